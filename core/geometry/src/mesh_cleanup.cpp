#include "geometry/mesh_cleanup.h"

#include "detail/edge_groups.h"
#include "detail/vertex_weld.h"
#include "geometry/error.h"
#include "geometry/large_buffer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <span>
#include <string>

namespace geocover::geometry {
namespace {

std::string formatPoint(const Vec3& p) {
    return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
           std::to_string(p.z()) + ")";
}

bool isDegenerate(const TriangleMesh& mesh, const Triangle& t) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        return true;
    const Vec3& a = mesh.positions[t[0]];
    const Vec3& b = mesh.positions[t[1]];
    const Vec3& c = mesh.positions[t[2]];
    const double longest2 =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    // Collinear within rounding: the area is a vanishing fraction of the longest edge squared.
    // Genuine slivers (1000 mm × 1 µm) stay far above this.
    return (b - a).cross(c - a).norm() <= 1e-12 * longest2;
}

Triangle sortedCorners(Triangle t) {
    if (t[0] > t[1])
        std::swap(t[0], t[1]);
    if (t[1] > t[2])
        std::swap(t[1], t[2]);
    if (t[0] > t[1])
        std::swap(t[0], t[1]);
    return t;
}

// The duplicates among the triangles in `keep` (which already excludes the degenerate ones):
// all but the first of every set on the same three vertices lose their mark. Triangles are
// bucketed by their lowest vertex, where duplicates meet; a bucket holds a handful.
std::size_t dropDuplicates(const std::vector<Triangle>& triangles, std::size_t vertexCount,
                           std::vector<std::uint8_t>& keep) {
    const detail::Buckets byLowest(triangles.size(), vertexCount, [&](std::size_t f) {
        return std::min({triangles[f][0], triangles[f][1], triangles[f][2]});
    });
    std::size_t dropped = 0;
    std::vector<std::pair<Triangle, std::int32_t>> bucket; // (sorted corners, triangle)
    for (std::size_t v = 0; v < vertexCount; ++v) {
        bucket.clear();
        for (std::int32_t i = byLowest.start[v]; i < byLowest.start[v + 1]; ++i) {
            const std::int32_t f = byLowest.order[static_cast<std::size_t>(i)];
            if (keep[static_cast<std::size_t>(f)])
                bucket.emplace_back(sortedCorners(triangles[static_cast<std::size_t>(f)]), f);
        }
        std::sort(bucket.begin(), bucket.end());
        for (std::size_t i = 1; i < bucket.size(); ++i)
            if (bucket[i].first == bucket[i - 1].first) {
                keep[static_cast<std::size_t>(bucket[i].second)] = 0;
                ++dropped;
            }
    }
    return dropped;
}

// Drops degenerate triangles and keeps the first of every set of triangles on the same three
// vertices, compacting in place.
void removeBadTriangles(TriangleMesh& mesh, CleanupReport& report) {
    std::vector<Triangle>& triangles = mesh.triangles;
    std::vector<std::uint8_t> keep;
    assignLarge(keep, triangles.size(), std::uint8_t{1});
    for (std::size_t f = 0; f < triangles.size(); ++f)
        if (isDegenerate(mesh, triangles[f])) {
            keep[f] = 0;
            ++report.degenerateTriangles;
        }
    report.duplicateTriangles = dropDuplicates(triangles, mesh.positions.size(), keep);
    std::size_t kept = 0;
    for (std::size_t f = 0; f < triangles.size(); ++f)
        if (keep[f])
            triangles[kept++] = triangles[f];
    triangles.resize(kept);
}

// Renumbers the vertices in order of first use, dropping those no triangle uses. A file's
// reader numbers them so already (the STL reader does), and when nothing was welded or removed
// the numbering is the identity: then neither the triangles nor the positions change, and the
// copy of the positions (24 bytes a vertex of fresh memory) is not made.
void removeUnreferencedVertices(TriangleMesh& mesh, CleanupReport& report) {
    const std::size_t vertexCount = mesh.positions.size();
    std::vector<std::int32_t> newIndex;
    assignLarge(newIndex, vertexCount, -1);
    std::int32_t used = 0;
    bool identity = true;
    for (const Triangle& t : mesh.triangles)
        for (const std::int32_t v : t)
            if (newIndex[v] < 0) {
                identity = identity && v == used;
                newIndex[v] = used++;
            }
    const auto kept = static_cast<std::size_t>(used);
    report.unreferencedVertices = vertexCount - kept - report.weldedVertices;
    if (identity && kept == vertexCount)
        return;
    for (Triangle& t : mesh.triangles)
        for (std::int32_t& v : t)
            v = newIndex[v];
    std::vector<Vec3> positions;
    resizeLarge(positions, kept); // Eigen's vectors are left unset: each is written once below
    for (std::size_t v = 0; v < vertexCount; ++v)
        if (newIndex[v] >= 0)
            positions[static_cast<std::size_t>(newIndex[v])] = mesh.positions[v];
    mesh.positions = std::move(positions);
}

// Signed volume of the tetrahedron (origin, triangle): summed over a closed shell, its volume.
double signedVolume(const TriangleMesh& mesh, std::int32_t f) {
    const Triangle& t = mesh.triangles[f];
    return mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
}

constexpr std::int32_t kOpenEdge = -1;   // no other face on the edge
constexpr std::int32_t kSharedEdge = -2; // more than two faces on the edge
constexpr std::int32_t kSameWay = -3;    // partner p running the same way: kSameWay - p

// For each half-edge, the half-edge of the one other face on its edge, p when the two run
// opposite ways and kSameWay - p when they run the same way, or kOpenEdge / kSharedEdge.
// MeshTopology calls an edge whose two halves run the same way non-manifold, which is exactly
// what orientation has to see through. The direction is settled here, in edge order, because
// the breadth-first walk would otherwise load both faces' corners at random (an eighth of the
// clean-up's own time at 5M faces); no face is flipped before its component's walk ends.
std::vector<std::int32_t> edgePartners(const TriangleMesh& mesh) {
    std::vector<std::int32_t> partner;
    assignLarge(partner, 3 * mesh.triangles.size(), kOpenEdge);
    auto from = [&](std::int32_t h) { return mesh.triangles[h / 3][h % 3]; };
    detail::forEachEdge(mesh.triangles, mesh.positions.size(),
                        [&](std::span<const std::int32_t> halves) {
                            if (halves.size() == 2) {
                                const bool sameWay = from(halves[0]) == from(halves[1]);
                                partner[halves[0]] = sameWay ? kSameWay - halves[1] : halves[1];
                                partner[halves[1]] = sameWay ? kSameWay - halves[0] : halves[0];
                            } else if (halves.size() > 2) {
                                for (const std::int32_t h : halves)
                                    partner[h] = kSharedEdge;
                            }
                        });
    return partner;
}

struct ComponentWalk {
    bool conflict = false; ///< some face would have to be flipped both ways
    bool closed = true;    ///< no edge with a single face
};

// Breadth-first from seed across edges with exactly two faces: component receives the faces in
// visiting order (it doubles as the queue), flip[f] whether f must turn to agree with the seed.
ComponentWalk walkComponent(const std::vector<std::int32_t>& partner, std::int32_t seed,
                            std::vector<std::int8_t>& flip, std::vector<std::int32_t>& component) {
    ComponentWalk walk;
    component.assign(1, seed);
    flip[seed] = 0;
    for (std::size_t next = 0; next < component.size(); ++next) {
        const std::int32_t f = component[next];
        for (int k = 0; k < 3; ++k) {
            const std::int32_t code = partner[3 * f + k];
            if (code == kOpenEdge)
                walk.closed = false;
            if (code == kOpenEdge || code == kSharedEdge)
                continue; // boundary or non-manifold: orientation does not propagate
            const bool sameDirection = code <= kSameWay;
            const std::int32_t other = (sameDirection ? kSameWay - code : code) / 3;
            const auto wanted = static_cast<std::int8_t>(flip[f] ^ (sameDirection ? 1 : 0));
            if (flip[other] < 0) {
                flip[other] = wanted;
                component.push_back(other);
            } else if (flip[other] != wanted) {
                walk.conflict = true;
            }
        }
    }
    return walk;
}

// Decides for each face whether it must be flipped to agree with its neighbours; then keeps
// whichever orientation most of the area already had.
void orientComponents(TriangleMesh& mesh, CleanupReport& report) {
    const std::vector<std::int32_t> partner = edgePartners(mesh);
    const std::size_t faceCount = mesh.triangles.size();
    std::vector<std::int8_t> flip;
    assignLarge(flip, faceCount, std::int8_t{-1});
    std::vector<std::int32_t> component;
    for (std::size_t seed = 0; seed < faceCount; ++seed) {
        if (flip[seed] >= 0)
            continue;
        const ComponentWalk walk =
            walkComponent(partner, static_cast<std::int32_t>(seed), flip, component);
        if (walk.conflict)
            ++report.nonOrientableComponents;
        double flippedArea = 0.0, keptArea = 0.0, volume = 0.0;
        for (std::int32_t f : component) {
            (flip[f] ? flippedArea : keptArea) += faceArea(mesh, f);
            volume += (flip[f] ? -1.0 : 1.0) * signedVolume(mesh, f);
        }
        bool invert = flippedArea > keptArea;
        // A closed shell faces outward: there the exporter's intent is unambiguous.
        if (walk.closed && !walk.conflict)
            invert = volume < 0.0;
        for (std::int32_t f : component) {
            if ((flip[f] != 0) != invert) {
                std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
                ++report.flippedTriangles;
            }
        }
    }
}

} // namespace

