#pragma once

#include "robot/robot_model.h"

#include <array>
#include <optional>

/// Joint motion timing (docs/motion.md "Cycle time"): synchronised trapezoidal PTP moves.
namespace geocover::motion {

/// Joint acceleration taken when neither the URDF nor the user gives one: full speed in half a
/// second (a = v / 0.5 s). No acceleration is published for GeoCover's robots (robots.md).
inline constexpr double kDefaultRampS = 0.5;

/// Per-joint speed (rad/s) and acceleration (rad/s²) limits a PTP move uses.
struct JointMotionLimits {
    std::array<double, robot::kJointCount> velocity{};
    std::array<double, robot::kJointCount> acceleration{};
};

/// The model's limits scaled by `speedFactor` (0, 1] (velocity · f, acceleration · f²: the same
/// profile, slower); acceleration from `acceleration` (rad/s², one a joint) when given, else the
/// URDF's, else velocity / kDefaultRampS. Joints without a velocity limit get 1 rad/s.
JointMotionLimits motionLimits(
    const robot::RobotModel& model, double speedFactor = 1.0,
    const std::optional<std::array<double, robot::kJointCount>>& acceleration = std::nullopt);

/// Time of a trapezoidal (or, when too short to reach vmax, triangular) profile covering
/// `distance` from rest to rest: d/v + v/a when d ≥ v²/a, else 2·√(d/a).
double trapezoidTime(double distance, double vmax, double amax);

/// Time of a synchronised PTP move from a to b: the slowest joint's trapezoid; the other joints
/// are slowed to the same duration and profile shape, so the joints move along the straight line
/// in joint space and arrive together.
double ptpTime(const robot::JointVector& a, const robot::JointVector& b,
               const JointMotionLimits& limits);

/// The shape of a rest-to-rest profile: its duration and how long it accelerates (and, as long,
/// decelerates); rampS = timeS / 2 for a triangular one.
struct TrapezoidProfile {
    double timeS = 0.0;
    double rampS = 0.0;
};

/// The profile of trapezoidTime(distance, vmax, amax).
TrapezoidProfile trapezoidProfile(double distance, double vmax, double amax);
/// The profile of the synchronised PTP a → b: the slowest joint's (the others follow its shape).
TrapezoidProfile ptpProfile(const robot::JointVector& a, const robot::JointVector& b,
                            const JointMotionLimits& limits);
/// The fraction of the distance covered at time t of a profile: 0 at the start, 1 at the end,
/// 1/2 at mid-time (symmetric); parabolic while accelerating, linear at full speed.
double profileFraction(const TrapezoidProfile& profile, double t);

} // namespace geocover::motion
