#pragma once

// Internal: the area samples coverage is evaluated on, bucketed in a uniform grid so that each
// viewpoint only looks at the samples near its frustum.

#include "geometry/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::planning::detail {

using geometry::Vec3;

/// Sample points of a mesh: each face is cut into k² congruent sub-triangles (k from the face's
/// longest edge and the spacing) and sampled at their centroids, so every sample of a face
/// stands for the same share of its area. Face f has faceStart[f+1] − faceStart[f] samples;
/// the samples are stored cell by cell of the grid.
struct CoverageSamples {
    std::vector<std::uint32_t> faceStart; ///< size faceCount + 1

    // Entry i is a sample of face face[i] at point[i].
    std::vector<Vec3> point;
    std::vector<std::int32_t> face;
    /// Which of its face's k² sub-triangles it samples, in planning::subTriangle's order.
    std::vector<std::uint32_t> indexInFace;

    Vec3 origin = Vec3::Zero();
    double cell = 1.0;
    std::array<std::int64_t, 3> dims{1, 1, 1};
    std::vector<std::uint32_t>
        cellStart; ///< entries of cell c are cellStart[c] .. cellStart[c+1]-1

    std::size_t size() const { return point.size(); }
    std::uint32_t sampleCount(std::int32_t f) const { return faceStart[f + 1] - faceStart[f]; }
};

/// Samples every face whose mask entry is non-zero (all faces for an empty mask) at about the
/// given spacing (coarsened if the count would exceed a memory cap), bucketed in cells of about
/// `cellSize` (coarsened to keep the cell count proportional to the samples).
CoverageSamples buildCoverageSamples(const geometry::PanelMesh& mesh, double spacing,
                                     double cellSize, const std::vector<std::uint8_t>& faceMask);

/// Calls f(begin, end) for the runs of grid entries in the cells that overlap the box.
template <class F>
void forEachRunInBox(const CoverageSamples& s, const Vec3& lo, const Vec3& hi, F&& f) {
    std::array<std::int64_t, 3> a{}, b{};
    for (int k = 0; k < 3; ++k) {
        const double l = std::floor((lo[k] - s.origin[k]) / s.cell);
        const double h = std::floor((hi[k] - s.origin[k]) / s.cell);
        if (h < 0.0 || l >= static_cast<double>(s.dims[k]))
            return;
        a[k] = static_cast<std::int64_t>(std::max(l, 0.0));
        b[k] = static_cast<std::int64_t>(std::min(h, static_cast<double>(s.dims[k] - 1)));
    }
    // Cells are numbered x fastest, so a row of x cells is one contiguous run of entries.
    for (std::int64_t z = a[2]; z <= b[2]; ++z)
        for (std::int64_t y = a[1]; y <= b[1]; ++y) {
            const std::int64_t row = (z * s.dims[1] + y) * s.dims[0];
            const std::uint32_t begin = s.cellStart[row + a[0]];
            const std::uint32_t end = s.cellStart[row + b[0] + 1];
            if (begin < end)
                f(begin, end);
        }
}

} // namespace geocover::planning::detail
