// `geocover-cli reach`: which viewpoints of a plan or project a robot reaches, with which joint
// solution and configuration, and (--place) where to put the robot's base.
#include "cli_support.h"
#include "commands/robot_commands.h"
#include "commands/robot_options.h"
#include "geometry/error.h"
#include "planning/coverage.h"
#include "robot/arm_configuration.h"
#include "robot/base_placement.h"
#include "robot/reachability.h"

namespace geocover::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

const char* const kUsage =
    "reach PLAN.json|P.cppproj [--robot ID | --robot-file URDF] [--solver ID] "
    "[--param KEY=VALUE]... [--base X,Y,Z,A,B,C] [--tool X,Y,Z,A,B,C] [--no-roll] "
    "[--limit-margin DEG] [--wrist-singular DEG] [--min-manipulability F] [--roll-tol DEG] "
    "[--tilt-tol DEG] [--standoff-tol MM] [--place "
    "[--place-step MM] [--place-yaw-step DEG] [--place-region XMIN,XMAX,YMIN,YMAX] "
    "[--place-z MIN:MAX:STEP]] "
    "[-o REACH.json]";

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
    // The freedom used beyond the 180° roll (all 0: the viewpoint as planned).
    out.insert("offset", QJsonObject{{"roll_deg", r.offset.rollDeg},
                                     {"tilt_deg", r.offset.tiltDeg},
                                     {"tilt_azimuth_deg", r.offset.tiltAzimuthDeg},
                                     {"standoff_mm", r.offset.standoffMm}});
    out.insert("score", r.quality.score);
    out.insert("margins", QJsonObject{{"limit_deg", r.quality.limitMarginDeg},
                                      {"wrist_deg", r.quality.wristDeg},
                                      {"manipulability", r.quality.manipulability}});
    out.insert("tool_pose",
               QJsonObject{{"position_mm", toJson(r.tool.translation)}, {"rotation", rows}});
    return out;
}

// The search from the options given; what is not given comes from the project's cell (`saved`,
// as Place Robot Automatically searches), else PlacementOptions' defaults.
robot::PlacementOptions placementOptions(const QCommandLineParser& parser, double z,
                                         const std::optional<document::RobotCell>& saved) {
    robot::PlacementOptions o;
    o.z = z;
    if (saved) {
        o.step = saved->placementStepMm;
        o.yawMinDeg = saved->placementYawMinDeg;
        o.yawMaxDeg = saved->placementYawMaxDeg;
        o.yawStepDeg = saved->placementYawStepDeg;
        if (saved->searchesHeight()) {
            o.zMin = saved->placementZMinMm;
            o.zMax = saved->placementZMaxMm;
            o.zStep = saved->placementZStepMm;
        }
    }
    if (parser.isSet("place-step"))
        o.step = parseNumber(parser.value("place-step"), "place-step");
    if (parser.isSet("place-yaw-step"))
        o.yawStepDeg = parseNumber(parser.value("place-yaw-step"), "place-yaw-step");
    if (!(o.step >= 10.0) || !(o.yawStepDeg >= 1.0 && o.yawStepDeg <= 360.0))
        throw InputError("--place-step must be ≥ 10 mm and --place-yaw-step in [1, 360] degrees");
    if (parser.isSet("place-region")) {
        const auto v = parseNumbers(parser.value("place-region"), "place-region", 4);
        o.xMin = v[0];
        o.xMax = v[1];
        o.yMin = v[2];
        o.yMax = v[3];
        if (!(o.xMin < o.xMax) || !(o.yMin < o.yMax))
            throw InputError("--place-region: expected XMIN < XMAX and YMIN < YMAX");
    }
    if (parser.isSet("place-z")) {
        const QStringList parts = parser.value("place-z").split(QLatin1Char(':'));
        if (parts.size() != 3)
            throw InputError("--place-z: expected MIN:MAX:STEP (mm), e.g. 0:1200:200");
        o.zMin = parseNumber(parts[0], "place-z");
        o.zMax = parseNumber(parts[1], "place-z");
        o.zStep = parseNumber(parts[2], "place-z");
        if (!(o.zStep > 0.0) || !(o.zMin <= o.zMax))
            throw InputError("--place-z: expected MIN <= MAX and a STEP > 0 (mm)");
    }
    return o;
}

} // namespace

