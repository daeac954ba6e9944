// Straightest geodesics on a triangle mesh (Polthier & Schmies 1998), walked over the mesh
// connectivity: cost proportional to the faces crossed, never a search of the mesh.

#include "geometry/geodesic_trace.h"

#include "detail/geodesic_walk.h"
#include "detail/walk_layout.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace geocover::geometry {
namespace detail {

Continuation startOnEdge(const PanelMesh& mesh, std::int32_t h, double s, const Vec3& tangent,
                         const Vec3& normal) {
    Continuation out;
    const std::int32_t f = MeshTopology::face(h);
    const int j = h % 3;
    const Triangle& tri = mesh.triangle(f);
    const Vec3 e = (mesh.position(tri[(j + 1) % 3]) - mesh.position(tri[j])).normalized();
    // The direction's components along the edge and across it (positive: into f); in the
    // chosen face the same angle with the edge is kept, so the start unfolds like a crossing.
    const double along = tangent.dot(e);
    const double across = tangent.dot(normal.cross(e));
    WalkState& st = out.state;
    if (across >= 0.0) {
        if (!(mesh.faceArea(f) > 0.0)) {
            out.blockingHalfedge = h;
            return out;
        }
        st.face = f;
        st.dir = along * e + across * mesh.faceNormal(f).cross(e);
        st.b[j] = 1.0 - s;
        st.b[(j + 1) % 3] = s;
        st.b[(j + 2) % 3] = 0.0;
        st.onEdgeMask = 1u << ((j + 2) % 3);
    } else {
        const std::int32_t twin = mesh.topology().twin(h);
        if (twin < 0 || !(mesh.faceArea(MeshTopology::face(twin)) > 0.0)) {
            out.blockingHalfedge = h;
            return out;
        }
        const std::int32_t g = MeshTopology::face(twin);
        const int jg = twin % 3; // the twin runs from h's end vertex to its start vertex
        st.face = g;
        st.dir = along * e + across * mesh.faceNormal(g).cross(e);
        st.b[jg] = s;
        st.b[(jg + 1) % 3] = 1.0 - s;
        st.b[(jg + 2) % 3] = 0.0;
        st.onEdgeMask = 1u << ((jg + 2) % 3);
    }
    const double len = st.dir.norm();
    if (!(len > 0.0)) {
        out.blockingHalfedge = h;
        return out;
    }
    st.dir /= len;
    out.onSurface = true;
    return out;
}

} // namespace detail

