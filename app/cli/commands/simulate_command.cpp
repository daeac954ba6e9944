// `geocover-cli simulate`: the program a robot would run over a plan, a travel path or a
// project, checked before it runs (issue 16): one joint solution per viewpoint, sequenced without
// flips where possible, every move checked for collisions, and the cycle time.
#include "cli_support.h"
#include "commands/robot_commands.h"
#include "commands/robot_options.h"
#include "commands/simulation_options.h"
#include "commands/travel_command.h"
#include "document/document.h"
#include "document/path_json.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "host/plugin_criterion_provider.h"
#include "motion/simulation.h"
#include "planning/coverage.h"
#include "robot/arm_configuration.h"

#include <QDir>
#include <QFileInfo>
#include <cmath>

namespace geocover::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

const QString kUsage =
    QStringLiteral("simulate PLAN.json|PATH.json|P.cppproj %1 [--mesh MESH] [--units U] %2 "
                   "[--approach MM] [--dwell S] [--replan] [-o SIM.json]")
        .arg(QString::fromLatin1(kRobotCellUsage), QString::fromLatin1(kSimulationUsage));

/// One viewpoint of the program, where it came from and its pose in the world.
struct Stop {
    int set = 0;
    planning::GridIndex index;
    planning::ViewpointPose pose;
};

/// What the input gives: the viewpoints in visiting order, the panel in the world, and the path's
/// own approach and dwell when it is a travel path.
struct SimulationInput {
    std::vector<Stop> stops;
    geometry::TriangleMesh panel;
    QString panelFile;
    std::optional<double> approachMm;
    std::optional<double> approachSpeedMmS; ///< the path's LIN speed of approach and retract
    std::optional<double> dwellS;
    /// The camera's stand-off d0 of a plan or project: tilt tolerances turn about the point it
    /// looks at and stand-off ones stay in its depth band, as `reach` has them.
    std::optional<double> standoffMm;
};

SimulationInput readInput(CliContext& context, const QString& input, const QString& mesh,
                          const QString& units, bool replan) {
    SimulationInput out;
    QString meshFile;
    if (QFileInfo(input).suffix().compare(QLatin1String("cppproj"), Qt::CaseInsensitive) == 0) {
        host::PluginCriterionProvider criteria(context.plugins());
        document::Document d(&criteria);
        d.load(input);
        out.standoffMm = d.camera().standoffMm;
        if (const auto travel = projectTravel(context, d, input, replan, {}, {}, mesh, units)) {
            // The project's travel path (world frame), its order, approach and dwell: what the
            // workstation simulates, so both give the same cycle time. Refused when out of date.
            for (const planning::TravelStop& stop : travel->path.order)
                out.stops.push_back({stop.set, stop.index, stop.pose});
            out.approachMm = travel->path.settings.clearanceMm;
            out.approachSpeedMmS = travel->path.settings.approachSpeedMmS;
            out.dwellS = travel->path.settings.dwellS;
        } else {
            const document::Plan plan = d.plan(document::PlanFrame::World);
            for (std::size_t s = 0; s < plan.sets.size(); ++s)
                for (const planning::Node& node : plan.sets[s].nodes)
                    out.stops.push_back({static_cast<int>(s), node.index, node.viewpoint});
        }
        WorldPanel panel = worldPanel(context, "simulate", input, &d, {}, mesh, units);
        out.panel = std::move(panel.mesh);
        out.panelFile = panel.file;
        return out;
    }
    const QJsonObject json = document::readJsonObjectFile(input);
    if (document::isTravelJson(json)) {
        const document::TravelResult path = document::travelFromJson(json, input);
        for (const planning::TravelStop& stop : path.path.order)
            out.stops.push_back({stop.set, stop.index, stop.pose});
        out.approachMm = path.path.settings.clearanceMm;
        out.approachSpeedMmS = path.path.settings.approachSpeedMmS;
        out.dwellS = path.path.settings.dwellS;
        meshFile = path.meshFile;
    } else {
        const document::Plan plan = document::readPlanFile(input);
        for (std::size_t s = 0; s < plan.sets.size(); ++s)
            for (const planning::Node& node : plan.sets[s].nodes)
                out.stops.push_back({static_cast<int>(s), node.index, node.viewpoint});
        meshFile = plan.meshFile;
        out.standoffMm = plan.camera.standoffMm;
    }
    WorldPanel panel = worldPanel(context, "simulate", input, nullptr, meshFile, mesh, units);
    out.panel = std::move(panel.mesh);
    out.panelFile = panel.file;
    return out;
}

QJsonArray degrees(const robot::JointVector& q) {
    QJsonArray out;
    for (const double v : q)
        out.append(v / kDeg);
    return out;
}

