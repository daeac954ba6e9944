// `geocover-cli reach`: which viewpoints of a plan or project a robot reaches, with which joint
// solution and configuration, and (--place) where to put the robot's base.
#include "cli_support.h"
#include "commands/robot_commands.h"
#include "document/document.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "host/plugin_criterion_provider.h"
#include "robot/arm_configuration.h"
#include "robot/base_placement.h"
#include "robot/reachability.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>

namespace geocover::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

const char* const kUsage =
    "reach PLAN.json|P.cppproj (--robot ID | --robot-file URDF) [--solver ID] "
    "[--param KEY=VALUE]... [--base X,Y,Z,A,B,C] [--tool X,Y,Z,A,B,C] [--no-roll] "
    "[--limit-margin DEG] [--wrist-singular DEG] [--min-manipulability F] [--place "
    "[--place-step MM] [--place-yaw-step DEG] [--place-region XMIN,XMAX,YMIN,YMAX]] "
    "[-o REACH.json]";

/// "X,Y,Z,A,B,C" (mm, degrees, R = Rz(A)·Ry(B)·Rx(C)) → frame; throws InputError naming the
/// option.
std::array<double, 6> parseSix(const QString& text, const QString& option, int count = 6) {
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
    const auto v = parseSix(parser.value(option), option);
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

/// The plan's sets in the world frame: a plan file as it is, a project's saved sets placed.
document::Plan readViewpoints(CliContext& context, const QString& path) {
    if (QFileInfo(path).suffix().compare(QLatin1String("cppproj"), Qt::CaseInsensitive) == 0) {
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

QJsonObject viewpointJson(const robot::RobotModel& model, const robot::ViewpointReach& r, int set,
                          const planning::GridIndex& index) {
    QJsonObject out{{"set", set},
                    {"i", index.i},
                    {"j", index.j},
                    {"reachable", r.reachable()},
                    {"reason", QString::fromLatin1(robot::reachStatusName(r.status).data())}};
    if (!r.reachable()) {
        out.insert("joints_deg", QJsonValue());
        out.insert("config", QJsonValue());
        out.insert("tool_pose", QJsonValue());
        return out;
    }
    QJsonArray joints;
    for (const double q : r.joints)
        joints.append(q / kDeg);
    QJsonArray rows;
    for (int k = 0; k < 3; ++k)
        rows.append(
            QJsonArray{r.tool.rotation(k, 0), r.tool.rotation(k, 1), r.tool.rotation(k, 2)});
    out.insert("joints_deg", joints);
    out.insert("config", configJson(model, r.joints));
    out.insert("roll_deg", r.rollDeg);
    out.insert("score", r.quality.score);
    out.insert("margins", QJsonObject{{"limit_deg", r.quality.limitMarginDeg},
                                      {"wrist_deg", r.quality.wristDeg},
                                      {"manipulability", r.quality.manipulability}});
    out.insert("tool_pose",
               QJsonObject{{"position_mm", toJson(r.tool.translation)}, {"rotation", rows}});
    return out;
}

robot::PlacementOptions placementOptions(const QCommandLineParser& parser, double z) {
    robot::PlacementOptions o;
    o.z = z;
    if (parser.isSet("place-step"))
        o.step = parseNumber(parser.value("place-step"), "place-step");
    if (parser.isSet("place-yaw-step"))
        o.yawStepDeg = parseNumber(parser.value("place-yaw-step"), "place-yaw-step");
    if (!(o.step >= 10.0) || !(o.yawStepDeg >= 1.0 && o.yawStepDeg <= 360.0))
        throw InputError("--place-step must be ≥ 10 mm and --place-yaw-step in [1, 360] degrees");
    if (parser.isSet("place-region")) {
        const auto v = parseSix(parser.value("place-region"), "place-region", 4);
        o.xMin = v[0];
        o.xMax = v[1];
        o.yMin = v[2];
        o.yMax = v[3];
        if (!(o.xMin < o.xMax) || !(o.yMin < o.yMax))
            throw InputError("--place-region: expected XMIN < XMAX and YMIN < YMAX");
    }
    return o;
}

void writeJson(const QJsonObject& json, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(QJsonDocument(json).toJson(QJsonDocument::Indented)) < 0 || !file.commit())
        throw InputError((path + ": cannot write the file").toStdString());
}

} // namespace

int runReachCommand(CliContext& context) {
    QCommandLineParser parser;
    const QList<QCommandLineOption> options{
        {"robot", "Robot id (see `robots`).", "ID"},
        {"robot-file", "A URDF file instead of --robot.", "URDF"},
        {"solver", "Kinematics solver plugin (default: opw where it applies, else kdl).", "ID"},
        {"param", "Solver parameter (repeatable).", "KEY=VALUE"},
        {"base", "Robot base in the world: mm and degrees.", "X,Y,Z,A,B,C"},
        {"tool", "Camera frame in tool0: mm and degrees.", "X,Y,Z,A,B,C"},
        {"no-roll", "Do not turn the camera 180° about its axis."},
        {"limit-margin", "Joint-limit margin.", "DEG", "1"},
        {"wrist-singular", "Joints 4 and 6 closer to parallel are singular.", "DEG", "5"},
        {"min-manipulability", "Normalised manipulability below is singular.", "F", "0.02"},
        {"place", "Search the base position (x, y, yaw) first."},
        {"place-step", "Grid spacing of the search.", "MM"},
        {"place-yaw-step", "Yaw step of the search.", "DEG"},
        {"place-region", "Search region (default: the viewpoints ± the reach).",
         "XMIN,XMAX,YMIN,YMAX"},
        {{"o", "output"}, "Reach file to write.", "REACH.json"},
    };
    parser.addOptions(options);
    parseOrThrow(parser, context.arguments(), 2, QString::fromLatin1(kUsage));
    if (parser.isSet("robot") == parser.isSet("robot-file"))
        throw UsageError("reach: give one of --robot ID and --robot-file URDF\nusage: " +
                         QString::fromLatin1(kUsage));

    const QString input = parser.positionalArguments().at(1);
    const document::Plan plan = readViewpoints(context, input);
    const robot::RobotModel model = loadRobot(parser.value("robot"), parser.value("robot-file"));
    QString solverId;
    const auto solver =
        makeSolver(context, model, parser.value("solver"), parser.values("param"), &solverId);

    robot::ReachOptions reach;
    reach.base = frameOption(parser, "base");
    reach.mount = frameOption(parser, "tool");
    reach.allowRoll180 = !parser.isSet("no-roll");
    reach.limitMarginDeg = parseNumber(parser.value("limit-margin"), "limit-margin");
    reach.wristSingularDeg = parseNumber(parser.value("wrist-singular"), "wrist-singular");
    reach.minManipulability = parseNumber(parser.value("min-manipulability"), "min-manipulability");
    const std::vector<planning::ViewpointPose> poses = plan.viewpoints();

    QJsonObject result{{"robot", QString::fromStdString(model.name)},
                       {"robot_file", QString::fromStdString(model.source)},
                       {"solver", solverId}};
    if (parser.isSet("place")) {
        const robot::ReachEvaluator search(model, *solver, reach);
        const robot::PlacementResult placed =
            robot::placeBase(search, poses, placementOptions(parser, reach.base.translation.z()));
        reach.base = placed.base;
        result.insert("placement", QJsonObject{{"x", placed.best.x},
                                               {"y", placed.best.y},
                                               {"yaw_deg", placed.best.yawDeg},
                                               {"reachable", placed.best.reachable},
                                               {"mean_score", placed.best.meanScore},
                                               {"candidates", placed.evaluated}});
    }
    const robot::ReachEvaluator evaluator(model, *solver, reach);
    const std::vector<robot::ViewpointReach> reached = evaluator.evaluateAll(poses);

    QJsonArray viewpoints;
    int counts[4] = {0, 0, 0, 0};
    std::size_t k = 0;
    for (std::size_t s = 0; s < plan.sets.size(); ++s)
        for (const planning::Node& node : plan.sets[s].nodes) {
            const robot::ViewpointReach& r = reached[k++];
            ++counts[static_cast<int>(r.status)];
            viewpoints.append(viewpointJson(model, r, static_cast<int>(s), node.index));
        }
    result.insert("base", frameJson(reach.base));
    result.insert("tool", frameJson(reach.mount));
    result.insert("roll_180", reach.allowRoll180);
    result.insert("thresholds", QJsonObject{{"limit_margin_deg", reach.limitMarginDeg},
                                            {"wrist_singular_deg", reach.wristSingularDeg},
                                            {"min_manipulability", reach.minManipulability}});
    result.insert("viewpoints", viewpoints);
    const QJsonObject summary{{"reachable", counts[0]},
                              {"total", static_cast<qint64>(reached.size())},
                              {"singular", counts[1]},
                              {"joint_limits", counts[2]},
                              {"out_of_reach", counts[3]}};
    result.insert("summary", summary);
    if (parser.isSet("output")) {
        writeJson(result, parser.value("output"));
        QJsonObject brief = summary;
        brief.insert("file", parser.value("output"));
        if (result.contains("placement"))
            brief.insert("placement", result.value("placement"));
        printJson(brief);
    } else {
        printJson(result);
    }
    return kExitOk;
}

} // namespace geocover::cli
