#include "coverage_regions.h"

#include "geometry/huge_page_allocator.h"
#include "geometry/panel_mesh.h"

#include <algorithm>
#include <limits>

namespace geocover::planning::detail {
namespace {

// More than half missing, a face belongs to a patch: footprint borders cut faces, and a face that
// is mostly seen should not bridge two patches.
constexpr float kMissingAbove = 0.5f;

Vec3 faceCentroid(const geometry::PanelMesh& mesh, std::int32_t f) {
    const auto& t = mesh.triangle(f);
    return (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
}

std::int32_t findRoot(geometry::LargeVector<std::int32_t>& parent, std::int32_t f) {
    while (parent[f] != f) {
        parent[f] = parent[parent[f]]; // path halving
        f = parent[f];
    }
    return f;
}

// Labels every open face (`faces`, ascending) with its patch (faces joined across interior
// edges), patches numbered in order of their lowest face. Union–find in face order reads the
// connectivity in sequence, where a flood fill would jump around the mesh. Only the open faces'
// entries of `parent` and `label` are written or read: the work follows the open faces, not the
// mesh. Returns the count.
std::int32_t labelPatches(const geometry::PanelMesh& mesh,
                          const geometry::LargeVector<std::uint8_t>& open,
                          const std::vector<std::int32_t>& faces,
                          geometry::LargeVector<std::int32_t>& label) {
    const geometry::MeshTopology& topo = mesh.topology();
    geometry::LargeVector<std::int32_t> parent(mesh.faceCount()); // open faces' entries set below
    for (const std::int32_t f : faces) {
        parent[f] = f;
        for (int k = 0; k < 3; ++k) {
            const std::int32_t twin = topo.twin(3 * f + k);
            if (twin < 0)
                continue;
            const std::int32_t g = geometry::MeshTopology::face(twin);
            if (g >= f || !open[g]) // a lower open face g was visited (and rooted) before f
                continue;
            const std::int32_t a = findRoot(parent, f), b = findRoot(parent, g);
            if (a != b)
                parent[std::max(a, b)] = std::min(a, b); // the lowest face stays the root
        }
    }
    // A root is its patch's lowest face, so in face order it is labelled before its members.
    label.resize(mesh.faceCount()); // open faces' entries set below
    std::int32_t patches = 0;
    for (const std::int32_t f : faces) {
        const std::int32_t root = findRoot(parent, f);
        label[f] = root == f ? patches++ : label[root];
    }
    return patches;
}

struct PatchSums {
    double area = 0.0;
    Vec3 weighted = Vec3::Zero();
    Vec3 plain = Vec3::Zero();
    double best = std::numeric_limits<double>::infinity();
    UncoveredRegion region;
};

} // namespace

std::vector<UncoveredRegion> findUncoveredRegions(const geometry::PanelMesh& mesh,
                                                  std::span<const float> faceMissing,
                                                  const std::vector<std::uint8_t>& faceMask) {
    const std::size_t n = mesh.faceCount();
    geometry::LargeVector<std::uint8_t> open(n); // each entry set below
    std::vector<std::int32_t> faces;             // the open ones, ascending
    for (std::size_t f = 0; f < n; ++f) {
        open[f] = (faceMask.empty() || faceMask[f]) && faceMissing[f] > kMissingAbove;
        if (open[f])
            faces.push_back(static_cast<std::int32_t>(f));
    }
    if (faces.empty()) // no patch (a panel seen everywhere)
        return {};
    geometry::LargeVector<std::int32_t> label;
    const std::int32_t patches = labelPatches(mesh, open, faces, label);

    // The sums run in face order, not flood order: memory is read in sequence, and the result
    // does not depend on where a flood started. Each open face's centroid is kept for the seeds.
    std::vector<PatchSums> sums(static_cast<std::size_t>(patches));
    std::vector<Vec3> centroids(faces.size());
    for (std::size_t k = 0; k < faces.size(); ++k) {
        const std::int32_t face = faces[k];
        PatchSums& p = sums[label[face]];
        const double a = mesh.faceArea(face) * static_cast<double>(faceMissing[face]);
        const Vec3 c = faceCentroid(mesh, face);
        centroids[k] = c;
        p.area += a;
        p.weighted += a * c;
        p.plain += c;
        ++p.region.faceCount;
    }
    for (PatchSums& p : sums) {
        p.region.areaMm2 = p.area;
        p.region.centroid = p.area > 0.0 ? Vec3(p.weighted / p.area)
                                         : Vec3(p.plain / static_cast<double>(p.region.faceCount));
    }
    // The seed: the patch's face nearest its centroid (the first such face on ties).
    for (std::size_t k = 0; k < faces.size(); ++k) {
        PatchSums& p = sums[label[faces[k]]];
        const double d = (centroids[k] - p.region.centroid).squaredNorm();
        if (d < p.best) {
            p.best = d;
            p.region.seedFace = faces[k];
        }
    }
    std::vector<UncoveredRegion> regions;
    regions.reserve(sums.size());
    for (const PatchSums& p : sums)
        regions.push_back(p.region);
    std::sort(regions.begin(), regions.end(), [](const auto& a, const auto& b) {
        return a.areaMm2 != b.areaMm2 ? a.areaMm2 > b.areaMm2 : a.seedFace < b.seedFace;
    });
    return regions;
}

} // namespace geocover::planning::detail
