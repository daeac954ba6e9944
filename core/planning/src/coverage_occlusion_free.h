#pragma once

// Internal: a proof, once per panel, that no ray coverage traces from a sample towards the
// inspected side can be blocked, so that a convex panel's samples need no occlusion rays.

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::planning::detail {

/// An upper bound K on (x − p)·n / |x − p| over every face (n its normal times `side`, the
/// inspected side), point p on it and point x of the mesh: the panel never rises above a face's
/// plane more steeply than K, seen from the face; +infinity when the proof does not apply. The
/// proof (coverage_occlusion_free.cpp) needs the mesh to be the graph of a function over a
/// convex outline, seen along one direction; K sums the folds towards the inspected side.
double steepestRiseAboveFacePlanes(const geometry::PanelMesh& mesh, double side);

} // namespace geocover::planning::detail
