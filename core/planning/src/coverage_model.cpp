#include "planning/coverage_model.h"

#include "camera_frame.h"
#include "coverage_occlusion_free.h"
#include "coverage_regions.h"
#include "coverage_samples.h"
#include "geometry/error.h"
#include "geometry/huge_page_allocator.h"
#include "geometry/large_buffer.h"
#include "geometry/panel_mesh.h"
#include "geometry/prefetch.h"
#include "geometry/ray_caster.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <set>
#include <string>
#include <tuple>

namespace geocover::planning {
namespace detail {

struct Frustum {
    ViewpointPose pose;
    double tanH = 0.0, tanV = 0.0, zMin = 0.0, zMax = 0.0;
};

// A probe direction as weights of (n, u, v), u and v spanning the tangent plane.
struct ProbeDirection {
    double n = 1.0, u = 0.0, v = 0.0;
};

// The probe set: the normal, then 15°, 30° and 45° tilts in eight azimuths (docs/design.md).
std::array<ProbeDirection, 25> makeProbes() {
    std::array<ProbeDirection, 25> probes{};
    std::size_t k = 1;
    for (const double tiltDeg : {15.0, 30.0, 45.0})
        for (int a = 0; a < 8; ++a) {
            const double tilt = tiltDeg * std::numbers::pi / 180.0;
            const double azimuth = a * std::numbers::pi / 4.0;
            probes[k++] = {std::cos(tilt), std::sin(tilt) * std::cos(azimuth),
                           std::sin(tilt) * std::sin(azimuth)};
        }
    return probes;
}

const std::array<ProbeDirection, 25> kProbes = makeProbes();

enum ProbeState : std::uint8_t { kUnknown = 0, kCoverable = 1, kUncoverable = 2 };

struct CoverageModelData {
    const geometry::PanelMesh* mesh = nullptr;
    CameraModel camera;
    CoverageOptions options;
    CoverageSamples samples;
    FieldOfView fov;
    double cosMax = 0.5;
    double side = 1.0; ///< −1 when the inspected side is opposite to the face normals
    const geometry::RayCaster* rays = nullptr; ///< null: no occlusion tests
    /// The same for the rays from the samples: also null when the panel is proved to hide no
    /// sample from an admissible camera (coverage_occlusion_free.h).
    const geometry::RayCaster* sampleRays = nullptr;
    double offsetMm = 0.0;                     ///< occlusion rays start this far from the surface
    double zoneArea = 0.0;
    mutable geometry::LargeVector<std::uint8_t> probe; ///< ProbeState per sample, settled lazily

