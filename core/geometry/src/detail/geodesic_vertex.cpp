// Vertices in a straightest-geodesic walk (Polthier & Schmies 1998): passing through one with
// equal angles on both sides, and choosing the face a walk starting at one (or on an edge)
// enters.

#include "geodesic_walk.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace geocover::geometry::detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Into [0, 2π).
double wrapAngle(double a) {
    a = std::fmod(a, kTwoPi);
    return a < 0.0 ? a + kTwoPi : a;
}

Vec3 cornerPosition(const PanelMesh& mesh, std::int32_t f, int k) {
    return mesh.position(mesh.triangle(f)[k % 3]);
}

// The faces around a vertex, counter-clockwise: from the edge to corner k+1 toward the edge to
// corner k+2, across which the next face follows (its half-edge out of the vertex is the twin).
struct FanScan {
    bool closed = false;        // a full ring of crossable edges back to the first face
    std::int32_t blocking = -1; // otherwise the first boundary / sharp half-edge met
    double theta = 0.0;         // total angle of the faces visited
    std::size_t count = 0;      // faces visited
};

// Corner angles remembered by scanFan for the walk's second pass over the fan (a vertex of
// higher valence recomputes the rest).
constexpr std::size_t kCachedAngles = 32;
using AngleCache = std::array<double, kCachedAngles>;

FanScan scanFan(const PanelMesh& mesh, std::int32_t f, int k, double cosFoldLimit,
                AngleCache* angles = nullptr) {
    const MeshTopology& topo = mesh.topology();
    const std::int32_t v = mesh.triangle(f)[k];
    const std::size_t limit = topo.vertexFaces(v).size();
    const std::int32_t h0 = 3 * f + k;
    FanScan scan;
    std::int32_t h = h0;
    for (std::size_t n = 0; n < limit; ++n) {
        const std::int32_t face = MeshTopology::face(h);
        const double alpha = cornerAngle(mesh, face, h % 3);
        if (angles && n < kCachedAngles)
            (*angles)[n] = alpha;
        scan.theta += alpha;
        ++scan.count;
        const std::int32_t in = MeshTopology::prev(h); // from corner k+2 into the vertex
        if (!isCrossable(mesh, in, cosFoldLimit)) {
            scan.blocking = in;
            return scan;
        }
        h = topo.twin(in);
        if (h == h0) {
            scan.closed = true;
            return scan;
        }
    }
    return scan; // the ring does not close within the vertex's faces: inconsistent, blocked
}

// Angle of w (in face f's plane) from the edge to corner k+1, clamped into the corner.
double angleInCorner(const PanelMesh& mesh, std::int32_t f, int k, const Vec3& w, double alpha) {
    const Vec3 e1 = cornerPosition(mesh, f, k + 1) - cornerPosition(mesh, f, k);
    const double phi = std::atan2(mesh.faceNormal(f).dot(e1.cross(w)), e1.dot(w));
    if (phi >= 0.0 && phi <= alpha)
        return phi;
    const double toZero = phi < 0.0 ? -phi : std::min(phi, kTwoPi - phi);
    const double toAlpha = phi > alpha ? phi - alpha : std::min(alpha - phi, kTwoPi - alpha + phi);
    return toZero <= toAlpha ? 0.0 : alpha;
}

WalkState leaveCorner(const PanelMesh& mesh, std::int32_t f, int k, double beta) {
    WalkState s;
    s.face = f;
    s.b = {0.0, 0.0, 0.0};
    s.b[k] = 1.0;
    s.onEdgeMask = (1u << ((k + 1) % 3)) | (1u << ((k + 2) % 3));
    s.dir = directionFromCorner(mesh, f, k, beta);
    return s;
}

struct FanFace {
    std::int32_t face;
    int corner;
    double alpha; // corner angle
    double start; // where its sector starts in the lookup angle space
};

// The smooth fan around a vertex that holds a given face: the whole ring when it closes, else
// the chain of faces between two boundary or sharp edges, counter-clockwise.
struct Fan {
    std::vector<FanFace> faces;
    bool closed = false;
    std::int32_t firstBlock = -1; // open: the first face's edge out of the vertex
    std::int32_t lastBlock = -1;  // open: the last face's edge into the vertex
};

Fan collectFan(const PanelMesh& mesh, std::int32_t f, int k, double cosFoldLimit) {
    const MeshTopology& topo = mesh.topology();
    const std::size_t limit = topo.vertexFaces(mesh.triangle(f)[k]).size();
    Fan fan;
    const FanScan scan = scanFan(mesh, f, k, cosFoldLimit);
    std::int32_t h = 3 * f + k;
    if (!scan.closed) { // back up clockwise to the start of the chain
        for (std::size_t n = 0; n < limit && isCrossable(mesh, h, cosFoldLimit); ++n)
            h = MeshTopology::next(topo.twin(h));
        fan.firstBlock = h;
    }
    fan.closed = scan.closed;
    fan.faces.reserve(scan.closed ? scan.count : limit);
    for (std::size_t n = 0; n < limit; ++n) {
        const std::int32_t face = MeshTopology::face(h);
        fan.faces.push_back({face, h % 3, cornerAngle(mesh, face, h % 3), 0.0});
        if (scan.closed && fan.faces.size() == scan.count)
            break;
        const std::int32_t in = MeshTopology::prev(h);
        if (!isCrossable(mesh, in, cosFoldLimit)) {
            fan.lastBlock = in;
            break;
        }
        h = topo.twin(in);
    }
    return fan;
}

