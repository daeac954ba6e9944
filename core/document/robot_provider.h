#pragma once

#include "document/robot_cell.h"

#include <QString>
#include <QStringList>
#include <memory>

namespace geocover::robot {
class KinematicsSolver;
struct RobotModel;
} // namespace geocover::robot

namespace geocover::document {

/// The robot model and solver of a cell, shared read-only (the solvers are immutable, so a
/// background job and the views may use them at once).
struct CellRobot {
    std::shared_ptr<const robot::RobotModel> model;
    std::shared_ptr<const robot::KinematicsSolver> solver;
    QString solverId; ///< the solver chosen (the automatic choice resolved)
};

/// Where the document gets robots and solvers from. Solvers are plugins, which the document may
/// not load (docs/design.md, "Layers"): the programs implement this over their PluginManager and
/// robot folders (host::PluginRobotProvider); tests may implement it with anything. Called on the
/// document's thread.
class RobotProvider {
public:
    virtual ~RobotProvider() = default;
    /// The ids of the robot library, sorted.
    virtual QStringList robotIds() const = 0;
    /// The cell's robot and solver. Throws InputError: unknown robot, broken URDF, unknown
    /// solver or one that refuses the robot, each in one line.
    virtual CellRobot load(const RobotCell& cell) const = 0;
};

} // namespace geocover::document
