#pragma once

#include "geometry/mesh.h"

#include <cstdint>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::planning {

using geometry::Vec3;

/// Per face, 1 when the face belongs to the inspection zone (the faces that must be seen).
using FaceMask = std::vector<std::uint8_t>;

struct ZoneOptions {
    /// Edges folding more than this bound the patches (the geodesic search angle by default).
    double sharpAngleDeg = 30.0;
    /// The inspected side is the one opposite to the face normals.
    bool flipOuterSide = false;
    /// The panel frame's up direction: of a thin solid's two skins, the one facing up is the
    /// outer side (panels rest on the floor, the camera comes from above).
    Vec3 up = Vec3::UnitZ();
};

/// Patch label per face: faces joined across interior edges that fold at most the sharp angle;
/// labels 0..count-1 in order of each patch's lowest face.
std::vector<std::int32_t> facePatches(const geometry::PanelMesh& mesh, double sharpAngleDeg,
                                      std::int32_t* count = nullptr);

/// The default zone (docs/design.md, "Inspection zone"): every face of an open sheet; of a closed
/// component that is a thin solid (its two largest patches hold most of its area and are of
/// similar size), the skin facing up — the other skin with flipOuterSide — without the rims;
/// every face of any other closed component.
FaceMask defaultInspectionZone(const geometry::PanelMesh& mesh, const ZoneOptions& options = {});

/// Area of the faces in the zone (all faces for an empty mask).
double zoneArea(const geometry::PanelMesh& mesh, const FaceMask& zone);

/// Sets (on) or clears every face of the patch containing `face`.
void setPatch(const geometry::PanelMesh& mesh, FaceMask& zone, std::int32_t face, bool on,
              double sharpAngleDeg = 30.0);
/// Sets or clears the faces connected to `face` whose centroid lies within `radiusMm` of
/// `centre` (a brush stroke on the surface: it does not jump to a skin behind).
void paintZone(const geometry::PanelMesh& mesh, FaceMask& zone, std::int32_t face,
               const Vec3& centre, double radiusMm, bool on);

/// Run-length form of a zone for files: [begin, end) face ranges in the zone, ascending.
std::vector<std::pair<std::int32_t, std::int32_t>> zoneRanges(const FaceMask& zone);
/// The zone of `faceCount` faces from ranges; throws InputError for ranges out of order or range.
FaceMask zoneFromRanges(const std::vector<std::pair<std::int32_t, std::int32_t>>& ranges,
                        std::size_t faceCount);

} // namespace geocover::planning