enum class Lookup { Inside, OutsideNearFirst, OutsideNearLast, Undefined };

// The angle frame of the tangent plane: zero along the fan's first edge.
struct TangentFrame {
    Vec3 r0, r90;
    double angleOf(const Vec3& w) const { return std::atan2(w.dot(r90), w.dot(r0)); }
};

// Fan edge i (edge to corner+1 of face i; for an open fan, edge m is the last face's edge to
// corner+2) projected into the tangent plane, or zero if it stands along the normal.
Vec3 projectedFanEdge(const PanelMesh& mesh, const Fan& fan, std::size_t i, const Vec3& normal) {
    const std::size_t m = fan.faces.size();
    const FanFace& ff = fan.faces[std::min(i, m - 1)];
    const int to = i < m ? ff.corner + 1 : ff.corner + 2;
    Vec3 e = cornerPosition(mesh, ff.face, to) - cornerPosition(mesh, ff.face, ff.corner);
    const double len = e.norm();
    e -= e.dot(normal) * normal;
    return e.norm() > 1e-9 * len ? e : Vec3(Vec3::Zero());
}

// Sets each face's sector start and returns where the last sector ends, or a negative value
// when no sector layout exists. The fan edges' own angles in the tangent plane are used when
// they wind around it in order (then a direction along an edge follows that edge); a closed
// fan that does not gets its corner angles scaled to 2π (the normalised angle space, always
// well defined).
double layOutSectors(const PanelMesh& mesh, Fan& fan, const Vec3& normal,
                     const TangentFrame& frame) {
    const std::size_t m = fan.faces.size();
    const std::size_t edges = fan.closed ? m : m + 1;
    bool monotone = true;
    double cumulative = 0.0, theta = 0.0, previous = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
        fan.faces[i].start = cumulative;
        theta += fan.faces[i].alpha;
        const Vec3 e = projectedFanEdge(mesh, fan, (i + 1) % edges, normal);
        const double psi = frame.angleOf(e);
        const double step = wrapAngle(psi - previous);
        monotone = monotone && !e.isZero() && step > 0.0 && step < std::numbers::pi;
        cumulative += step;
        previous = psi;
    }
    const bool wound =
        monotone && (fan.closed ? std::abs(cumulative - kTwoPi) <= 1e-6 : cumulative < kTwoPi);
    if (wound)
        return cumulative;
    if (!fan.closed || !(theta > 0.0))
        return -1.0;
    double s = 0.0;
    for (FanFace& ff : fan.faces) {
        ff.start = kTwoPi * s / theta;
        s += ff.alpha;
    }
    return kTwoPi;
}

// Locates the tangent direction among the fan's sectors: the sector and the angle from its
// first edge. An open fan covers only its own angle: a direction outside it leaves the smooth
// surface at once.
Lookup locateInFan(const PanelMesh& mesh, Fan& fan, const Vec3& tangent, const Vec3& normal,
                   std::size_t& sector, double& beta) {
    const Vec3 ref0 = projectedFanEdge(mesh, fan, 0, normal);
    if (ref0.isZero())
        return Lookup::Undefined;
    TangentFrame frame;
    frame.r0 = ref0.normalized();
    frame.r90 = normal.cross(frame.r0);
    const double total = layOutSectors(mesh, fan, normal, frame);
    if (total < 0.0)
        return Lookup::Undefined;
    double psi = wrapAngle(frame.angleOf(tangent));
    constexpr double kSlack = 1e-12;
    if (!fan.closed && psi > total + kSlack) {
        if (psi < kTwoPi - kSlack)
            return psi - total < kTwoPi - psi ? Lookup::OutsideNearLast : Lookup::OutsideNearFirst;
        psi = 0.0;
    }
    const std::size_t m = fan.faces.size();
    sector = m - 1;
    for (std::size_t j = 0; j + 1 < m; ++j)
        if (psi < fan.faces[j + 1].start) {
            sector = j;
            break;
        }
    const double end = sector + 1 < m ? fan.faces[sector + 1].start : total;
    const double width = end - fan.faces[sector].start;
    const double fraction =
        width > 0.0 ? std::clamp((psi - fan.faces[sector].start) / width, 0.0, 1.0) : 0.0;
    beta = fraction * fan.faces[sector].alpha;
    return Lookup::Inside;
}

