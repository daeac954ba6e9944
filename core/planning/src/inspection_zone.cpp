#include "planning/inspection_zone.h"

#include "geometry/error.h"
#include "geometry/panel_mesh.h"

#include <algorithm>
#include <numbers>
#include <numeric>
#include <string>

namespace geocover::planning {
namespace {

using geometry::MeshTopology;

// The two largest patches of a thin solid hold at least this share of its area (the rest are
// rims and cut-out walls) ...
constexpr double kSkinShare = 0.7;
// ... and the smaller skin has at least this fraction of the larger one's area.
constexpr double kSkinBalance = 0.5;

std::int32_t findRoot(std::vector<std::int32_t>& parent, std::int32_t f) {
    while (parent[f] != f) {
        parent[f] = parent[parent[f]];
        f = parent[f];
    }
    return f;
}

struct PatchStats {
    double area = 0.0;
    Vec3 normalSum = Vec3::Zero(); ///< area-weighted
    std::int32_t component = -1;
};

struct ComponentStats {
    double area = 0.0;
    bool closed = true;
    std::vector<std::int32_t> patches;
};

Vec3 centroid(const geometry::PanelMesh& mesh, std::int32_t f) {
    const auto& t = mesh.triangle(f);
    return (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
}

// The outer skin of a thin solid, or -1 when the component is not one.
std::int32_t outerSkin(const ComponentStats& c, const std::vector<PatchStats>& patches,
                       const ZoneOptions& options) {
    if (!c.closed || c.patches.size() < 2)
        return -1;
    std::vector<std::int32_t> order = c.patches;
    std::partial_sort(order.begin(), order.begin() + 2, order.end(), [&](auto a, auto b) {
        return patches[a].area != patches[b].area ? patches[a].area > patches[b].area : a < b;
    });
    const PatchStats& a = patches[order[0]];
    const PatchStats& b = patches[order[1]];
    if (a.area + b.area < kSkinShare * c.area || b.area < kSkinBalance * a.area)
        return -1;
    const double upA = a.normalSum.dot(options.up) / a.area;
    const double upB = b.normalSum.dot(options.up) / b.area;
    const bool aIsOuter = upA >= upB;
    return (aIsOuter != options.flipOuterSide) ? order[0] : order[1];
}

} // namespace

std::vector<std::int32_t> facePatches(const geometry::PanelMesh& mesh, double sharpAngleDeg,
                                      std::int32_t* count) {
    const double sharp = sharpAngleDeg * std::numbers::pi / 180.0;
    const MeshTopology& topo = mesh.topology();
    const auto n = static_cast<std::int32_t>(mesh.faceCount());
    std::vector<std::int32_t> parent(mesh.faceCount());
    std::iota(parent.begin(), parent.end(), 0);
    for (std::int32_t f = 0; f < n; ++f)
        for (int k = 0; k < 3; ++k) {
            const std::int32_t h = 3 * f + k;
            const std::int32_t twin = topo.twin(h);
            if (twin < 0 || mesh.foldAngle(h) > sharp)
                continue;
            const std::int32_t a = findRoot(parent, f);
            const std::int32_t b = findRoot(parent, MeshTopology::face(twin));
            if (a != b)
                parent[std::max(a, b)] = std::min(a, b);
        }
    std::vector<std::int32_t> label(mesh.faceCount(), -1);
    std::int32_t patches = 0;
    for (std::int32_t f = 0; f < n; ++f) {
        const std::int32_t root = findRoot(parent, f);
        label[f] = root == f ? patches++ : label[root];
    }
    if (count)
        *count = patches;
    return label;
}

FaceMask defaultInspectionZone(const geometry::PanelMesh& mesh, const ZoneOptions& options) {
    std::int32_t patchCount = 0;
    const std::vector<std::int32_t> patch = facePatches(mesh, options.sharpAngleDeg, &patchCount);
    const MeshTopology& topo = mesh.topology();
    std::vector<PatchStats> patches(static_cast<std::size_t>(patchCount));
    std::vector<ComponentStats> components(topo.componentCount());
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto face = static_cast<std::int32_t>(f);
        PatchStats& p = patches[patch[f]];
        p.area += mesh.faceArea(face);
        p.normalSum += mesh.faceArea(face) * mesh.faceNormal(face);
        p.component = topo.component(face);
        ComponentStats& c = components[topo.component(face)];
        c.area += mesh.faceArea(face);
        for (int k = 0; k < 3; ++k)
            c.closed = c.closed && topo.twin(3 * face + k) >= 0;
    }
    for (std::int32_t p = 0; p < patchCount; ++p)
        components[patches[p].component].patches.push_back(p);
    std::vector<std::int32_t> skin(components.size(), -1);
    for (std::size_t c = 0; c < components.size(); ++c)
        skin[c] = outerSkin(components[c], patches, options);
    FaceMask zone(mesh.faceCount(), 1);
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const std::int32_t s = skin[topo.component(static_cast<std::int32_t>(f))];
        if (s >= 0)
            zone[f] = patch[f] == s ? 1 : 0;
    }
    return zone;
}