    Vec3 normal(std::uint32_t i) const { return side * mesh->faceNormal(samples.face[i]); }
    double weight(std::uint32_t i) const {
        const std::int32_t f = samples.face[i];
        return shareOf(mesh->faceArea(f), samples.sampleCount(f));
    }
    /// value / n; a division by one is exact, so a fine tessellation's one sample a face (the
    /// common case at a million faces) skips the division and gets the same bits.
    static double shareOf(double value, std::uint32_t n) { return n == 1 ? value : value / n; }
    bool free(const Vec3& point, const Vec3& toCamera, const geometry::RayCaster* by) const {
        if (!by)
            return true;
        return !by->occluded(point, toCamera, 1.0, offsetMm / toCamera.norm());
    }
    Frustum frustum(const ViewpointPose& pose) const {
        return {orthonormalFrame(pose, "coverage viewpoint"), fov.tanH, fov.tanV,
                camera.standoffMm * (1.0 - options.depthTolerance),
                camera.standoffMm * (1.0 + options.depthTolerance)};
    }
};

} // namespace detail

namespace {

using detail::CoverageModelData;
using detail::Frustum;

// Above this many candidates one viewpoint's occlusion rays are themselves shared out.
constexpr std::size_t kParallelRays = 8192;
// The histogram's last bucket collects this many views and more.
constexpr std::size_t kMaxOverlapBucket = 15;

void requireRange(double value, double lo, double hi, bool openLo, const char* name) {
    const bool ok = std::isfinite(value) && (openLo ? value > lo : value >= lo) && value <= hi;
    if (!ok)
        throw InputError(std::string("coverage option '") + name + "' = " + std::to_string(value) +
                         " must be in " + (openLo ? "(" : "[") + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
}

void validate(const CoverageOptions& o) {
    requireRange(o.maxIncidenceDeg, 0.0, 90.0, true, "maxIncidenceDeg");
    requireRange(o.depthTolerance, 0.0, 0.99, false, "depthTolerance");
    requireRange(o.sampleSpacingMm, 0.0, 1e9, false, "sampleSpacingMm");
}

// The box around the part of the frustum inside the depth band.
void frustumBox(const Frustum& f, Vec3& lo, Vec3& hi) {
    lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const double z : {f.zMin, f.zMax})
        for (const double sx : {-1.0, 1.0})
            for (const double sy : {-1.0, 1.0}) {
                const Vec3 p = f.pose.position + z * (f.pose.axis + sx * f.tanH * f.pose.right +
                                                      sy * f.tanV * f.pose.up);
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
}

// The frustum's six planes: its box alone holds several times the samples it sees (a tilted
// view's box spans much empty space), and the cells wholly outside need no per-sample test.
detail::CellCuller frustumCuller(const Frustum& f, double cell) {
    const ViewpointPose& p = f.pose;
    detail::CellCuller c;
    const std::array<Vec3, 6> normals{p.axis,
                                      -p.axis,
                                      f.tanH * p.axis - p.right,
                                      f.tanH * p.axis + p.right,
                                      f.tanV * p.axis - p.up,
                                      f.tanV * p.axis + p.up};
    const std::array<double, 6> depth{-f.zMin, f.zMax, 0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < 6; ++k) {
        c.normal[k] = normals[k];
        c.offset[k] = depth[k] - normals[k].dot(p.position);
    }
    c.planes = 6;
    c.slack = 1e-6 * (cell + f.zMax + p.position.cwiseAbs().maxCoeff());
    return c;
}

// How many samples ahead the scan asks for a face normal: a cell's samples come from a few runs
// of faces far apart in the mesh's order, and the normal was a cache miss per new run.
constexpr std::uint32_t kNormalAhead = 16;

// Samples inside the frustum and the depth band, at an acceptable incidence, in index order.
void gatherCandidates(const CoverageModelData& d, const Frustum& f,
                      const std::vector<std::uint8_t>* only, std::vector<std::uint32_t>& out) {
    Vec3 lo, hi;
    frustumBox(f, lo, hi);
    const ViewpointPose& p = f.pose;
    const detail::CoverageSamples& s = d.samples;
    const detail::CellCuller culler = frustumCuller(f, s.cell);
    detail::forEachRunInRegion(s, lo, hi, culler, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i) {
            if (i + kNormalAhead < end)
                geometry::prefetchLine(&d.mesh->faceNormal(s.face[i + kNormalAhead]));
            if (only && !(*only)[i])
                continue;
            const Vec3 v = s.point[i] - p.position;
            const double z = v.dot(p.axis);
            if (z < f.zMin || z > f.zMax || !(z > 0.0))
                continue;
            if (std::abs(v.dot(p.right)) > z * f.tanH || std::abs(v.dot(p.up)) > z * f.tanV)
                continue;
            // cos(incidence) · distance, with the direction to the camera being −v.
            double facing = -d.normal(i).dot(v);
            if (d.options.bothSides)
                facing = std::abs(facing);
            if (!(facing > 0.0) || facing < d.cosMax * v.norm())
                continue;
            out.push_back(i);
        }
    });
}

// For each entry, in order, whether its ray to the camera is free (d.free, traced in packets:
// the rays of one frustum start close together and meet at the camera, the coherent case).
template <class OnFree>
void forEachUnoccluded(const CoverageModelData& d, const Frustum& f, const std::uint32_t* entries,
                       std::size_t count, OnFree&& onFree) {
    if (!d.sampleRays) {
        for (std::size_t k = 0; k < count; ++k)
            onFree(entries[k]);
        return;
    }
    constexpr std::size_t kChunk = 256;
    std::array<std::uint8_t, kChunk> blocked;
    for (std::size_t begin = 0; begin < count; begin += kChunk) {
        const std::size_t n = std::min(kChunk, count - begin);
        // The segments {point, camera − point, 1, offset / |camera − point|}, set up once each.
        d.sampleRays->occludedTowards(d.samples.point.data(), entries + begin, n, f.pose.position,
                                      d.offsetMm, blocked.data());
        for (std::size_t k = 0; k < n; ++k)
            if (!blocked[k])
                onFree(entries[begin + k]);
    }
}

void countUnoccluded(const CoverageModelData& d, const Frustum& f, const std::uint32_t* entries,
                     std::size_t count, std::vector<std::uint32_t>& views) {
    forEachUnoccluded(d, f, entries, count, [&](std::uint32_t i) {
        std::atomic_ref<std::uint32_t>(views[i]).fetch_add(1, std::memory_order_relaxed);
    });
}

void countViewpoint(const CoverageModelData& d, const Frustum& f,
                    std::vector<std::uint32_t>& views) {
    std::vector<std::uint32_t> candidates;
    gatherCandidates(d, f, nullptr, candidates);
    if (candidates.size() <= kParallelRays) {
        countUnoccluded(d, f, candidates.data(), candidates.size(), views);
        return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), 2048),
                      [&](const auto& r) {
                          countUnoccluded(d, f, candidates.data() + r.begin(), r.size(), views);
                      });
}

