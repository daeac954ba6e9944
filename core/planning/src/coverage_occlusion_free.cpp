#include "coverage_occlusion_free.h"

#include "geometry/mesh_topology.h"
#include "geometry/panel_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_reduce.h>
#include <vector>

// The proof. Let m be a unit direction, e1, e2 unit vectors with e1 × e2 = side·m (so that a
// face's winding, whose normal times `side` is the inspected side's, projects with its own
// orientation), P(x) = (x·e1, x·e2) the projection along m and z(x) = x·m the height. Suppose
//  (1) every face's normal on the inspected side, ν, has ν·m > 0: each face projects onto a
//      triangle of positive orientation;
//  (2) the mesh has no non-manifold edge, so every interior edge is used once in each
//      direction by its two faces, and its boundary half-edges form one closed loop whose
//      projection turns left (or goes straight) at every vertex, 2π in all: a convex polygon Γ.
// Then the projected faces, as a 2-chain, have boundary P(loop) (interior edges cancel in
// pairs), so the number of faces over a point y not on an edge, each counting +1 by (1), is
// the winding number of Γ around y: 1 inside Γ, 0 outside. So the mesh is the graph of a
// continuous piecewise-linear function u over the convex region Ω inside Γ.
// Across an interior edge from face f to face g, u's gradient jumps by ∇u_g − ∇u_f (normal to
// the projected edge); let κ_e ≥ 0 bound its component along any unit direction crossing from
// either side (> 0 only where the panel folds towards the inspected side), and K = Σ κ_e.
// Take a face f (plane height L_f, unit normal ν), a point p on it and a mesh point x. On the
// segment from P(p) to P(x), inside Ω as Ω is convex, φ = u − L_f starts at 0 with slope 0 and
// its slope gains at most κ_e·|P(x) − P(p)| at each edge it crosses (through a vertex: by
// continuity), so φ(P(x)) ≤ K·|P(x) − P(p)| ≤ K·|x − p|. The height of x above f's plane is
// (x − p)·ν = (ν·m)·φ(P(x)) ≤ K·|x − p|: the panel never rises above a face's plane more
// steeply than K, seen from any point of the face.
// In floating point each face's gradient ∇u = −(ν·e1, ν·e2) / ν·m is computed from the stored
// normal, whose direction is within θ_f ≈ 16 ε L² / (2·area) of the true one (L the longest
// edge); κ_e adds the resulting error bound of both gradients and of the projected edge's
// direction to the computed jump across the edge, so K stays an upper bound.

namespace geocover::planning::detail {
namespace {

using geometry::MeshTopology;
using geometry::Vec3;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// Faces steeper than this against m are not trusted to project with a positive orientation.
constexpr double kMinFacing = 1e-6;

struct Frame {
    Vec3 m, e1, e2;
    double x(const Vec3& p) const { return p.dot(e1); }
    double y(const Vec3& p) const { return p.dot(e2); }
};

// m: the area-weighted mean normal on the inspected side (exactly a flat panel's normal).
bool chooseFrame(const geometry::PanelMesh& mesh, double side, Frame& frame) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto face = static_cast<std::int32_t>(f);
        sum += mesh.faceArea(face) * mesh.faceNormal(face);
    }
    sum *= side;
    if (!(sum.norm() > 0.0) || !sum.allFinite())
        return false;
    frame.m = sum.normalized();
    const Vec3 helper = std::abs(frame.m.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    frame.e1 = (helper - helper.dot(frame.m) * frame.m).normalized();
    // e1 × e2 = side·m: seen from the inspected side, faces project counter-clockwise (left of
    // their half-edges) whichever way the mesh's winding points. (A right-handed frame about m
    // made every face clockwise on the flipped side, and no flipped panel was ever proved.)
    frame.e2 = side * frame.m.cross(frame.e1);
    return true;
}

// K = Σ κ_e over the interior edges (each once), or +infinity when a face faces away from m.
// Across an edge the true jump is normal to the edge, so κ_e is its computed component across,
// if positive, plus the error bounds of both gradients (each face's counted three times, once
// for each edge it may have, so the twin's corners are never read) and of the edge's projected
// direction. The common case, a fold away from the cameras, is settled by the sign of the jump
// scaled by both faces' facing (positive), with no division.
double sumOfUpwardKinks(const geometry::PanelMesh& mesh, const Frame& frame, double side,
                        double coordinateScale) {
    const MeshTopology& topo = mesh.topology();
    const auto faces = static_cast<std::int32_t>(mesh.faceCount());
    // The rounding of a projected edge vector: of its end points' coordinates, and relative.
    const double directionError = 8.0 * kEpsilon * coordinateScale;
    // The stored normals dotted with the frame times `side`: (side·n)·e = n·(side·e) exactly
    // (a sign), so the inspected side's normals are never formed.
    const Frame sided{side * frame.m, side * frame.e1, side * frame.e2};
    // Deterministic: the same bound, so the same decision, on every run and thread count.
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::int32_t>(0, faces, 4096), 0.0,
        [&](const tbb::blocked_range<std::int32_t>& r, double sum) {
            for (std::int32_t f = r.begin(); f != r.end(); ++f) {
                const Vec3& n = mesh.faceNormal(f);
                const double facing = n.dot(sided.m);
                if (!(facing >= kMinFacing))
                    return kInfinity;
                const double tx = n.dot(sided.e1), ty = n.dot(sided.e2); // ∇u_f = −t / facing
                const auto& tri = mesh.triangle(f);
                const Vec3& c0 = mesh.position(tri[0]);
                const Vec3& c1 = mesh.position(tri[1]);
                const Vec3& c2 = mesh.position(tri[2]);
                // Half-edge k's vector, made once for the longest edge and the folds.
                const std::array<Vec3, 3> edges{c1 - c0, c2 - c1, c0 - c2};
                const double longest = std::max(
                    {edges[0].squaredNorm(), edges[1].squaredNorm(), edges[2].squaredNorm()});
                // θ_f (1 + |∇u_f|) / facing + 4 ε |∇u_f|, θ_f = 16 ε L² / (2·area), with
                // |∇u_f| ≤ (|tx| + |ty|) / facing: in one division.
                const double area = mesh.faceArea(f), slope = std::abs(tx) + std::abs(ty);
                const double error =
                    kEpsilon * (8.0 * longest * (facing + slope) + 4.0 * slope * facing * area) /
                    (area * facing * facing);
                if (!std::isfinite(error))
                    return kInfinity;
                sum += 3.0 * error;
                for (std::int32_t k = 0; k < 3; ++k) {
                    const std::int32_t h = 3 * f + k;
                    const std::int32_t twin = topo.twin(h);
                    if (twin < h) // a boundary edge, or the twin's face counts this edge
                        continue;
                    const Vec3& mu = mesh.faceNormal(MeshTopology::face(twin));
                    const double twinFacing = mu.dot(sided.m);
                    if (!(twinFacing >= kMinFacing))
                        return kInfinity;
                    // (∇u_g − ∇u_f) · facing · twinFacing, and the projected edge.
                    const double jx = tx * twinFacing - mu.dot(sided.e1) * facing;
                    const double jy = ty * twinFacing - mu.dot(sided.e2) * facing;
                    const double dx = frame.x(edges[k]), dy = frame.y(edges[k]);
                    // f lies left of its half-edge in the projection, the twin's face right.
                    const double across = jx * dy - jy * dx;
                    const double slack = (std::abs(jx) + std::abs(jy)) *
                                         (directionError + 1e-12 * (std::abs(dx) + std::abs(dy)));
                    if (!(across + slack <= 0.0)) {
                        const double length = std::sqrt(dx * dx + dy * dy);
                        if (!(length > 0.0))
                            return kInfinity;
                        sum += (across + slack) / (length * facing * twinFacing);
                    }
                }
            }
            return sum;
        },
        [](double a, double b) { return a + b; });
}

