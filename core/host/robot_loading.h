#pragma once

#include "document/robot_provider.h"
#include "robot/robot_model.h"

#include <QString>
#include <QStringList>
#include <memory>
#include <string>
#include <vector>

namespace geocover::robot {
class KinematicsSolver;
}

/// Robots and their solvers for the programs (the CLI's `robots` and `reach`, the workstation's
/// Robot dock and the Document's robot jobs): one way to find a robot, read it and choose its
/// kinematics solver plugin.
namespace geocover::host {

class PluginManager;

/// The folders searched for robot files: `extraDirs` first (the workstation's Preferences),
/// then robot::defaultRobotDirs of the program's folder.
std::vector<std::string> robotDirs(const QString& appDir, const QStringList& extraDirs = {});

/// Robot `id` of the folders, or the URDF `file` when given. Throws InputError naming the known
/// ids or the file and what is wrong with it.
robot::RobotModel loadRobot(const QString& id, const QString& file,
                            const std::vector<std::string>& dirs);

/// The solver plugin `id` for the model, or (empty id) "opw" when it handles the model and "kdl"
/// otherwise; `params` are KEY=VALUE assignments. Throws InputError naming the known solvers or
/// why the model is refused. The PluginManager must outlive the solver.
std::unique_ptr<robot::KinematicsSolver> makeSolver(const PluginManager& plugins,
                                                    const robot::RobotModel& model,
                                                    const QString& id, const QStringList& params,
                                                    QString* chosenId = nullptr);

/// The Document's robots from the robot folders and the loaded kinematics plugins. The
/// PluginManager must outlive it and the robots it hands out.
class PluginRobotProvider final : public document::RobotProvider {
public:
    PluginRobotProvider(const PluginManager& plugins, std::vector<std::string> dirs);

    void setDirs(std::vector<std::string> dirs) { m_dirs = std::move(dirs); }
    const std::vector<std::string>& dirs() const { return m_dirs; }

    QStringList robotIds() const override;
    document::CellRobot load(const document::RobotCell& cell) const override;

private:
    const PluginManager& m_plugins;
    std::vector<std::string> m_dirs;
};

} // namespace geocover::host