namespace {

using detail::Continuation;
using detail::WalkLayout;
using detail::WalkState;

// The walk's view of the user's own arrays, for panels below walkLayoutMinFaces(): the same
// reads as before the layout existed (their working set fits the caches, where a second copy
// of the faces would only crowd them). Its interface is WalkLayout's; face numbers are the
// user's in both directions.
class UserArrays {
public:
    explicit UserArrays(const PanelMesh& mesh)
        : m_mesh(mesh) {}
    const Vec3& corner(std::int32_t f, int k) const {
        return m_mesh.position(m_mesh.triangle(f)[k]);
    }
    const Vec3& normal(std::int32_t f) const { return m_mesh.faceNormal(f); }
    std::int32_t twin(std::int32_t h) const { return m_mesh.topology().twin(h); }
    std::int32_t userFace(std::int32_t f) const { return f; }
    std::int32_t walkFace(std::int32_t f) const { return f; }
    void prefetchAhead(std::int32_t, int) const {}

private:
    const PanelMesh& m_mesh;
};

// An exit this close to a corner (as a fraction of the edge) passes through the vertex.
constexpr double kCornerTolerance = 1e-9;

struct FaceExit {
    enum class Kind { Inside, Edge, Corner, Stuck };
    Kind kind = Kind::Stuck;
    double t = 0.0;          // length walked in the face
    int edge = -1;           // Edge / Corner: the edge left through (opposite corner index)
    int corner = -1;         // Corner: the corner reached
    double s = 0.0;          // Edge: weight of corner edge+2 on the exit point
    Vec3 edgeVector;         // Edge: corner edge+1 to corner edge+2 (the crossing needs it)
    std::array<double, 3> b; // Inside: barycentrics of the end
};

// Straight across the current face: each barycentric changes linearly along the direction
// (its gradient is n × E_k / 2A, E_k the edge opposite corner k), so the exit is the first
// that reaches zero: an exact 2-D line/edge intersection in the face's own frame. s.face is
// numbered as the view numbers faces (WalkLayout or UserArrays).
template <class View> FaceExit walkFace(const View& view, const WalkState& s, double remaining) {
    const Vec3& p0 = view.corner(s.face, 0);
    const Vec3& p1 = view.corner(s.face, 1);
    const Vec3& p2 = view.corner(s.face, 2);
    const Vec3& normal = view.normal(s.face);
    // The faces beyond the edges the walk may leave by (not the one it came in by), loading
    // while this one's exit is worked out.
    for (int k = 0; k < 3; ++k)
        if (!((s.onEdgeMask >> k) & 1u))
            view.prefetchAhead(s.face, (k + 1) % 3);
    const std::array<Vec3, 3> edges{p2 - p1, p0 - p2, p1 - p0};
    // Rates scaled by 2A (the division is deferred to the one exit that wins).
    const Vec3 w = s.dir.cross(normal);
    const std::array<double, 3> rate{edges[0].dot(w), edges[1].dot(w), edges[2].dot(w)};
    FaceExit ex;
    // Smallest b_k / -rate_k, compared by cross-multiplication (both sides positive).
    double bestB = 0.0, bestRate = 0.0;
    for (int k = 0; k < 3; ++k) {
        if ((s.onEdgeMask >> k) & 1u || !(rate[k] < 0.0))
            continue;
        if (ex.edge < 0 || s.b[k] * bestRate < bestB * -rate[k]) {
            ex.edge = k;
            bestB = s.b[k];
            bestRate = -rate[k];
        }
    }
    // Twice the area from the edges already in hand (the area array would be one more cache
    // line per step on a large mesh).
    const double twiceArea = normal.dot(edges[2].cross(-edges[1]));
    const double tBest = ex.edge >= 0 ? bestB * twiceArea / bestRate : 0.0;
    if (ex.edge < 0 || !std::isfinite(tBest))
        return ex; // no way out: the direction has no component in this face's plane
    if (remaining <= tBest) {
        ex.kind = FaceExit::Kind::Inside;
        ex.t = remaining;
        const double scale = remaining / twiceArea;
        double sum = 0.0;
        for (int k = 0; k < 3; ++k) {
            ex.b[k] = std::max(0.0, s.b[k] + scale * rate[k]);
            sum += ex.b[k];
        }
        for (double& x : ex.b)
            x /= sum;
        return ex;
    }
    ex.t = tBest;
    const double scale = bestB / bestRate; // tBest / 2A
    const int i = (ex.edge + 1) % 3, j = (ex.edge + 2) % 3;
    const double bi = std::max(0.0, s.b[i] + scale * rate[i]);
    const double bj = std::max(0.0, s.b[j] + scale * rate[j]);
    ex.s = bi + bj > 0.0 ? bj / (bi + bj) : 0.0;
    if (ex.s <= kCornerTolerance || ex.s >= 1.0 - kCornerTolerance) {
        ex.kind = FaceExit::Kind::Corner;
        ex.corner = ex.s <= kCornerTolerance ? i : j;
    } else {
        ex.kind = FaceExit::Kind::Edge;
        ex.edgeVector = edges[ex.edge];
    }
    return ex;
}

// detail::isCrossable on the view (its half-edge h): the same test on the same normals.
template <class View> bool isCrossable(const View& view, std::int32_t h, double cosFoldLimit) {
    const std::int32_t twin = view.twin(h);
    if (twin < 0)
        return false;
    const Vec3& ng = view.normal(MeshTopology::face(twin));
    return ng.squaredNorm() > 0.5 && view.normal(MeshTopology::face(h)).dot(ng) >= cosFoldLimit;
}

// Across the view's half-edge h (crossable) at parameter s01 of edge vector e: the next face
// unfolded about the shared edge, the direction rotated about it (its angle with the edge is
// kept).
template <class View>
void crossEdge(const View& view, WalkState& s, std::int32_t h, const Vec3& e, double s01) {
    const std::int32_t twin = view.twin(h);
    const std::int32_t g = MeshTopology::face(twin);
    // Components along the edge and across it (< 0: leaving s.face), both scaled by |e|; the
    // common factor goes with the normalisation.
    const double along = s.dir.dot(e);
    const double across = s.dir.dot(view.normal(s.face).cross(e));
    const Vec3 dir = along * e + across * view.normal(g).cross(e);
    s.dir = dir / dir.norm();
    s.face = g;
    const int jg = twin % 3;
    s.b[jg] = s01;
    s.b[(jg + 1) % 3] = 1.0 - s01;
    s.b[(jg + 2) % 3] = 0.0;
    s.onEdgeMask = 1u << ((jg + 2) % 3);
}

// Generous for slivers and wrap-arounds, yet bounded whatever the length asked for, so that a
// runaway request (a 1e12 mm trace round a closed surface) ends in well under a second and its
// polyline stays within ~130 MB.
std::size_t automaticStepCap(const PanelMesh& mesh, double length) {
    const double edge = std::max(mesh.meanEdgeLength(), std::numeric_limits<double>::min());
    const double byLength = std::min(64.0 * (length / edge), 2e6);
    const double byFaces = std::min(4.0 * static_cast<double>(mesh.faceCount()), 2e6);
    return static_cast<std::size_t>(1024.0 + byLength + byFaces);
}

Vec3 facePoint(const PanelMesh& mesh, std::int32_t f, const std::array<double, 3>& b) {
    const Triangle& tri = mesh.triangle(f);
    const Vec3& a = mesh.position(tri[0]);
    return a + b[1] * (mesh.position(tri[1]) - a) + b[2] * (mesh.position(tri[2]) - a);
}

SurfacePoint edgePoint(std::int32_t f, int edge, double s) {
    std::array<double, 3> b{};
    b[(edge + 1) % 3] = 1.0 - s;
    b[(edge + 2) % 3] = s;
    SurfacePoint p;
    p.face = f;
    p.u = b[1];
    p.v = b[2];
    p.location = PointLocation::Edge;
    p.halfedge = 3 * f + (edge + 1) % 3;
    return p;
}

SurfacePoint cornerPoint(const PanelMesh& mesh, std::int32_t f, int corner) {
    SurfacePoint p;
    p.face = f;
    p.u = corner == 1 ? 1.0 : 0.0;
    p.v = corner == 2 ? 1.0 : 0.0;
    p.location = PointLocation::Vertex;
    p.vertex = mesh.triangle(f)[corner];
    return p;
}

// The start snapped to what its location claims (when consistent), then classified.
SurfacePoint normaliseStart(const PanelMesh& mesh, const SurfacePoint& p) {
    SurfacePoint c = classifySurfacePoint(mesh, p.face, p.u, p.v);
    const Triangle& tri = mesh.triangle(p.face);
    if (p.location == PointLocation::Vertex) {
        for (int k = 0; k < 3; ++k)
            if (tri[k] == p.vertex)
                return cornerPoint(mesh, p.face, k);
    } else if (p.location == PointLocation::Edge && p.halfedge >= 0 &&
               MeshTopology::face(p.halfedge) == p.face) {
        const int j = p.halfedge % 3;
        const std::array<double, 3> b{1.0 - c.u - c.v, c.u, c.v};
        const double rest = b[j] + b[(j + 1) % 3];
        const double s = rest > 0.0 ? b[(j + 1) % 3] / rest : 0.5;
        std::array<double, 3> snapped{};
        snapped[j] = 1.0 - s;
        snapped[(j + 1) % 3] = s;
        return classifySurfacePoint(mesh, p.face, snapped[1], snapped[2]);
    }
    return c;
}

class Walker {
public:
    Walker(const PanelMesh& mesh, const TraceOptions& options, double length, TraceResult& result)
        : m_mesh(mesh)
        , m_options(options)
        , m_length(length)
        , m_remaining(length)
        , m_result(result) {
        const double limit =
            std::clamp(options.searchAngleDeg, 0.0, 180.0) * std::numbers::pi / 180;
        m_cosFoldLimit = std::cos(limit);
        m_maxSteps = options.maxSteps > 0 ? options.maxSteps : automaticStepCap(mesh, length);
    }

