#include "coverage_samples.h"

#include "geometry/error.h"
#include "geometry/panel_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <string>

namespace geocover::planning::detail {
namespace {

// Beyond this the samples would not fit comfortably in memory (~40 bytes each).
constexpr double kMaxSamples = 1.6e7;
constexpr double kMaxSubdivision = 2048.0;

// Below this squared edge a face gets one sample, settled without the root and the division:
// for L² ≤ s²(1 − 10⁻¹²) the true √L² / s is below 1 − 4·10⁻¹³, and three roundings (the
// product here, the root, the quotient) of at most 2⁻⁵² each keep the computed quotient ≤ 1,
// whose ceiling, clamped, is 1. A fine tessellation's faces (every face of the 1M-triangle
// benchmark) all take this path. The rounding bound holds for normal doubles only: a spacing so
// small that s² is subnormal (below 1e-154 mm) takes the root and the division.
double oneSampleBelow(double spacing) {
    const double product = spacing * spacing * (1.0 - 1e-12);
    return product >= std::numeric_limits<double>::min() ? product : -1.0;
}

std::int32_t subdivisions(const geometry::PanelMesh& mesh, std::int32_t f, double spacing,
                          double oneSample) {
    const auto& t = mesh.triangle(f);
    const Vec3& a = mesh.position(t[0]);
    const Vec3& b = mesh.position(t[1]);
    const Vec3& c = mesh.position(t[2]);
    const double longestSquared =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (longestSquared <= oneSample)
        return 1;
    // One square root, not three: √ is monotone and correctly rounded, so the longest of the
    // norms is exactly the root of the longest squared norm.
    const double k = std::ceil(std::sqrt(longestSquared) / spacing);
    return std::isfinite(k) ? static_cast<std::int32_t>(std::clamp(k, 1.0, kMaxSubdivision)) : 1;
}

// Per face k (0 for a masked face), coarsening the spacing until the total fits the cap.
geometry::LargeVector<std::int32_t> chooseSubdivisions(const geometry::PanelMesh& mesh,
                                                       double spacing,
                                                       const std::vector<std::uint8_t>& mask) {
    const auto faces = static_cast<std::int32_t>(mesh.faceCount());
    geometry::LargeVector<std::int32_t> k(mesh.faceCount()); // each entry set below
    for (int attempt = 0;; ++attempt) {
        const double oneSample = oneSampleBelow(spacing);
        tbb::parallel_for(tbb::blocked_range<std::int32_t>(0, faces, 4096), [&](const auto& r) {
            for (std::int32_t f = r.begin(); f != r.end(); ++f)
                k[f] = (mask.empty() || mask[f]) ? subdivisions(mesh, f, spacing, oneSample) : 0;
        });
        double total = 0.0;
        std::int32_t most = 0;
        for (const std::int32_t n : k) {
            total += static_cast<double>(n) * n;
            most = std::max(most, n);
        }
        if (total <= kMaxSamples || most <= 1 || attempt > 40)
            return k;
        spacing *= std::max(1.1, std::sqrt(total / kMaxSamples));
    }
}

// Calls emit(point) for the sub-triangle centroids of face f at level k, in a fixed order.
template <class Emit>
void sampleFace(const geometry::PanelMesh& mesh, std::int32_t f, std::int32_t k, Emit&& emit) {
    const auto& t = mesh.triangle(f);
    const Vec3& a = mesh.position(t[0]);
    const Vec3 e1 = mesh.position(t[1]) - a;
    const Vec3 e2 = mesh.position(t[2]) - a;
    if (k == 1) {
        emit(Vec3(a + (e1 + e2) / 3.0));
        return;
    }
    const double inv = 1.0 / k;
    for (std::int32_t i = 0; i < k; ++i)
        for (std::int32_t j = 0; i + j < k; ++j) {
            const double di = i, dj = j;
            emit(Vec3(a + ((di + 1.0 / 3.0) * inv) * e1 + ((dj + 1.0 / 3.0) * inv) * e2));
            if (i + j + 1 < k) // the upside-down neighbour
                emit(Vec3(a + ((di + 2.0 / 3.0) * inv) * e1 + ((dj + 2.0 / 3.0) * inv) * e2));
        }
}

struct GridShape {
    Vec3 origin;
    double cell;
    std::array<std::int64_t, 3> dims;

