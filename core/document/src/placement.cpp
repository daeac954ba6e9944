#include "document/placement.h"

#include "geometry/error.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace geocover::document {

void validatePlacement(const Eigen::Matrix4d& m, const QString& what) {
    auto fail = [&](const char* reason) {
        throw InputError((what + ": " + QString::fromLatin1(reason)).toStdString());
    };
    if (!m.allFinite())
        fail("not a finite matrix");
    if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0)
        fail("the last row must be 0 0 0 1");
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    if (!(r.transpose() * r).isIdentity(1e-6))
        fail("not a rigid transform (the rotation part is not orthonormal)");
    if (r.determinant() < 0.0)
        fail("a mirror, not a rotation (determinant -1)");
}

geometry::Vec3 placePoint(const Eigen::Matrix4d& m, const geometry::Vec3& p) {
    return m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>();
}

geometry::Vec3 placeDirection(const Eigen::Matrix4d& m, const geometry::Vec3& v) {
    return m.topLeftCorner<3, 3>() * v;
}

planning::Node placeNode(const Eigen::Matrix4d& m, const planning::Node& node) {
    planning::Node out = node;
    out.position = placePoint(m, node.position);
    out.normal = placeDirection(m, node.normal);
    out.tangent = placeDirection(m, node.tangent);
    out.binormal = placeDirection(m, node.binormal);
    out.viewpoint.position = placePoint(m, node.viewpoint.position);
    out.viewpoint.axis = placeDirection(m, node.viewpoint.axis);
    out.viewpoint.right = placeDirection(m, node.viewpoint.right);
    out.viewpoint.up = placeDirection(m, node.viewpoint.up);
    for (geometry::Vec3& p : out.geodesic)
        p = placePoint(m, p);
    return out;
}

Eigen::Matrix4d rotationAbout(int axis, double deg, const geometry::Vec3& centre) {
    const geometry::Vec3 unit = axis == 0   ? geometry::Vec3::UnitX()
                                : axis == 1 ? geometry::Vec3::UnitY()
                                            : geometry::Vec3::UnitZ();
    Eigen::Affine3d t = Eigen::Translation3d(centre) *
                        Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, unit) *
                        Eigen::Translation3d(-centre);
    Eigen::Matrix4d m = t.matrix();
    m.row(3) << 0, 0, 0, 1;
    return m;
}

Eigen::Matrix4d restOnFloor(const geometry::Aabb& placedBounds) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (placedBounds.empty())
        return m;
    const geometry::Vec3 c = placedBounds.center();
    m.topRightCorner<3, 1>() = geometry::Vec3(-c.x(), -c.y(), -placedBounds.min.z());
    return m;
}

std::optional<geometry::Vec3> defaultStartDirection(const Eigen::Matrix4d& placement) {
    const Eigen::Matrix3d r = placement.topLeftCorner<3, 3>();
    if (r.isIdentity(0.0))
        return std::nullopt;
    return r.transpose() * geometry::Vec3::UnitX();
}

} // namespace geocover::document