    double cosFoldLimit() const { return m_cosFoldLimit; }

    /// Walks from s (a user-order face): each step on the panel's walk layout when it has one
    /// (large panels), on its own arrays otherwise; the rare vertex and boundary events, and
    /// everything recorded, in the user's numbering.
    void run(const WalkState& s) {
        if (const WalkLayout* layout = m_mesh.walkLayout())
            run(*layout, s);
        else
            run(UserArrays(m_mesh), s);
    }
    void stopAtBoundary(const SurfacePoint& where, const Vec3& position, std::int32_t face,
                        std::int32_t halfedge, const Vec3& dir, bool recordExit);
    void record(const Vec3& p, std::int32_t face) {
        if (m_options.recordPolyline)
            m_result.polyline.push_back({p, face});
    }
    void reserve() {
        if (!m_options.recordPolyline)
            return;
        const double edge = std::max(m_mesh.meanEdgeLength(), std::numeric_limits<double>::min());
        const double estimate = std::min(8.0 + 3.0 * m_length / edge, double(1 << 20));
        m_result.polyline.reserve(std::min(static_cast<std::size_t>(estimate), m_maxSteps + 3));
    }

private:
    template <class View> void run(const View& layout, WalkState s);
    void finishOnSurface(std::int32_t face, const WalkState& s, const std::array<double, 3>& b,
                         bool capped);

