#pragma once

#include "document/cell_reachability.h"

#include <QThreadPool>
#include <atomic>
#include <functional>
#include <memory>

namespace geocover::document::detail {

/// One robot job (a reachability check or a base placement search): snapshots of its inputs,
/// a cancel flag, and its output. The worker writes the output, then sets `done`; the document
/// thread reads it only after seeing `done`.
struct RobotJob {
    enum class Kind { Reach, Place };
    Kind kind = Kind::Reach;
    quint64 generation = 0;
    RobotCell cell;
    CellRobot robot;
    std::vector<SetId> setIds;
    std::vector<std::shared_ptr<const SetNodes>> setNodes;
    std::vector<planning::ViewpointPose> poses; ///< world frame, set by set
    double stepMm = 200.0, yawStepDeg = 30.0;   ///< Place
    std::atomic<bool> cancel{false};
    std::atomic<bool> done{false};

    std::shared_ptr<CellReachability> reach; ///< at the cell's base, or the base found
    std::shared_ptr<BaseMap> map;            ///< Place
    XyzAbc placedBase{};                     ///< Place
    QString error;
    bool cancelled = false;
};

/// Runs the job; never throws (errors end up in job.error). `progress(done, total)` is called
/// from worker threads.
void runRobotJob(RobotJob& job, const std::function<void(int, int)>& progress) noexcept;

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