// Whether the boundary is one loop projecting onto a convex polygon.
bool convexOutline(const geometry::PanelMesh& mesh, const Frame& frame) {
    const MeshTopology& topo = mesh.topology();
    std::vector<std::pair<std::int32_t, std::int32_t>> edges; // (from, to) of boundary edges
    for (std::size_t f = 0; f < mesh.faceCount(); ++f)
        for (std::int32_t k = 0; k < 3; ++k)
            if (topo.twin(static_cast<std::int32_t>(3 * f) + k) == MeshTopology::kBoundary) {
                const auto& t = mesh.triangle(static_cast<std::int32_t>(f));
                edges.emplace_back(t[k], t[(k + 1) % 3]);
            }
    if (edges.size() < 3)
        return false;
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 1; i < edges.size(); ++i)
        if (edges[i].first == edges[i - 1].first) // two boundary edges leave one vertex
            return false;
    std::vector<Vec3> loop;
    std::int32_t v = edges.front().first;
    do {
        const auto it = std::lower_bound(edges.begin(), edges.end(),
                                         std::make_pair(v, std::numeric_limits<int>::min()));
        if (it == edges.end() || it->first != v || loop.size() == edges.size())
            return false;
        loop.push_back(mesh.position(v));
        v = it->second;
    } while (v != edges.front().first);
    if (loop.size() != edges.size()) // more than one loop
        return false;
    double turning = 0.0;
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = loop[(i + n - 1) % n];
        const Vec3& q = loop[i];
        const Vec3& r = loop[(i + 1) % n];
        const double ax = frame.x(q) - frame.x(p), ay = frame.y(q) - frame.y(p);
        const double bx = frame.x(r) - frame.x(q), by = frame.y(r) - frame.y(q);
        const double cross = ax * by - ay * bx, dot = ax * bx + ay * by;
        // A right turn, a reversal or a repeat. A straight edge cut into several boundary edges
        // turns by rounding, either way, once it is not axis-aligned: a right turn of at most
        // 1e-12 (relative) counts as straight. The outline then differs from a convex one by
        // under 1e-12 of an edge's length, far inside the rays' clearance (a tenth of their
        // offset, itself 1e-5 of the panel's diagonal).
        const double lengths = std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
        if (cross < -1e-12 * lengths || (!(cross > 0.0) && !(dot > 0.0)))
            return false;
        turning += std::atan2(cross, dot);
    }
    // Left turns add up to 2πk; k = 1 is a simple, convex polygon.
    return std::abs(turning - 2.0 * std::numbers::pi) < 1.0;
}

} // namespace

double steepestRiseAboveFacePlanes(const geometry::PanelMesh& mesh, double side) {
    const MeshTopology& topo = mesh.topology();
    if (mesh.faceCount() == 0 || topo.nonManifoldEdgeCount() != 0 || topo.boundaryLoopCount() != 1)
        return kInfinity;
    Frame frame;
    if (!chooseFrame(mesh, side, frame))
        return kInfinity;
    if (!convexOutline(mesh, frame))
        return kInfinity;
    const geometry::Aabb& box = mesh.bounds();
    const double scale = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
    return sumOfUpwardKinks(mesh, frame, side, scale);
}

} // namespace geocover::planning::detail
