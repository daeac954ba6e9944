#pragma once

#include "planning/robot_frames.h"

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

/// Robot arms as data (docs/design.md, "The robot cell"): a chain of six revolute joints from
/// `base_link` to `tool0`, read from URDF. Lengths are millimetres (converted from the URDF's
/// metres on load), angles radians, in the robot's own joint convention (the URDF's).
namespace geocover::robot {

using geometry::Vec3;
using planning::Mat3;
using planning::RigidTransform;

inline constexpr int kJointCount = 6;
/// One value per joint, radians.
using JointVector = std::array<double, kJointCount>;

struct JointLimits {
    double lower = 0.0;    ///< rad
    double upper = 0.0;    ///< rad
    double velocity = 0.0; ///< rad/s; 0 when the URDF gives none
    /// rad/s²; URDF has no field for it and no value is published for GeoCover's robots.
    std::optional<double> acceleration;
};

/// A revolute joint of the chain: frame_i = frame_{i-1} · origin · Rot(axis, q_i), where
/// `origin` folds in every fixed joint between the previous revolute joint and this one.
struct RobotJoint {
    std::string name;
    RigidTransform origin;     ///< mm
    Vec3 axis = Vec3::UnitZ(); ///< unit, in the joint's own frame
    JointLimits limits;
};

/// A simple link shape for drawing and, later, collision checks (URDF visual/collision).
struct LinkShape {
    enum class Type { Box, Cylinder, Sphere, Mesh };
    std::string link;
    int frame = -1;         ///< -1: base_link, 0..5: the frame after that joint
    bool collision = false; ///< from <collision> (else <visual>)
    Type type = Type::Box;
    Vec3 size = Vec3::Zero(); ///< box edge lengths (mm); mesh scale for Mesh
    double radius = 0.0;      ///< cylinder, sphere (mm)
    double length = 0.0;      ///< cylinder, along its local Z (mm)
    std::string meshFile;     ///< Mesh: the file name as the URDF gives it
    /// Mesh: the file to read (resolveMeshFile); its coordinates are metres like the URDF's,
    /// times `size` (the scale).
    std::string meshPath;
    RigidTransform origin;    ///< the shape's frame in the link frame (mm)
};

/// A six-axis arm: base_link → 6 revolute joints → tool0.
struct RobotModel {
    std::string name;   ///< the URDF's robot name
    std::string source; ///< the file it was read from (for messages)
    std::array<RobotJoint, kJointCount> joints;
    RigidTransform tool0; ///< tool0 in the frame after joint 6 (fixed joints folded)
    std::vector<LinkShape> shapes;
};

/// Reads a URDF file with urdfdom. Throws InputError "<file>: <reason>" (one line) for an
/// unreadable file, invalid XML/URDF, or a chain base_link → tool0 that is not six revolute
/// joints with finite limits.
RobotModel loadRobotModel(const std::string& path);
/// The same for URDF text; `source` names it in messages.
RobotModel parseRobotModel(const std::string& xml, const std::string& source);

/// Where a URDF's mesh file name points, for a URDF read from `urdfPath`: a relative name is
/// relative to the URDF's folder, "file://" is stripped, and "package://PKG/REST" (ROS) is
/// REST in the URDF's folder, else in its parent (the usual urdf/ beside meshes/ layout). The
/// first candidate when none exists (the caller says it is missing).
std::string resolveMeshFile(const std::string& meshFile, const std::string& urdfPath);

/// tool0 in base_link at q (mm).
RigidTransform forwardKinematics(const RobotModel& model, const JointVector& q);
/// The frame after each joint (0..5) and tool0 (6), in base_link.
std::array<RigidTransform, kJointCount + 1> jointFrames(const RobotModel& model,
                                                        const JointVector& q);

/// The geometric Jacobian at tool0 in base_link: rows 0-2 linear velocity (mm/rad), 3-5 angular.
Eigen::Matrix<double, 6, 6> jacobian(const RobotModel& model, const JointVector& q);

/// Whether every joint lies within its limits shrunk by `margin` (rad) at both ends.
bool withinLimits(const RobotModel& model, const JointVector& q, double margin = 0.0);
/// Smallest distance of any joint to its nearer limit (rad); negative when outside.
double limitMargin(const RobotModel& model, const JointVector& q);

/// Wraps an angle to (−π, π].
double wrapAngle(double a);
/// Of q_i + 2πk (k = −1, 0, 1) the one within the limits with the largest margin, per joint, for
/// joints whose range exceeds a turn; false when some joint fits no such value.
bool fitToLimits(const RobotModel& model, JointVector& q, double margin = 0.0);

/// A sphere tool0 never leaves, whatever the joints: centred on joint 1's frame origin, radius
/// the sum of the link offsets after it. Rejects hopeless targets early and scales the Jacobian.
struct ReachSphere {
    Vec3 center = Vec3::Zero(); ///< mm, in base_link
    double radius = 0.0;        ///< mm
};
ReachSphere reachSphere(const RobotModel& model);

} // namespace geocover::robot
