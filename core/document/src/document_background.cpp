// Background work of the Document: previews and automatic coverage. Jobs get snapshots of their
// inputs, run in the document's thread pools, poll an atomic cancel flag, and post their result
// back to the document's thread, where a generation check drops superseded results.
#include "background_jobs.h"
#include "document/cell_simulation.h"
#include "document/commands/set_commands.h"
#include "document/criterion_provider.h"
#include "document/document.h"
#include "document/placement.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"

#include <QDeadlineTimer>
#include <QThreadPool>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>

namespace geocover::document {
namespace {

const Preview kNoPreview;

} // namespace

const Preview& Document::preview(SessionId id) const {
    const auto it = m_previews.find(id);
    return it == m_previews.end() ? kNoPreview : it->second;
}

planning::InsertionOptions Document::insertionOptions(const planning::CameraModel& camera) const {
    planning::InsertionOptions options;
    options.camera = camera;
    options.searchAngleDeg = m_data.planning.searchAngleDeg;
    options.flipOuterSide = m_data.outerSideFlipped;
    return options;
}

std::vector<geometry::Vec3> Document::savedPositions() const {
    std::vector<geometry::Vec3> positions;
    for (const SavedSet& s : m_data.sets)
        for (const planning::Node& n : s.nodes->nodes)
            positions.push_back(n.position);
    return positions;
}

void Document::setPreviewState(SessionId id, PreviewState state, const QString& error) {
    Preview& p = m_previews[id];
    p.state = state;
    p.error = error;
    if (state == PreviewState::None || state == PreviewState::Failed)
        p.result.reset();
    emit previewStateChanged(id);
    if (state == PreviewState::Failed)
        emit previewFailed(id, error);
}

bool Document::requestPreview(SessionId id) {
    const StartSession* s = session(id);
    if (!s)
        return false;
    m_previewRequests.erase(id);
    m_spentPreviews.erase(id); // asked for explicitly: computed again even after a save
    if (const auto it = m_previewJobs.find(id); it != m_previewJobs.end()) {
        it->second->cancel(); // superseded
        m_previewJobs.erase(it);
    }
    const quint64 generation = ++m_generationCounter;
    m_previewGeneration[id] = generation;
    if (!hasPanel() || !s->start) {
        setPreviewState(id, PreviewState::None);
        return false;
    }
    std::unique_ptr<planning::StoppageCriterion> criterion;
    try {
        if (!m_criteria)
            throw InputError("no stoppage criteria are available (no criterion plugin loaded)");
        criterion = m_criteria->create(s->criterionId, s->criterionParameters);
        if (!criterion)
            throw InputError("criterion '" + s->criterionId.toStdString() + "' is not available");
    } catch (const std::exception& e) {
        setPreviewState(id, PreviewState::Failed, QString::fromStdString(e.what()));
        return false;
    }
    auto job = std::make_shared<detail::PreviewJob>();
    job->session = id;
    job->generation = generation;
    job->mesh = m_data.panel.mesh;
    job->start.point = *s->start;
    job->start.angleDeg = s->angleDeg;
    job->start.direction = defaultStartDirection(m_data.placement);
    job->options = insertionOptions(sessionCamera(id));
    job->criterion = std::move(criterion);
    job->savedPositions = savedPositions();
    m_previewJobs[id] = job;
    setPreviewState(id, PreviewState::Pending);
    runInBackground(
        *m_previewPool, this, job, [](detail::PreviewJob& j) { return detail::computePreview(j); },
        [this](const std::shared_ptr<detail::PreviewJob>& j) { deliverPreview(j); });
    return true;
}

void Document::requestAllPreviews() {
    for (const StartSession& s : m_data.sessions)
        requestPreview(s.id);
}

void Document::deliverPreview(std::shared_ptr<detail::PreviewJob> job) {
    const auto it = m_previewJobs.find(job->session);
    if (it == m_previewJobs.end() || it->second != job)
        return; // superseded or cancelled: dropped
    m_previewJobs.erase(it);
    if (m_previewGeneration[job->session] != job->generation)
        return;
    const TaskOutcome<detail::PreviewResult>& outcome = job->outcome();
    if (outcome.cancelled) {
        setPreviewState(job->session,
                        m_previews[job->session].result ? PreviewState::Stale : PreviewState::None);
    } else if (!outcome.succeeded()) {
        setPreviewState(job->session, PreviewState::Failed, outcome.error);
    } else {
        m_previews[job->session].result = *outcome.result;
        setPreviewState(job->session, PreviewState::Ready);
        emit previewReady(job->session);
    }
}

void Document::cancelPreview(SessionId id) {
    m_previewRequests.erase(id);
    const auto it = m_previewJobs.find(id);
    if (it == m_previewJobs.end())
        return;
    it->second->cancel();
    m_previewJobs.erase(it);
    m_previewGeneration[id] = ++m_generationCounter;
    setPreviewState(id, m_previews[id].result ? PreviewState::Stale : PreviewState::None);
}

void Document::cancelAllPreviews() {
    std::vector<SessionId> ids;
    for (const auto& [id, job] : m_previewJobs)
        ids.push_back(id);
    for (SessionId id : m_previewRequests)
        ids.push_back(id);
    for (SessionId id : ids)
        cancelPreview(id);
}

bool Document::waitForPreview(int timeoutMs) {
    const QDeadlineTimer deadline(timeoutMs < 0 ? QDeadlineTimer::Forever
                                                : QDeadlineTimer(timeoutMs));
    while (!m_previewRequests.empty() || !m_previewJobs.empty()) {
        flushPreviewRequests();
        const qint64 left = deadline.remainingTime();
        if (!m_previewPool->waitForDone(left < 0 ? -1 : int(std::min<qint64>(left, 1 << 30))))
            return false;
        std::vector<std::shared_ptr<detail::PreviewJob>> jobs;
        for (const auto& [id, job] : m_previewJobs)
            jobs.push_back(job);
        for (const auto& job : jobs)
            if (job->claim())
                deliverPreview(job); // may start new requests through the signals
        if (deadline.hasExpired() && (!m_previewRequests.empty() || !m_previewJobs.empty()))
            return false;
    }
    return true;
}

bool Document::isPreviewRunning() const {
    return !m_previewJobs.empty() || !m_previewRequests.empty();
}

void Document::setAutoPreview(bool on) {
    m_autoPreview = on;
    if (on)
        for (const StartSession& s : m_data.sessions)
            if (preview(s.id).state != PreviewState::Ready &&
                preview(s.id).state != PreviewState::Pending)
                invalidatePreview(s.id);
}

void Document::invalidatePreview(SessionId id) {
    if (const auto it = m_previewJobs.find(id); it != m_previewJobs.end()) {
        it->second->cancel();
        m_previewJobs.erase(it);
    }
    m_previewGeneration[id] = ++m_generationCounter;
    const Preview& p = preview(id);
    if (m_spentPreviews.count(id) > 0) {
        setPreviewState(id, PreviewState::None); // saved: empty until the session changes
    } else if (m_autoPreview) {
        m_previewRequests.insert(id);
        m_previewTimer->start();
        setPreviewState(id, PreviewState::Pending);
    } else {
        setPreviewState(id, p.result ? PreviewState::Stale : PreviewState::None);
    }
}

void Document::invalidateAllPreviews() {
    for (const StartSession& s : m_data.sessions)
        invalidatePreview(s.id);
}

void Document::flushPreviewRequests() {
    const std::set<SessionId> ids = std::move(m_previewRequests);
    m_previewRequests.clear();
    for (SessionId id : ids)
        requestPreview(id);
}

// --- Automatic coverage ------------------------------------------------------------------------

namespace {

// What the reachable-only filter is built from: the cell's robot (loaded here, so a broken
// URDF is the request's one message), its reach options with the camera's depth, the panel
// placement, and the collision options the simulation uses.
detail::AutoCoverageJob::Reach reachInputs(const Document& d, const RobotProvider* provider) {
    if (!d.cell())
        throw InputError("automatic coverage: only reachable viewpoints asks for a robot cell: "
                         "choose a robot first");
    if (!provider)
        throw InputError("automatic coverage: no robots are available");
    detail::AutoCoverageJob::Reach reach;
    reach.robot = provider->load(*d.cell()); // InputError in one line
    reach.options = d.cell()->reachOptions(&d.camera());
    reach.placement.rotation = d.placement().topLeftCorner<3, 3>();
    reach.placement.translation = d.placement().topRightCorner<3, 1>();
    reach.collision = simulationCollisionOptions(*d.cell());
    return reach;
}

} // namespace

void Document::requestAutoCoverage(const AutoCoverageRequest& request) {
    if (!hasPanel())
        throw InputError("automatic coverage: there is no panel");
    if (!m_criteria)
        throw InputError("automatic coverage: no stoppage criteria are available");
    if (!m_planners || m_planners->ids().isEmpty())
        throw InputError("automatic coverage: no coverage planner plugin is loaded");
    if (!(request.targetCoverage > 0.0 && request.targetCoverage <= 1.0))
        throw InputError("automatic coverage: the target coverage must lie in (0, 1]");
    AutoCoverageRequest checked = request;
    checked.criterionParameters =
        m_criteria->validate(request.criterionId, request.criterionParameters);
    checked.plannerParameters = m_planners->validate(request.plannerId, request.plannerParameters);
    planning::CameraModel camera = m_data.camera;
    camera.projectionFactor = request.projectionFactor;
    camera.validate();
    auto job = std::make_shared<detail::AutoCoverageJob>();
    job->planners = m_planners;
    job->models = m_coverageModels;
    job->criterion = m_criteria->create(checked.criterionId, checked.criterionParameters);
    job->mesh = m_data.panel.mesh;
    for (const SavedSet& s : m_data.sets)
        job->existing.insert(job->existing.end(), s.nodes->nodes.begin(), s.nodes->nodes.end());
    job->insertion = insertionOptions(camera);
    job->coverage = request.coverage;
    // The document's zone unless the request brings its own.
    if (job->coverage.faceMask.empty())
        job->coverage.faceMask = inspectionZone();
    job->request = checked;
    if (request.reachableOnly)
        job->reach = reachInputs(*this, robotProvider());
    abandonAutoCoverage(tr("superseded by a new request"));
    m_autoJob = job;
    const auto work = [this, job](detail::AutoCoverageJob& j) {
        return detail::computeAutoCoverage(j, [this, job](double fraction, double coverage) {
            postToThreadOf(this, [this, job, fraction, coverage] {
                if (job == m_autoJob)
                    emit autoCoverageProgress(fraction, coverage);
            });
        });
    };
    runInBackground(
        *m_autoPool, this, job, work,
        [this](const std::shared_ptr<detail::AutoCoverageJob>& j) { deliverAutoCoverage(j); });
}

namespace {

// A saved set's name for a planned set: grids grown by the criterion are numbered on from the
// document's sets, gap filling is "gap fill", anything else keeps the planner's name.
QString plannedSetName(const CoveragePlanSet& set, int& counter) {
    ++counter;
    if (!set.grid)
        return Document::tr("gap fill");
    if (set.stats || set.name.isEmpty())
        return Document::tr("auto %1").arg(counter);
    return set.name;
}

} // namespace

void Document::deliverAutoCoverage(std::shared_ptr<detail::AutoCoverageJob> job) {
    if (job != m_autoJob)
        return;
    m_autoJob.reset();
    const TaskOutcome<CoveragePlan>& outcome = job->outcome();
    if (!outcome.succeeded()) {
        m_autoOutcome = {};
        m_autoOutcome.message = outcome.cancelled ? tr("cancelled") : outcome.error;
        emit autoCoverageFinished(false, m_autoOutcome.message);
        return;
    }
    const CoveragePlan& plan = *outcome.result;
    const AutoCoverageRequest& r = job->request;
    int added = 0;
    int viewpoints = 0;
    if (plan.viewpoints() > 0) {
        m_undo->beginMacro(tr("Automatic coverage"));
        int n = static_cast<int>(m_data.sets.size());
        for (const CoveragePlanSet& planned : plan.sets) {
            if (planned.nodes.empty())
                continue;
            SavedSet set;
            set.id = allocateSetId();
            set.name = plannedSetName(planned, n);
            set.colour = defaultSetColour(idValue(set.id));
            set.origin = {planned.nodes.front().position, planned.startAngleDeg,
                          plan.gridPf.value_or(r.projectionFactor), r.criterionId,
                          r.criterionParameters};
            auto nodes = std::make_shared<SetNodes>();
            for (const planning::Node& node : planned.nodes)
                nodes->nodes.push_back(detail::savedNode(node));
            set.nodes = std::move(nodes);
            if (planned.stats) {
                set.stats = *planned.stats;
            } else {
                set.stats.nodes = planned.nodes.size();
                set.stats.leaves = planned.nodes.size();
            }
            ++added;
            viewpoints += static_cast<int>(planned.nodes.size());
            m_undo->push(new AddSetCommand(*this, std::move(set)));
        }
        m_undo->endMacro();
    }
    m_autoOutcome = {};
    m_autoOutcome.finished = true;
    m_autoOutcome.message = plan.stopReason;
    m_autoOutcome.setsAdded = added;
    m_autoOutcome.viewpointsAdded = viewpoints;
    m_autoOutcome.coverage = plan.coverage;
    m_autoOutcome.lowerBound = plan.lowerBound.value_or(-1.0);
    m_autoOutcome.figures = plan.figures;
    m_autoOutcome.reachableOnly = r.reachableOnly;
    m_autoOutcome.reachable = plan.admissible;
    // The run's own evaluation is of the sets as they are now (the ones it added included).
    setCoverage(plan.coverage);
    emit autoCoverageFinished(true, m_autoOutcome.message);
}

void Document::abandonAutoCoverage(const QString& reason) {
    if (!m_autoJob)
        return;
    m_autoJob->cancel();
    m_autoJob.reset();
    m_autoOutcome = {};
    m_autoOutcome.message = reason;
    emit autoCoverageFinished(false, reason);
}

void Document::cancelAutoCoverage() {
    abandonAutoCoverage(tr("cancelled"));
}

bool Document::waitForAutoCoverage(int timeoutMs) {
    if (!m_autoJob)
        return true;
    if (!m_autoPool->waitForDone(timeoutMs))
        return false;
    if (const auto job = m_autoJob; job->claim())
        deliverAutoCoverage(job);
    return true;
}

} // namespace geocover::document
