// The Document's simulation of the travel path with the robot cell (issue 16): in the background
// with progress and Cancel, every failure one message; the result stays until the cell, the
// panel or its placement, the travel path or a set's nodes change.
#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/path_json.h"
#include "document/placement.h"
#include "document/travel_staleness.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "simulation_job.h"

namespace geocover::document {

void Document::initSimulation() {
    m_simulation = std::make_shared<detail::SimulationJobs>();
    const auto drop = [this] { dropSimulation(tr("what was simulated changed")); };
    for (const auto signal :
         {&Document::cellChanged, &Document::placementChanged, &Document::panelChanged,
          &Document::travelSettingsChanged, &Document::documentReset, &Document::cameraChanged})
        connect(this, signal, this, drop);
    connect(this, &Document::setAdded, this, drop);
    connect(this, &Document::setRemoved, this, drop);
    // Renaming, recolouring or hiding a set keeps its nodes (shared, immutable): keep it.
    connect(this, &Document::setChanged, this, [this, drop](SetId id) {
        if (!m_simulation)
            return;
        const SavedSet* s = set(id);
        bool stale = !s;
        for (const auto& [setId, nodes] : m_simulation->nodes)
            stale = stale || (setId == id && nodes != s->nodes);
        if (const auto& job = m_simulation->job; job && !stale)
            for (std::size_t k = 0; k < job->setIds.size(); ++k)
                stale = stale || (job->setIds[k] == id && job->setNodes[k] != s->nodes);
        if (stale)
            drop();
    });
}

void Document::requestSimulation() {
    if (!m_data.cell)
        throw InputError("simulation: choose a robot first");
    if (!robotProvider())
        throw InputError("simulation: no robots are available");
    if (!hasPanel())
        throw InputError("simulation: there is no panel to check the robot against");
    if (m_data.travel.result.isEmpty())
        throw InputError("simulation: there is no travel path: plan one first");
    const TravelResult travel = travelFromJson(m_data.travel.result, QStringLiteral("travel path"));
    if (travel.path.order.empty())
        throw InputError("simulation: the travel path visits no viewpoint");
    if (const TravelStaleness stale = travelStaleness(*this, travel);
        stale != TravelStaleness::Current)
        throw InputError(("simulation: the travel path is out of date: " + stalenessText(stale) +
                          "; plan it again (Travel → Plan Path)")
                             .toStdString());
    auto job = std::make_shared<detail::SimulationJob>();
    auto simulation = std::make_shared<CellSimulation>();
    simulation->cell = *m_data.cell;
    // The camera's d0 is the tilt tolerance's pivot and bounds the stand-off, as in `simulate`.
    simulation->reach = simulation->cell.reachOptions(&m_data.camera);
    simulation->robot = robotProvider()->load(simulation->cell); // InputError in one line
    simulation->collision = simulationCollisionOptions(simulation->cell);
    simulation->settings =
        simulationSettings(*simulation->robot.model, simulation->cell, travel.path.settings);
    simulation->stops = travel.path.order;
    job->simulation = std::move(simulation);
    job->panel = panelMesh()->mesh();
    for (geometry::Vec3& p : job->panel.positions)
        p = placePoint(m_data.placement, p);
    for (const SavedSet& s : m_data.sets) {
        job->setIds.push_back(s.id);
        job->setNodes.push_back(s.nodes);
    }

    if (m_simulation->job) {
        m_simulation->job->cancel();
        m_simulation->job.reset();
        emit simulationFinished(false, tr("superseded by a new request"));
    }
    job->generation = ++m_simulation->generation;
    m_simulation->job = job;
    const quint64 generation = job->generation;
    const auto work = [this, generation](const detail::SimulationJob& j) {
        return detail::computeSimulation(j, [this, generation](double fraction) {
            postToThreadOf(this, [this, generation, fraction] {
                if (m_simulation->job && m_simulation->job->generation == generation)
                    emit simulationProgress(fraction);
            });
        });
    };
    runInBackground(
        *m_simulation->pool, this, job, work,
        [this](const std::shared_ptr<detail::SimulationJob>& j) { deliverSimulation(j); });
}

void Document::deliverSimulation(const std::shared_ptr<detail::SimulationJob>& job) {
    if (job != m_simulation->job)
        return; // superseded or cancelled: dropped
    m_simulation->job.reset();
    const auto& outcome = job->outcome();
    if (!outcome.succeeded()) {
        emit simulationFinished(false, outcome.cancelled ? tr("cancelled") : outcome.error);
        return;
    }
    m_simulation->result = *outcome.result;
    m_simulation->nodes.clear();
    for (std::size_t k = 0; k < job->setIds.size(); ++k)
        m_simulation->nodes.emplace_back(job->setIds[k], job->setNodes[k]);
    const CellSimulation& s = *m_simulation->result;
    emit simulationChanged();
    emit simulationFinished(true, tr("cycle time %1 s, %2 collision(s), %3 flip(s)")
                                      .arg(s.result.cycleTimeS, 0, 'f', 1)
                                      .arg(s.result.collisions)
                                      .arg(s.flips()));
}

void Document::cancelSimulation() {
    if (!m_simulation || !m_simulation->job)
        return;
    m_simulation->job->cancel();
    m_simulation->job.reset();
    emit simulationFinished(false, tr("cancelled"));
}

bool Document::waitForSimulation(int timeoutMs) {
    if (!m_simulation->job)
        return true;
    if (!m_simulation->pool->waitForDone(timeoutMs))
        return false;
    if (const auto job = m_simulation->job; job->claim())
        deliverSimulation(job);
    return true;
}

bool Document::isSimulationRunning() const {
    return m_simulation && m_simulation->job != nullptr;
}

std::shared_ptr<const CellSimulation> Document::simulation() const {
    return m_simulation ? m_simulation->result : nullptr;
}

void Document::dropSimulation(const QString& reason) {
    if (!m_simulation)
        return;
    if (m_simulation->job) {
        m_simulation->job->cancel();
        m_simulation->job.reset();
        emit simulationFinished(false, reason);
    }
    if (m_simulation->result) {
        m_simulation->result.reset();
        m_simulation->nodes.clear();
        emit simulationChanged();
    }
}

} // namespace geocover::document
