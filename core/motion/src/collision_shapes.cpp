#include "collision_shapes.h"

#include <algorithm>
#include <cmath>

namespace geocover::motion::detail {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const ArmShape& s) {
    return grownGeometry(s, 0.0);
}

void complete(ArmShape& a, const CollisionOptions& options) {
    a.geometry = makeGeometry(a);
    a.withMargin = grownGeometry(a, std::max(0.0, options.marginMm));
    a.withWatch = grownGeometry(a, std::max(options.marginMm, options.watchMm));
}

} // namespace

std::shared_ptr<fcl::CollisionGeometryd> grownGeometry(const ArmShape& s, double grow) {
    switch (s.type) {
    case robot::LinkShape::Type::Box:
        return std::make_shared<fcl::Boxd>(s.size.x() + 2 * grow, s.size.y() + 2 * grow,
                                           s.size.z() + 2 * grow);
    case robot::LinkShape::Type::Cylinder:
        return std::make_shared<fcl::Cylinderd>(s.radius + grow, s.length + 2 * grow);
    case robot::LinkShape::Type::Sphere:
        return std::make_shared<fcl::Sphered>(s.radius + grow);
    case robot::LinkShape::Type::Mesh:
        break;
    }
    return nullptr;
}

std::vector<ArmShape> armShapes(const robot::RobotModel& model, const CollisionOptions& options) {
    bool anyCollision = false;
    for (const robot::LinkShape& s : model.shapes)
        anyCollision = anyCollision || s.collision;
    std::vector<ArmShape> out;
    for (const robot::LinkShape& s : model.shapes) {
        if (s.collision != anyCollision || s.type == robot::LinkShape::Type::Mesh)
            continue;
        ArmShape a{s.link, s.frame, s.type, s.size, s.radius, s.length, s.origin, {}, {}, {}};
        complete(a, options);
        if (a.geometry)
            out.push_back(std::move(a));
    }
    if (options.withCamera) {
        ArmShape camera{"camera",
                        robot::kJointCount,
                        robot::LinkShape::Type::Box,
                        options.camera.size,
                        0.0,
                        0.0,
                        {},
                        {},
                        {},
                        {}};
        // The camera frame is tool0 · mount; the body sits in it.
        camera.origin =
            options.mount * RigidTransform{Eigen::Matrix3d::Identity(), options.camera.center};
        complete(camera, options);
        out.push_back(std::move(camera));
    }
    return out;
}

Vec3 lowestPoint(const ArmShape& shape, const RigidTransform& pose) {
    const Eigen::Matrix3d& r = pose.rotation;
    const Vec3 c = pose.translation;
    switch (shape.type) {
    case robot::LinkShape::Type::Box: {
        Vec3 p = c;
        for (int k = 0; k < 3; ++k)
            p -= (r(2, k) > 0 ? 1.0 : -1.0) * 0.5 * shape.size(k) * r.col(k);
        return p;
    }
    case robot::LinkShape::Type::Cylinder: {
        // The end cap lower along the axis, then down its rim to the lowest point.
        const Vec3 axis = r.col(2);
        Vec3 p = c - (axis.z() > 0 ? 1.0 : -1.0) * 0.5 * shape.length * axis;
        const Vec3 down = Vec3(0, 0, -1) - axis * (-axis.z()); // −z without its axial part
        if (down.norm() > 1e-12)
            p += shape.radius * down.normalized();
        return p;
    }
    case robot::LinkShape::Type::Sphere:
        return c - Vec3(0, 0, shape.radius);
    case robot::LinkShape::Type::Mesh:
        break;
    }
    return c;
}

double lowestZ(const ArmShape& shape, const RigidTransform& pose) {
    return lowestPoint(shape, pose).z();
}

fcl::Transform3d toFcl(const RigidTransform& t) {
    fcl::Transform3d out = fcl::Transform3d::Identity();
    out.linear() = t.rotation;
    out.translation() = t.translation;
    return out;
}

} // namespace geocover::motion::detail
