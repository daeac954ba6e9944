#pragma once

// Viewpoints with known reachability for the robot GUI tests: camera poses the KUKA KR 16 takes
// by forward kinematics at mid-range joints (reachable), and poses metres away (not).

#include "document/project_data.h"
#include "robot/robot_library.h"
#include "robot/robot_model.h"

#include <QCoreApplication>
#include <cmath>

namespace geocover::gui::test {

inline robot::RobotModel kr16() {
    const std::vector<std::string> dirs =
        robot::defaultRobotDirs(QCoreApplication::applicationDirPath().toStdString());
    return robot::loadRobotModel(robot::findRobot("kuka-kr16-2", dirs));
}

/// Joint vectors well inside the limits, away from singularities (degrees turned to radians).
inline robot::JointVector midJoints(int k, int count) {
    constexpr double deg = M_PI / 180.0;
    const double t = k / std::max(1.0, count - 1.0);
    return {(-30.0 + 60.0 * t) * deg, -80.0 * deg, 80.0 * deg,
            (10.0 - 20.0 * t) * deg,  45.0 * deg,  (30.0 * t) * deg};
}

/// A saved set whose viewpoints are the camera frames `poses` (zero mount: the tool0 frames).
inline document::SavedSet setOfPoses(const std::vector<planning::RigidTransform>& poses,
                                     const QString& name) {
    auto nodes = std::make_shared<document::SetNodes>();
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const planning::RigidTransform& pose = poses[k];
        planning::Node n;
        n.index = {static_cast<int>(k), 0};
        n.position = pose.translation + 300.0 * pose.rotation.col(2);
        n.normal = -pose.rotation.col(2);
        n.tangent = pose.rotation.col(0);
        n.binormal = n.normal.cross(n.tangent);
        n.viewpoint.position = pose.translation;
        n.viewpoint.axis = pose.rotation.col(2);
        n.viewpoint.right = pose.rotation.col(0);
        n.viewpoint.up = n.binormal;
        n.active = false;
        n.leaf = true;
        nodes->nodes.push_back(n);
    }
    document::SavedSet set;
    set.name = name;
    set.origin.criterionId = QStringLiteral("direct");
    set.nodes = std::move(nodes);
    set.stats.nodes = poses.size();
    return set;
}

/// `count` poses the robot reaches with its base at `base`.
inline std::vector<planning::RigidTransform> reachablePoses(int count,
                                                            const planning::RigidTransform& base) {
    const robot::RobotModel model = kr16();
    std::vector<planning::RigidTransform> poses;
    for (int k = 0; k < count; ++k)
        poses.push_back(base * robot::forwardKinematics(model, midJoints(k, count)));
    return poses;
}

/// Far beyond the KR 16's 1.6 m reach from a base at the origin.
inline std::vector<planning::RigidTransform> farPoses(int count) {
    std::vector<planning::RigidTransform> poses(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)
        poses[static_cast<std::size_t>(k)].translation = geometry::Vec3(5000.0 + 100.0 * k, 0, 0);
    return poses;
}

} // namespace geocover::gui::test
