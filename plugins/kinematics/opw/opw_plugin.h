#pragma once

#include "pluginapi/kinematics_plugin.h"

#include <QObject>

namespace geocover::plugins {

/// The closed-form OPW solver (robot::OpwSolver) for ortho-parallel arms with a spherical wrist.
class OpwKinematicsPlugin : public QObject, public pluginapi::KinematicsPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID GEOCOVER_KINEMATICS_IID FILE "opw.json")
    Q_INTERFACES(geocover::pluginapi::KinematicsPlugin)

public:
    pluginapi::ParameterSchema parameters() const override;
    QString unsupportedReason(const robot::RobotModel& model) const override;
    std::unique_ptr<robot::KinematicsSolver>
    create(const robot::RobotModel& model, const pluginapi::ParameterValues& values) const override;
};

} // namespace geocover::plugins
