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
