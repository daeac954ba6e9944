#pragma once

#include "document/background_task.h"
#include "document/cell_reachability.h"

#include <QThreadPool>
#include <functional>
#include <memory>

namespace geocover::document::detail {

/// What a robot job found.
struct RobotRun {
    std::shared_ptr<CellReachability> reach; ///< at the cell's base, or the base found
    std::shared_ptr<BaseMap> map;            ///< Place
    XyzAbc placedBase{};                     ///< Place
};

/// One robot job (a reachability check or a base placement search): snapshots of its inputs;
/// the task (document/background_task.h) holds the cancel token and the outcome.
struct RobotJob : BackgroundTask<RobotRun> {
    RobotJob();
    enum class Kind { Reach, Place };
    Kind kind = Kind::Reach;
    quint64 generation = 0;
    RobotCell cell;
    CellRobot robot;
    std::vector<SetId> setIds;
    std::vector<std::shared_ptr<const SetNodes>> setNodes;
    std::vector<planning::ViewpointPose> poses; ///< world frame, set by set
    planning::CameraModel camera; ///< its d0: the tilt pivot and depth band of the tolerances
    double stepMm = 200.0, yawStepDeg = 30.0;   ///< Place (the yaw range is the cell's)
};

/// Runs the job (in a worker); `progress(done, total)` is called from worker threads.
RobotRun computeRobotJob(const RobotJob& job, const std::function<void(int, int)>& progress);

/// The Document's robot state: provider, the running job, the last results.
struct RobotJobs {
    RobotJobs();
    ~RobotJobs(); ///< cancels the job and waits for the worker

    const RobotProvider* provider = nullptr;
    std::shared_ptr<RobotJob> job;
    quint64 generation = 0;
    std::shared_ptr<const CellReachability> reach;
    std::shared_ptr<const BaseMap> map;
    RobotCell mapCell;       ///< the cell the map was searched for
    bool delivering = false; ///< the job's own cell change must not cancel or drop it
    std::unique_ptr<QThreadPool> pool;
};

} // namespace geocover::document::detail