int runReachCommand(CliContext& context) {
    QCommandLineParser parser;
    parser.addOptions(robotCellOptions());
    const QList<QCommandLineOption> options{
        {"place", "Search the base position (x, y, yaw; z with --place-z) first."},
        {"place-step", "Grid spacing of the search.", "MM"},
        {"place-yaw-step", "Yaw step of the search.", "DEG"},
        {"place-region", "Search region (default: the viewpoints ± the reach).",
         "XMIN,XMAX,YMIN,YMAX"},
        {"place-z", "Also search the base height (a pedestal): from MIN to MAX in STEP (mm).",
         "MIN:MAX:STEP"},
        {{"o", "output"}, "Reach file to write.", "REACH.json"},
    };
    parser.addOptions(options);
    parseOrThrow(parser, context.arguments(), 2, QString::fromLatin1(kUsage));
    const QString input = parser.positionalArguments().at(1);
    RobotCellArgs cell =
        parseRobotCell(context, parser, "reach", QString::fromLatin1(kUsage), input);
    const document::Plan plan = readViewpoints(context, input);
    const robot::RobotModel& model = cell.model;
    const auto& solver = cell.solver;
    const QString& solverId = cell.solverId;
    robot::ReachOptions& reach = cell.reach;
    robot::setCameraDepth(reach, plan.camera.standoffMm,
                          planning::CoverageOptions{}.depthTolerance);
    const std::vector<planning::ViewpointPose> poses = plan.viewpoints();

    QJsonObject result{{"robot", QString::fromStdString(model.name)},
                       {"robot_file", QString::fromStdString(model.source)},
                       {"solver", solverId}};
    if (parser.isSet("place")) {
        const robot::ReachEvaluator search(model, *solver, reach);
        const robot::PlacementOptions searchOptions =
            placementOptions(parser, reach.base.translation.z(), cell.saved);
        const robot::PlacementResult placed = robot::placeBase(search, poses, searchOptions);
        reach.base = placed.base;
        result.insert("placement", QJsonObject{{"x", placed.best.x},
                                               {"y", placed.best.y},
                                               {"yaw_deg", placed.best.yawDeg},
                                               {"z", placed.best.z},
                                               {"reachable", placed.best.reachable},
                                               {"mean_score", placed.best.meanScore},
                                               {"candidates", placed.evaluated}});
    }
    const robot::ReachEvaluator evaluator(model, *solver, reach);
    const std::vector<robot::ViewpointReach> reached = evaluator.evaluateAll(poses);

    QJsonArray viewpoints;
    int counts[4] = {0, 0, 0, 0};
    int offsetCount = 0;
    std::size_t k = 0;
    for (std::size_t s = 0; s < plan.sets.size(); ++s)
        for (const planning::Node& node : plan.sets[s].nodes) {
            const robot::ViewpointReach& r = reached[k++];
            ++counts[static_cast<int>(r.status)];
            offsetCount += r.offset.any() ? 1 : 0;
            viewpoints.append(viewpointJson(model, r, static_cast<int>(s), node.index));
        }
    result.insert("base", frameJson(reach.base));
    result.insert("tool", frameJson(reach.mount));
    result.insert("roll_180", reach.allowRoll180);
    result.insert("thresholds", QJsonObject{{"limit_margin_deg", reach.limitMarginDeg},
                                            {"wrist_singular_deg", reach.wristSingularDeg},
                                            {"min_manipulability", reach.minManipulability}});
    result.insert("tolerance", QJsonObject{{"roll_deg", reach.tolerance.rollDeg},
                                           {"tilt_deg", reach.tolerance.tiltDeg},
                                           {"standoff_mm", reach.tolerance.standoffMm},
                                           {"depth_band_mm", reach.depthBandMm},
                                           {"offset_viewpoints", offsetCount}});
    result.insert("viewpoints", viewpoints);
    const QJsonObject summary{{"reachable", counts[0]},
                              {"total", static_cast<qint64>(reached.size())},
                              {"singular", counts[1]},
                              {"joint_limits", counts[2]},
                              {"out_of_reach", counts[3]}};
    result.insert("summary", summary);
    if (parser.isSet("output")) {
        writeJsonFile(result, parser.value("output"));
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