// A tangent basis (u, v) of n, fixed by n alone so the probe set is deterministic.
void tangentBasis(const Vec3& n, Vec3& u, Vec3& v) {
    const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    u = (helper - helper.dot(n) * n).normalized();
    v = n.cross(u);
}

// The first probe direction at point p with normal n whose ray to the camera is free (traced
// by `rays`), or −1; the directions before `first` are known to be blocked.
int firstFreeProbe(const CoverageModelData& d, const geometry::RayCaster* rays, const Vec3& p,
                   const Vec3& n, std::size_t first = 0) {
    Vec3 u, v;
    tangentBasis(n, u, v);
    for (std::size_t k = first; k < detail::kProbes.size(); ++k) {
        const detail::ProbeDirection& pr = detail::kProbes[k];
        const Vec3 dir = pr.n * n + pr.u * u + pr.v * v;
        if (d.free(p, d.camera.standoffMm * dir, rays))
            return static_cast<int>(k);
    }
    return -1;
}

int firstFreeProbe(const CoverageModelData& d, std::uint32_t i) {
    return firstFreeProbe(d, d.sampleRays, d.samples.point[i], d.normal(i));
}

Vec3 probeDirection(const Vec3& n, int k) {
    Vec3 u, v;
    tangentBasis(n, u, v);
    const detail::ProbeDirection& pr = detail::kProbes[static_cast<std::size_t>(k)];
    return pr.n * n + pr.u * u + pr.v * v;
}

std::uint8_t settleProbe(const CoverageModelData& d, std::uint32_t i) {
    std::atomic_ref<std::uint8_t> state(d.probe[i]);
    std::uint8_t s = state.load(std::memory_order_relaxed);
    if (s == detail::kUnknown) {
        s = firstFreeProbe(d, i) >= 0 ? detail::kCoverable : detail::kUncoverable;
        state.store(s, std::memory_order_relaxed);
    }
    return s;
}

// Whether no ray from a sample to an admissible camera or probe pose can be blocked. Such a ray
// from p (inspected-side normal n) ends at the camera and starts offsetMm along it, and each of
// its points q rises above p's face plane at least as steeply as c = min(cos of the incidence
// limit (gatherCandidates), cos 45° (the probes)): (q − p)·n ≥ c·|q − p|, |q − p| ≥ offsetMm.
// When every mesh point x rises less steeply, (x − p)·n ≤ (c/2)·|x − p|, then, the height
// being 1-Lipschitz, |q − x| ≥ c·|q − p| / (2 + c) ≥ c·offsetMm / (2 + c): every ray clears the
// whole mesh by that much, as it clears the sample's own face (in the plane) by c·offsetMm on
// every traced ray today. Asking for at least a tenth of the offset keeps that margin ten times
// Embree's float rounding (~1e-7 of the scene against 1e-5 of its diagonal), so skipping these
// rays changes no answer.
bool samplesCannotBeHidden(const CoverageModelData& d) {
    const double c = std::min(d.cosMax, std::cos(45.0 * std::numbers::pi / 180.0));
    if (c / (2.0 + c) < 0.1)
        return false;
    return detail::steepestRiseAboveFacePlanes(*d.mesh, d.side) <= 0.5 * c;
}

} // namespace

