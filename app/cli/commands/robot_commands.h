#pragma once

#include "robot/robot_model.h"

#include <QString>
#include <QStringList>
#include <memory>
#include <string>
#include <vector>

namespace geocover::robot {
class KinematicsSolver;
}

namespace geocover::cli {

class CliContext;

int runRobotsCommand(CliContext& context);
int runReachCommand(CliContext& context);
int runSimulateCommand(CliContext& context);

// Thin over host/robot_loading.h (shared with the workstation), with the CLI's folders.
/// The robots folders of the CLI (robot::defaultRobotDirs beside the executable).
std::vector<std::string> robotDirs();
/// --robot ID (from the robots folders) or --robot-file URDF; throws InputError.
robot::RobotModel loadRobot(const QString& id, const QString& file);
/// The solver plugin `id` for the model, or (empty id) "opw" when it handles the model and
/// "kdl" otherwise; throws InputError naming the known solvers or why the model is refused.
std::unique_ptr<robot::KinematicsSolver> makeSolver(CliContext& context,
                                                    const robot::RobotModel& model,
                                                    const QString& id, const QStringList& params,
                                                    QString* chosenId);

} // namespace geocover::cli
