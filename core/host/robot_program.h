#pragma once

#include "geometry/mesh.h"
#include "motion/simulation.h"
#include "planning/travel_path.h"
#include "pluginapi/post_plugin.h"

#include <QString>
#include <QStringList>
#include <span>
#include <vector>

/// A program made for a robot cell (issue 16, docs/motion.md "Programs for a robot"): the one
/// way `geocover-cli simulate`, `geocover-cli export --robot` and the workstation's Export
/// Program run the cell's reachability, collision checks and sequencing, and what a
/// post-processor then needs of it (joint targets, work object, tool, cycle time).
namespace geocover::host {

/// The robot, its solver and every setting of the simulation. `collision.base` and
/// `collision.mount` are taken from `reach`.
struct ProgramCell {
    const robot::RobotModel& model;
    const robot::KinematicsSolver& solver;
    robot::ReachOptions reach;
    motion::CollisionOptions collision;
    motion::SimulationSettings settings;
};

/// The cell with motion::defaultSimulationSettings, the collision options' defaults and the
/// floor at the base's height: what the workstation exports with, and the CLI without options.
ProgramCell defaultProgramCell(const robot::RobotModel& model,
                               const robot::KinematicsSolver& solver,
                               const robot::ReachOptions& reach);

/// The viewpoints (world frame, in visiting order) simulated in the cell against the panel
/// (world frame): motion::simulate with the scene and the evaluator the cell describes.
motion::SimulationResult simulateCell(const ProgramCell& cell,
                                      std::span<const planning::ViewpointPose> viewpoints,
                                      const geometry::TriangleMesh& panel,
                                      const motion::Progress& progress = {});

/// What keeps a program from being exported as it is: a viewpoint without a usable solution, or
/// a move that collides.
struct ProgramProblem {
    int stop = -1;  ///< index into the path's order (the viewpoint entered, for a move)
    QString reason; ///< out_of_reach, joint_limits, singular, collision, or the contact
};

/// The program of a travel path for a robot cell, ready for a post-processor.
struct RobotProgram {
    motion::SimulationResult simulation;
    /// The path the program runs: the travel path with each viewpoint's waypoints turned by the
    /// roll its chosen solution has (0° or 180° about the optical axis).
    planning::TravelPath path;
    /// One a waypoint of `path`: the chosen joints at a viewpoint, the nearest solution in the
    /// same configuration at its approach, retract and lift points; invalid without one.
    std::vector<pluginapi::PostJointTarget> joints;
    /// The simulated moves, home to home (pluginapi::PostMove): what the KRL and RAPID
    /// programs write, so the file is the program the simulation timed and checked.
    std::vector<pluginapi::PostMove> moves;
    pluginapi::PostCycleTime cycleTime;
    /// The PTP speed the simulation timed: percent of each joint's speed limit (`--speed` ×
    /// 100). The KRL program commands it (ptp_velocity, cellFrameValues); RAPID runs each PTP in
    /// its simulated time (\T).
    double ptpSpeedPercent = 100.0;
    planning::RigidTransform workObject; ///< the path's frame in the robot base
    planning::RigidTransform tool;       ///< the camera frame in tool0 (the mount)
    std::vector<ProgramProblem> unreachable;
    std::vector<ProgramProblem> collisions;
    bool cancelled = false;

    bool refused() const { return !unreachable.empty() || !collisions.empty(); }

    /// The post-processor's request for this program: its path, joints, moves and cycle time.
    pluginapi::PostRequest request(const QStringList& setNames, const QString& fileName) const {
        return {path, setNames, fileName, &joints, &cycleTime, &moves};
    }
};

/// Simulates the stops of `path` (poses in its own frame; `pathToWorld` places them in the
/// world) in the cell against `panel` (world frame), and gives each waypoint its joints. The
/// approach distance is the path's clearance (its approach and retract points are there) and
/// the dwell the path's: the one dwell of the program, as the workstation's simulation has it.
RobotProgram robotProgram(const ProgramCell& cell, const planning::TravelPath& path,
                          const planning::RigidTransform& pathToWorld,
                          const geometry::TriangleMesh& panel,
                          const motion::Progress& progress = {});

/// The program of `path` from a simulation of its stops already run in the cell (the
/// Document's, for the workstation): `simulation` must be of path.order placed by `pathToWorld`
/// with the robot `model`, `solver` and `reach` options.
/// `limits` are the PTP limits it was timed with (motion::SimulationSettings::limits).
RobotProgram
programFromSimulation(const robot::RobotModel& model, const robot::KinematicsSolver& solver,
                      const robot::ReachOptions& reach, const planning::TravelPath& path,
                      const planning::RigidTransform& pathToWorld,
                      motion::SimulationResult simulation, const motion::JointMotionLimits& limits);

/// The PTP speed of `limits`: percent of the model's joint speed limits (the smallest share;
/// `--speed` scales every joint alike).
double ptpSpeedPercent(const robot::RobotModel& model, const motion::JointMotionLimits& limits);

/// "3 of 40 viewpoints are not reachable, 1 move collides: set 0 (i 2, j 1) out_of_reach, ...":
/// the counts and the first `listed` problems, in English (the CLI's message; the workstation
/// translates its own frame around the same list).
QString refusalText(const RobotProgram& program, int listed = 3);
/// The first `listed` problems, "set 0 (i 2, j 1) out_of_reach", one an entry.
QStringList problemList(const RobotProgram& program, int listed = 3);

/// The post-processor's wobj_* and tool_* values for the program (mm, degrees, ZYX Euler) and
/// its ptp_velocity (the simulated PTP speed, percent).
pluginapi::ParameterValues cellFrameValues(const RobotProgram& program);
/// The values the cell sets (tool_*, wobj_*, clearance_mm, dwell_s) that `assignments`
/// (KEY=VALUE) also give; empty when none clash.
QStringList clashingParameters(const QStringList& assignments);
/// The same for stored values (the workstation's export settings) differing from `schema`'s
/// defaults.
QStringList clashingParameters(const pluginapi::ParameterValues& values,
                               const pluginapi::ParameterSchema& schema);

} // namespace geocover::host