ViewpointPose aimedPose(const Vec3& p, const Vec3& dir, double distance, const Vec3& right) {
    ViewpointPose pose;
    pose.axis = -dir.normalized();
    pose.position = p - distance * pose.axis;
    Vec3 r = right - right.dot(pose.axis) * pose.axis;
    if (!(r.norm() > 1e-9)) {
        Vec3 u, v;
        tangentBasis(pose.axis, u, v);
        r = u;
    }
    pose.right = r.normalized();
    pose.up = pose.right.cross(pose.axis);
    return pose;
}

CoverageModel::CoverageModel(const geometry::PanelMesh& mesh, const CameraModel& camera,
                             const CoverageOptions& options,
                             const std::function<bool(double)>& keepGoing)
    : m_data(std::make_unique<detail::CoverageModelData>()) {
    validate(options);
    camera.validate();
    CoverageModelData& d = *m_data;
    d.mesh = &mesh;
    d.camera = camera;
    d.options = options;
    d.fov = detail::fieldOfView(camera);
    d.cosMax = std::cos(options.maxIncidenceDeg * std::numbers::pi / 180.0);
    d.side = options.flipOuterSide ? -1.0 : 1.0;
    if (keepGoing && !keepGoing(0.0))
        throw Cancelled();
    const double spacing =
        options.sampleSpacingMm > 0.0
            ? options.sampleSpacingMm
            : std::min(camera.footprintWidthMm(), camera.footprintHeightMm()) / 8.0;
    // Cells about half the narrow side of the far footprint: a frustum box spans a few cells.
    const double cell =
        camera.standoffMm * (1.0 + options.depthTolerance) * std::min(d.fov.tanH, d.fov.tanV);
    d.samples = detail::buildCoverageSamples(mesh, spacing, cell, options.faceMask);
    // Built here, not lazily inside a task: a task waiting on another's one-time build can be
    // handed that very build's work by the scheduler and deadlock.
    if (options.checkOcclusion && d.samples.size() > 0)
        d.rays = &mesh.rayCaster();
    // Past Embree's single-precision rounding (~1e-7 of the scene) even at grazing rays.
    d.offsetMm = 1e-5 * std::max(mesh.bounds().diagonal(), 1e-3);
    d.sampleRays = d.rays;
    if (d.rays && !options.bothSides && samplesCannotBeHidden(d))
        d.sampleRays = nullptr;
    // With no sample ray to trace every probe is free: each sample is settled coverable here
    // (what settleProbe would find), and classifyUncovered has nothing left to do.
    d.probe.assign(d.samples.size(), d.sampleRays ? detail::kUnknown : detail::kCoverable);
    d.zoneArea = d.samples.zoneArea;
}

CoverageModel::~CoverageModel() = default;

const geometry::PanelMesh& CoverageModel::mesh() const {
    return *m_data->mesh;
}
const CameraModel& CoverageModel::camera() const {
    return m_data->camera;
}
const CoverageOptions& CoverageModel::options() const {
    return m_data->options;
}
std::size_t CoverageModel::sampleCount() const {
    return m_data->samples.size();
}
const Vec3& CoverageModel::samplePoint(std::uint32_t i) const {
    return m_data->samples.point[i];
}
std::int32_t CoverageModel::sampleFace(std::uint32_t i) const {
    return m_data->samples.face[i];
}
Vec3 CoverageModel::sampleNormal(std::uint32_t i) const {
    return m_data->normal(i);
}
double CoverageModel::sampleWeight(std::uint32_t i) const {
    return m_data->weight(i);
}
double CoverageModel::zoneAreaMm2() const {
    return m_data->zoneArea;
}
bool CoverageModel::occlusionFree() const {
    return m_data->rays && !m_data->sampleRays;
}

