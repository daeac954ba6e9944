#pragma once

#include "pluginapi/parameter_schema.h"
#include "robot/kinematics_solver.h"

#include <QObject>
#include <QString>
#include <memory>

/// The interface id of KinematicsPlugin; bump the suffix on any incompatible change.
#define GEOCOVER_KINEMATICS_IID "org.geocover.KinematicsSolver/1"

namespace geocover::pluginapi {

/// An inverse-kinematics solver (kind "kinematics", docs/design.md): makes a Qt-free
/// robot::KinematicsSolver for a robot model. A plugin using this header links geocover::robot.
class KinematicsPlugin {
public:
    virtual ~KinematicsPlugin() = default;
    virtual ParameterSchema parameters() const = 0;
    /// Empty when the solver handles this model, else why not (one line, for listings).
    virtual QString unsupportedReason(const robot::RobotModel& model) const = 0;
    /// Throws InputError (the reason) for a model it does not handle. The host validates the
    /// values against parameters() first.
    virtual std::unique_ptr<robot::KinematicsSolver>
    create(const robot::RobotModel& model, const ParameterValues& values) const = 0;
};

} // namespace geocover::pluginapi

Q_DECLARE_INTERFACE(geocover::pluginapi::KinematicsPlugin, GEOCOVER_KINEMATICS_IID)
