// `geocover-cli robots`: the robot models found in the robots folders and the kinematics
// solver plugins, with which solver handles which robot.
#include "cli_support.h"
#include "commands/robot_commands.h"
#include "geometry/error.h"
#include "host/plugin_lookup.h"
#include "host/robot_loading.h"
#include "pluginapi/kinematics_plugin.h"
#include "robot/kinematics_solver.h"
#include "robot/robot_library.h"

#include <QCoreApplication>

namespace geocover::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

QJsonObject modelJson(CliContext& context, const robot::RobotModel& model) {
    QJsonArray joints;
    for (const robot::RobotJoint& j : model.joints)
        joints.append(QJsonObject{{"name", QString::fromStdString(j.name)},
                                  {"lower_deg", j.limits.lower / kDeg},
                                  {"upper_deg", j.limits.upper / kDeg},
                                  {"velocity_deg_s", j.limits.velocity / kDeg}});
    QJsonObject solvers;
    for (const auto& [record, plugin] :
         context.plugins().instancesOf<pluginapi::KinematicsPlugin>()) {
        const QString reason = plugin->unsupportedReason(model);
        solvers.insert(record->meta.id, reason.isEmpty() ? QStringLiteral("ok") : reason);
    }
    return QJsonObject{{"name", QString::fromStdString(model.name)},
                       {"joints", joints},
                       {"reach_mm", robot::reachSphere(model).radius},
                       {"shapes", static_cast<qint64>(model.shapes.size())},
                       {"solvers", solvers}};
}

} // namespace

std::vector<std::string> robotDirs() {
    return host::robotDirs(QCoreApplication::applicationDirPath());
}

robot::RobotModel loadRobot(const QString& id, const QString& file) {
    return host::loadRobot(id, file, robotDirs());
}

std::unique_ptr<robot::KinematicsSolver> makeSolver(CliContext& context,
                                                    const robot::RobotModel& model,
                                                    const QString& id, const QStringList& params,
                                                    QString* chosenId) {
    return host::makeSolver(context.plugins(), model, id, params, chosenId);
}

int runRobotsCommand(CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption file("robot-file", "Also describe this URDF file.", "URDF");
    parser.addOption(file);
    parseOrThrow(parser, context.arguments(), 1, QStringLiteral("robots [--robot-file URDF]"));
    QJsonArray robots;
    std::vector<robot::RobotEntry> entries = robot::listRobots(robotDirs());
    if (parser.isSet(file))
        entries.push_back({"", parser.value(file).toStdString()});
    for (const robot::RobotEntry& entry : entries) {
        QJsonObject item{{"id", QString::fromStdString(entry.id)},
                         {"file", QString::fromStdString(entry.path)}};
        try {
            const QJsonObject model = modelJson(context, robot::loadRobotModel(entry.path));
            for (auto it = model.begin(); it != model.end(); ++it)
                item.insert(it.key(), it.value());
        } catch (const InputError& e) {
            item.insert("error", QString::fromStdString(e.what()));
        }
        robots.append(item);
    }
    QJsonArray solvers;
    for (const host::PluginRecord& record : context.plugins().plugins()) {
        if (record.meta.kind != QLatin1String("kinematics"))
            continue;
        QJsonObject s{{"id", record.meta.id},
                      {"display_name", record.meta.displayName},
                      {"description", record.meta.description},
                      {"state", host::pluginStateName(record.state)},
                      {"error", record.error}};
        if (auto* p = qobject_cast<pluginapi::KinematicsPlugin*>(record.instance))
            s.insert("parameters", pluginapi::schemaToJson(p->parameters()));
        solvers.append(s);
    }
    printJson(QJsonObject{{"robots", robots}, {"solvers", solvers}});
    return kExitOk;
}

} // namespace geocover::cli