    std::uint32_t cellOf(const Vec3& p) const {
        std::int64_t idx[3];
        // Clamped first, then truncated: the same cell as floor-then-clamp (a coordinate below 0
        // goes to 0 either way), without floor's rounding sequence.
        for (int k = 0; k < 3; ++k)
            idx[k] = static_cast<std::int64_t>(
                std::clamp((p[k] - origin[k]) / cell, 0.0, static_cast<double>(dims[k] - 1)));
        return static_cast<std::uint32_t>((idx[2] * dims[1] + idx[1]) * dims[0] + idx[0]);
    }
    std::size_t cellCount() const { return static_cast<std::size_t>(dims[0] * dims[1] * dims[2]); }
};

// Cells of about the requested size, coarsened so that their count stays near the sample count
// (a huge, sparse scene gets coarser cells rather than a huge, empty grid).
GridShape chooseGrid(const geometry::Aabb& bounds, double cellSize, std::size_t samples) {
    const Vec3 size = bounds.size();
    const double maxCells = std::max(2.0 * static_cast<double>(samples), 65536.0);
    const auto cellsFor = [&](double c) {
        double n = 1.0;
        for (int k = 0; k < 3; ++k)
            n *= std::floor(size[k] / c) + 1.0;
        return n;
    };
    double cell = std::max(cellSize, 1e-9 * std::max(bounds.diagonal(), 1.0));
    while (cellsFor(cell) > maxCells)
        cell *= 1.25;
    GridShape g{bounds.min, cell, {1, 1, 1}};
    for (int k = 0; k < 3; ++k)
        g.dims[k] = static_cast<std::int64_t>(std::floor(size[k] / cell)) + 1;
    return g;
}

} // namespace

CoverageSamples buildCoverageSamples(const geometry::PanelMesh& mesh, double spacing,
                                     double cellSize, const std::vector<std::uint8_t>& faceMask) {
    if (!faceMask.empty() && faceMask.size() != mesh.faceCount())
        throw InputError("coverage option 'faceMask' has " + std::to_string(faceMask.size()) +
                         " entries for a mesh of " + std::to_string(mesh.faceCount()) + " faces");
    const geometry::LargeVector<std::int32_t> k = chooseSubdivisions(mesh, spacing, faceMask);
    CoverageSamples s;
    s.faceStart.assign(mesh.faceCount() + 1, 0);
    for (std::size_t f = 0; f < k.size(); ++f) {
        const auto count = static_cast<std::uint32_t>(k[f] * k[f]);
        s.faceStart[f + 1] = s.faceStart[f] + count;
        s.mostInFace = std::max(s.mostInFace, count);
        if (count > 0)
            s.zoneArea += mesh.faceArea(static_cast<std::int32_t>(f));
    }
    const std::size_t n = s.faceStart.back();
    const GridShape grid = chooseGrid(mesh.bounds(), cellSize, n);
    s.origin = grid.origin;
    s.cell = grid.cell;
    s.dims = grid.dims;

    // Counting sort by cell, stable in sample order, so the layout (and every result built on
    // it) is deterministic. Points are generated twice rather than stored twice: cheaper than
    // the memory traffic.
    geometry::LargeVector<std::uint32_t> slotOfSample(n); // each entry set below
    const auto faces = static_cast<std::int32_t>(mesh.faceCount());
    tbb::parallel_for(tbb::blocked_range<std::int32_t>(0, faces, 2048), [&](const auto& r) {
        for (std::int32_t f = r.begin(); f != r.end(); ++f) {
            std::uint32_t i = s.faceStart[f];
            sampleFace(mesh, f, k[f], [&](const Vec3& p) { slotOfSample[i++] = grid.cellOf(p); });
        }
    });
    // The one serial step: each sample's place, its cell's next free slot in sample order.
    // Counted one entry up, cellStart[c + 1] is cell c's start after the prefix sum, its next
    // free slot while places are handed out, and cell c + 1's start at the end: no second
    // array of cursors (megabytes, copied) is needed.
    s.cellStart.assign(grid.cellCount() + 2, 0);
    for (const std::uint32_t c : slotOfSample)
        ++s.cellStart[c + 2];
    for (std::size_t c = 2; c < s.cellStart.size(); ++c)
        s.cellStart[c] += s.cellStart[c - 1];
    for (std::uint32_t& slot : slotOfSample)
        slot = s.cellStart[slot + 1]++;
    s.cellStart.pop_back();
    s.point.resize(n); // default-initialised: every entry is written below
    s.face.resize(n);
    s.indexInFace.resize(n);
    tbb::parallel_for(tbb::blocked_range<std::int32_t>(0, faces, 2048), [&](const auto& r) {
        for (std::int32_t f = r.begin(); f != r.end(); ++f) {
            const std::uint32_t first = s.faceStart[f];
            std::uint32_t i = first;
            sampleFace(mesh, f, k[f], [&](const Vec3& p) {
                const std::uint32_t slot = slotOfSample[i];
                s.point[slot] = p;
                s.face[slot] = f;
                s.indexInFace[slot] = i++ - first;
            });
        }
    });
    return s;
}

} // namespace geocover::planning::detail
