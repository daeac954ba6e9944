#include "host/robot_program.h"

#include "motion/default_settings.h"
#include "motion/ptp_timing.h"
#include "planning/robot_frames.h"
#include "robot/arm_configuration.h"

#include <cmath>
#include <limits>

namespace geocover::host {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Waypoint poses turned 180° about the optical axis: X (right) and Y (up) reversed.
planning::ViewpointPose rolled(planning::ViewpointPose pose) {
    pose.right = -pose.right;
    pose.up = -pose.up;
    return pose;
}

planning::ViewpointPose placed(const planning::RigidTransform& t,
                               const planning::ViewpointPose& p) {
    planning::ViewpointPose out;
    out.position = t.rotation * p.position + t.translation;
    out.axis = t.rotation * p.axis;
    out.right = t.rotation * p.right;
    out.up = t.rotation * p.up;
    return out;
}

pluginapi::PostJointTarget jointTarget(const robot::RobotModel& model,
                                       const robot::JointVector& q) {
    pluginapi::PostJointTarget t;
    t.valid = true;
    for (std::size_t i = 0; i < robot::kJointCount; ++i)
        t.jointsDeg[i] = q[i] / kDeg;
    const robot::ArmConfiguration c = robot::armConfiguration(model, q);
    t.kukaStatus = c.kukaStatus;
    t.kukaTurn = c.kukaTurn;
    t.abbConfdata = c.abbConfdata;
    return t;
}

using PostMove = pluginapi::PostMove;
using Segment = motion::MoveSegment;

/// What the target of segment `s` of `move` is (its last one ends at the leg's end).
PostMove::Point pointOf(const motion::MoveReport& move, std::size_t s) {
    if (s + 1 == move.path.size())
        return move.to >= 0 ? PostMove::Point::Viewpoint : PostMove::Point::Home;
    switch (move.path[s].kind) {
    case Segment::Kind::Retract:
        return PostMove::Point::Retract;
    case Segment::Kind::Via:
        return PostMove::Point::Via;
    case Segment::Kind::Ptp:
    case Segment::Kind::Approach:
        break;
    }
    return PostMove::Point::ApproachStart;
}

/// The simulation's moves as a program runs them: PTP home, then every piece of every leg, each
/// with its joints and the camera pose they give in the work object's frame.
std::vector<PostMove> programMoves(const robot::RobotModel& model,
                                   const motion::SimulationResult& sim,
                                   const planning::RigidTransform& workObject,
                                   const planning::RigidTransform& mount) {
    const planning::RigidTransform inWorkObject = workObject.inverse();
    const auto moveTo = [&](const robot::JointVector& q) {
        PostMove m;
        m.joints = jointTarget(model, q);
        m.pose = inWorkObject * robot::forwardKinematics(model, q) * mount;
        return m;
    };
    std::vector<PostMove> out;
    if (sim.moves.empty())
        return out;
    // Home is where the first leg starts: the joints its first piece leaves from.
    const motion::MoveReport& last = sim.moves.back();
    out.push_back(moveTo(last.path.empty() ? last.joints : last.path.back().q));
    for (const motion::MoveReport& leg : sim.moves)
        for (std::size_t s = 0; s < leg.path.size(); ++s) {
            const Segment& piece = leg.path[s];
            PostMove m = moveTo(piece.q);
            const bool axial =
                piece.kind == Segment::Kind::Retract || piece.kind == Segment::Kind::Approach;
            m.motion = axial ? PostMove::Motion::Lin : PostMove::Motion::Ptp;
            m.point = pointOf(leg, s);
            m.stop = piece.kind == Segment::Kind::Retract ? leg.from : leg.to;
            m.timeS = piece.profile.timeS;
            if (piece.kind == Segment::Kind::Via)
                m.viaLiftMm = leg.viaLiftMm;
            out.push_back(m);
        }
    return out;
}

QString contactText(const motion::CollisionReport& c) {
    QString with = QString::fromLatin1(motion::obstacleName(c.obstacle));
    if (c.obstacle == motion::Obstacle::Link)
        with += QLatin1Char(' ') + QString::fromStdString(c.otherLink);
    return QStringLiteral("collision (%1 with %2)").arg(QString::fromStdString(c.link), with);
}

} // namespace

ProgramCell defaultProgramCell(const robot::RobotModel& model,
                               const robot::KinematicsSolver& solver,
                               const robot::ReachOptions& reach) {
    ProgramCell cell{model, solver, reach, {}, motion::defaultSimulationSettings(model)};
    cell.collision.floorZ = reach.base.translation.z();
    return cell;
}

