#pragma once

#include "planning/camera_model.h"
#include "planning/viewpoint.h"

#include <cstdint>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::planning {

struct FootprintOptions {
    int samplesPerSide = 16;     ///< rays per image side (corners included once), at least 1
    double maxRangeFactor = 3.0; ///< rays longer than factor·d0 count as misses
};

/// The frustum's intersection with the mesh (docs/algorithms.md), for display: the hits of rays
/// cast from the camera through the image border. The full field of view counts, independent of pf.
struct Footprint {
    /// Closed loop (first point not repeated), counter-clockwise in the image (right, up) from
    /// the bottom-left corner: bottom side, right side, top side, left side.
    std::vector<Vec3> outline;
    /// Per outline point: false where the ray missed the panel; the point is then on the plane
    /// at d0 along the axis, so the outline stays drawable.
    std::vector<bool> onSurface;
    std::vector<std::int32_t> faces; ///< per outline point: hit face or -1
    Vec3 centre = Vec3::Zero();      ///< hit of the optical axis (or the d0 point)
    std::int32_t centreFace = -1;    ///< face hit by the optical axis or -1

    /// Every border ray hit the panel.
    bool complete() const;
};

/// Casts 4·samplesPerSide rays through the image border (and one along the axis). Throws
/// InputError for options out of range.
Footprint computeFootprint(const geometry::PanelMesh& mesh, const ViewpointPose& pose,
                           const CameraModel& camera, const FootprintOptions& options = {});

} // namespace geocover::planning
