#pragma once

#include "motion/simulation.h"
#include "robot/robot_model.h"

namespace geocover::motion {

/// The home pose a program starts and ends at when the user gives none: KUKA A2 −90°, A3 90°,
/// A5 45°; ABB A5 30°; otherwise, or when the family's home lies outside the model's limits,
/// every joint 0.
robot::JointVector defaultHome(const robot::RobotModel& model);

/// The settings a cell simulates with when the user gives none: defaultHome(), the model's speed
/// limits (motionLimits()), the rest SimulationSettings' defaults. `geocover-cli simulate` and
/// `export --robot` and the workstation's simulation all start from these, so they agree.
SimulationSettings defaultSimulationSettings(const robot::RobotModel& model);

} // namespace geocover::motion