    const PanelMesh& m_mesh;
    const TraceOptions& m_options;
    double m_length;
    double m_remaining;
    double m_cosFoldLimit = 1.0;
    std::size_t m_maxSteps = 0;
    TraceResult& m_result;
};

template <class View> void Walker::run(const View& view, WalkState s) {
    s.face = view.walkFace(s.face);
    std::size_t steps = 0;
    for (;;) {
        const std::int32_t userFace = view.userFace(s.face);
        if (steps++ >= m_maxSteps) {
            finishOnSurface(userFace, s, s.b, true);
            return;
        }
        ++m_result.facesCrossed;
        const FaceExit ex = walkFace(view, s, m_remaining);
        switch (ex.kind) {
        case FaceExit::Kind::Inside:
            m_remaining = 0.0;
            finishOnSurface(userFace, s, ex.b, false);
            return;
        case FaceExit::Kind::Stuck: {
            const SurfacePoint here = classifySurfacePoint(m_mesh, userFace, s.b[1], s.b[2]);
            stopAtBoundary(here, facePoint(m_mesh, userFace, s.b), userFace, -1, s.dir, true);
            return;
        }
        case FaceExit::Kind::Edge: {
            m_remaining -= ex.t;
            const int k = (ex.edge + 1) % 3;
            const std::int32_t h = 3 * s.face + k;
            const Vec3& a = view.corner(s.face, k);
            const Vec3 p = a + ex.s * (view.corner(s.face, (ex.edge + 2) % 3) - a);
            if (!isCrossable(view, h, m_cosFoldLimit)) {
                stopAtBoundary(edgePoint(userFace, ex.edge, ex.s), p, userFace, 3 * userFace + k,
                               s.dir, true);
                return;
            }
            crossEdge(view, s, h, ex.edgeVector, ex.s);
            record(p, view.userFace(s.face));
            break;
        }
        case FaceExit::Kind::Corner: {
            m_remaining -= ex.t;
            const Vec3& p = view.corner(s.face, ex.corner);
            const Continuation c =
                detail::passThroughVertex(m_mesh, userFace, ex.corner, s.dir, m_cosFoldLimit);
            if (!c.onSurface) {
                stopAtBoundary(cornerPoint(m_mesh, userFace, ex.corner), p, userFace,
                               c.blockingHalfedge, s.dir, true);
                return;
            }
            s = c.state;
            record(p, s.face);
            s.face = view.walkFace(s.face);
            break;
        }
        }
    }
}

void Walker::finishOnSurface(std::int32_t face, const WalkState& s, const std::array<double, 3>& b,
                             bool capped) {
    m_result.status = TraceStatus::Completed;
    m_result.onSurface = true;
    m_result.stepLimitReached = capped;
    m_result.endPoint = classifySurfacePoint(m_mesh, face, b[1], b[2]);
    m_result.end = surfacePosition(m_mesh, m_result.endPoint);
    m_result.endDirection = s.dir;
    m_result.surfaceLength = capped ? m_length - m_remaining : m_length;
    record(m_result.end, face);
}

void Walker::stopAtBoundary(const SurfacePoint& where, const Vec3& position, std::int32_t face,
                            std::int32_t halfedge, const Vec3& dir, bool recordExit) {
    m_result.status = TraceStatus::Boundary;
    m_result.onSurface = false;
    m_result.endPoint = where;
    m_result.end = position + m_remaining * dir;
    m_result.endDirection = dir;
    m_result.exitHalfedge = halfedge;
    m_result.surfaceLength = std::max(0.0, m_length - m_remaining);
    if (recordExit)
        record(position, face);
    record(m_result.end, -1);
}

// A unit tangent of the start face, for results that have no direction of their own.
Vec3 fallbackDirection(const PanelMesh& mesh, const SurfacePoint& p) {
    const Triangle& tri = mesh.triangle(p.face);
    const Vec3 e = mesh.position(tri[1]) - mesh.position(tri[0]);
    const double len = e.norm();
    return len > 0.0 ? Vec3(e / len) : Vec3(Vec3::UnitX());
}

Continuation chooseStart(const PanelMesh& mesh, const SurfacePoint& p, const Vec3& tangent,
                         const Vec3& normal, double cosFoldLimit) {
    switch (p.location) {
    case PointLocation::Vertex: {
        const Triangle& tri = mesh.triangle(p.face);
        const int corner = tri[0] == p.vertex ? 0 : (tri[1] == p.vertex ? 1 : 2);
        return detail::startAtVertex(mesh, p.face, corner, tangent, normal, cosFoldLimit);
    }
    case PointLocation::Edge: {
        const int j = p.halfedge % 3;
        const std::array<double, 3> b{1.0 - p.u - p.v, p.u, p.v};
        return detail::startOnEdge(mesh, p.halfedge, b[(j + 1) % 3], tangent, normal);
    }
    case PointLocation::Face:
        break;
    }
    Continuation out;
    if (!(mesh.faceArea(p.face) > 0.0))
        return out;
    out.onSurface = true;
    out.state.face = p.face;
    out.state.b = {1.0 - p.u - p.v, p.u, p.v};
    out.state.dir = tangent; // the tessellation normal is the face normal: already in plane
    return out;
}

} // namespace

