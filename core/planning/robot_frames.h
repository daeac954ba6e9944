#pragma once

#include "planning/viewpoint.h"

#include <array>
#include <optional>

namespace geocover::planning {

using Mat3 = Eigen::Matrix3d;

/// A rigid transform p' = rotation · p + translation (a frame given in its parent's coordinates).
struct RigidTransform {
    Mat3 rotation = Mat3::Identity();
    Vec3 translation = Vec3::Zero();

    Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
    RigidTransform operator*(const RigidTransform& other) const;
    RigidTransform inverse() const;
};

/// Euler angles in degrees, ZYX convention as KUKA uses them: R = Rz(A) · Ry(B) · Rx(C).
struct EulerZyx {
    double a = 0.0;
    double b = 0.0;
    double c = 0.0;
};

/// A unit quaternion, scalar first (the order of ABB RAPID's q1..q4).
struct Quaternion {
    double w = 1.0;
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

/// The robot tool frame of a viewpoint (docs/design.md): Z along the optical axis, X = image right
/// (t), Y = Z × X. Re-orthonormalised, so slightly noisy input still gives a rotation.
Mat3 toolRotation(const ViewpointPose& pose);
/// The tool frame as a transform: rotation from toolRotation(), origin at the camera.
RigidTransform toolFrame(const ViewpointPose& pose);
/// The viewpoint pose of a tool frame, the inverse of toolFrame(): the optical axis its Z, image
/// right its X, image up −Y (Y = Z × X points down the image).
ViewpointPose viewpointPoseOfToolFrame(const RigidTransform& frame);

Mat3 rotationFromEulerZyx(const EulerZyx& angles);
/// B in [−90°, 90°], A and C in (−180°, 180°]; at B = ±90° (gimbal lock) C is 0.
EulerZyx eulerZyxFromRotation(const Mat3& rotation);

/// Normalised, with w ≥ 0 (of q and −q, the one a controller prints by convention).
Quaternion quaternionFromRotation(const Mat3& rotation);
/// Normalises q first; throws InputError for a zero quaternion.
Mat3 rotationFromQuaternion(const Quaternion& q);

/// A frame as robot controllers give it: origin x, y, z (mm) and ZYX Euler angles (degrees).
RigidTransform frameFromXyzAbc(const Vec3& origin, const EulerZyx& angles);

/// Angle of the rotation taking a to b, in degrees (0..180).
double rotationAngleDeg(const Mat3& a, const Mat3& b);
/// Angle between two directions, in degrees (0..180); 0 when either is zero.
double angleBetweenDeg(const Vec3& a, const Vec3& b);

// --- 5-axis machine kinematics (G-code) -------------------------------------------------------

/// Where the two rotary axes of a 5-axis machine sit. The tilt axis is A (about X) or B (about
/// Y), the other is C (about Z). A head turns the tool: at angles (θ, C) the tool axis is
/// Rz(C)·Rtilt(θ)·Z. A table turns the workpiece: a workpiece point p goes to Rtilt(θ)·Rz(C)·p
/// and the tool stays along the machine's Z. All rotations are right-handed about the machine
/// axes and positive angles follow them.
enum class RotaryLayout { AcHead, BcHead, AcTable, BcTable };

struct RotaryAngles {
    double tiltDeg = 0.0; ///< A or B
    double cDeg = 0.0;
};

/// Travel limits of the rotary axes; cLimitDeg 0 means an endless C axis.
struct RotaryLimits {
    double tiltMinDeg = -120.0;
    double tiltMaxDeg = 120.0;
    double cLimitDeg = 0.0; ///< C must stay within [−limit, limit] when > 0
};

/// The tool direction the machine produces at these angles, in workpiece coordinates: the unit
/// vector from the tool tip back into the spindle (for a camera: −optical axis).
Vec3 rotaryToolDirection(RotaryLayout layout, const RotaryAngles& angles);
/// Machine coordinates of a workpiece point at these angles (tables move the point, heads not).
Vec3 rotaryMachinePosition(RotaryLayout layout, const RotaryAngles& angles, const Vec3& p);
/// The C equivalent to cDeg (cDeg + k·360) nearest to previousDeg: C never jumps by a turn.
double unwindNear(double cDeg, double previousDeg);
/// The angles giving tool direction k (unit). Of the two solutions (θ, C) and (−θ, C + 180°),
/// with C unwound towards the previous C, the one within the limits that moves C least; at the
/// pole (θ = 0) C stays where it was. nullopt when no solution is within the limits.
std::optional<RotaryAngles> solveRotary(RotaryLayout layout, const Vec3& k,
                                        const RotaryAngles& previous, const RotaryLimits& limits);

} // namespace geocover::planning