motion::SimulationResult simulateCell(const ProgramCell& cell,
                                      std::span<const planning::ViewpointPose> viewpoints,
                                      const geometry::TriangleMesh& panel,
                                      const motion::Progress& progress) {
    motion::CollisionOptions collision = cell.collision;
    collision.base = cell.reach.base;
    collision.mount = cell.reach.mount;
    const motion::CollisionScene scene(cell.model, panel, collision);
    const robot::ReachEvaluator evaluator(cell.model, cell.solver, cell.reach);
    return motion::simulate(evaluator, cell.solver, scene, viewpoints, cell.settings, progress);
}

RobotProgram robotProgram(const ProgramCell& cell, const planning::TravelPath& path,
                          const planning::RigidTransform& pathToWorld,
                          const geometry::TriangleMesh& panel, const motion::Progress& progress) {
    ProgramCell simulated = cell;
    // The path's approach (its approach and retract points are there), its LIN speed and its
    // dwell: what the program commands, so the simulation times the file (docs/motion.md).
    simulated.settings.approachMm = path.settings.clearanceMm;
    simulated.settings.approachSpeedMmS = path.settings.approachSpeedMmS;
    simulated.settings.dwellS = path.settings.dwellS;
    std::vector<planning::ViewpointPose> viewpoints;
    viewpoints.reserve(path.order.size());
    for (const planning::TravelStop& stop : path.order)
        viewpoints.push_back(placed(pathToWorld, stop.pose));
    return programFromSimulation(cell.model, cell.solver, cell.reach, path, pathToWorld,
                                 simulateCell(simulated, viewpoints, panel, progress),
                                 cell.settings.limits);
}

double ptpSpeedPercent(const robot::RobotModel& model, const motion::JointMotionLimits& limits) {
    const motion::JointMotionLimits full = motion::motionLimits(model);
    double share = 1.0;
    for (std::size_t i = 0; i < robot::kJointCount; ++i)
        if (full.velocity[i] > 0.0)
            share = std::min(share, limits.velocity[i] / full.velocity[i]);
    return 100.0 * share;
}

RobotProgram programFromSimulation(const robot::RobotModel& model,
                                   const robot::KinematicsSolver& solver,
                                   const robot::ReachOptions& reach,
                                   const planning::TravelPath& path,
                                   const planning::RigidTransform& pathToWorld,
                                   motion::SimulationResult simulation,
                                   const motion::JointMotionLimits& limits) {
    RobotProgram out;
    out.simulation = std::move(simulation);
    out.cancelled = out.simulation.cancelled;
    out.workObject = reach.base.inverse() * pathToWorld;
    out.tool = reach.mount;
    out.path = path;
    out.ptpSpeedPercent = ptpSpeedPercent(model, limits);
    if (out.cancelled)
        return out;
    out.cycleTime.totalS = out.simulation.cycleTimeS;
    out.cycleTime.moves = static_cast<int>(out.simulation.moves.size());

    const motion::SimulationResult& sim = out.simulation;
    for (std::size_t k = 0; k < path.order.size(); ++k) {
        if (k < sim.ladder.size() && sim.chosen(k))
            continue;
        const robot::ReachStatus status =
            k < sim.ladder.size() ? sim.ladder[k].status : robot::ReachStatus::OutOfReach;
        out.unreachable.push_back(
            {static_cast<int>(k),
             status == robot::ReachStatus::Reachable
                 ? QStringLiteral("collision")
                 : QString::fromLatin1(robot::reachStatusName(status).data())});
    }
    for (const motion::MoveReport& m : sim.moves)
        if (m.collision)
            out.collisions.push_back({m.to >= 0 ? m.to : m.from, contactText(*m.collision)});

    out.moves = programMoves(model, sim, out.workObject, reach.mount);

    // Each waypoint in its viewpoint's roll, solved next to the chosen joints.
    const planning::RigidTransform mountInverse = reach.mount.inverse();
    out.joints.resize(path.waypoints.size());
    for (std::size_t w = 0; w < path.waypoints.size(); ++w) {
        planning::Waypoint& waypoint = out.path.waypoints[w];
        const std::size_t stop = static_cast<std::size_t>(waypoint.stop);
        const motion::Rung* rung =
            waypoint.stop >= 0 && stop < sim.ladder.size() ? sim.chosen(stop) : nullptr;
        if (!rung)
            continue;
        // A viewpoint reached within its tolerance: its waypoints move with the pose reached.
        waypoint.pose = motion::offsetWaypoint(waypoint.pose, path.order[stop].pose, rung->offset,
                                               reach.pivotMm);
        if (rung->rollDeg != 0.0)
            waypoint.pose = rolled(waypoint.pose);
        if (waypoint.kind == planning::WaypointKind::Viewpoint) {
            out.joints[w] = jointTarget(model, rung->q);
            continue;
        }
        const planning::RigidTransform tool0 =
            out.workObject * planning::toolFrame(waypoint.pose) * mountInverse;
        if (const auto q = motion::nearestSolution(model, solver, tool0, rung->q))
            out.joints[w] = jointTarget(model, *q);
    }
    return out;
}

