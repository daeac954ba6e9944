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
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace geocover::geometry {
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
// numbered as the view numbers faces (WalkLayout or UserArrays). kLookAhead: ask for the faces
// the walk may reach in one and two steps (a walk alone; interleaved walks ask for the one face
// they do reach, once they know it).
template <bool kLookAhead, class View>
[[gnu::always_inline]] inline FaceExit walkFace(const View& view, const WalkState& s,
                                                double remaining) {
    const Vec3& p0 = view.corner(s.face, 0);
    const Vec3& p1 = view.corner(s.face, 1);
    const Vec3& p2 = view.corner(s.face, 2);
    const Vec3& normal = view.normal(s.face);
    // The faces beyond the edges the walk may leave by (not the one it came in by), loading
    // while this one's exit is worked out.
    if constexpr (kLookAhead)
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
template <class View>
[[gnu::always_inline]] inline bool isCrossable(const View& view, std::int32_t h,
                                               double cosFoldLimit) {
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
[[gnu::always_inline]] inline void crossEdge(const View& view, WalkState& s, std::int32_t h,
                                             const Vec3& e, double s01) {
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

    /// Everything before the walk: the start classified and recorded, the result's fallbacks
    /// set. True with the first face (user numbering) in `first` when there is a walk to do;
    /// false when the result is already final (no direction, no length, blocked at the start).
    bool start(const SurfacePoint& start, const Vec3& direction, WalkState& first);
    /// Walks from s (a user-order face): each step on the panel's walk layout when it has one
    /// (large panels), on its own arrays otherwise; the rare vertex and boundary events, and
    /// everything recorded, in the user's numbering.
    void run(const WalkState& s) {
        if (const WalkLayout* layout = m_mesh.walkLayout())
            run(*layout, s);
        else
            run(UserArrays(m_mesh), s);
    }
    /// What the last turn left to the next: an edge the walk has reached and will cross if
    /// it can (the view's half-edge h), or the end it has reached in userFace (barycentrics
    /// b), classified two turns later, once the face's triangle and then its corners have come.
    struct Pending {
        enum class Kind { None, Edge, End, EndCorners };
        Kind kind = Kind::None;
        std::int32_t h = -1;
        std::int32_t userFace = -1;
        int edge = -1;
        double s = 0.0;
        Vec3 position;
        Vec3 edgeVector;
        std::array<double, 3> b;
    };
    /// The walk one face at a time, for interleaving several: s from start() goes through
    /// enter() once, then turn() is called until it returns false (the end). A turn crosses
    /// the edge the last one reached (the next face's record, asked for then, has arrived
    /// meanwhile), walks across that face and asks for the face beyond.
    template <class View> void enter(const View& view, WalkState& s) const {
        s.face = view.walkFace(s.face);
    }
    template <class View> bool turn(const View& view, WalkState& s, Pending& pending) {
        switch (pending.kind) {
        case Pending::Kind::None:
            break;
        case Pending::Kind::Edge:
            if (!cross(view, s, pending.h, pending.userFace, pending.edge, pending.s,
                       pending.position, pending.edgeVector))
                return false;
            break;
        case Pending::Kind::End:
            for (const std::int32_t v : m_mesh.triangle(pending.userFace))
                prefetchLine(&m_mesh.position(v));
            pending.kind = Pending::Kind::EndCorners;
            return true;
        case Pending::Kind::EndCorners:
            finishOnSurface(pending.userFace, s, pending.b, false);
            return false;
        }
        return step<true>(view, s, pending, m_steps);
    }

private:
    template <class View> void run(const View& view, WalkState s) {
        enter(view, s);
        Pending next;
        std::size_t steps = 0;
        while (step<false>(view, s, next, steps)) {
        }
    }
    /// One face: walks across it to the end or to an edge (next); kDefer leaves the crossing
    /// of that edge, or the end's classification, to the next turns, else does it now. Both
    /// inlined into the loops, as are the helpers they call: out of line, the walk's state went
    /// through memory at every face (13 % more instructions a trace at 20k triangles).
    template <bool kDefer, class View>
    [[gnu::always_inline]] inline bool step(const View& view, WalkState& s, Pending& next,
                                            std::size_t& steps);
    /// Across the view's half-edge h (the edge-th of userFace) at s01, if it is crossable.
    template <class View>
    [[gnu::always_inline]] inline bool cross(const View& view, WalkState& s, std::int32_t h,
                                             std::int32_t userFace, int edge, double s01,
                                             const Vec3& position, const Vec3& edgeVector);
    void finishOnSurface(std::int32_t face, const WalkState& s, const std::array<double, 3>& b,
                         bool capped);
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

    const PanelMesh& m_mesh;
    const TraceOptions& m_options;
    double m_length;
    double m_remaining;
    double m_cosFoldLimit = 1.0;
    std::size_t m_maxSteps = 0;
    std::size_t m_steps = 0; ///< faces walked by turn()
    TraceResult& m_result;
};

template <bool kDefer, class View>
bool Walker::step(const View& view, WalkState& s, Pending& next, std::size_t& steps) {
    const std::int32_t userFace = view.userFace(s.face);
    if (steps++ >= m_maxSteps) {
        finishOnSurface(userFace, s, s.b, true);
        return false;
    }
    ++m_result.facesCrossed;
    const FaceExit ex = walkFace<!kDefer>(view, s, m_remaining);
    switch (ex.kind) {
    case FaceExit::Kind::Inside:
        m_remaining = 0.0;
        if constexpr (kDefer) {
            next.kind = Pending::Kind::End;
            next.userFace = userFace;
            next.b = ex.b;
            prefetchLine(&m_mesh.triangle(userFace));
            return true;
        }
        finishOnSurface(userFace, s, ex.b, false);
        return false;
    case FaceExit::Kind::Stuck: {
        const SurfacePoint here = classifySurfacePoint(m_mesh, userFace, s.b[1], s.b[2]);
        stopAtBoundary(here, facePoint(m_mesh, userFace, s.b), userFace, -1, s.dir, true);
        return false;
    }
    case FaceExit::Kind::Edge: {
        m_remaining -= ex.t;
        const int k = (ex.edge + 1) % 3;
        const Vec3& a = view.corner(s.face, k);
        const std::int32_t h = 3 * s.face + k;
        const Vec3 p = a + ex.s * (view.corner(s.face, (ex.edge + 2) % 3) - a);
        if constexpr (kDefer) {
            next = {Pending::Kind::Edge, h, userFace, ex.edge, ex.s, p, ex.edgeVector, {}};
            if (const std::int32_t twin = view.twin(h); twin >= 0)
                view.prefetchFace(MeshTopology::face(twin));
            return true;
        } else {
            return cross(view, s, h, userFace, ex.edge, ex.s, p, ex.edgeVector);
        }
    }
    case FaceExit::Kind::Corner: {
        m_remaining -= ex.t;
        next.kind = Pending::Kind::None;
        const Vec3& p = view.corner(s.face, ex.corner);
        const Continuation c =
            detail::passThroughVertex(m_mesh, userFace, ex.corner, s.dir, m_cosFoldLimit);
        if (!c.onSurface) {
            stopAtBoundary(cornerPoint(m_mesh, userFace, ex.corner), p, userFace,
                           c.blockingHalfedge, s.dir, true);
            return false;
        }
        s = c.state;
        record(p, s.face);
        s.face = view.walkFace(s.face);
        return true;
    }
    }
    return false;
}

template <class View>
bool Walker::cross(const View& view, WalkState& s, std::int32_t h, std::int32_t userFace, int edge,
                   double s01, const Vec3& position, const Vec3& edgeVector) {
    if (!isCrossable(view, h, m_cosFoldLimit)) {
        stopAtBoundary(edgePoint(userFace, edge, s01), position, userFace, 3 * userFace + h % 3,
                       s.dir, true);
        return false;
    }
    crossEdge(view, s, h, edgeVector, s01);
    record(position, view.userFace(s.face));
    return true;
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

bool Walker::start(const SurfacePoint& start, const Vec3& direction, WalkState& first) {
    const SurfacePoint sp = normaliseStart(m_mesh, start);
    const Vec3 startPosition = surfacePosition(m_mesh, sp);
    const Vec3 normal = tessellationNormal(m_mesh, sp);
    const Vec3 tangent = projectOntoTangentPlane(m_mesh, sp, direction);
    m_result.endPoint = sp;
    m_result.end = startPosition;
    m_result.endDirection = tangent.isZero() ? fallbackDirection(m_mesh, sp) : tangent;
    // No tangent component, or nothing to walk: the start itself, Completed, zero length.
    if (tangent.isZero() || m_length == 0.0) {
        record(startPosition, sp.face);
        return false;
    }
    const Continuation c = chooseStart(m_mesh, sp, tangent, normal, m_cosFoldLimit);
    reserve();
    record(startPosition, c.onSurface ? c.state.face : sp.face);
    if (!c.onSurface) {
        stopAtBoundary(sp, startPosition, sp.face, c.blockingHalfedge, tangent, false);
        return false;
    }
    first = c.state;
    return true;
}

void checkRequest(const PanelMesh& mesh, const SurfacePoint& start, double length) {
    if (!std::isfinite(length) || length < 0.0)
        throw InputError("geodesic length must be a finite, non-negative number of mm (got " +
                         std::to_string(length) + ")");
    if (start.face < 0 || static_cast<std::size_t>(start.face) >= mesh.faceCount())
        throw std::out_of_range("traceGeodesic: start face " + std::to_string(start.face) +
                                " is out of range");
}

// A start face's data, asked for ahead of its trace's turn: the first stage what depends on the
// face number alone, the second what the first brought the addresses of.
void prefetchStart(const WalkLayout& layout, const PanelMesh& mesh, std::int32_t face,
                   bool second) {
    if (!second) {
        prefetchLine(&mesh.triangle(face));
        prefetchLine(&mesh.faceNormal(face));
        layout.prefetchWalkFaceOf(face);
        return;
    }
    for (const std::int32_t v : mesh.triangle(face))
        prefetchLine(&mesh.position(v));
    layout.prefetchFace(layout.walkFace(face));
}

// How many traces a batch walks at once: each step's record has this many other steps' time to
// arrive from memory.
constexpr std::size_t kInterleaved = 8;

// The requests walked kInterleaved at a time, one face each in turn; a trace that ends hands
// its lane to the next request. Each trace does exactly what traceGeodesic does with it.
void traceInterleaved(const WalkLayout& layout, const PanelMesh& mesh,
                      std::span<const TraceRequest> requests, const TraceOptions& options,
                      std::vector<TraceResult>& results) {
    struct Lane {
        std::optional<Walker> walker;
        WalkState state;
        Walker::Pending pending;
    };
    std::array<Lane, kInterleaved> lanes;
    std::size_t next = 0;
    // The lane takes the next request with a walk to do (those that end at their start are
    // finished here); false when none is left.
    const auto refill = [&](Lane& lane) {
        while (next < requests.size()) {
            if (next + kInterleaved < requests.size())
                prefetchStart(layout, mesh, requests[next + kInterleaved].start.face, false);
            if (next + kInterleaved / 2 < requests.size())
                prefetchStart(layout, mesh, requests[next + kInterleaved / 2].start.face, true);
            const TraceRequest& r = requests[next];
            Walker& walker = lane.walker.emplace(mesh, options, r.length, results[next++]);
            if (walker.start(r.start, r.direction, lane.state)) {
                walker.enter(layout, lane.state);
                lane.pending.kind = Walker::Pending::Kind::None;
                return true;
            }
        }
        lane.walker.reset();
        return false;
    };
    std::size_t active = 0;
    for (Lane& lane : lanes)
        active += refill(lane) ? 1 : 0;
    while (active > 0)
        for (Lane& lane : lanes)
            if (lane.walker && !lane.walker->turn(layout, lane.state, lane.pending) &&
                !refill(lane))
                --active;
}

void traceOne(const PanelMesh& mesh, const TraceRequest& r, const TraceOptions& options,
              TraceResult& result) {
    Walker walker(mesh, options, r.length, result);
    WalkState first;
    if (walker.start(r.start, r.direction, first))
        walker.run(first);
}

} // namespace

TraceResult traceGeodesic(const PanelMesh& mesh, const SurfacePoint& start, const Vec3& direction,
                          double length, const TraceOptions& options) {
    checkRequest(mesh, start, length);
    TraceResult result;
    traceOne(mesh, {start, direction, length}, options, result);
    return result;
}

std::vector<TraceResult> traceGeodesics(const PanelMesh& mesh,
                                        std::span<const TraceRequest> requests,
                                        const TraceOptions& options) {
    for (const TraceRequest& r : requests)
        checkRequest(mesh, r.start, r.length);
    std::vector<TraceResult> results(requests.size());
    // On the walk layout (the panels whose faces outgrow the caches) interleaved; below it a
    // step has nothing to wait for, and the traces go one at a time.
    if (const WalkLayout* layout = mesh.walkLayout()) {
        traceInterleaved(*layout, mesh, requests, options, results);
        return results;
    }
    for (std::size_t i = 0; i < requests.size(); ++i)
        traceOne(mesh, requests[i], options, results[i]);
    return results;
}

bool tracesInterleaved(const PanelMesh& mesh) { return mesh.walkLayout() != nullptr; }

} // namespace geocover::geometry
