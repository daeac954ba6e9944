#pragma once

#include "geometry/mesh.h"
#include "geometry/surface_point.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace geocover::geometry {

class PanelMesh;

struct TraceOptions {
    double searchAngleDeg = 30.0; ///< an edge whose fold exceeds this is a boundary (sharp edge)
    /// Cap on faces walked; 0 = automatic: 1024 + min(64 · length / meanEdgeLength, 2e6)
    /// + min(4 · faceCount, 2e6): generous for slivers and wrap-arounds, bounded on any input.
    std::size_t maxSteps = 0;
    bool recordPolyline = true;
};

enum class TraceStatus { Completed, Boundary };

/// A polyline point and the face the walk enters (or is in) there; -1 off the surface.
struct TraceCrossing {
    Vec3 position;
    std::int32_t face;
};

struct TraceResult {
    TraceStatus status = TraceStatus::Completed;
    /// False when the walk hit a boundary and the rest was laid out straight.
    bool onSurface = true;
    /// On the surface: the end; after a boundary: the point where the walk left the surface.
    SurfacePoint endPoint;
    Vec3 end = Vec3::Zero();          ///< the end position (off the surface when !onSurface)
    Vec3 endDirection = Vec3::Zero(); ///< unit, tangent to the last face
    /// Start, every edge/vertex crossing, end (the straight extension's end too, face -1).
    std::vector<TraceCrossing> polyline;
    std::size_t facesCrossed = 0; ///< face visits, the start face included (0: did not move)
    double surfaceLength = 0;     ///< length walked on the surface (≤ requested length)
    /// The boundary half-edge that stopped the walk (Boundary); at a vertex, a boundary or
    /// sharp half-edge of that vertex; -1 where no half-edge describes it (a degenerate face).
    std::int32_t exitHalfedge = -1;
    /// True when the iteration cap ended the walk early (status Completed, surfaceLength short).
    bool stepLimitReached = false;
};

/// Algorithm 3 as a straightest geodesic (Polthier & Schmies 1998): walks `length` mm from
/// `start` along `direction` (projected into the tangent plane) over the mesh connectivity,
/// unfolding across edges and leaving vertices with equal angles on both sides. Boundary,
/// non-manifold and sharp edges (fold > searchAngleDeg) end the surface walk; the rest is laid
/// out straight. A direction with no tangent component gives a Completed result of zero length
/// at the start (end direction: the start face's first edge). Cost is proportional to the
/// faces crossed. Throws std::out_of_range for a start face out of range and InputError for a
/// negative or non-finite length. Thread-safe: the mesh is only read.
TraceResult traceGeodesic(const PanelMesh& mesh, const SurfacePoint& start, const Vec3& direction,
                          double length, const TraceOptions& options = {});

/// One trace of a batch: traceGeodesic's arguments.
struct TraceRequest {
    SurfacePoint start;
    Vec3 direction = Vec3::Zero();
    double length = 0.0;
};

/// traceGeodesic for each request, the results in request order and bit for bit those of one
/// call each. Several walks are interleaved a face at a time in the calling thread, so that on a
/// large mesh (where a step waits for its next face to come from memory) the loads of one overlap
/// the others' work: for callers with many independent traces at hand. Throws what
/// traceGeodesic throws for a request: for a bad length or start face before tracing any.
std::vector<TraceResult> traceGeodesics(const PanelMesh& mesh,
                                        std::span<const TraceRequest> requests,
                                        const TraceOptions& options = {});

/// Whether traceGeodesics interleaves its walks on this panel (one with a walk layout, which
/// this builds if it is due): elsewhere a batch is traced one at a time and gains nothing.
bool tracesInterleaved(const PanelMesh& mesh);

} // namespace geocover::geometry
