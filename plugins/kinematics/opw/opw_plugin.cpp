#include "opw_plugin.h"

#include "geometry/error.h"
#include "robot/opw_solver.h"

namespace geocover::plugins {

pluginapi::ParameterSchema OpwKinematicsPlugin::parameters() const {
    return {};
}

QString OpwKinematicsPlugin::unsupportedReason(const robot::RobotModel& model) const {
    try {
        robot::deriveOpwParameters(model);
        return {};
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
}

std::unique_ptr<robot::KinematicsSolver>
OpwKinematicsPlugin::create(const robot::RobotModel& model,
                            const pluginapi::ParameterValues&) const {
    return std::make_unique<robot::OpwSolver>(model);
}

} // namespace geocover::plugins
