#include "report/viewing_statistics.h"

#include "geometry/panel_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace geocover::report {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

void add(Distribution& d, double value, double area) {
    const auto bins = static_cast<double>(d.areaMm2.size());
    const double k = std::clamp(std::floor((value - d.lo) / d.step), 0.0, bins - 1.0);
    d.areaMm2[static_cast<std::size_t>(k)] += area;
}

// The camera whose image centre is closest (in normalised image coordinates) to the point among
// those framing it within the depth band; -1 when none does.
int centralCamera(const geometry::Vec3& p, const std::vector<planning::ViewpointPose>& poses,
                  double tanHalfH, double tanHalfV, double depthLo, double depthHi) {
    int best = -1;
    double bestOffset = 2.0;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const geometry::Vec3 d = p - poses[k].position;
        const double depth = d.dot(poses[k].axis);
        if (depth < depthLo || depth > depthHi)
            continue;
        const double x = d.dot(poses[k].right) / (depth * tanHalfH);
        const double y = d.dot(poses[k].up) / (depth * tanHalfV);
        const double offset = std::max(std::abs(x), std::abs(y));
        if (offset <= 1.0 && offset < bestOffset) {
            bestOffset = offset;
            best = static_cast<int>(k);
        }
    }
    return best;
}

} // namespace

ViewingStatistics viewingStatistics(const geometry::PanelMesh& mesh,
                                    const planning::CoverageResult& coverage,
                                    const std::vector<planning::ViewpointPose>& viewpoints,
                                    const planning::CameraModel& camera,
                                    const planning::CoverageOptions& options) {
    ViewingStatistics s;
    s.incidenceDeg = {0.0, 5.0, std::vector<double>(18, 0.0)};
    const double d0 = camera.standoffMm;
    const double lo = d0 * (1.0 - options.depthTolerance), hi = d0 * (1.0 + options.depthTolerance);
    s.standoffMm = {lo, std::max(hi - lo, 1e-9) / 10.0, std::vector<double>(10, 0.0)};
    const double tanHalfH = std::tan(camera.hfovDeg() / kDeg / 2.0);
    const double tanHalfV = std::tan(camera.vfovDeg / kDeg / 2.0);
    const double side = options.flipOuterSide ? -1.0 : 1.0;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        if (f >= coverage.faceViewCount.size() || coverage.faceViewCount[f] == 0 ||
            (f < coverage.faceInZone.size() && !coverage.faceInZone[f]))
            continue;
        const auto face = static_cast<std::int32_t>(f);
        const geometry::Triangle& t = mesh.triangle(face);
        const geometry::Vec3 c =
            (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
        const int k = centralCamera(c, viewpoints, tanHalfH, tanHalfV, lo, hi);
        if (k < 0)
            continue;
        const planning::ViewpointPose& pose = viewpoints[static_cast<std::size_t>(k)];
        const geometry::Vec3 toCamera = (pose.position - c).normalized();
        const double cosine = std::clamp(side * mesh.faceNormal(face).dot(toCamera), -1.0, 1.0);
        const double area = mesh.faceArea(face) * coverage.faceCoverage[f];
        add(s.incidenceDeg, std::acos(std::abs(cosine)) * kDeg, area);
        add(s.standoffMm, (c - pose.position).dot(pose.axis), area);
    }
    return s;
}

} // namespace geocover::report
