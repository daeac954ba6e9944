#pragma once

#include "geometry/mesh.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>

namespace geocover::geometry {

/// A point on a face: face index, barycentric weights of the face's 2nd and 3rd vertex (the
/// first is 1 − u − v), and the 3-D point.
struct FacePoint {
    std::int32_t face = -1;
    double u = 0.0;
    double v = 0.0;
    Vec3 point = Vec3::Zero();
};

struct RayHit : FacePoint {
    double distance = 0.0; ///< along the (unit) ray direction
};

struct ClosestPoint : FacePoint {
    double distance = 0.0; ///< from the query point
};

/// A segment for RayCaster::occluded on many: origin + t·direction, t in (tMin, tMax).
struct Segment {
    Vec3 origin = Vec3::Zero();
    Vec3 direction = Vec3::Zero();
    double tMax = 1.0;
    double tMin = 0.0;
};

/// How Embree lays out the ray index (built by its SAH builder but for Morton). Ties between faces
/// are settled by RayCaster's own rule (below), so the layouts give the same answers; they differ
/// in build time, memory and ray time (docs/performance.md, issue #18).
enum class RayIndexLayout {
    Copied,  ///< BVH8, each leaf holding copies of its triangles' corners (triangle4v)
    Compact, ///< BVH4 whose leaves index the shared vertices (triangle4i, SCENE_FLAG_COMPACT)
    Bvh4,    ///< BVH4 of copied corners (the device's tri_accel=bvh4.triangle4v)
    Morton,  ///< BVH8 of copied corners by the Morton builder (SCENE_FLAG_DYNAMIC, quality LOW)
    Quads,   ///< BVH8 of pairs of faces sharing an edge as Embree quads, copied corners (quad4v)
};

struct RayIndexOptions {
    // Quads: half the primitives, so half the build, the same ray time, and fewer vertex-aimed
    // rays slipping through Embree's float test than Copied (docs/performance.md, issue #18).
    RayIndexLayout layout = RayIndexLayout::Quads;
};

/// The layout PanelMesh's index uses (process-wide, read when the index is built;
/// RayIndexOptions{}.layout unless changed, e.g. by a benchmark comparing layouts).
RayIndexLayout defaultRayIndexLayout();
void setDefaultRayIndexLayout(RayIndexLayout layout);

/// Ray and closest-point queries on a mesh through Embree 3. Embree works in single precision,
/// so hits are refined in double against the hit triangle before they are returned.
///
/// Ties do not depend on Embree's tree: a ray that meets several faces at one point (through a
/// shared edge or vertex, within the refinement tolerance, a few of float's units of the scene)
/// reports the lowest face number among them, and closestPoint the lowest among faces at the
/// same distance. So any layout, builder or thread count gives the same answers. Not settled:
/// faces overlapping in one plane on vertices of their own (a doubler modelled on a skin; the
/// clean-up removes only faces on the same three vertices), where a crossing well inside one
/// face is taken as no tie, so which of them a ray reports depends on the tree; whether it is
/// occluded does not.
class RayCaster {
public:
    /// Indexes mesh, which is referenced, not copied: it must outlive the caster unchanged.
    explicit RayCaster(const TriangleMesh& mesh, RayIndexOptions options = {});
    ~RayCaster();
    RayCaster(const RayCaster&) = delete;
    RayCaster& operator=(const RayCaster&) = delete;

    /// Closest hit along origin + t·direction for t in (tMin, tMax]; direction need not be unit.
    std::optional<RayHit> intersect(const Vec3& origin, const Vec3& direction,
                                    double tMax = std::numeric_limits<double>::infinity(),
                                    double tMin = 0.0) const;
    /// True when anything lies on the segment origin + t·direction, t in (tMin, tMax).
    bool occluded(const Vec3& origin, const Vec3& direction, double tMax, double tMin = 0.0) const;
    /// occluded() of each segment (blocked[i] = 1 when blocked, else 0), traced as packets of
    /// 16 rays: faster when neighbouring segments are alike (many from nearby points to one
    /// camera), and the same answers as one by one.
    void occluded(const Segment* segments, std::size_t count, std::uint8_t* blocked) const;
    /// The same for the segments from points[indices[k]] (k < count) to `target`, each from
    /// `offset` (mm) along it: exactly the rays occluded() makes of the Segments {p, target − p,
    /// 1, offset / |target − p|}, set up once each (coverage's rays from samples to a camera).
    void occludedTowards(const Vec3* points, const std::uint32_t* indices, std::size_t count,
                         const Vec3& target, double offset, std::uint8_t* blocked) const;
    /// The point of the mesh closest to p (always found for a non-empty mesh).
    ClosestPoint closestPoint(const Vec3& p) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace geocover::geometry