std::vector<double> CoverageModel::maskedWeights(const std::vector<std::uint8_t>& mask,
                                                 double& total) const {
    std::vector<double> weight(m_data->samples.size(), 0.0);
    total = 0.0;
    for (std::uint32_t i = 0; i < mask.size() && i < weight.size(); ++i)
        if (mask[i]) {
            weight[i] = m_data->weight(i);
            total += weight[i];
        }
    return weight;
}

std::vector<std::uint32_t> CoverageModel::thinnedSamples(const std::vector<std::uint8_t>& mask,
                                                         double spacing) const {
    std::set<std::tuple<std::int64_t, std::int64_t, std::int64_t>> taken;
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < mask.size(); ++i) {
        if (!mask[i])
            continue;
        const Vec3& p = m_data->samples.point[i];
        if (taken
                .emplace(static_cast<std::int64_t>(std::floor(p.x() / spacing)),
                         static_cast<std::int64_t>(std::floor(p.y() / spacing)),
                         static_cast<std::int64_t>(std::floor(p.z() / spacing)))
                .second)
            out.push_back(i);
    }
    return out;
}

void CoverageModel::visibleSamples(const ViewpointPose& pose, std::vector<std::uint32_t>& out,
                                   const std::vector<std::uint8_t>* only) const {
    const CoverageModelData& d = *m_data;
    const Frustum f = d.frustum(pose);
    std::vector<std::uint32_t> candidates;
    gatherCandidates(d, f, only, candidates);
    out.clear();
    forEachUnoccluded(d, f, candidates.data(), candidates.size(),
                      [&](std::uint32_t i) { out.push_back(i); });
}

std::vector<std::uint32_t>
CoverageModel::viewCounts(const std::vector<ViewpointPose>& poses,
                          const std::function<bool(double)>& keepGoing) const {
    const CoverageModelData& d = *m_data;
    std::vector<Frustum> frusta;
    frusta.reserve(poses.size());
    for (std::size_t v = 0; v < poses.size(); ++v) {
        Frustum f = d.frustum(ViewpointPose{}); // shape only; the pose is checked below
        f.pose = detail::orthonormalFrame(poses[v], "coverage viewpoint " + std::to_string(v));
        frusta.push_back(f);
    }
    std::vector<std::uint32_t> views;
    geometry::assignLarge(views, d.samples.size(), 0u);
    const std::size_t n = frusta.size();
    const std::size_t batch =
        keepGoing ? std::max<std::size_t>(8, n / 50) : std::max<std::size_t>(n, 1);
    for (std::size_t begin = 0; begin < n; begin += batch) {
        if (keepGoing && !keepGoing(static_cast<double>(begin) / static_cast<double>(n)))
            throw Cancelled();
        const std::size_t end = std::min(n, begin + batch);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 1), [&](const auto& r) {
            for (std::size_t v = r.begin(); v != r.end(); ++v)
                countViewpoint(d, frusta[v], views);
        });
    }
    return views;
}

bool CoverageModel::probeCoverable(std::uint32_t i) const {
    return settleProbe(*m_data, i) == detail::kCoverable;
}

std::optional<ViewpointPose> CoverageModel::probePose(std::uint32_t i, const Vec3& right,
                                                      const ViewpointFilter& admissible) const {
    return poseAt(m_data->samples.point[i], m_data->normal(i), right, admissible);
}

std::optional<ViewpointPose> CoverageModel::poseAt(const Vec3& p, const Vec3& n, const Vec3& right,
                                                   const ViewpointFilter& admissible) const {
    const CoverageModelData& d = *m_data;
    if (!admissible) {
        const int k = firstFreeProbe(d, d.rays, p, n);
        if (k < 0)
            return std::nullopt;
        return aimedPose(p, probeDirection(n, k), d.camera.standoffMm, right);
    }
    Vec3 u, v;
    tangentBasis(n, u, v);
    for (const detail::ProbeDirection& pr : detail::kProbes) {
        const Vec3 dir = pr.n * n + pr.u * u + pr.v * v;
        if (!d.free(p, d.camera.standoffMm * dir, d.rays))
            continue;
        const ViewpointPose pose = aimedPose(p, dir, d.camera.standoffMm, right);
        if (admissible(pose))
            return pose;
    }
    return std::nullopt;
}

