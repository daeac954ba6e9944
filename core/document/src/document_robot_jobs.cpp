// The Document's robot jobs: reachability of the saved viewpoints and the base placement
// search, in the background with progress and Cancel, every failure one message.
#include "document/document.h"
#include "document/placement.h"
#include "geometry/error.h"
#include "robot_jobs.h"

#include <QUndoStack>

namespace geocover::document {

namespace {

std::shared_ptr<detail::RobotJob> makeJob(const Document& d, const RobotProvider* provider,
                                          const char* what) {
    const std::string name(what);
    if (!d.cell())
        throw InputError(name + ": choose a robot first");
    if (!provider)
        throw InputError(name + ": no robots are available");
    auto job = std::make_shared<detail::RobotJob>();
    job->cell = *d.cell();
    job->camera = d.camera();
    for (const SavedSet& s : d.sets()) {
        job->setIds.push_back(s.id);
        job->setNodes.push_back(s.nodes);
        for (const planning::Node& n : s.nodes->nodes)
            job->poses.push_back(placeNode(d.placement(), n).viewpoint);
    }
    if (job->poses.empty())
        throw InputError(name + ": there are no saved viewpoints");
    job->robot = provider->load(job->cell); // throws InputError in one line
    return job;
}

} // namespace

void Document::requestReachability() {
    auto job = makeJob(*this, m_robot->provider, "reachability");
    job->kind = detail::RobotJob::Kind::Reach;
    startRobotJob(std::move(job));
}

void Document::requestRobotPlacement(std::optional<double> step, std::optional<double> yawStep) {
    const double stepMm = step.value_or(cell() ? cell()->placementStepMm : 200.0);
    const double yawStepDeg = yawStep.value_or(cell() ? cell()->placementYawStepDeg : 30.0);
    if (!(stepMm >= 10.0) || !(yawStepDeg >= 1.0 && yawStepDeg <= 360.0))
        throw InputError("robot placement: the step must be at least 10 mm and the yaw step "
                         "within [1, 360] degrees");
    auto job = makeJob(*this, m_robot->provider, "robot placement");
    job->kind = detail::RobotJob::Kind::Place;
    job->stepMm = stepMm;
    job->yawStepDeg = yawStepDeg;
    startRobotJob(std::move(job));
}

void Document::startRobotJob(std::shared_ptr<detail::RobotJob> job) {
    if (m_robot->job) {
        m_robot->job->cancel();
        m_robot->job.reset();
        emit robotJobFinished(false, tr("superseded by a new request"));
    }
    job->generation = ++m_robot->generation;
    m_robot->job = job;
    const quint64 generation = job->generation;
    const auto work = [this, generation](const detail::RobotJob& j) {
        return detail::computeRobotJob(j, [this, generation](int done, int total) {
            postToThreadOf(this, [this, generation, done, total] {
                if (m_robot->job && m_robot->job->generation == generation)
                    emit robotJobProgress(done, total);
            });
        });
    };
    runInBackground(*m_robot->pool, this, job, work,
                    [this](const std::shared_ptr<detail::RobotJob>& j) { deliverRobotJob(j); });
}

void Document::deliverRobotJob(const std::shared_ptr<detail::RobotJob>& job) {
    if (job != m_robot->job)
        return; // superseded or cancelled: dropped
    m_robot->job.reset();
    const TaskOutcome<detail::RobotRun>& outcome = job->outcome();
    if (!outcome.succeeded()) {
        emit robotJobFinished(false, outcome.cancelled ? tr("cancelled") : outcome.error);
        return;
    }
    const detail::RobotRun& run = *outcome.result;
    QString message;
    if (job->kind == detail::RobotJob::Kind::Place) {
        m_robot->delivering = true;
        std::optional<RobotCell> placed = m_data.cell;
        placed->base = run.placedBase;
        setCell(placed, tr("Place robot automatically"));
        m_robot->delivering = false;
        m_robot->map = run.map;
        m_robot->mapCell = job->cell;
        message = job->cell.searchesHeight()
                      ? tr("robot placed at x %1, y %2, height %3 mm, yaw %4°: ")
                            .arg(run.placedBase[0], 0, 'f', 0)
                            .arg(run.placedBase[1], 0, 'f', 0)
                            .arg(run.placedBase[2], 0, 'f', 0)
                            .arg(run.placedBase[3], 0, 'f', 1)
                      : tr("robot placed at x %1, y %2 mm, yaw %3°: ")
                            .arg(run.placedBase[0], 0, 'f', 0)
                            .arg(run.placedBase[1], 0, 'f', 0)
                            .arg(run.placedBase[3], 0, 'f', 1);
    }
    m_robot->reach = run.reach;
    message +=
        tr("%1 of %2 viewpoints reachable").arg(run.reach->reachable()).arg(run.reach->total());
    emit reachabilityChanged();
    emit robotJobFinished(true, message);
}

void Document::cancelRobotJob() {
    if (!m_robot->job)
        return;
    m_robot->job->cancel();
    m_robot->job.reset();
    emit robotJobFinished(false, tr("cancelled"));
}

bool Document::waitForRobotJob(int timeoutMs) {
    if (!m_robot->job)
        return true;
    if (!m_robot->pool->waitForDone(timeoutMs))
        return false;
    if (const auto job = m_robot->job; job->claim())
        deliverRobotJob(job);
    return true;
}

bool Document::isRobotJobRunning() const {
    return m_robot && m_robot->job != nullptr;
}

} // namespace geocover::document
