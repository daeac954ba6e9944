#pragma once

#include "document/background_task.h"
#include "document/cell_simulation.h"
#include "document/project_data.h"

#include <QThreadPool>
#include <functional>
#include <memory>

namespace geocover::document::detail {

/// One simulation of the travel path (snapshots of its inputs); the task holds the cancel token
/// and the outcome.
struct SimulationJob : BackgroundTask<std::shared_ptr<const CellSimulation>> {
    SimulationJob();
    quint64 generation = 0;
    std::shared_ptr<CellSimulation> simulation; ///< inputs filled, result computed by the job
    geometry::TriangleMesh panel;               ///< in the world
    std::vector<std::shared_ptr<const SetNodes>> setNodes; ///< the nodes it was made for
    std::vector<SetId> setIds;
};

/// Builds the collision scene and simulates (in a worker); `progress(fraction)` from workers.
std::shared_ptr<const CellSimulation>
computeSimulation(const SimulationJob& job, const std::function<void(double)>& progress);

/// The Document's simulation state: the running job and the last result.
struct SimulationJobs {
    SimulationJobs();
    ~SimulationJobs(); ///< cancels the job and waits for the worker

    std::shared_ptr<SimulationJob> job;
    quint64 generation = 0;
    std::shared_ptr<const CellSimulation> result;
    /// The nodes of every set the result was made for (a set's nodes replaced: stale).
    std::vector<std::pair<SetId, std::shared_ptr<const SetNodes>>> nodes;
    std::unique_ptr<QThreadPool> pool;
};

} // namespace geocover::document::detail
