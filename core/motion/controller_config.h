#pragma once

#include "robot/kinematics_solver.h"

#include <array>
#include <optional>

/// How a controller reads a Cartesian target back into joints (docs/design.md, "The robot cell"):
/// the inverse of robot::armConfiguration, so a program's S/T or confdata can be checked to give
/// back the joint solution the sequencing chose.
namespace geocover::motion {

/// KUKA E6POS {…, S, T}: of the solutions for tool0 at `tool0InBase`, the one whose status S
/// matches, each joint turned (±360°, within the limits) to the sign its T bit gives (bit i set:
/// axis i+1 < 0; a joint within 1e-4 rad of 0 matches either sign, as a rounded target may read
/// back just across it). nullopt when no solution matches.
std::optional<robot::JointVector> decodeKukaStatusTurn(const robot::RobotModel& model,
                                                       const robot::KinematicsSolver& solver,
                                                       const robot::RigidTransform& tool0InBase,
                                                       int status, int turn);

/// ABB robtarget confdata [cf1, cf4, cf6, cfx]: the solution whose cfx matches, axes 1, 4 and 6
/// turned into the quadrants [90°·cf, 90°·(cf + 1)) (within 1e-4 rad of a boundary: either side).
/// nullopt when no solution matches.
std::optional<robot::JointVector> decodeAbbConfdata(const robot::RobotModel& model,
                                                    const robot::KinematicsSolver& solver,
                                                    const robot::RigidTransform& tool0InBase,
                                                    const std::array<int, 4>& confdata);

} // namespace geocover::motion
