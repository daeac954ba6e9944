#pragma once

#include "robot/robot_model.h"

#include <array>
#include <string>

namespace geocover::robot {

/// Which of the (up to 8) arm configurations a joint solution is, and how the controllers name
/// it (robots.md §7). Shoulder, elbow and wrist are read from the geometry: the wrist centre
/// (joint 5's origin) in joint 1's frame (X along the arm in the KUKA and ABB URDFs), the elbow
/// (joint 3) against the line from the shoulder (joint 2) to the wrist centre, and joint 5's sign.
struct ArmConfiguration {
    bool shoulderBack = false; ///< wrist centre at negative X of joint 1's frame ("overhead")
    bool elbowDown = false;    ///< elbow below the shoulder–wrist line
    bool wristFlipped = false; ///< joint 5 < 0
    /// KUKA E6POS S: bit 0 shoulderBack, bit 1 elbow up (A3 beyond the stretched angle), bit 2
    /// A5 < 0; T: bit i set when axis i+1 < 0. Marked "verify on a controller" in robots.md.
    int kukaStatus = 0;
    int kukaTurn = 0;
    /// ABB confdata [cf1, cf4, cf6, cfx]: quadrants ⌊θ/90°⌋ of axes 1, 4, 6; cfx = 4·(wrist
    /// centre behind axis 1) + 2·(behind the lower arm) + (axis 5 < 0).
    std::array<int, 4> abbConfdata{};
};

ArmConfiguration armConfiguration(const RobotModel& model, const JointVector& q);

/// "kuka", "abb" or "" from the robot's name prefix: which controller convention applies.
std::string controllerFamily(const RobotModel& model);

} // namespace geocover::robot