QJsonValue clearanceJson(double mm) {
    return std::isfinite(mm) ? QJsonValue(mm) : QJsonValue();
}

QJsonValue collisionJson(const std::optional<motion::CollisionReport>& c) {
    if (!c)
        return QJsonValue();
    QJsonObject out{{"link", QString::fromStdString(c->link)},
                    {"with", QString::fromLatin1(motion::obstacleName(c->obstacle))},
                    {"where_mm", toJson(c->where)},
                    {"depth_mm", c->depthMm},
                    {"clearance_mm", clearanceJson(c->minClearanceMm)}};
    if (c->obstacle == motion::Obstacle::Link)
        out.insert("other_link", QString::fromStdString(c->otherLink));
    return out;
}

QJsonValue endJson(int index) {
    return index < 0 ? QJsonValue(QStringLiteral("home")) : QJsonValue(index);
}

/// The viewpoint tolerance a solution uses (all 0: the viewpoint as planned), as `reach` writes it.
QJsonObject offsetJson(const robot::PoseOffset& o) {
    return QJsonObject{{"roll_deg", o.rollDeg},
                       {"tilt_deg", o.tiltDeg},
                       {"tilt_azimuth_deg", o.tiltAzimuthDeg},
                       {"standoff_mm", o.standoffMm}};
}

/// A camera frame in the world: position (mm) and rotation matrix rows, as `reach`'s tool_pose.
QJsonObject poseJson(const planning::RigidTransform& t) {
    QJsonArray rows;
    for (int k = 0; k < 3; ++k)
        rows.append(QJsonArray{t.rotation(k, 0), t.rotation(k, 1), t.rotation(k, 2)});
    return QJsonObject{{"position_mm", toJson(t.translation)}, {"rotation", rows}};
}

QJsonArray viewpointsJson(const robot::RobotModel& model, const std::vector<Stop>& stops,
                          const motion::SimulationResult& r) {
    QJsonArray out;
    for (std::size_t k = 0; k < stops.size(); ++k) {
        const motion::ViewpointRungs& rungs = r.ladder[k];
        const motion::Rung* chosen = r.chosen(k);
        QString reason = QString::fromLatin1(robot::reachStatusName(rungs.status).data());
        if (!chosen && rungs.status == robot::ReachStatus::Reachable)
            reason = QStringLiteral("collision");
        QJsonObject v{{"index", static_cast<int>(k)},
                      {"set", stops[k].set},
                      {"i", stops[k].index.i},
                      {"j", stops[k].index.j},
                      {"reachable", chosen != nullptr},
                      {"reason", chosen ? QStringLiteral("reachable") : reason},
                      {"solutions", static_cast<qint64>(rungs.rungs.size())},
                      {"colliding_solutions", rungs.colliding}};
        v.insert("joints_deg", chosen ? QJsonValue(degrees(chosen->q)) : QJsonValue());
        v.insert("config", chosen ? QJsonValue(configJson(model, chosen->q)) : QJsonValue());
        if (chosen) {
            v.insert("roll_deg", chosen->rollDeg);
            v.insert("offset", offsetJson(chosen->offset));
        }
        out.append(v);
    }
    return out;
}

/// The pieces of a move as the program runs them (retract, PTP or via and PTP, approach).
QJsonArray segmentsJson(const motion::MoveReport& m) {
    QJsonArray out;
    for (const motion::MoveSegment& s : m.path)
        out.append(QJsonObject{{"kind", QString::fromLatin1(motion::segmentKindName(s.kind))},
                               {"joints_deg", degrees(s.q)},
                               {"time_s", s.profile.timeS}});
    return out;
}

QJsonArray movesJson(const motion::SimulationResult& r) {
    QJsonArray out;
    for (const motion::MoveReport& m : r.moves)
        out.append(QJsonObject{
            {"from", endJson(m.from)},
            {"to", endJson(m.to)},
            {"joints_deg", degrees(m.joints)},
            {"time_s", m.timeS},
            {"min_clearance_mm", clearanceJson(m.minClearanceMm)},
            {"collision", collisionJson(m.collision)},
            {"via_lift_mm", m.viaLiftMm ? QJsonValue(*m.viaLiftMm) : QJsonValue()},
            {"flip", m.flip},
            {"samples", m.samples},
            {"segments", segmentsJson(m)},
            {"reached_pose", poseJson(m.camera)},
            {"deviation", m.to >= 0 ? QJsonValue(offsetJson(m.offset)) : QJsonValue()}});
    return out;
}

} // namespace

