#include "geometry/ray_caster.h"

#include "detail/quad_pairing.h"
#include "geometry/error.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <embree3/rtcore.h>
#include <limits>
#include <stdexcept>
#include <string>

namespace geocover::geometry {
namespace {

std::atomic<RayIndexLayout> g_defaultLayout{RayIndexOptions{}.layout};

} // namespace

RayIndexLayout defaultRayIndexLayout() {
    return g_defaultLayout.load(std::memory_order_relaxed);
}

void setDefaultRayIndexLayout(RayIndexLayout layout) {
    g_defaultLayout.store(layout, std::memory_order_relaxed);
}

namespace {

// One Embree device for the process (creating one spins up its thread pool), and one more for
// the 4-wide layout, which Embree takes from the device's configuration only.
RTCDevice newDevice(const char* config) {
    RTCDevice d = rtcNewDevice(config);
    if (!d)
        throw std::runtime_error("Embree could not create a device");
    return d;
}

RTCDevice deviceFor(RayIndexLayout layout) {
    if (layout == RayIndexLayout::Bvh4) {
        static RTCDevice bvh4 = newDevice("verbose=0,tri_accel=bvh4.triangle4v");
        return bvh4;
    }
    static RTCDevice device = newDevice("verbose=0");
    return device;
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection §5.1.5), in double;
// returns the barycentric weights (u, v) of b and c.
Eigen::Vector2d closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return {0, 0};
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return {1, 0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double t = d1 / (d1 - d3);
        return {t, 0};
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return {0, 1};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double t = d2 / (d2 - d6);
        return {0, t};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {1 - t, t};
    }
    const double denom = va + vb + vc;
    if (!(std::abs(denom) > 0))
        return {0, 0};
    return {vb / denom, vc / denom};
}

// Embree asserts, and so aborts the process (Debian builds it with assertions on), on a ray
// whose origin has a component beyond its FLT_LARGE or whose range is NaN; such a ray cannot be
// traced in single precision at all, so it hits nothing. Checked in double, before the
// conversion to float (out of float's range, that conversion is undefined).
constexpr double kEmbreeLarge = 1.844e18;

bool embreeCanTrace(const Vec3& origin, double tMin, double tMax) {
    return origin.cwiseAbs().maxCoeff() <= kEmbreeLarge && !std::isnan(tMin) && !std::isnan(tMax);
}

/// Lane k of a packet: the ray from o (relative to the scene's origin) along the unit dir, over
/// [tnear, tfar] in millimetres.
void setLane(RTCRay16& rays, std::size_t k, const Vec3& o, const Vec3& dir, double tnear,
             double tfar) {
    rays.org_x[k] = static_cast<float>(o.x());
    rays.org_y[k] = static_cast<float>(o.y());
    rays.org_z[k] = static_cast<float>(o.z());
    rays.dir_x[k] = static_cast<float>(dir.x());
    rays.dir_y[k] = static_cast<float>(dir.y());
    rays.dir_z[k] = static_cast<float>(dir.z());
    rays.tnear[k] = static_cast<float>(tnear);
    rays.tfar[k] = static_cast<float>(tfar);
    rays.mask[k] = 0xFFFFFFFFu;
}

/// Occlusion of `count` rays, 16 a packet, marked coherent (a viewpoint's rays start close
/// together and meet at its camera): laneFor(i, rays, k) puts ray i in lane k, or returns false
/// for a ray that cannot be traced, which is then reported free. blocked[i] = 1 where something
/// lies on ray i.
template <typename LaneFor>
void occludedInPackets(RTCScene scene, std::size_t count, std::uint8_t* blocked,
                       LaneFor&& laneFor) {
    constexpr std::size_t kLanes = 16;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (std::size_t begin = 0; begin < count; begin += kLanes) {
        const std::size_t lanes = std::min(kLanes, count - begin);
        alignas(64) int valid[kLanes] = {};
        RTCRay16 rays{};
        for (std::size_t k = 0; k < lanes; ++k)
            valid[k] = laneFor(begin + k, rays, k) ? -1 : 0;
        rtcOccluded16(valid, scene, &context, &rays);
        for (std::size_t k = 0; k < lanes; ++k)
            blocked[begin + k] =
                valid[k] && rays.tfar[k] == -std::numeric_limits<float>::infinity() ? 1 : 0;
    }
}

// The ray o + t·dir (dir unit) against a face in double (Möller–Trumbore): the weights u, v of
// its 2nd and 3rd corner, unclamped, and t; and what tells how far the crossing lies from the
// triangle's edges in its plane (weight × altitude is the signed distance from the opposite
// edge's line), kept squared so that an interior hit, nearly every one, takes no square root.
struct FaceCrossing {
    bool solved = false; // false for a ray in the face's plane
    bool valid = false;  // solved, and the face is not degenerate: the fields below hold
    double u = 0.0, v = 0.0, t = 0.0;
    double weights[3] = {0, 0, 0};   // of each corner
    double twiceArea2 = 0.0;         // |e1 × e2|²
    double opposite2[3] = {0, 0, 0}; // squared length of the edge opposite each corner