// Fallback for a fan whose edges do not wind in order around the tangent plane: the face
// whose corner sector holds the direction projected onto its plane, preferring the face that
// holds most of the direction.
bool startInAnyFace(const PanelMesh& mesh, const Fan& fan, const Vec3& tangent, Continuation& out) {
    double bestScore = 1e-6;
    const FanFace* best = nullptr;
    double bestBeta = 0.0;
    for (const FanFace& ff : fan.faces) {
        if (!(mesh.faceArea(ff.face) > 0.0))
            continue;
        const Vec3& n = mesh.faceNormal(ff.face);
        const Vec3 dg = tangent - tangent.dot(n) * n;
        const double score = dg.norm();
        if (score <= bestScore)
            continue;
        const Vec3 p = cornerPosition(mesh, ff.face, ff.corner);
        const Vec3 e1 = cornerPosition(mesh, ff.face, ff.corner + 1) - p;
        const Vec3 e2 = cornerPosition(mesh, ff.face, ff.corner + 2) - p;
        const double slack = 1e-12 * score;
        if (n.dot(e1.cross(dg)) < -slack * e1.norm() || n.dot(dg.cross(e2)) < -slack * e2.norm())
            continue;
        bestScore = score;
        best = &ff;
        bestBeta = std::clamp(std::atan2(n.dot(e1.cross(dg)), e1.dot(dg)), 0.0, ff.alpha);
    }
    if (!best)
        return false;
    out.onSurface = true;
    out.state = leaveCorner(mesh, best->face, best->corner, bestBeta);
    return true;
}

} // namespace

double cornerAngle(const PanelMesh& mesh, std::int32_t f, int k) {
    const Vec3 p = cornerPosition(mesh, f, k);
    const Vec3 e1 = cornerPosition(mesh, f, k + 1) - p;
    const Vec3 e2 = cornerPosition(mesh, f, k + 2) - p;
    return std::atan2(e1.cross(e2).norm(), e1.dot(e2));
}

Vec3 directionFromCorner(const PanelMesh& mesh, std::int32_t f, int k, double beta) {
    Vec3 e1 = cornerPosition(mesh, f, k + 1) - cornerPosition(mesh, f, k);
    e1.normalize();
    const Vec3 perp = mesh.faceNormal(f).cross(e1);
    Vec3 d = std::cos(beta) * e1 + std::sin(beta) * perp;
    const double len = d.norm();
    return len > 0.0 ? Vec3(d / len) : e1;
}

Continuation passThroughVertex(const PanelMesh& mesh, std::int32_t face, int corner,
                               const Vec3& dir, double cosFoldLimit) {
    Continuation out;
    AngleCache angles;
    const FanScan scan = scanFan(mesh, face, corner, cosFoldLimit, &angles);
    if (!scan.closed) {
        out.blockingHalfedge = scan.blocking;
        return out;
    }
    // Where the walk came from, measured around the vertex from the first face's first edge;
    // the straightest continuation leaves half the total angle further on, so the angles on
    // its left and on its right are equal (θ/2 each), whether or not θ = 2π.
    const double phiIn = angleInCorner(mesh, face, corner, -dir, angles[0]);
    double phiOut = phiIn + 0.5 * scan.theta;
    if (phiOut >= scan.theta)
        phiOut -= scan.theta;
    const MeshTopology& topo = mesh.topology();
    std::int32_t h = 3 * face + corner;
    double start = 0.0;
    for (std::size_t n = 0; n < scan.count; ++n) {
        const std::int32_t f = MeshTopology::face(h);
        const int k = h % 3;
        const double alpha = n < kCachedAngles ? angles[n] : cornerAngle(mesh, f, k);
        if (phiOut < start + alpha || n + 1 == scan.count) {
            out.onSurface = true;
            out.state = leaveCorner(mesh, f, k, std::clamp(phiOut - start, 0.0, alpha));
            return out;
        }
        start += alpha;
        h = topo.twin(MeshTopology::prev(h));
    }
    return out; // unreachable: scan.count >= 1 for a closed fan
}

Continuation startAtVertex(const PanelMesh& mesh, std::int32_t face, int corner,
                           const Vec3& tangent, const Vec3& normal, double cosFoldLimit) {
    Continuation out;
    Fan fan = collectFan(mesh, face, corner, cosFoldLimit);
    std::size_t sector = 0;
    double beta = 0.0;
    switch (locateInFan(mesh, fan, tangent, normal, sector, beta)) {
    case Lookup::Inside:
        out.onSurface = true;
        out.state = leaveCorner(mesh, fan.faces[sector].face, fan.faces[sector].corner, beta);
        return out;
    case Lookup::OutsideNearFirst:
        out.blockingHalfedge = fan.firstBlock;
        return out;
    case Lookup::OutsideNearLast:
        out.blockingHalfedge = fan.lastBlock;
        return out;
    case Lookup::Undefined:
        break;
    }
    if (!startInAnyFace(mesh, fan, tangent, out))
        out.blockingHalfedge = fan.lastBlock >= 0 ? fan.lastBlock : fan.firstBlock;
    return out;
}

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

} // namespace geocover::geometry::detail
