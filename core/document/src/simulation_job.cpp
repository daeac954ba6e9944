#include "simulation_job.h"

#include "planning/cancel.h"

namespace geocover::document::detail {

SimulationJob::SimulationJob()
    : BackgroundTask(QStringLiteral("simulating the robot's program")) {}

std::shared_ptr<const CellSimulation>
computeSimulation(const SimulationJob& job, const std::function<void(double)>& progress) {
    auto out = std::make_shared<CellSimulation>(*job.simulation);
    const robot::RobotModel& model = *out->robot.model;
    const robot::KinematicsSolver& solver = *out->robot.solver;
    const motion::CollisionScene scene(model, job.panel, out->collision);
    if (job.isCancelled())
        throw planning::Cancelled();
    const robot::ReachEvaluator evaluator(model, solver, out->reach);
    std::vector<planning::ViewpointPose> poses;
    poses.reserve(out->stops.size());
    for (const planning::TravelStop& stop : out->stops)
        poses.push_back(stop.pose);
    out->result = motion::simulate(evaluator, solver, scene, poses, out->settings,
                                   [&job, &progress](double fraction) {
                                       if (progress)
                                           progress(fraction);
                                       return !job.isCancelled();
                                   });
    if (out->result.cancelled)
        throw planning::Cancelled();
    return out;
}

SimulationJobs::SimulationJobs()
    : pool(std::make_unique<QThreadPool>()) {
    pool->setMaxThreadCount(1);
}

SimulationJobs::~SimulationJobs() {
    if (job)
        job->cancel();
    pool->waitForDone();
}

} // namespace geocover::document::detail
