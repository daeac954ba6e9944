#pragma once

#include "planning/coverage.h"
#include "planning/viewpoint_filter.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::planning {

namespace detail {
struct CoverageModelData;
}

/// The area samples of a panel's inspection zone with everything needed to ask, for any camera
/// pose, which samples it sees admissibly — built once and queried many times (evaluation,
/// automatic coverage, gap filling, the optimiser). Queries are const and thread-safe.
///
/// Coverable (docs/design.md, "Inspection zone and coverable area"): a zone sample is coverable
/// when one pose of the probe set sees it — the normal pose and poses tilted 15°, 30° and 45° in
/// eight azimuths, all aimed at the sample from the stand-off distance. Only the occlusion ray
/// can fail for a probe (centre of the image, depth d0, incidence ≤ 45° < the limit), so a
/// sample is uncoverable exactly when the panel itself hides it from every probe direction.
class CoverageModel {
public:
    /// Throws InputError for options or camera out of range, Cancelled when keepGoing says so.
    CoverageModel(const geometry::PanelMesh& mesh, const CameraModel& camera,
                  const CoverageOptions& options = {},
                  const std::function<bool(double)>& keepGoing = {});
    ~CoverageModel();
    CoverageModel(const CoverageModel&) = delete;
    CoverageModel& operator=(const CoverageModel&) = delete;

    const geometry::PanelMesh& mesh() const;
    const CameraModel& camera() const;
    const CoverageOptions& options() const;

    std::size_t sampleCount() const;
    const Vec3& samplePoint(std::uint32_t i) const;
    std::int32_t sampleFace(std::uint32_t i) const;
    /// The face normal on the inspected side (flipped with options().flipOuterSide).
    Vec3 sampleNormal(std::uint32_t i) const;
    /// The area a sample stands for (its face's area over the face's sample count).
    double sampleWeight(std::uint32_t i) const;
    /// Total area of the zone (the sampled faces).
    double zoneAreaMm2() const;
    /// True when occlusion is checked but no sample can be hidden from an admissible camera or
    /// probe pose: the panel is proved a concave height field over a convex outline on the
    /// inspected side (a convex panel), so the samples' occlusion rays are not traced.
    bool occlusionFree() const;
    /// Per sample its weight where `mask` is set, 0 elsewhere; `total` gets their sum.
    std::vector<double> maskedWeights(const std::vector<std::uint8_t>& mask, double& total) const;
    /// The samples set in `mask` thinned to about one per cube of the given size, ascending.
    std::vector<std::uint32_t> thinnedSamples(const std::vector<std::uint8_t>& mask,
                                              double spacing) const;

    /// The samples `pose` sees admissibly (frustum, depth band, incidence, occlusion), ascending.
    /// With `only`, samples whose entry is 0 are skipped before the (costly) occlusion test.
    void visibleSamples(const ViewpointPose& pose, std::vector<std::uint32_t>& out,
                        const std::vector<std::uint8_t>* only = nullptr) const;
    /// For each sample, how many of the poses see it. keepGoing(progress) as in evaluateCoverage.
    std::vector<std::uint32_t> viewCounts(const std::vector<ViewpointPose>& poses,
                                          const std::function<bool(double)>& keepGoing = {}) const;

    /// Whether a probe pose sees sample i (computed once per sample, then cached).
    bool probeCoverable(std::uint32_t i) const;
    /// The first probe pose (normal first, then by tilt and azimuth) that sees sample i, rolled
    /// so that its image right is as close as possible to `right`; nothing when none does. With
    /// `admissible`, the first such pose it admits.
    std::optional<ViewpointPose> probePose(std::uint32_t i, const Vec3& right,
                                           const ViewpointFilter& admissible = {}) const;
    /// The same for any surface point p with normal n on the inspected side.
    std::optional<ViewpointPose> poseAt(const Vec3& p, const Vec3& n, const Vec3& right,
                                        const ViewpointFilter& admissible = {}) const;
    /// Settles probeCoverable for every sample with a zero view count (in parallel).
    void classifyUncovered(const std::vector<std::uint32_t>& views) const;

    /// The coverage figures of a view count per sample (see CoverageResult): covered and
    /// coverable areas, overlap, per-face values, uncovered and uncoverable regions.
    CoverageResult summarize(const std::vector<std::uint32_t>& views) const;

private:
    std::unique_ptr<detail::CoverageModelData> m_data;
};

/// A pose looking at p along −dir from distance d, its image right as near to `right` as the
/// axis allows (any perpendicular when `right` is along the axis).
ViewpointPose aimedPose(const Vec3& p, const Vec3& dir, double distance, const Vec3& right);

} // namespace geocover::planning
