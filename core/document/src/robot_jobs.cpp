#include "robot_jobs.h"

#include "planning/cancel.h"

namespace geocover::document::detail {

namespace {

// Reports every this many viewpoints: often enough for a bar, rare enough to cost nothing.
constexpr std::size_t kProgressStride = 64;

std::shared_ptr<CellReachability> reachAt(const RobotJob& job, const RobotCell& cell,
                                          const robot::ReachOptions& options,
                                          const std::function<void(int, int)>& progress) {
    const robot::ReachEvaluator evaluator(*job.robot.model, *job.robot.solver, options);
    auto out = std::make_shared<CellReachability>();
    out->cell = cell;
    out->robot = job.robot;
    const auto total = static_cast<int>(job.poses.size());
    std::size_t k = 0;
    const robot::JointVector* seed = nullptr;
    for (std::size_t s = 0; s < job.setIds.size(); ++s) {
        CellReachability::SetReach& set = out->sets[job.setIds[s]];
        set.nodes = job.setNodes[s];
        set.viewpoints.reserve(set.nodes->nodes.size());
        for (std::size_t n = 0; n < set.nodes->nodes.size(); ++n, ++k) {
            if (job.isCancelled())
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

RobotRun runPlacement(const RobotJob& job, const std::function<void(int, int)>& progress) {
    const robot::ReachOptions options = job.cell.reachOptions(&job.camera);
    const robot::ReachEvaluator evaluator(*job.robot.model, *job.robot.solver, options);
    robot::PlacementOptions search;
    search.z = job.cell.base[2];
    search.step = job.stepMm;
    search.yawStepDeg = job.yawStepDeg;
    search.yawMinDeg = job.cell.placementYawMinDeg;
    search.yawMaxDeg = job.cell.placementYawMaxDeg;
    if (job.cell.searchesHeight()) {
        search.zMin = job.cell.placementZMinMm;
        search.zMax = job.cell.placementZMaxMm;
        search.zStep = job.cell.placementZStepMm;
    }
    search.cancelled = [&job] { return job.isCancelled(); };
    search.progress = progress;
    const robot::PlacementResult placed = robot::placeBase(evaluator, job.poses, search);
    RobotRun run;
    run.map = std::make_shared<BaseMap>(
        baseMapFromPlacement(placed, search.step, search.z, static_cast<int>(job.poses.size())));
    // The base stays upright (placeBase turns yaw only): x, y, A, and z when searched.
    run.placedBase = job.cell.base;
    run.placedBase[0] = placed.best.x;
    run.placedBase[1] = placed.best.y;
    run.placedBase[2] = placed.best.z;
    run.placedBase[3] =
        placed.best.yawDeg > 180.0 ? placed.best.yawDeg - 360.0 : placed.best.yawDeg;
    run.placedBase[4] = 0.0;
    run.placedBase[5] = 0.0;
    RobotCell placedCell = job.cell;
    placedCell.base = run.placedBase;
    run.reach = reachAt(job, placedCell, placedCell.reachOptions(&job.camera), {});
    return run;
}

} // namespace

RobotJob::RobotJob()
    : BackgroundTask(QStringLiteral("checking the robot's reach")) {}

RobotRun computeRobotJob(const RobotJob& job, const std::function<void(int, int)>& progress) {
    if (job.kind == RobotJob::Kind::Place)
        return runPlacement(job, progress);
    RobotRun run;
    run.reach = reachAt(job, job.cell, job.cell.reachOptions(&job.camera), progress);
    return run;
}

RobotJobs::RobotJobs()
    : pool(std::make_unique<QThreadPool>()) {
    pool->setMaxThreadCount(1);
}

RobotJobs::~RobotJobs() {
    if (job)
        job->cancel();
    pool->waitForDone();
}

} // namespace geocover::document::detail