TraceResult traceGeodesic(const PanelMesh& mesh, const SurfacePoint& start, const Vec3& direction,
                          double length, const TraceOptions& options) {
    if (!std::isfinite(length) || length < 0.0)
        throw InputError("geodesic length must be a finite, non-negative number of mm (got " +
                         std::to_string(length) + ")");
    if (start.face < 0 || static_cast<std::size_t>(start.face) >= mesh.faceCount())
        throw std::out_of_range("traceGeodesic: start face " + std::to_string(start.face) +
                                " is out of range");
    TraceResult result;
    const SurfacePoint sp = normaliseStart(mesh, start);
    const Vec3 startPosition = surfacePosition(mesh, sp);
    const Vec3 normal = tessellationNormal(mesh, sp);
    const Vec3 tangent = projectOntoTangentPlane(mesh, sp, direction);
    result.endPoint = sp;
    result.end = startPosition;
    result.endDirection = tangent.isZero() ? fallbackDirection(mesh, sp) : tangent;
    Walker walker(mesh, options, length, result);
    // No tangent component, or nothing to walk: the start itself, Completed, zero length.
    if (tangent.isZero() || length == 0.0) {
        walker.record(startPosition, sp.face);
        return result;
    }
    const Continuation c = chooseStart(mesh, sp, tangent, normal, walker.cosFoldLimit());
    walker.reserve();
    walker.record(startPosition, c.onSurface ? c.state.face : sp.face);
    if (!c.onSurface) {
        walker.stopAtBoundary(sp, startPosition, sp.face, c.blockingHalfedge, tangent, false);
        return result;
    }
    walker.run(c.state);
    return result;
}

} // namespace geocover::geometry
