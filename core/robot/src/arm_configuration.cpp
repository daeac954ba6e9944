#include "robot/arm_configuration.h"

#include <cmath>

namespace geocover::robot {

ArmConfiguration armConfiguration(const RobotModel& model, const JointVector& q) {
    const auto frames = jointFrames(model, q);
    const RigidTransform& f1 = frames[0];
    const Vec3 shoulder = frames[1].translation;
    const Vec3 elbow = frames[2].translation;
    const Vec3 wrist = frames[4].translation;
    const Vec3 axis2 = frames[1].rotation * model.joints[1].axis;
    ArmConfiguration c;
    c.shoulderBack = (f1.inverse().apply(wrist)).x() < 0;
    // Seen along joint 2's axis: the elbow left of the shoulder→wrist line is "up" for arms that
    // reach forward along +X with joint 2 about +Y (both KUKA and ABB).
    const Vec3 toWrist = wrist - shoulder;
    const Vec3 toElbow = elbow - shoulder;
    c.elbowDown = toWrist.cross(toElbow).dot(axis2) > 0;
    c.wristFlipped = q[4] < 0;
    c.kukaStatus = (c.shoulderBack ? 1 : 0) | (c.elbowDown ? 0 : 2) | (c.wristFlipped ? 4 : 0);
    for (std::size_t i = 0; i < kJointCount; ++i)
        if (q[i] < 0)
            c.kukaTurn |= 1 << i;
    const auto quadrant = [](double rad) {
        return static_cast<int>(std::floor(rad * 180.0 / M_PI / 90.0));
    };
    const bool behindLowerArm = (elbow - shoulder).cross(wrist - shoulder).dot(axis2) < 0;
    c.abbConfdata = {quadrant(q[0]), quadrant(q[3]), quadrant(q[5]),
                     (c.shoulderBack ? 4 : 0) + (behindLowerArm ? 2 : 0) + (q[4] < 0 ? 1 : 0)};
    return c;
}

std::string controllerFamily(const RobotModel& model) {
    if (model.name.rfind("kuka", 0) == 0)
        return "kuka";
    if (model.name.rfind("abb", 0) == 0)
        return "abb";
    return {};
}

} // namespace geocover::robot
