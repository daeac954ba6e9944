#include "commands/robot_options.h"

#include "cli_support.h"
#include "commands/robot_commands.h"
#include "document/document.h"
#include "document/plan_json.h"
#include "document/project_json.h"
#include "geometry/error.h"
#include "host/plugin_criterion_provider.h"
#include "robot/arm_configuration.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>

namespace geocover::cli {

const char* const kRobotCellUsage =
    "[--robot ID | --robot-file URDF] [--solver ID] [--param KEY=VALUE]... [--base X,Y,Z,A,B,C] "
    "[--tool X,Y,Z,A,B,C] [--no-roll] [--limit-margin DEG] [--wrist-singular DEG] "
    "[--min-manipulability F] [--roll-tol DEG] [--tilt-tol DEG] [--standoff-tol MM]";

QList<QCommandLineOption> robotCellOptions(const QString& solverParam) {
    return {
        {"robot", "Robot id (see `robots`).", "ID"},
        {"robot-file", "A URDF file instead of --robot.", "URDF"},
        {"solver", "Kinematics solver plugin (default: opw where it applies, else kdl).", "ID"},
        {solverParam, "Solver parameter (repeatable).", "KEY=VALUE"},
        {"base", "Robot base in the world: mm and degrees.", "X,Y,Z,A,B,C"},
        {"tool", "Camera frame in tool0: mm and degrees.", "X,Y,Z,A,B,C"},
        {"no-roll", "Do not turn the camera 180° about its axis."},
        {"limit-margin", "Joint-limit margin.", "DEG", "1"},
        {"wrist-singular", "Joints 4 and 6 closer to parallel are singular.", "DEG", "5"},
        {"min-manipulability", "Normalised manipulability below is singular.", "F", "0.02"},
        {"roll-tol", "Tried when a viewpoint is out of reach: roll ± about the axis.", "DEG", "0"},
        {"tilt-tol", "Tried when out of reach: the axis tilted within ±.", "DEG", "0"},
        {"standoff-tol", "Tried when out of reach: stand-off ± (within the depth band).", "MM",
         "0"},
    };
}

std::array<double, 6> parseNumbers(const QString& text, const QString& option, int count) {
    const QStringList parts = text.split(',');
    if (parts.size() != count)
        throw InputError(("--" + option + ": expected " + QString::number(count) +
                          " comma-separated numbers, got '" + text + "'")
                             .toStdString());
    std::array<double, 6> v{};
    for (int k = 0; k < count; ++k)
        v[static_cast<std::size_t>(k)] = parseNumber(parts[k].trimmed(), option);
    return v;
}

planning::RigidTransform frameOption(const QCommandLineParser& parser, const QString& option) {
    if (!parser.isSet(option))
        return {};
    const auto v = parseNumbers(parser.value(option), option);
    return planning::frameFromXyzAbc(geometry::Vec3(v[0], v[1], v[2]), {v[3], v[4], v[5]});
}

QJsonObject frameJson(const planning::RigidTransform& t) {
    const planning::EulerZyx e = planning::eulerZyxFromRotation(t.rotation);
    return QJsonObject{{"x", t.translation.x()},
                       {"y", t.translation.y()},
                       {"z", t.translation.z()},
                       {"a", e.a},
                       {"b", e.b},
                       {"c", e.c}};
}

namespace {

bool isProject(const QString& path) {
    return QFileInfo(path).suffix().compare(QLatin1String("cppproj"), Qt::CaseInsensitive) == 0;
}

/// The robot cell saved in the project `path` (the workstation's Robot dock), if any.
std::optional<document::RobotCell> projectCell(CliContext& context, const QString& path) {
    if (!isProject(path))
        return std::nullopt;
    const host::PluginCriterionProvider criteria(context.plugins());
    return document::readProjectFile(path, &criteria).cell;
}

} // namespace

RobotCellArgs parseRobotCell(CliContext& context, const QCommandLineParser& parser,
                             const QString& command, const QString& usage, const QString& input,
                             const QString& solverParam) {
    if (parser.isSet("robot") && parser.isSet("robot-file"))
        throw UsageError(command +
                         ": give only one of --robot ID and --robot-file URDF\nusage: " + usage);
    // Without either, a project's own cell; each option given still overrides its part of it.
    std::optional<document::RobotCell> saved;
    if (!parser.isSet("robot") && !parser.isSet("robot-file")) {
        saved = projectCell(context, input);
        if (!saved)
            throw UsageError(command + ": give one of --robot ID and --robot-file URDF (or a " +
                             "project with a robot cell)\nusage: " + usage);
    }
    RobotCellArgs out;
    if (saved) {
        out.model = loadRobot(saved->robotId, saved->robotFile);
        out.reach = saved->reachOptions();
    } else {
        out.model = loadRobot(parser.value("robot"), parser.value("robot-file"));
    }
    const QString solver =
        parser.isSet("solver") || !saved ? parser.value("solver") : saved->solverId;
    out.solver = makeSolver(context, out.model, solver, parser.values(solverParam), &out.solverId);
    if (parser.isSet("base") || !saved)
        out.reach.base = frameOption(parser, "base");
    if (parser.isSet("tool") || !saved)
        out.reach.mount = frameOption(parser, "tool");
    if (parser.isSet("no-roll") || !saved)
        out.reach.allowRoll180 = !parser.isSet("no-roll");
    if (parser.isSet("limit-margin") || !saved)
        out.reach.limitMarginDeg = parseNumber(parser.value("limit-margin"), "limit-margin");
    if (parser.isSet("wrist-singular") || !saved)
        out.reach.wristSingularDeg = parseNumber(parser.value("wrist-singular"), "wrist-singular");
    if (parser.isSet("min-manipulability") || !saved)
        out.reach.minManipulability =
            parseNumber(parser.value("min-manipulability"), "min-manipulability");
    // The viewpoint's freedom beyond the 180° roll (off unless given or saved in the cell).
    const auto tolerance = [&](const QString& option, double hi, double& value) {
        if (!parser.isSet(option) && saved)
            return;
        value = parseNumber(parser.value(option), option);
        if (!(value >= 0.0 && value <= hi))
            throw InputError(QStringLiteral("--%1: expected a value in [0, %2], got '%3'")
                                 .arg(option, QString::number(hi), parser.value(option))
                                 .toStdString());
    };
    tolerance(QStringLiteral("roll-tol"), robot::kMaxRollToleranceDeg, out.reach.tolerance.rollDeg);
    tolerance(QStringLiteral("tilt-tol"), robot::kMaxTiltToleranceDeg, out.reach.tolerance.tiltDeg);
    tolerance(QStringLiteral("standoff-tol"), robot::kMaxStandoffToleranceMm,
              out.reach.tolerance.standoffMm);
    out.saved = std::move(saved);
    return out;
}

bool projectHasCell(CliContext& context, const QString& input) {
    return projectCell(context, input).has_value();
}

document::Plan readViewpoints(CliContext& context, const QString& path) {
    if (isProject(path)) {
        host::PluginCriterionProvider criteria(context.plugins());
        document::Document d(&criteria);
        d.load(path);
        return d.plan(document::PlanFrame::World);
    }
    return document::readPlanFile(path);
}

QJsonObject configJson(const robot::RobotModel& model, const robot::JointVector& q) {
    const robot::ArmConfiguration c = robot::armConfiguration(model, q);
    QJsonObject out{{"shoulder", c.shoulderBack ? "back" : "front"},
                    {"elbow", c.elbowDown ? "down" : "up"},
                    {"wrist", c.wristFlipped ? "flip" : "noflip"}};
    const std::string family = robot::controllerFamily(model);
    if (family == "kuka")
        out.insert("kuka", QJsonObject{{"s", c.kukaStatus}, {"t", c.kukaTurn}});
    else if (family == "abb")
        out.insert("abb", QJsonObject{{"cf1", c.abbConfdata[0]},
                                      {"cf4", c.abbConfdata[1]},
                                      {"cf6", c.abbConfdata[2]},
                                      {"cfx", c.abbConfdata[3]}});
    return out;
}

void writeJsonFile(const QJsonObject& json, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(QJsonDocument(json).toJson(QJsonDocument::Indented)) < 0 || !file.commit())
        throw InputError((path + ": cannot write the file").toStdString());
}

} // namespace geocover::cli