void CoverageModel::classifyUncovered(const std::vector<std::uint32_t>& views) const {
    const CoverageModelData& d = *m_data;
    if (!d.sampleRays) // every probe is free: each sample was settled coverable at the start
        return;
    const auto n = static_cast<std::uint32_t>(d.samples.size());
    // The normal probe of the unsettled samples traced in packets (neighbouring samples in grid
    // order, near-parallel rays): it is the one free for most samples. The segments are made
    // exactly as firstFreeProbe makes that probe's, so the answers are the same; a blocked
    // sample tries the other probes one by one as before.
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, n, 4096), [&](const auto& r) {
        constexpr std::size_t kChunk = 256;
        std::array<std::uint32_t, kChunk> todo;
        std::array<geometry::Segment, kChunk> segments;
        std::array<std::uint8_t, kChunk> blocked;
        std::size_t count = 0;
        const auto flush = [&] {
            d.sampleRays->occluded(segments.data(), count, blocked.data());
            for (std::size_t k = 0; k < count; ++k) {
                const std::uint32_t i = todo[k];
                const bool free = !blocked[k] || firstFreeProbe(d, d.sampleRays, d.samples.point[i],
                                                                d.normal(i), 1) >= 0;
                std::atomic_ref<std::uint8_t>(d.probe[i])
                    .store(free ? detail::kCoverable : detail::kUncoverable,
                           std::memory_order_relaxed);
            }
            count = 0;
        };
        for (std::uint32_t i = r.begin(); i != r.end(); ++i) {
            if (views[i] != 0 ||
                std::atomic_ref<std::uint8_t>(d.probe[i]).load(std::memory_order_relaxed) !=
                    detail::kUnknown)
                continue;
            const Vec3& p = d.samples.point[i];
            const Vec3 toCamera = d.camera.standoffMm * probeDirection(d.normal(i), 0);
            todo[count] = i;
            segments[count] = {p, toCamera, 1.0, d.offsetMm / toCamera.norm()};
            if (++count == kChunk)
                flush();
        }
        if (count > 0)
            flush();
    });
}

namespace {

// A face's samples: how many are seen, how many are hidden from every probe, the most views.
struct FaceViews {
    std::uint32_t seen = 0, hidden = 0, most = 0;
};

/// Per face cut into several samples, each sample's views in subTriangle order (the order the
/// samples were made in, kept by CoverageSamples::indexInFace).
std::vector<FaceSampleHeat> sampleHeat(const CoverageModelData& d,
                                       const std::vector<std::uint32_t>& views) {
    const geometry::PanelMesh& mesh = *d.mesh;
    std::vector<FaceSampleHeat> heat;
    if (d.samples.mostInFace <= 1) // a fine tessellation has one sample a face: nothing to do
        return heat;
    geometry::LargeVector<std::int32_t> slot;
    slot.assign(mesh.faceCount(), -1);
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto face = static_cast<std::int32_t>(f);
        const std::uint32_t n = d.samples.sampleCount(face);
        if (n <= 1)
            continue;
        slot[f] = static_cast<std::int32_t>(heat.size());
        const auto k = static_cast<std::int32_t>(std::lround(std::sqrt(double(n))));
        heat.push_back({face, k, std::vector<std::uint16_t>(n, 0)});
    }
    for (std::uint32_t i = 0; i < d.samples.size(); ++i) {
        const std::int32_t f = d.samples.face[i];
        if (slot[f] < 0)
            continue;
        const std::uint32_t v = views[i];
        heat[static_cast<std::size_t>(slot[f])].views[d.samples.indexInFace[i]] =
            v == 0 && d.probe[i] == detail::kUncoverable
                ? kUncoverableViews
                : static_cast<std::uint16_t>(std::min<std::uint32_t>(v, kUncoverableViews - 1));
    }
    return heat;
}

} // namespace

