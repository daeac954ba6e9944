#include "host/robot_loading.h"

#include "geometry/error.h"
#include "host/plugin_lookup.h"
#include "pluginapi/kinematics_plugin.h"
#include "robot/kinematics_solver.h"
#include "robot/robot_library.h"

namespace geocover::host {

std::vector<std::string> robotDirs(const QString& appDir, const QStringList& extraDirs) {
    std::vector<std::string> dirs;
    for (const QString& d : extraDirs)
        if (!d.isEmpty())
            dirs.push_back(d.toStdString());
    for (std::string& d : robot::defaultRobotDirs(appDir.toStdString()))
        dirs.push_back(std::move(d));
    return dirs;
}

robot::RobotModel loadRobot(const QString& id, const QString& file,
                            const std::vector<std::string>& dirs) {
    if (!file.isEmpty())
        return robot::loadRobotModel(file.toStdString());
    return robot::loadRobotModel(robot::findRobot(id.toStdString(), dirs));
}

std::unique_ptr<robot::KinematicsSolver> makeSolver(const PluginManager& plugins,
                                                    const robot::RobotModel& model,
                                                    const QString& id, const QStringList& params,
                                                    QString* chosenId) {
    const QStringList known = pluginIds<pluginapi::KinematicsPlugin>(plugins);
    QString chosen = id;
    if (chosen.isEmpty()) {
        const bool opwFits = known.contains(QStringLiteral("opw")) &&
                             pluginById<pluginapi::KinematicsPlugin>(plugins, u"opw")
                                 .unsupportedReason(model)
                                 .isEmpty();
        chosen = opwFits ? QStringLiteral("opw") : QStringLiteral("kdl");
    }
    const pluginapi::KinematicsPlugin& plugin =
        pluginById<pluginapi::KinematicsPlugin>(plugins, chosen);
    const QString reason = plugin.unsupportedReason(model);
    if (!reason.isEmpty())
        throw InputError(reason.toStdString());
    const pluginapi::ParameterValues values =
        pluginapi::parseParameterAssignments(plugin.parameters(), params, chosen);
    if (chosenId)
        *chosenId = chosen;
    return plugin.create(model, values);
}

PluginRobotProvider::PluginRobotProvider(const PluginManager& plugins,
                                         std::vector<std::string> dirs)
    : m_plugins(plugins)
    , m_dirs(std::move(dirs)) {}

QStringList PluginRobotProvider::robotIds() const {
    QStringList ids;
    for (const robot::RobotEntry& e : robot::listRobots(m_dirs))
        ids.append(QString::fromStdString(e.id));
    return ids;
}

document::CellRobot PluginRobotProvider::load(const document::RobotCell& cell) const {
    auto model =
        std::make_shared<const robot::RobotModel>(loadRobot(cell.robotId, cell.robotFile, m_dirs));
    document::CellRobot out;
    out.solver = makeSolver(m_plugins, *model, cell.solverId, {}, &out.solverId);
    out.model = std::move(model);
    return out;
}

} // namespace geocover::host