    // Inside, farther than `margin` from every edge.
    bool insideBy(double margin) const {
        for (int k = 0; k < 3; ++k)
            if (!(weights[k] > 0.0) ||
                !(weights[k] * weights[k] * twiceArea2 > margin * margin * opposite2[k]))
                return false;
        return true;
    }
    bool inside() const { return weights[0] >= 0.0 && weights[1] >= 0.0 && weights[2] >= 0.0; }
    // Inside, or within `margin` of each edge's line outside it: necessary for lying within
    // `margin` of the face, not sufficient (beyond a sharp corner the two lines' strips overlap
    // far out: along a needle face's axis, margin / sin(angle / 2) away).
    bool within(double margin) const {
        for (int k = 0; k < 3; ++k)
            if (weights[k] < 0.0 &&
                !(weights[k] * weights[k] * twiceArea2 <= margin * margin * opposite2[k]))
                return false;
        return true;
    }
};

FaceCrossing crossFace(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& o,
                       const Vec3& dir) {
    FaceCrossing x;
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 pvec = dir.cross(e2);
    const double det = e1.dot(pvec);
    if (!(std::abs(det) > 1e-300))
        return x;
    const Vec3 tvec = o - a;
    x.u = tvec.dot(pvec) / det;
    const Vec3 qvec = tvec.cross(e1);
    x.v = dir.dot(qvec) / det;
    x.t = e2.dot(qvec) / det;
    x.solved = std::isfinite(x.t);
    x.twiceArea2 = e1.cross(e2).squaredNorm();
    if (!x.solved || !(x.twiceArea2 > 0.0))
        return x;
    x.weights[0] = 1.0 - x.u - x.v;
    x.weights[1] = x.u;
    x.weights[2] = x.v;
    x.opposite2[0] = (c - b).squaredNorm();
    x.opposite2[1] = e2.squaredNorm();
    x.opposite2[2] = e1.squaredNorm();
    x.valid = true;
    return x;
}

// Calls visit(face) for each face of Embree's primitive primID: the face itself, or the one or
// two faces of a quad.
template <typename Visit>
void forFacesOf(const detail::QuadPairing* quads, unsigned primID, Visit&& visit) {
    visit(static_cast<std::int32_t>(primID));
    if (quads && quads->paired(primID))
        visit(static_cast<std::int32_t>(primID) + 1);
}

struct TieCandidates {
    const detail::QuadPairing* quads;
    std::vector<std::int32_t> faces;
};

bool collectCandidate(RTCPointQueryFunctionArguments* args) {
    auto* candidates = static_cast<TieCandidates*>(args->userPtr);
    forFacesOf(candidates->quads, args->primID,
               [&](std::int32_t f) { candidates->faces.push_back(f); });
    return false; // the query's radius stays
}

} // namespace

struct RayCaster::Impl {
    const TriangleMesh* mesh = nullptr;
    Vec3 origin = Vec3::Zero(); // Embree sees positions relative to this, for float precision
    double extent = 0.0;        // the largest coordinate Embree sees, in millimetres
    std::unique_ptr<const detail::QuadPairing> quads; // Embree's primitives, in the Quads layout
    RTCScene scene = nullptr;