CoverageResult CoverageModel::summarize(const std::vector<std::uint32_t>& views) const {
    const CoverageModelData& d = *m_data;
    if (views.size() != d.samples.size())
        throw InputError("coverage: " + std::to_string(views.size()) + " view counts for " +
                         std::to_string(d.samples.size()) + " samples");
    classifyUncovered(views);
    const geometry::PanelMesh& mesh = *d.mesh;
    const std::size_t faces = mesh.faceCount();
    // Megabytes of fresh memory on a large panel, written once: on huge pages. One record a
    // face, as the samples visit their faces in grid order: one cache line, not three.
    geometry::LargeVector<FaceViews> perFace;
    perFace.assign(faces, FaceViews{});
    std::vector<double> histogram(kMaxOverlapBucket + 1, 0.0);
    double overlapArea = 0.0;
    std::uint32_t hiddenSamples = 0;
    for (std::uint32_t i = 0; i < d.samples.size(); ++i) {
        const std::int32_t f = d.samples.face[i];
        const std::uint32_t v = views[i];
        const double weight = d.weight(i);
        const bool isHidden = v == 0 && d.probe[i] == detail::kUncoverable;
        FaceViews& face = perFace[f];
        face.seen += v > 0;
        face.hidden += isHidden;
        hiddenSamples += isHidden;
        face.most = std::max(face.most, v);
        histogram[std::min<std::size_t>(v, kMaxOverlapBucket)] += weight;
        overlapArea += weight * v;
    }
    CoverageResult r;
    r.samples = d.samples.size();
    geometry::assignLarge(r.faceCoverage, faces, 0.0f);
    geometry::assignLarge(r.faceUncoverable, faces, 0.0f);
    geometry::assignLarge(r.faceViewCount, faces, std::uint16_t{0});
    geometry::assignLarge(r.faceInZone, faces, std::uint8_t{0});
    geometry::LargeVector<float> missing;
    missing.assign(faces, 0.0f);
    std::uint32_t maxViews = 0;
    double uncoverableArea = 0.0;
    for (std::size_t f = 0; f < faces; ++f) {
        const auto face = static_cast<std::int32_t>(f);
        const std::uint32_t n = d.samples.sampleCount(face);
        if (n == 0)
            continue;
        const double area = mesh.faceArea(face);
        const FaceViews& c = perFace[f];
        r.faceInZone[f] = 1;
        r.areaMm2 += area;
        r.coveredAreaMm2 += CoverageModelData::shareOf(area * c.seen, n);
        uncoverableArea += CoverageModelData::shareOf(area * c.hidden, n);
        r.faceCoverage[f] = static_cast<float>(CoverageModelData::shareOf(c.seen, n));
        r.faceUncoverable[f] = static_cast<float>(CoverageModelData::shareOf(c.hidden, n));
        missing[f] = static_cast<float>(CoverageModelData::shareOf(n - c.seen - c.hidden, n));
        r.faceViewCount[f] = static_cast<std::uint16_t>(std::min<std::uint32_t>(c.most, 65535));
        maxViews = std::max(maxViews, c.most);
    }
    r.coverage = r.areaMm2 > 0.0 ? r.coveredAreaMm2 / r.areaMm2 : 0.0;
    r.coverableAreaMm2 = std::max(0.0, r.areaMm2 - uncoverableArea);
    r.coverableCoverage = r.coverableAreaMm2 > 0.0
                              ? std::min(1.0, r.coveredAreaMm2 / r.coverableAreaMm2)
                              : (r.areaMm2 > 0.0 ? 0.0 : 1.0);
    r.meanOverlap = r.coveredAreaMm2 > 0.0 ? overlapArea / r.coveredAreaMm2 : 0.0;
    // The buckets above the most views seen are empty.
    histogram.resize(std::clamp<std::size_t>(maxViews, 1, kMaxOverlapBucket) + 1);
    r.overlapHistogramMm2 = std::move(histogram);
    r.sampleHeat = sampleHeat(d, views);
    r.uncovered = detail::findUncoveredRegions(mesh, missing, d.options.faceMask);
    if (hiddenSamples > 0) // else no face is uncoverable, and no patch: skip the pass
        r.uncoverable = detail::findUncoveredRegions(mesh, r.faceUncoverable, d.options.faceMask);
    return r;
}

} // namespace geocover::planning