QStringList problemList(const RobotProgram& program, int listed) {
    QStringList out;
    for (const auto* list : {&program.unreachable, &program.collisions})
        for (const ProgramProblem& p : *list) {
            if (out.size() >= listed)
                return out;
            if (p.stop < 0) { // a move from home to home: no viewpoint to name
                out << QStringLiteral("home %1").arg(p.reason);
                continue;
            }
            const planning::TravelStop& stop = program.path.order[static_cast<std::size_t>(p.stop)];
            out << QStringLiteral("set %1 (i %2, j %3) %4")
                       .arg(stop.set)
                       .arg(stop.index.i)
                       .arg(stop.index.j)
                       .arg(p.reason);
        }
    return out;
}

QString refusalText(const RobotProgram& program, int listed) {
    QStringList counts;
    if (!program.unreachable.empty())
        counts << QStringLiteral("%1 of %2 viewpoints %3 not reachable")
                      .arg(program.unreachable.size())
                      .arg(program.path.order.size())
                      .arg(QLatin1String(program.unreachable.size() == 1 ? "is" : "are"));
    if (!program.collisions.empty())
        counts << QStringLiteral("%1 move%2 collide%3")
                      .arg(program.collisions.size())
                      .arg(QLatin1String(program.collisions.size() == 1 ? "" : "s"),
                           QLatin1String(program.collisions.size() == 1 ? "s" : ""));
    return counts.join(QStringLiteral(", ")) + QStringLiteral(": ") +
           problemList(program, listed).join(QStringLiteral("; "));
}

pluginapi::ParameterValues cellFrameValues(const RobotProgram& program) {
    pluginapi::ParameterValues values;
    for (const auto& [prefix, frame] :
         {std::pair{"wobj_", &program.workObject}, std::pair{"tool_", &program.tool}}) {
        const planning::EulerZyx e = planning::eulerZyxFromRotation(frame->rotation);
        const double v[6] = {
            frame->translation.x(), frame->translation.y(), frame->translation.z(), e.a, e.b, e.c};
        static const char* const axes[] = {"x", "y", "z", "a", "b", "c"};
        for (int k = 0; k < 6; ++k)
            values.insert(QString::fromLatin1(prefix) + QString::fromLatin1(axes[k]), v[k]);
    }
    values.insert(QStringLiteral("ptp_velocity"), program.ptpSpeedPercent);
    return values;
}

namespace {

/// The post-processor values a robot cell decides: its frames, the approach distance (a
/// re-cleared path would leave the chosen joints behind), the dwell and the approach's LIN
/// speed (the path's, which the simulation times) and the PTP speed (the simulated one,
/// `--speed`).
bool setByCell(const QString& key) {
    return key.startsWith(QLatin1String("wobj_")) || key.startsWith(QLatin1String("tool_")) ||
           key == QLatin1String("clearance_mm") || key == QLatin1String("dwell_s") ||
           key == QLatin1String("approach_speed_mm_s") || key == QLatin1String("ptp_velocity");
}

} // namespace

QStringList clashingParameters(const QStringList& assignments) {
    QStringList out;
    for (const QString& a : assignments) {
        const QString key = a.section(QLatin1Char('='), 0, 0).trimmed();
        if (setByCell(key))
            out << key;
    }
    return out;
}

QStringList clashingParameters(const pluginapi::ParameterValues& values,
                               const pluginapi::ParameterSchema& schema) {
    QStringList out;
    for (const pluginapi::ParameterSpec& spec : schema)
        if (setByCell(spec.key) && values.contains(spec.key) &&
            values.value(spec.key).toDouble() != spec.defaultValue.toDouble())
            out << spec.key;
    return out;
}

} // namespace geocover::host
