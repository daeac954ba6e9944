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

void Document::requestRobotPlacement(double stepMm, double yawStepDeg) {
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
        m_robot->job->cancel = true;
        m_robot->job.reset();
        emit robotJobFinished(false, tr("superseded by a new request"));
    }
    job->generation = ++m_robot->generation;
    m_robot->job = job;
    const quint64 generation = job->generation;
    m_robot->pool->start([this, job, generation] {
        detail::runRobotJob(*job, [this, generation](int done, int total) {
            QMetaObject::invokeMethod(
                this,
                [this, generation, done, total] {
                    if (m_robot->job && m_robot->job->generation == generation)
                        emit robotJobProgress(done, total);
                },
                Qt::QueuedConnection);
        });
        QMetaObject::invokeMethod(
            this, [this, generation] { deliverRobotJob(generation); }, Qt::QueuedConnection);
    });
}

void Document::deliverRobotJob(quint64 generation) {
    const std::shared_ptr<detail::RobotJob> job = m_robot->job;
    if (!job || job->generation != generation || !job->done.load(std::memory_order_acquire))
        return;
    m_robot->job.reset();
    if (job->cancelled || !job->error.isEmpty()) {
        emit robotJobFinished(false, job->cancelled ? tr("cancelled") : job->error);
        return;
    }
    QString message;
    if (job->kind == detail::RobotJob::Kind::Place) {
        m_robot->delivering = true;
        std::optional<RobotCell> placed = m_data.cell;
        placed->base = job->placedBase;
        setCell(placed, tr("Place robot automatically"));
        m_robot->delivering = false;
        m_robot->map = job->map;
        m_robot->mapCell = job->cell;
        message = tr("robot placed at x %1, y %2 mm, yaw %3°: ")
                      .arg(job->placedBase[0], 0, 'f', 0)
                      .arg(job->placedBase[1], 0, 'f', 0)
                      .arg(job->placedBase[3], 0, 'f', 1);
    }
    m_robot->reach = job->reach;
    message +=
        tr("%1 of %2 viewpoints reachable").arg(job->reach->reachable()).arg(job->reach->total());
    emit reachabilityChanged();
    emit robotJobFinished(true, message);
}

void Document::cancelRobotJob() {
    if (!m_robot->job)
        return;
    m_robot->job->cancel = true;
    m_robot->job.reset();
    emit robotJobFinished(false, tr("cancelled"));
}

bool Document::waitForRobotJob(int timeoutMs) {
    if (!m_robot->job)
        return true;
    if (!m_robot->pool->waitForDone(timeoutMs))
        return false;
    deliverRobotJob(m_robot->job->generation);
    return true;
}

bool Document::isRobotJobRunning() const {
    return m_robot && m_robot->job != nullptr;
}

} // namespace geocover::document
