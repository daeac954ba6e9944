#pragma once

#include "document/robot_provider.h"
#include "motion/simulation.h"
#include "planning/travel_path.h"

#include <vector>

/// The Document's simulation of the travel path with the robot cell (derived, not saved): the
/// program the robot would run, checked for collisions, with its cycle time (docs/motion.md).
namespace geocover::document {

struct CellSimulation {
    RobotCell cell; ///< what it was computed for
    /// The cell's reach options with the camera's d0 (the tilt pivot, the stand-off band)
    robot::ReachOptions reach;
    CellRobot robot; ///< the model (for drawing) and solver used
    motion::CollisionOptions collision;
    motion::SimulationSettings settings;
    std::vector<planning::TravelStop> stops; ///< the travel order simulated (world frame)
    motion::SimulationResult result;

    /// Held at each visited viewpoint: dwell and trigger.
    double holdS() const { return settings.dwellS + settings.triggerS; }
    int flips() const { return static_cast<int>(result.sequence.flipsAt.size()); }
    /// Stops without a usable joint solution (passed over).
    int unreachable() const;
};

/// The collision options of `s` with the floor at `baseZ` unless it gives its own (the watch
/// distance at least the margin, the camera body behind the lens); base and mount left identity.
motion::CollisionOptions simulationCollisionOptions(const CellSimulationSettings& s, double baseZ);
/// The cell's: its simulation settings with its base and camera mount.
motion::CollisionOptions simulationCollisionOptions(const RobotCell& cell);
/// The settings `s` gives for `model`: the home pose (the family's when none: KUKA 0, −90, 90,
/// 0, 45, 0°; ABB 0, 0, 0, 0, 30, 0°; else zero), the model's joint limits scaled by the speed
/// factor, the trigger, the flip penalty. Approach, LIN speed and dwell keep their defaults.
/// Throws InputError when the home pose is outside the model's joint limits.
motion::SimulationSettings simulationSettings(const robot::RobotModel& model,
                                              const CellSimulationSettings& s);
/// The settings the workstation simulates the cell with: the cell's, with the travel path's
/// own approach (clearance), LIN speed and dwell.
motion::SimulationSettings simulationSettings(const robot::RobotModel& model, const RobotCell& cell,
                                              const planning::MoveSettings& travel);

} // namespace geocover::document
