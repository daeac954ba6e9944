#pragma once

// The robot cell options shared by `reach`, `simulate` and `export --robot`: which robot and
// solver, where its base stands, where the camera sits on the flange, and the reach thresholds.
#include "document/plan.h"
#include "document/robot_cell.h"
#include "robot/kinematics_solver.h"
#include "robot/reachability.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <array>
#include <memory>
#include <optional>

namespace geocover::cli {

class CliContext;

/// --robot, --robot-file, --solver, --param, --base, --tool, --no-roll, --limit-margin,
/// --wrist-singular, --min-manipulability. `solverParam` names the solver's parameter option
/// (`export` has its own --param, the post-processor's: there it is --solver-param).
QList<QCommandLineOption> robotCellOptions(const QString& solverParam = QStringLiteral("param"));

/// The usage fragment naming those options, for the commands' usage lines.
extern const char* const kRobotCellUsage;

/// A robot, its solver and the cell, read from the options above.
struct RobotCellArgs {
    robot::RobotModel model;
    std::unique_ptr<robot::KinematicsSolver> solver;
    QString solverId;
    robot::ReachOptions reach;
    /// The project's own cell when it was read from one (its placement search settings are
    /// the defaults of reach --place).
    std::optional<document::RobotCell> saved;
};

/// Reads the robot cell options. Without --robot and --robot-file, the cell saved in the project
/// `input` (a .cppproj), each option given overriding its part. Throws UsageError when both are
/// given, or neither and `input` has no cell (`command` and `usage` name the command in the
/// message), InputError for a bad value.
RobotCellArgs parseRobotCell(CliContext& context, const QCommandLineParser& parser,
                             const QString& command, const QString& usage, const QString& input,
                             const QString& solverParam = QStringLiteral("param"));

/// True when `input` is a project (.cppproj) that has a robot cell.
bool projectHasCell(CliContext& context, const QString& input);

/// `count` comma-separated numbers; throws InputError naming the option.
std::array<double, 6> parseNumbers(const QString& text, const QString& option, int count = 6);
/// "X,Y,Z,A,B,C" (mm, degrees, R = Rz(A)·Ry(B)·Rx(C)) of a set option; identity when unset.
planning::RigidTransform frameOption(const QCommandLineParser& parser, const QString& option);
/// {x, y, z, a, b, c}.
QJsonObject frameJson(const planning::RigidTransform& t);

/// The plan's sets in the world frame: a plan file as it is, a project's saved sets placed.
document::Plan readViewpoints(CliContext& context, const QString& path);

/// shoulder, elbow, wrist and the controller's own bits (KUKA S/T, ABB confdata).
QJsonObject configJson(const robot::RobotModel& model, const robot::JointVector& q);

/// Writes the JSON atomically; throws InputError naming the file.
void writeJsonFile(const QJsonObject& json, const QString& path);

} // namespace geocover::cli
