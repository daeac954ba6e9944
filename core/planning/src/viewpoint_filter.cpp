#include "planning/viewpoint_filter.h"

#include "planning/cancel.h"
#include "planning/coverage_model.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <optional>

namespace geocover::planning {
namespace {

// Seeds a batch: their candidates run in parallel, what they see is merged after, so later
// batches skip the samples already seen before the occlusion test (the costly part).
constexpr std::size_t kBatch = 256;

std::vector<std::uint8_t> coverableSamples(const CoverageModel& model) {
    std::vector<std::uint8_t> coverable(model.sampleCount(), 0);
    tbb::parallel_for(
        tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(coverable.size()), 1024),
        [&](const auto& r) {
            for (std::uint32_t i = r.begin(); i != r.end(); ++i)
                coverable[i] = model.probeCoverable(i);
        });
    return coverable;
}

double areaOf(const CoverageModel& model, const std::vector<std::uint8_t>& mask) {
    double area = 0.0;
    model.maskedWeights(mask, area);
    return area;
}

} // namespace

double AdmissibleZone::restrictedTarget(double target) const {
    return coverableAreaMm2 > 0.0 ? target * admissibleAreaMm2 / coverableAreaMm2 : 1.0;
}

AdmissibleZone admissibleZone(const CoverageModel& model, const ViewpointFilter& admissible,
                              double spacingFraction, const std::function<bool()>& keepGoing) {
    const auto began = std::chrono::steady_clock::now();
    AdmissibleZone zone;
    const std::vector<std::uint8_t> coverable = coverableSamples(model);
    zone.coverableAreaMm2 = areaOf(model, coverable);
    if (!admissible) {
        zone.seen = coverable;
        zone.admissibleAreaMm2 = zone.coverableAreaMm2;
        return zone;
    }
    std::atomic<std::size_t> tried{0}, admitted{0};
    const ViewpointFilter counted = [&](const ViewpointPose& pose) {
        tried.fetch_add(1, std::memory_order_relaxed);
        const bool ok = admissible(pose);
        if (ok)
            admitted.fetch_add(1, std::memory_order_relaxed);
        return ok;
    };
    const CameraModel& camera = model.camera();
    const double spacing =
        spacingFraction * std::min(camera.footprintWidthMm(), camera.footprintHeightMm());
    const std::vector<std::uint32_t> seeds = model.thinnedSamples(coverable, spacing);
    zone.seen.assign(model.sampleCount(), 0);
    std::vector<std::uint8_t> open = coverable;
    std::vector<std::vector<std::uint32_t>> seenBy(kBatch);
    std::vector<std::optional<ViewpointPose>> poses(kBatch);
    for (std::size_t from = 0; from < seeds.size(); from += kBatch) {
        if (keepGoing && !keepGoing())
            throw Cancelled();
        const std::size_t count = std::min(kBatch, seeds.size() - from);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 4), [&](const auto& r) {
            for (std::size_t k = r.begin(); k != r.end(); ++k) {
                seenBy[k].clear();
                poses[k] = model.probePose(seeds[from + k], Vec3::UnitX(), counted);
                if (poses[k])
                    model.visibleSamples(*poses[k], seenBy[k], &open);
            }
        });
        for (std::size_t k = 0; k < count; ++k) {
            if (!seenBy[k].empty())
                zone.candidates.push_back({*poses[k], seeds[from + k]});
            for (const std::uint32_t i : seenBy[k]) {
                zone.seen[i] = 1;
                open[i] = 0;
            }
        }
    }
    zone.admissibleAreaMm2 = areaOf(model, zone.seen);
    zone.probesTried = tried.load();
    zone.probesAdmitted = admitted.load();
    zone.elapsedMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    return zone;
}

AdmissibleCoverage admissibleCoverage(const CoverageModel& model, const AdmissibleZone& zone,
                                      const std::vector<ViewpointPose>& poses) {
    const std::vector<std::uint32_t> views = model.viewCounts(poses);
    AdmissibleCoverage out;
    out.probesTried = zone.probesTried;
    out.probesAdmitted = zone.probesAdmitted;
    out.zoneMs = zone.elapsedMs;
    // As CoverageResult: what the plan sees counts as coverable (and admissible) too.
    for (std::uint32_t i = 0; i < views.size(); ++i) {
        const double w = model.sampleWeight(i);
        const bool covered = views[i] > 0;
        if (covered || model.probeCoverable(i))
            out.coverableAreaMm2 += w;
        if (covered || zone.seen[i])
            out.admissibleAreaMm2 += w;
        if (covered)
            out.coveredAreaMm2 += w;
        if (zone.seen[i]) {
            out.zoneAreaMm2 += w;
            if (covered)
                out.zoneCoveredAreaMm2 += w;
        }
    }
    return out;
}

} // namespace geocover::planning