    Vec3 corner(std::int32_t f, int k) const { return mesh->positions[mesh->triangles[f][k]]; }

    FaceCrossing cross(std::int32_t f, const Vec3& o, const Vec3& dir) const {
        return crossFace(corner(f, 0), corner(f, 1), corner(f, 2), o, dir);
    }

    double distanceToFace(std::int32_t f, const Vec3& p) const {
        const Vec3 a = corner(f, 0), b = corner(f, 1), c = corner(f, 2);
        const Eigen::Vector2d uv = closestOnTriangle(p, a, b, c);
        return (a + uv[0] * (b - a) + uv[1] * (c - a) - p).norm();
    }

    // How far Embree's single-precision answer may be from the exact one (mm): a few of float's
    // units of the largest coordinate in the sum (ray origin, distance, the scene). Embree's
    // watertight test settles a ray within about one unit of an edge by the order it visits the
    // faces; this tolerance keeps those rays, whatever the tree, inside the tie rule.
    double tolerance(const Vec3& o, double t) const {
        return 16.0 * FLT_EPSILON * ((o - origin).cwiseAbs().maxCoeff() + std::abs(t) + extent);
    }

    struct Settled {
        std::int32_t face;
        FaceCrossing crossing; // the ray against that face
    };
    Settled settleTie(const Vec3& o, const Vec3& dir, std::int32_t face, double t, double tNear,
                      double tFar) const;

    // Exact ray–plane distance of the hit triangle in double (x, the ray against hit.face from
    // o along dir): Embree's float answer is only good to ~1e-7 of the scene size.
    bool refine(const FaceCrossing& x, const Vec3& o, const Vec3& dir, RayHit& hit) const {
        if (!x.solved)
            return false;
        const Vec3 a = corner(hit.face, 0), b = corner(hit.face, 1), c = corner(hit.face, 2);
        hit.distance = x.t;
        // A crossing outside its face only by rounding is clamped into it. A tie's winner may
        // lie up to the tolerance beyond its boundary, where clamping u then v is no projection
        // (on a needle it moved the point along the whole face, tens of millimetres): there the
        // face's point closest to the crossing is taken.
        hit.u = std::clamp(x.u, 0.0, 1.0);
        hit.v = std::clamp(x.v, 0.0, 1.0 - hit.u);
        const Vec3 crossing = o + x.t * dir;
        if ((a + hit.u * (b - a) + hit.v * (c - a) - crossing).norm() > tolerance(o, x.t)) {
            const Eigen::Vector2d uv = closestOnTriangle(crossing, a, b, c);
            hit.u = uv[0];
            hit.v = uv[1];
        }
        hit.point = a + hit.u * (b - a) + hit.v * (c - a);
        return true;
    }
};

// The tie rule: Embree hit `face` at t. When the exact crossing lies within the tolerance of the
// face's boundary, every face that the ray meets within the tolerance at that distance (found by
// a point query around the crossing, so soups and non-manifold fans count too) is a candidate,
// and the lowest face number wins: the answer no longer depends on which of them Embree's
// traversal happened to reach first.
RayCaster::Impl::Settled RayCaster::Impl::settleTie(const Vec3& o, const Vec3& dir,
                                                    std::int32_t face, double t, double tNear,
                                                    double tFar) const {
    const FaceCrossing hit = cross(face, o, dir);
    if (hit.solved)
        t = hit.t;
    const double tol = tolerance(o, t);
    if (hit.valid && hit.insideBy(tol))
        return {face, hit}; // well inside its face: no other face meets the ray there
    const Vec3 at = o + t * dir - origin;
    RTCPointQuery query{};
    query.x = static_cast<float>(at.x());
    query.y = static_cast<float>(at.y());
    query.z = static_cast<float>(at.z());
    query.radius = static_cast<float>(4.0 * tol);
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    TieCandidates candidates{quads.get(), {}};
    rtcPointQuery(scene, &query, &context, collectCandidate, &candidates);
    Settled best{face, hit};
    bool found = false;
    for (const std::int32_t f : candidates.faces) {
        if (found && f >= best.face)
            continue;
        const FaceCrossing x = f == face ? hit : cross(f, o, dir);
        if (x.valid && x.within(tol) && std::abs(x.t - t) <= 2.0 * tol && x.t >= tNear &&
            x.t <= tFar && (x.inside() || distanceToFace(f, o + x.t * dir) <= tol)) {
            best = {f, x};
            found = true;
        }
    }
    return best;
}

