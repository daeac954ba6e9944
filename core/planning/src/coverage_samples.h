#pragma once

// Internal: the area samples coverage is evaluated on, bucketed in a uniform grid so that each
// viewpoint only looks at the samples near its frustum.

#include "geometry/huge_page_allocator.h"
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
    // Megabytes on a large panel, made afresh for every evaluation: on huge pages.
    geometry::LargeVector<std::uint32_t> faceStart; ///< size faceCount + 1

    // Entry i is a sample of face face[i] at point[i].
    geometry::LargeVector<Vec3> point;
    geometry::LargeVector<std::int32_t> face;
    /// Which of its face's k² sub-triangles it samples, in planning::subTriangle's order.
    geometry::LargeVector<std::uint32_t> indexInFace;

    Vec3 origin = Vec3::Zero();
    double cell = 1.0;
    std::array<std::int64_t, 3> dims{1, 1, 1};
    /// Entries of cell c are cellStart[c] .. cellStart[c+1]-1.
    geometry::LargeVector<std::uint32_t> cellStart;

    /// The most samples any face has (1 on a fine tessellation: no heat map by sample).
    std::uint32_t mostInFace = 0;
    /// The area of the sampled faces, summed in face order.
    double zoneArea = 0.0;

    std::size_t size() const { return point.size(); }
    std::uint32_t sampleCount(std::int32_t f) const { return faceStart[f + 1] - faceStart[f]; }
};

/// Samples every face whose mask entry is non-zero (all faces for an empty mask) at about the
/// given spacing (coarsened if the count would exceed a memory cap), bucketed in cells of about
/// `cellSize` (coarsened to keep the cell count proportional to the samples).
CoverageSamples buildCoverageSamples(const geometry::PanelMesh& mesh, double spacing,
                                     double cellSize, const std::vector<std::uint8_t>& faceMask);

/// A convex region as planes n·x + offset ≥ 0 (inside), for culling the grid's cells.
struct CellCuller {
    std::array<Vec3, 6> normal{};
    std::array<double, 6> offset{};
    int planes = 0;
    /// Added to every plane's value: keeps a cell whose box only touches the region, so that
    /// rounding in the cell test never drops a sample the exact per-sample test would keep.
    double slack = 0.0;

    bool mayMeet(const Vec3& centre, const Vec3& half) const {
        for (int k = 0; k < planes; ++k)
            if (normal[k].dot(centre) + normal[k].cwiseAbs().dot(half) + offset[k] + slack < 0.0)
                return false;
        return true;
    }
};

/// Calls f(begin, end) for the runs of grid entries in the cells that overlap the box and may
/// meet the culler's region (consecutive such cells of a row make one run), in entry order.
template <class F>
void forEachRunInRegion(const CoverageSamples& s, const Vec3& lo, const Vec3& hi,
                        const CellCuller& region, F&& f) {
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
    // The edge cells hold the samples clamped into the grid (CoverageSamples' cellOf): their
    // boxes reach out to infinity on the clamped side.
    const auto cellRange = [&](int k, std::int64_t c, double& from, double& to) {
        from = c == 0 ? -1e300 : s.origin[k] + static_cast<double>(c) * s.cell;
        to = c == s.dims[k] - 1 ? 1e300 : s.origin[k] + static_cast<double>(c + 1) * s.cell;
    };
    for (std::int64_t z = a[2]; z <= b[2]; ++z)
        for (std::int64_t y = a[1]; y <= b[1]; ++y) {
            const std::int64_t row = (z * s.dims[1] + y) * s.dims[0];
            double y0, y1, z0, z1;
            cellRange(1, y, y0, y1);
            cellRange(2, z, z0, z1);
            std::int64_t runFrom = -1;
            for (std::int64_t x = a[0]; x <= b[0] + 1; ++x) {
                bool keep = false;
                if (x <= b[0]) {
                    double x0, x1;
                    cellRange(0, x, x0, x1);
                    const Vec3 cLo(x0, y0, z0), cHi(x1, y1, z1);
                    const Vec3 cellLo = cLo.cwiseMax(lo), cellHi = cHi.cwiseMin(hi);
                    keep = region.mayMeet(0.5 * (cellLo + cellHi), 0.5 * (cellHi - cellLo));
                }
                if (keep && runFrom < 0)
                    runFrom = x;
                if (!keep && runFrom >= 0) {
                    const std::uint32_t begin = s.cellStart[row + runFrom];
                    const std::uint32_t end = s.cellStart[row + x];
                    if (begin < end)
                        f(begin, end);
                    runFrom = -1;
                }
            }
        }
}

} // namespace geocover::planning::detail
