#include "planning/coverage.h"

#include "planning/coverage_model.h"

#include <algorithm>
#include <cmath>

namespace geocover::planning {

CoverageResult evaluateCoverage(const geometry::PanelMesh& mesh,
                                const std::vector<ViewpointPose>& viewpoints,
                                const CameraModel& camera, const CoverageOptions& options,
                                const std::function<bool(double progress)>& keepGoing) {
    const CoverageModel model(mesh, camera, options, keepGoing);
    return evaluateCoverage(model, viewpoints, keepGoing);
}

CoverageResult evaluateCoverage(const CoverageModel& model,
                                const std::vector<ViewpointPose>& viewpoints,
                                const std::function<bool(double progress)>& keepGoing) {
    CoverageResult result = model.summarize(model.viewCounts(viewpoints, keepGoing));
    result.viewpoints = viewpoints.size();
    return result;
}

HeatClass heatClassOf(std::uint16_t viewCount) {
    switch (viewCount) {
    case 0:
        return HeatClass::Uncovered;
    case 1:
        return HeatClass::Once;
    case 2:
        return HeatClass::Twice;
    case kUncoverableViews:
        return HeatClass::Uncoverable;
    default:
        return HeatClass::ThreeOrMore;
    }
}

std::array<std::uint8_t, 3> heatmapColour(HeatClass heatClass) {
    switch (heatClass) {
    case HeatClass::OutsideZone:
        return {150, 150, 150};
    case HeatClass::Uncoverable:
        return {130, 60, 200};
    case HeatClass::Uncovered:
        return {225, 35, 35};
    case HeatClass::Once:
        return {140, 215, 90};
    case HeatClass::Twice:
        return {30, 150, 70};
    case HeatClass::ThreeOrMore:
        break;
    }
    return {30, 80, 200};
}

std::array<std::uint8_t, 3> heatmapColour(std::uint16_t viewCount) {
    return heatmapColour(heatClassOf(viewCount));
}

std::array<std::array<double, 2>, 3> subTriangle(std::int32_t k, std::int32_t index) {
    // Row i holds 2(k − i) − 1 sub-triangles and starts at 2ki − i² (the samples' order).
    std::int32_t i = 0;
    while (i + 1 < k && 2 * k * (i + 1) - (i + 1) * (i + 1) <= index)
        ++i;
    const std::int32_t rest = index - (2 * k * i - i * i);
    const std::int32_t j = rest / 2;
    const double inv = 1.0 / k;
    const double a = i * inv, b = j * inv;
    if (rest % 2 == 0) // upright
        return {{{a, b}, {a + inv, b}, {a, b + inv}}};
    return {{{a + inv, b}, {a + inv, b + inv}, {a, b + inv}}};
}

std::int32_t subTriangleAt(std::int32_t k, double s, double t) {
    const double ks = k * s, kt = k * t;
    const bool down = (ks - std::floor(ks)) + (kt - std::floor(kt)) > 1.0;
    const auto row = std::clamp<std::int32_t>(static_cast<std::int32_t>(std::floor(ks)), 0, k - 1);
    const auto col =
        std::clamp<std::int32_t>(static_cast<std::int32_t>(std::floor(kt)), 0, k - 1 - row);
    const bool upsideDown = down && row + col + 1 < k; // the last of a row is upright
    return 2 * k * row - row * row + 2 * col + (upsideDown ? 1 : 0);
}

std::vector<HeatClass> heatClasses(const CoverageResult& result,
                                   const std::vector<std::uint8_t>& faceMask) {
    std::vector<HeatClass> classes(result.faceViewCount.size(), HeatClass::OutsideZone);
    const std::vector<std::uint8_t>& zone = faceMask.empty() ? result.faceInZone : faceMask;
    for (std::size_t f = 0; f < classes.size(); ++f) {
        if (!zone.empty() && (f >= zone.size() || !zone[f]))
            continue;
        if (result.faceViewCount[f] == 0 && f < result.faceUncoverable.size() &&
            result.faceUncoverable[f] > 0.5f)
            classes[f] = HeatClass::Uncoverable;
        else
            classes[f] = heatClassOf(result.faceViewCount[f]);
    }
    return classes;
}

} // namespace geocover::planning
