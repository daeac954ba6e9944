#pragma once

#include "robot/robot_model.h"

#include <random>
#include <string>

namespace geocover::robot::testing {

inline const char* const kRobotIds[] = {"kuka-kr16-2", "kuka-kr210-r3100-2", "abb-irb4600-60-205",
                                        "ur10"};
inline const char* const kOpwRobotIds[] = {"kuka-kr16-2", "kuka-kr210-r3100-2",
                                           "abb-irb4600-60-205"};

inline RobotModel loadShipped(const std::string& id) {
    return loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/" + id + ".urdf");
}

inline JointVector degrees(double a, double b, double c, double d, double e, double f) {
    constexpr double k = M_PI / 180.0;
    return {a * k, b * k, c * k, d * k, e * k, f * k};
}

/// Uniform within the limits shrunk by `margin` rad.
inline JointVector randomJoints(const RobotModel& model, std::mt19937_64& rng,
                                double margin = 0.0) {
    JointVector q;
    for (std::size_t i = 0; i < kJointCount; ++i) {
        const JointLimits& l = model.joints[i].limits;
        std::uniform_real_distribution<double> u(l.lower + margin, l.upper - margin);
        q[i] = u(rng);
    }
    return q;
}

inline double positionError(const RigidTransform& a, const RigidTransform& b) {
    return (a.translation - b.translation).norm();
}
inline double rotationError(const RigidTransform& a, const RigidTransform& b) {
    return (a.rotation - b.rotation).cwiseAbs().maxCoeff();
}

/// Equal up to whole turns per joint.
inline bool sameJoints(const JointVector& a, const JointVector& b, double tol) {
    for (std::size_t i = 0; i < kJointCount; ++i)
        if (std::abs(wrapAngle(a[i] - b[i])) > tol)
            return false;
    return true;
}

} // namespace geocover::robot::testing