double zoneArea(const geometry::PanelMesh& mesh, const FaceMask& zone) {
    double area = 0.0;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f)
        if (zone.empty() || zone[f])
            area += mesh.faceArea(static_cast<std::int32_t>(f));
    return area;
}

void setPatch(const geometry::PanelMesh& mesh, FaceMask& zone, std::int32_t face, bool on,
              double sharpAngleDeg) {
    if (face < 0 || static_cast<std::size_t>(face) >= mesh.faceCount())
        throw InputError("zone: face " + std::to_string(face) + " is not on the panel");
    if (zone.size() != mesh.faceCount())
        zone.assign(mesh.faceCount(), 1);
    const std::vector<std::int32_t> patch = facePatches(mesh, sharpAngleDeg);
    for (std::size_t f = 0; f < zone.size(); ++f)
        if (patch[f] == patch[face])
            zone[f] = on ? 1 : 0;
}

void paintZone(const geometry::PanelMesh& mesh, FaceMask& zone, std::int32_t face,
               const Vec3& centre, double radiusMm, bool on) {
    if (face < 0 || static_cast<std::size_t>(face) >= mesh.faceCount())
        throw InputError("zone: face " + std::to_string(face) + " is not on the panel");
    if (zone.size() != mesh.faceCount())
        zone.assign(mesh.faceCount(), 1);
    const MeshTopology& topo = mesh.topology();
    const double r2 = radiusMm * radiusMm;
    std::vector<std::uint8_t> visited(mesh.faceCount(), 0);
    std::vector<std::int32_t> stack{face};
    visited[face] = 1;
    while (!stack.empty()) {
        const std::int32_t f = stack.back();
        stack.pop_back();
        zone[f] = on ? 1 : 0;
        for (int k = 0; k < 3; ++k) {
            const std::int32_t twin = topo.twin(3 * f + k);
            if (twin < 0)
                continue;
            const std::int32_t g = MeshTopology::face(twin);
            if (visited[g] || (centroid(mesh, g) - centre).squaredNorm() > r2)
                continue;
            visited[g] = 1;
            stack.push_back(g);
        }
    }
}

std::vector<std::pair<std::int32_t, std::int32_t>> zoneRanges(const FaceMask& zone) {
    std::vector<std::pair<std::int32_t, std::int32_t>> ranges;
    const auto n = static_cast<std::int32_t>(zone.size());
    for (std::int32_t f = 0; f < n;) {
        if (!zone[f]) {
            ++f;
            continue;
        }
        std::int32_t end = f;
        while (end < n && zone[end])
            ++end;
        ranges.emplace_back(f, end);
        f = end;
    }
    return ranges;
}

FaceMask zoneFromRanges(const std::vector<std::pair<std::int32_t, std::int32_t>>& ranges,
                        std::size_t faceCount) {
    FaceMask zone(faceCount, 0);
    std::int64_t last = 0;
    for (const auto& [begin, end] : ranges) {
        if (begin < last || end <= begin || static_cast<std::size_t>(end) > faceCount)
            throw InputError("zone: the face range [" + std::to_string(begin) + ", " +
                             std::to_string(end) + ") is out of order or beyond the panel's " +
                             std::to_string(faceCount) + " faces");
        std::fill(zone.begin() + begin, zone.begin() + end, 1);
        last = end;
    }
    return zone;
}

} // namespace geocover::planning
