#include "kdl_plugin.h"

#include "robot/kdl_solver.h"

namespace geocover::plugins {

pluginapi::ParameterSchema KdlKinematicsPlugin::parameters() const {
    using pluginapi::param::whole;
    return {whole("restarts", 6, 0, 64,
                  tr("Starts tried after the seed, spread over the joint "
                     "ranges: more find more solutions, slower")),
            whole("iterations", 100, 10, 5000, tr("Iterations per start"))};
}

QString KdlKinematicsPlugin::unsupportedReason(const robot::RobotModel&) const {
    return {}; // any six revolute joints
}

std::unique_ptr<robot::KinematicsSolver>
KdlKinematicsPlugin::create(const robot::RobotModel& model,
                            const pluginapi::ParameterValues& values) const {
    robot::KdlOptions options;
    options.restarts = values.value("restarts", options.restarts).toInt();
    options.maxIterations = values.value("iterations", options.maxIterations).toInt();
    return std::make_unique<robot::KdlSolver>(model, options);
}

} // namespace geocover::plugins