RayCaster::RayCaster(const TriangleMesh& mesh, RayIndexOptions options)
    : m_impl(std::make_unique<Impl>()) {
    m_impl->mesh = &mesh;
    m_impl->origin = boundingBox(mesh).center();
    RTCDevice device = deviceFor(options.layout);
    const bool quads = options.layout == RayIndexLayout::Quads;
    if (quads)
        m_impl->quads = std::make_unique<const detail::QuadPairing>(mesh);
    RTCGeometry geometry =
        rtcNewGeometry(device, quads ? RTC_GEOMETRY_TYPE_QUAD : RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size() + (quads ? 1 : 0)));
    if (!vertices) {
        rtcReleaseGeometry(geometry);
        throw std::runtime_error("Embree could not allocate the ray index");
    }
    float extent = 0.0f;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            vertices[3 * i + k] = static_cast<float>(mesh.positions[i][k] - m_impl->origin[k]);
            extent = std::max(extent, std::abs(vertices[3 * i + k]));
        }
    m_impl->extent = extent;
    if (quads) // the NaN corner of every second half's slot (QuadPairing::unusedVertex)
        std::fill_n(vertices + 3 * mesh.positions.size(), 3,
                    std::numeric_limits<float>::quiet_NaN());
    // Embree reads the triangles where they are (non-negative int32 triples are UINT3):
    // 12 bytes a triangle less than a copy, at the price the mesh already pays, outliving us.
    // The quads are our own array, 16 bytes a face (a slot each), kept as long as the scene.
    static_assert(sizeof(Triangle) == 3 * sizeof(unsigned));
    static_assert(sizeof(detail::Quad) == 4 * sizeof(unsigned));
    if (quads)
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                   m_impl->quads->quads().data(), 0, sizeof(detail::Quad),
                                   m_impl->quads->slotCount());
    else
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   mesh.triangles.data(), 0, sizeof(Triangle),
                                   mesh.triangles.size());
    // Embree builds a geometry's tree by its Morton builder only in a dynamic scene (two-level)
    // whose geometry and scene both ask for the low quality; otherwise it is the SAH build.
    if (options.layout == RayIndexLayout::Morton)
        rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_LOW);
    rtcCommitGeometry(geometry);
    m_impl->scene = rtcNewScene(device);
    // Robust mode: a ray through a shared edge or vertex must hit one of the faces there, or a
    // footprint on a structured mesh shows false misses and occlusion rays slip through.
    int flags = RTC_SCENE_FLAG_ROBUST;
    if (options.layout == RayIndexLayout::Compact)
        flags |= RTC_SCENE_FLAG_COMPACT;
    if (options.layout == RayIndexLayout::Morton)
        flags |= RTC_SCENE_FLAG_DYNAMIC;
    rtcSetSceneBuildQuality(m_impl->scene, options.layout == RayIndexLayout::Morton
                                               ? RTC_BUILD_QUALITY_LOW
                                               : RTC_BUILD_QUALITY_HIGH);
    rtcSetSceneFlags(m_impl->scene, static_cast<RTCSceneFlags>(flags));
    rtcAttachGeometry(m_impl->scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(m_impl->scene);
    // Embree reports a failed build (out of memory, say) only through the device's error code,
    // leaving an empty scene that every ray misses: say so instead of answering "not seen".
    if (const RTCError error = rtcGetDeviceError(device); error != RTC_ERROR_NONE) {
        rtcReleaseScene(m_impl->scene);
        m_impl->scene = nullptr;
        throw std::runtime_error("Embree could not build the ray index (error " +
                                 std::to_string(static_cast<int>(error)) + ")");
    }
}