void validateMesh(const TriangleMesh& mesh) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!mesh.positions[i].allFinite())
            throw InputError("vertex " + std::to_string(i) + " has a non-finite coordinate " +
                             formatPoint(mesh.positions[i]));
        if (mesh.positions[i].cwiseAbs().maxCoeff() > kMaxCoordinate)
            throw InputError("vertex " + std::to_string(i) + " has a coordinate beyond ±1e12 mm " +
                             formatPoint(mesh.positions[i]));
    }
    const auto count = static_cast<std::int64_t>(mesh.positions.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        for (std::int32_t v : mesh.triangles[f])
            if (v < 0 || v >= count)
                throw InputError("triangle " + std::to_string(f) + " refers to vertex " +
                                 std::to_string(v) + " but the mesh has " +
                                 std::to_string(count) + " vertices");
}

CleanupReport cleanupMesh(TriangleMesh& mesh, const CleanupOptions& options) {
    validateMesh(mesh);
    if (mesh.triangles.empty())
        throw InputError("the mesh has no triangles");
    CleanupReport report;
    const Aabb box = boundingBox(mesh);
    const double tolerance = options.weldTolerance * box.diagonal();
    const std::vector<std::int32_t> target = detail::weldMap(mesh.positions, box, tolerance);
    for (std::size_t i = 0; i < target.size(); ++i)
        report.weldedVertices += target[i] != static_cast<std::int32_t>(i) ? 1 : 0;
    for (Triangle& t : mesh.triangles)
        for (std::int32_t& v : t)
            v = target[v];
    removeBadTriangles(mesh, report);
    removeUnreferencedVertices(mesh, report);
    if (mesh.triangles.empty())
        throw InputError("the mesh has no usable triangles (all " +
                         std::to_string(report.removedTriangles()) +
                         " were degenerate or duplicates)");
    if (options.orient)
        orientComponents(mesh, report);
    return report;
}

} // namespace geocover::geometry
