#include "robot/robot_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace geocover::robot {
namespace {

/// Rodrigues' rotation about a unit axis.
Mat3 axisRotation(const Vec3& axis, double angle) {
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const double t = 1.0 - c;
    const double x = axis.x(), y = axis.y(), z = axis.z();
    Mat3 r;
    r << c + x * x * t, x * y * t - z * s, x * z * t + y * s, //
        y * x * t + z * s, c + y * y * t, y * z * t - x * s,  //
        z * x * t - y * s, z * y * t + x * s, c + z * z * t;
    return r;
}

bool isIdentity(const Mat3& m) {
    return m(0, 0) == 1 && m(1, 1) == 1 && m(2, 2) == 1 && m(0, 1) == 0 && m(0, 2) == 0 &&
           m(1, 0) == 0 && m(1, 2) == 0 && m(2, 0) == 0 && m(2, 1) == 0;
}

/// frame · origin · Rot(axis, q), without building the intermediate transforms. Joints about a
/// frame axis (every shipped robot's) turn two columns; others go through Rodrigues.
void advance(RigidTransform& frame, const RobotJoint& joint, double q) {
    frame.translation += frame.rotation * joint.origin.translation;
    const Mat3 m = isIdentity(joint.origin.rotation) ? frame.rotation
                                                     : Mat3(frame.rotation * joint.origin.rotation);
    const Vec3& a = joint.axis;
    int along = -1;
    if (a.y() == 0 && a.z() == 0)
        along = 0;
    else if (a.x() == 0 && a.z() == 0)
        along = 1;
    else if (a.x() == 0 && a.y() == 0)
        along = 2;
    if (along < 0) {
        frame.rotation = m * axisRotation(a, q);
        return;
    }
    // Rot(±e_k, q): columns i, j (the other two, cyclic) turn by ±q in their plane.
    const double s = (a(along) > 0 ? 1.0 : -1.0) * std::sin(q);
    const double c = std::cos(q);
    const int i = (along + 1) % 3, j = (along + 2) % 3;
    frame.rotation.col(along) = m.col(along);
    frame.rotation.col(i) = c * m.col(i) + s * m.col(j);
    frame.rotation.col(j) = c * m.col(j) - s * m.col(i);
}

} // namespace

RigidTransform forwardKinematics(const RobotModel& model, const JointVector& q) {
    RigidTransform frame;
    for (int i = 0; i < kJointCount; ++i)
        advance(frame, model.joints[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(i)]);
    return frame * model.tool0;
}

std::array<RigidTransform, kJointCount + 1> jointFrames(const RobotModel& model,
                                                        const JointVector& q) {
    std::array<RigidTransform, kJointCount + 1> frames;
    RigidTransform frame;
    for (std::size_t i = 0; i < kJointCount; ++i) {
        advance(frame, model.joints[i], q[i]);
        frames[i] = frame;
    }
    frames[kJointCount] = frame * model.tool0;
    return frames;
}

Eigen::Matrix<double, 6, 6> jacobian(const RobotModel& model, const JointVector& q) {
    const auto frames = jointFrames(model, q);
    const Vec3 tip = frames[kJointCount].translation;
    Eigen::Matrix<double, 6, 6> j;
    for (std::size_t i = 0; i < kJointCount; ++i) {
        // The joint turns about its axis expressed in the frame after it (Rot(axis, q) leaves
        // the axis unchanged), through that frame's origin.
        const Vec3 axis = frames[i].rotation * model.joints[i].axis;
        const auto col = static_cast<Eigen::Index>(i);
        j.block<3, 1>(0, col) = axis.cross(tip - frames[i].translation);
        j.block<3, 1>(3, col) = axis;
    }
    return j;
}

bool withinLimits(const RobotModel& model, const JointVector& q, double margin) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
        const JointLimits& l = model.joints[i].limits;
        if (!(q[i] >= l.lower + margin && q[i] <= l.upper - margin))
            return false;
    }
    return true;
}

double limitMargin(const RobotModel& model, const JointVector& q) {
    double margin = INFINITY;
    for (std::size_t i = 0; i < kJointCount; ++i) {
        const JointLimits& l = model.joints[i].limits;
        margin = std::min({margin, q[i] - l.lower, l.upper - q[i]});
    }
    return margin;
}

double wrapAngle(double a) {
    if (a > -M_PI && a <= M_PI) // the common case, and exact
        return a;
    a = std::remainder(a, 2.0 * M_PI); // [−π, π]
    return a <= -M_PI ? a + 2.0 * M_PI : a;
}

bool fitToLimits(const RobotModel& model, JointVector& q, double margin) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
        const JointLimits& l = model.joints[i].limits;
        double best = NAN;
        double bestMargin = -INFINITY;
        for (const double turn : {0.0, 2.0 * M_PI, -2.0 * M_PI}) {
            const double v = q[i] + turn;
            const double m = std::min(v - l.lower, l.upper - v);
            if (m >= margin && m > bestMargin) {
                best = v;
                bestMargin = m;
            }
        }
        if (std::isnan(best))
            return false;
        q[i] = best;
    }
    return true;
}

ReachSphere reachSphere(const RobotModel& model) {
    ReachSphere sphere;
    sphere.center = model.joints[0].origin.translation;
    for (std::size_t i = 1; i < kJointCount; ++i)
        sphere.radius += model.joints[i].origin.translation.norm();
    sphere.radius += model.tool0.translation.norm();
    return sphere;
}

} // namespace geocover::robot
