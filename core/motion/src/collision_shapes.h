#pragma once

// Internal: the robot's link shapes as FCL geometries (collision_scene.cpp, tests through it).
#include "motion/collision_scene.h"

#include <fcl/fcl.h>

namespace geocover::motion::detail {

/// One convex shape fixed to a frame of the arm.
struct ArmShape {
    std::string link;
    int frame = -1; ///< -1 base_link, 0..5 after joint i, 6 the camera (on tool0)
    robot::LinkShape::Type type = robot::LinkShape::Type::Box;
    Vec3 size = Vec3::Zero(); ///< box edges (mm)
    double radius = 0.0;
    double length = 0.0;
    RigidTransform origin; ///< in the frame
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    std::shared_ptr<fcl::CollisionGeometryd> withMargin; ///< grown by the margin on every side
    std::shared_ptr<fcl::CollisionGeometryd> withWatch;  ///< grown by the watch distance
};

/// The model's collision shapes (visual ones when it has none; Mesh shapes skipped), then the
/// camera body when the options ask for it.
std::vector<ArmShape> armShapes(const robot::RobotModel& model, const CollisionOptions& options);

/// The shape's FCL geometry grown by `grow` mm on every side (boxes and cylinders a little more
/// at their edges: a conservative stand-in for the Minkowski sum).
std::shared_ptr<fcl::CollisionGeometryd> grownGeometry(const ArmShape& shape, double grow);

/// The lowest world z of a shape placed at `pose` (exact for boxes, cylinders and spheres).
double lowestZ(const ArmShape& shape, const RigidTransform& pose);
/// The point of the shape at its lowest z (a corner, a rim point or the sphere's bottom).
Vec3 lowestPoint(const ArmShape& shape, const RigidTransform& pose);

fcl::Transform3d toFcl(const RigidTransform& t);

} // namespace geocover::motion::detail
