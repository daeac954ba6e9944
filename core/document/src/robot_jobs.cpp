#include "robot_jobs.h"

#include "planning/cancel.h"

#include <new>

namespace geocover::document::detail {

namespace {

// Reports every this many viewpoints: often enough for a bar, rare enough to cost nothing.
constexpr std::size_t kProgressStride = 64;

std::shared_ptr<CellReachability> reachAt(const RobotJob& job, const robot::ReachOptions& options,
                                          const std::function<void(int, int)>& progress) {
    const robot::ReachEvaluator evaluator(*job.robot.model, *job.robot.solver, options);
    auto out = std::make_shared<CellReachability>();
    out->cell = job.cell;
    out->robot = job.robot;
    const auto total = static_cast<int>(job.poses.size());
    std::size_t k = 0;
    const robot::JointVector* seed = nullptr;
    for (std::size_t s = 0; s < job.setIds.size(); ++s) {
        CellReachability::SetReach& set = out->sets[job.setIds[s]];
        set.nodes = job.setNodes[s];
        set.viewpoints.reserve(set.nodes->nodes.size());
        for (std::size_t n = 0; n < set.nodes->nodes.size(); ++n, ++k) {
            if (job.cancel.load(std::memory_order_relaxed))
                throw planning::Cancelled();
            // Seeded with the previous reachable solution, as robot::ReachEvaluator::evaluateAll.
            set.viewpoints.push_back(evaluator.evaluate(job.poses[k], seed));
            const robot::ViewpointReach& r = set.viewpoints.back();
            ++out->counts[static_cast<std::size_t>(r.status)];
            if (r.reachable())
                seed = &r.joints;
            if (progress && (k + 1) % kProgressStride == 0)
                progress(static_cast<int>(k + 1), total);
        }
    }
    return out;
}

void runPlacement(RobotJob& job, const std::function<void(int, int)>& progress) {
    const robot::ReachOptions options = job.cell.reachOptions();
    const robot::ReachEvaluator evaluator(*job.robot.model, *job.robot.solver, options);
    robot::PlacementOptions search;
    search.z = job.cell.base[2];
    search.step = job.stepMm;
    search.yawStepDeg = job.yawStepDeg;
    search.cancelled = [&job] { return job.cancel.load(std::memory_order_relaxed); };
    search.progress = progress;
    const robot::PlacementResult placed = robot::placeBase(evaluator, job.poses, search);
    job.map = std::make_shared<BaseMap>(
        baseMapFromPlacement(placed, search.step, search.z, static_cast<int>(job.poses.size())));
    // The base stays upright (placeBase turns yaw only): keep x, y, A; z as it was.
    job.placedBase = job.cell.base;
    job.placedBase[0] = placed.best.x;
    job.placedBase[1] = placed.best.y;
    job.placedBase[3] =
        placed.best.yawDeg > 180.0 ? placed.best.yawDeg - 360.0 : placed.best.yawDeg;
    job.placedBase[4] = 0.0;
    job.placedBase[5] = 0.0;
    job.cell.base = job.placedBase;
    job.reach = reachAt(job, job.cell.reachOptions(), {});
}

} // namespace

void runRobotJob(RobotJob& job, const std::function<void(int, int)>& progress) noexcept {
    try {
        if (job.kind == RobotJob::Kind::Reach)
            job.reach = reachAt(job, job.cell.reachOptions(), progress);
        else
            runPlacement(job, progress);
    } catch (const planning::Cancelled&) {
        job.cancelled = true;
    } catch (const std::bad_alloc&) {
        job.error = QStringLiteral("out of memory in the robot job");
    } catch (const std::exception& e) {
        job.error = QString::fromStdString(e.what());
    } catch (...) {
        job.error = QStringLiteral("unknown error in the robot job");
    }
    job.done.store(true, std::memory_order_release);
}

RobotJobs::RobotJobs()
    : pool(std::make_unique<QThreadPool>()) {
    pool->setMaxThreadCount(1);
}

RobotJobs::~RobotJobs() {
    if (job)
        job->cancel = true;
    pool->waitForDone();
}

} // namespace geocover::document::detail
