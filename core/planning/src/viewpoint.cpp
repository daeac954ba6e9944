#include "planning/viewpoint.h"

namespace geocover::planning {

ViewpointPose viewpointAt(const Vec3& p, const Vec3& n, const Vec3& t, const Vec3& b, double d0) {
    return ViewpointPose{p + d0 * n, -n, t, b};
}

bool samePose(const ViewpointPose& a, const ViewpointPose& b, double toleranceMm) {
    constexpr double kCos01Deg = 0.99999847691; // cos 0.1°
    return (a.position - b.position).norm() <= toleranceMm &&
           a.axis.dot(b.axis) >= kCos01Deg * a.axis.norm() * b.axis.norm();
}

} // namespace geocover::planning
