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

/// The cell's collision options as `geocover-cli simulate` takes them by default: the camera
/// mount, a 10 mm margin, the floor at the base's height, a 100 × 100 × 150 mm camera body.
motion::CollisionOptions simulationCollisionOptions(const RobotCell& cell);
/// The settings the workstation simulates with, as the CLI's defaults: the family's home pose
/// (KUKA 0, −90, 90, 0, 45, 0°; ABB 0, 0, 0, 0, 30, 0°; else zero), the model's joint limits,
/// and the travel path's own approach (clearance) and dwell.
motion::SimulationSettings simulationSettings(const robot::RobotModel& model,
                                              const planning::MoveSettings& travel);

} // namespace geocover::document