int runSimulateCommand(CliContext& context) {
    QCommandLineParser parser;
    parser.addOptions(robotCellOptions());
    parser.addOptions(simulationOptions());
    parser.addOptions({
        {"mesh", "The panel (default: the plan's or path's mesh beside it, a project's own).",
         "MESH"},
        {"units", "Units of a unit-less mesh file.", "U", "mm"},
        {"approach", "Approach and retract along the optical axis (default: the path's, 50).",
         "MM"},
        {"dwell", "Held at each viewpoint (default: the path's, 2).", "S"},
        {{"o", "output"}, "Simulation file to write.", "SIM.json"},
        replanOption(),
    });
    parseOrThrow(parser, context.arguments(), 2, kUsage);
    const QString input = parser.positionalArguments().at(1);
    if (parser.isSet("replan") &&
        QFileInfo(input).suffix().compare(QLatin1String("cppproj"), Qt::CaseInsensitive) != 0)
        throw UsageError("simulate: --replan needs a project (P.cppproj), whose travel path it "
                         "plans afresh\nusage: " +
                         kUsage);
    RobotCellArgs cell = parseRobotCell(context, parser, "simulate", kUsage, input);
    const SimulationInput in = readInput(context, input, parser.value("mesh"),
                                         parser.value("units"), parser.isSet("replan"));
    if (in.standoffMm) // tolerances as `reach` applies them to the same plan
        robot::setCameraDepth(cell.reach, *in.standoffMm,
                              planning::CoverageOptions{}.depthTolerance);

    host::ProgramCell program = programCell(parser, cell);
    const motion::CollisionOptions& cellOptions = program.collision;
    motion::SimulationSettings& settings = program.settings;
    settings.approachMm = parser.isSet("approach") ? positiveOption(parser, "approach", true)
                                                   : in.approachMm.value_or(50.0);
    settings.dwellS =
        parser.isSet("dwell") ? positiveOption(parser, "dwell", true) : in.dwellS.value_or(2.0);
    if (in.approachSpeedMmS)
        settings.approachSpeedMmS = *in.approachSpeedMmS;

    std::vector<planning::ViewpointPose> poses;
    for (const Stop& s : in.stops)
        poses.push_back(s.pose);
    const motion::SimulationResult r = host::simulateCell(program, poses, in.panel);

    int unreachable = 0;
    for (std::size_t k = 0; k < in.stops.size(); ++k)
        unreachable += r.chosen(k) ? 0 : 1;
    QJsonArray flipsAt;
    for (const std::size_t k : r.sequence.flipsAt)
        flipsAt.append(static_cast<qint64>(k));
    QJsonArray velocity, acceleration;
    for (std::size_t i = 0; i < robot::kJointCount; ++i) {
        velocity.append(settings.limits.velocity[i] / kDeg);
        acceleration.append(settings.limits.acceleration[i] / kDeg);
    }
    const QJsonObject summary{{"cycle_time_s", r.cycleTimeS},
                              {"collisions", r.collisions},
                              {"flips", static_cast<qint64>(r.sequence.flipsAt.size())},
                              {"min_clearance_mm", clearanceJson(r.minClearanceMm)},
                              {"unreachable", unreachable},
                              {"viewpoints", static_cast<qint64>(in.stops.size())}};
    QJsonObject result = summary;
    result.insert("format", "geocover-simulation");
    result.insert("version", 1);
    result.insert("robot", QString::fromStdString(cell.model.name));
    result.insert("robot_file", QString::fromStdString(cell.model.source));
    result.insert("solver", cell.solverId);
    result.insert("input", QFileInfo(input).fileName());
    result.insert("panel", QFileInfo(in.panelFile).fileName());
    result.insert("base", frameJson(cell.reach.base));
    result.insert("tool", frameJson(cell.reach.mount));
    result.insert("settings",
                  QJsonObject{{"margin_mm", cellOptions.marginMm},
                              {"watch_mm", cellOptions.watchMm},
                              {"floor_z_mm", cellOptions.withFloor ? QJsonValue(cellOptions.floorZ)
                                                                   : QJsonValue()},
                              {"camera_box_mm", toJson(cellOptions.camera.size)},
                              {"home_deg", degrees(settings.home)},
                              {"velocity_deg_s", velocity},
                              {"acceleration_deg_s2", acceleration},
                              {"approach_mm", settings.approachMm},
                              {"approach_speed_mm_s", settings.approachSpeedMmS},
                              {"dwell_s", settings.dwellS},
                              {"trigger_s", settings.triggerS},
                              {"flip_penalty_s", settings.sequence.flipPenaltyS}});
    result.insert("flips_at", flipsAt);
    result.insert("viewpoint_results", viewpointsJson(cell.model, in.stops, r));
    result.insert("moves", movesJson(r));
    if (parser.isSet("output")) {
        writeJsonFile(result, parser.value("output"));
        QJsonObject brief = summary;
        brief.insert("file", parser.value("output"));
        printJson(brief);
    } else {
        printJson(result);
    }
    return kExitOk;
}

} // namespace geocover::cli
