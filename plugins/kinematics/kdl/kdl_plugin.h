#pragma once

#include "pluginapi/kinematics_plugin.h"

#include <QObject>

namespace geocover::plugins {

/// The numeric KDL solver (robot::KdlSolver) for any six-axis chain.
class KdlKinematicsPlugin : public QObject, public pluginapi::KinematicsPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID GEOCOVER_KINEMATICS_IID FILE "kdl.json")
    Q_INTERFACES(geocover::pluginapi::KinematicsPlugin)

public:
    pluginapi::ParameterSchema parameters() const override;
    QString unsupportedReason(const robot::RobotModel& model) const override;
    std::unique_ptr<robot::KinematicsSolver>
    create(const robot::RobotModel& model, const pluginapi::ParameterValues& values) const override;
};

} // namespace geocover::plugins
