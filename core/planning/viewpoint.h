#pragma once

#include "geometry/mesh.h"

namespace geocover::planning {

using geometry::Vec3;

/// A camera pose: where the camera is and how it is turned (docs/design.md, "Units and frames").
/// `axis` is the optical axis (looking at the node, −n), `right` the image's right (t), `up` the
/// image's up (b).
struct ViewpointPose {
    Vec3 position = Vec3::Zero();
    Vec3 axis = Vec3(0, 0, -1);
    Vec3 right = Vec3(1, 0, 0);
    Vec3 up = Vec3(0, 1, 0);
};

/// The pose looking at a surface point p with outward normal n, tangent t and binormal b from the
/// stand-off distance: position p + d0·n, axis −n, right t, up b.
ViewpointPose viewpointAt(const Vec3& p, const Vec3& n, const Vec3& t, const Vec3& b, double d0);

/// Below this distance (mm), two poses looking the same way are one pose.
inline constexpr double kSamePoseToleranceMm = 0.01;

/// True when the camera would stand in the same place looking the same way (within
/// `toleranceMm` and 0.1°): visiting both is visiting one pose twice.
bool samePose(const ViewpointPose& a, const ViewpointPose& b,
              double toleranceMm = kSamePoseToleranceMm);

} // namespace geocover::planning
