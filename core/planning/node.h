#pragma once

#include "geometry/mesh.h"
#include "geometry/surface_point.h"
#include "planning/viewpoint.h"

#include <cstdint>
#include <vector>

namespace geocover::planning {

/// Integer grid coordinates of a node relative to the start node (0, 0) (paper Table 1).
struct GridIndex {
    int i = 0;
    int j = 0;
    bool operator==(const GridIndex&) const = default;
};

/// What the stoppage criteria decided for a node (docs/algorithms.md, "Node insertion").
enum class Verdict {
    Continue, ///< inserted and expanded further
    Leaf,     ///< inserted as a viewpoint, not expanded
    Reject,   ///< not inserted
};

/// A node of the viewpoint grid: a point on the panel with its frame (t × b = n, n outward on the
/// inspected side), its grid position, and the viewpoint looking at it.
struct Node {
    GridIndex index;
    geometry::SurfacePoint surfacePoint;
    Vec3 position = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ();
    Vec3 tangent = Vec3::UnitX();
    Vec3 binormal = Vec3::UnitY();
    bool active = true; ///< still to be expanded
    bool leaf = false;  ///< a criterion stopped propagation here: a viewpoint, never expanded
    ViewpointPose viewpoint;
    std::int32_t parent = -1;          ///< index of the node it was reached from (-1: start)
    std::vector<Vec3> geodesic;        ///< the path from the parent (for display)
};

} // namespace geocover::planning