RayCaster::~RayCaster() {
    if (m_impl && m_impl->scene)
        rtcReleaseScene(m_impl->scene);
}

std::optional<RayHit> RayCaster::intersect(const Vec3& origin, const Vec3& direction, double tMax,
                                           double tMin) const {
    const double len = direction.norm();
    if (!(len > 0.0) || !origin.allFinite() || !direction.allFinite())
        return std::nullopt;
    const Vec3 dir = direction / len;
    const Vec3 o = origin - m_impl->origin;
    if (!embreeCanTrace(o, tMin, tMax))
        return std::nullopt;
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(o.x());
    rh.ray.org_y = static_cast<float>(o.y());
    rh.ray.org_z = static_cast<float>(o.z());
    rh.ray.dir_x = static_cast<float>(dir.x());
    rh.ray.dir_y = static_cast<float>(dir.y());
    rh.ray.dir_z = static_cast<float>(dir.z());
    const double tNear = std::max(0.0, tMin * len);
    const double tFar = tMax * len;
    rh.ray.tnear = static_cast<float>(tNear);
    rh.ray.tfar =
        std::isfinite(tMax) ? static_cast<float>(tFar) : std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect1(m_impl->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        return std::nullopt;
    // A quad's hit is on one of its two faces, told apart by (u, v); on the diagonal either
    // one, whose tie the rule settles like any shared edge's.
    const detail::QuadPairing* quads = m_impl->quads.get();
    const std::int32_t embreeFace = quads ? quads->faceAt(rh.hit.primID, rh.hit.u, rh.hit.v)
                                          : static_cast<std::int32_t>(rh.hit.primID);
    const Impl::Settled settled =
        m_impl->settleTie(origin, dir, embreeFace, rh.ray.tfar, tNear, tFar);
    RayHit hit;
    hit.face = settled.face;
    if (!m_impl->refine(settled.crossing, origin, dir, hit)) {
        // A ray in the plane of the face Embree hit, and no other face meeting it there: that
        // face, with Embree's own weights.
        const std::array<float, 2> uv =
            quads ? quads->faceWeights(*m_impl->mesh, rh.hit.primID, rh.hit.u, rh.hit.v)
                  : std::array<float, 2>{rh.hit.u, rh.hit.v};
        hit.u = uv[0];
        hit.v = uv[1];
        hit.distance = rh.ray.tfar;
        hit.point = origin + hit.distance * dir;
    }
    hit.distance /= len; // in units of the caller's direction vector
    return hit;
}

bool RayCaster::occluded(const Vec3& origin, const Vec3& direction, double tMax,
                         double tMin) const {
    const double len = direction.norm();
    if (!(len > 0.0) || !origin.allFinite() || !direction.allFinite())
        return false;
    const Vec3 dir = direction / len;
    const Vec3 o = origin - m_impl->origin;
    if (!embreeCanTrace(o, tMin, tMax))
        return false;
    RTCRay ray{};
    ray.org_x = static_cast<float>(o.x());
    ray.org_y = static_cast<float>(o.y());
    ray.org_z = static_cast<float>(o.z());
    ray.dir_x = static_cast<float>(dir.x());
    ray.dir_y = static_cast<float>(dir.y());
    ray.dir_z = static_cast<float>(dir.z());
    ray.tnear = static_cast<float>(std::max(0.0, tMin * len));
    ray.tfar = static_cast<float>(tMax * len);
    ray.mask = 0xFFFFFFFFu;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcOccluded1(m_impl->scene, &context, &ray);
    return ray.tfar == -std::numeric_limits<float>::infinity();
}

void RayCaster::occluded(const Segment* segments, std::size_t count, std::uint8_t* blocked) const {
    occludedInPackets(m_impl->scene, count, blocked,
                      [&](std::size_t i, RTCRay16& rays, std::size_t k) {
                          // Each lane's ray made exactly as occluded() makes its one.
                          const Segment& seg = segments[i];
                          const double len = seg.direction.norm();
                          if (!(len > 0.0) || !seg.origin.allFinite() || !seg.direction.allFinite())
                              return false;
                          const Vec3 dir = seg.direction / len;
                          const Vec3 o = seg.origin - m_impl->origin;
                          if (!embreeCanTrace(o, seg.tMin, seg.tMax))
                              return false;
                          setLane(rays, k, o, dir, std::max(0.0, seg.tMin * len), seg.tMax * len);
                          return true;
                      });
}

void RayCaster::occludedTowards(const Vec3* points, const std::uint32_t* indices, std::size_t count,
                                const Vec3& target, double offset, std::uint8_t* blocked) const {
    occludedInPackets(m_impl->scene, count, blocked,
                      [&](std::size_t i, RTCRay16& rays, std::size_t k) {
                          // The arithmetic of occluded(Segment*) for {p, target − p, 1, offset /
                          // len}.
                          const Vec3& p = points[indices[i]];
                          const Vec3 direction = target - p;
                          const double len = direction.norm();
                          if (!(len > 0.0) || !p.allFinite() || !direction.allFinite())
                              return false;
                          const double tMin = offset / len;
                          const Vec3 dir = direction / len;
                          const Vec3 o = p - m_impl->origin;
                          if (!embreeCanTrace(o, tMin, 1.0))
                              return false;
                          setLane(rays, k, o, dir, std::max(0.0, tMin * len), 1.0 * len);
                          return true;
                      });
}

namespace {

struct PointQueryState {
    const TriangleMesh* mesh;
    const detail::QuadPairing* quads;
    Vec3 query;
    ClosestPoint best;
    double bestDistance2;
};

// Face f as a candidate closest point: true when it is the best so far.
bool considerClosest(PointQueryState* state, std::int32_t f) {
    const Triangle& t = state->mesh->triangles[f];
    const Vec3& a = state->mesh->positions[t[0]];
    const Vec3& b = state->mesh->positions[t[1]];
    const Vec3& c = state->mesh->positions[t[2]];
    const Eigen::Vector2d uv = closestOnTriangle(state->query, a, b, c);
    const Vec3 p = a + uv[0] * (b - a) + uv[1] * (c - a);
    const double d2 = (p - state->query).squaredNorm();
    // Equally close faces (a vertex or edge nearest): the lowest face number, whatever order
    // the tree hands them over in.
    if (d2 > state->bestDistance2 || (d2 == state->bestDistance2 && f > state->best.face))
        return false;
    state->bestDistance2 = d2;
    state->best.face = f;
    state->best.u = uv[0];
    state->best.v = uv[1];
    state->best.point = p;
    return true;
}

bool closestPointCallback(RTCPointQueryFunctionArguments* args) {
    auto* state = static_cast<PointQueryState*>(args->userPtr);
    bool better = false;
    forFacesOf(state->quads, args->primID,
               [&](std::int32_t f) { better = considerClosest(state, f) || better; });
    if (better) // shrink the search radius (slightly padded for Embree's float bounds)
        args->query->radius =
            static_cast<float>(std::sqrt(state->bestDistance2) * (1.0 + 1e-6) + 1e-6);
    return better;
}

} // namespace

ClosestPoint RayCaster::closestPoint(const Vec3& p) const {
    PointQueryState state{
        m_impl->mesh, m_impl->quads.get(), p, {}, std::numeric_limits<double>::infinity()};
    if (!p.allFinite() || m_impl->mesh->triangles.empty())
        throw InputError("closest point query with a non-finite point or on an empty mesh");
    const Vec3 q = p - m_impl->origin;
    RTCPointQuery query{};
    query.x = static_cast<float>(q.x());
    query.y = static_cast<float>(q.y());
    query.z = static_cast<float>(q.z());
    query.time = 0.0f;
    query.radius = std::numeric_limits<float>::infinity();
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(m_impl->scene, &query, &context, closestPointCallback, &state);
    state.best.distance = std::sqrt(state.bestDistance2);
    return state.best;
}

} // namespace geocover::geometry
