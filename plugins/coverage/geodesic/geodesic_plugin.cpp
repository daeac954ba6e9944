#include "geodesic_plugin.h"

#include "planning/auto_coverage.h"
#include "planning/camera_model.h"

#include <algorithm>

namespace geocover::plugins {
namespace {

// The grid nodes of one automatic set, as a plan set.
pluginapi::CoveragePlanSet gridSet(const planning::AutoSet& set, std::size_t index) {
    pluginapi::CoveragePlanSet out;
    out.name = QStringLiteral("auto %1").arg(index);
    out.nodes = set.insertion.nodes;
    out.startAngleDeg = set.start.angleDeg;
    out.stats = set.insertion.stats;
    return out;
}

} // namespace

pluginapi::ParameterSchema GeodesicCoveragePlugin::parameters() const {
    using namespace pluginapi::param;
    return {
        number("grid_pf", 0.0, 0.0, 10.0, "",
               QStringLiteral("Projection factor of the grids; 0: the one of 1.0, 0.95 and 0.9 "
                              "that needs fewest viewpoints")),
        whole("max_sets", 40, 1, 10000, QStringLiteral("Most grid sets to add")),
        flag("fill", true,
             QStringLiteral("Close what the grids leave with single viewpoints and prune; off: "
                            "the grids alone, as far as they go (the paper's method)")),
    };
}

pluginapi::CoveragePlan
GeodesicCoveragePlugin::plan(const pluginapi::CoverageRequest& request,
                             const pluginapi::ParameterValues& values) const {
    planning::AutoCoverageOptions options;
    options.insertion = request.insertion;
    const bool fill = values.value(QStringLiteral("fill")).toBool();
    // Without gap filling the grids go as far as they can: the target would stop them early.
    options.targetCoverage = fill ? request.targetCoverage : 1.0;
    options.maxSets = static_cast<std::size_t>(values.value(QStringLiteral("max_sets")).toInt());
    std::vector<double> gridPfs = planning::kCompleteCoverageGridPfs;
    if (const double pf = values.value(QStringLiteral("grid_pf")).toDouble(); pf > 0.0) {
        planning::CameraModel check = request.insertion.camera;
        check.projectionFactor = pf;
        check.validate(); // InputError for a pf the camera cannot use
        gridPfs = {pf};
    }
    const double target = request.targetCoverage;
    const auto progress = [&request, target](std::size_t, double coverage) {
        return !request.progress ||
               request.progress(std::clamp(coverage / target, 0.0, 1.0), coverage);
    };
    const planning::CompleteCoverageResult r = planning::completeCoverage(
        request.model, request.criterion, request.existing, options, gridPfs, progress);

    pluginapi::CoveragePlan plan;
    for (const planning::AutoSet& set : r.grids.sets)
        plan.sets.push_back(gridSet(set, plan.sets.size() + 1));
    std::size_t gridNodes = 0;
    for (const pluginapi::CoveragePlanSet& set : plan.sets)
        gridNodes += set.nodes.size();
    if (fill && !r.gapFill.empty()) {
        pluginapi::CoveragePlanSet gaps;
        gaps.name = QStringLiteral("gap fill");
        gaps.nodes = r.gapFill;
        gaps.grid = false;
        plan.sets.push_back(std::move(gaps));
    }
    plan.coverage = fill ? r.coverage : r.grids.coverage;
    plan.stopReason = QString::fromStdString(fill ? r.stopReason : r.grids.stopReason);
    plan.elapsedMs = r.elapsedMs;
    plan.gridPf = r.gridPf;
    plan.figures.insert(QStringLiteral("grid_pf"), r.gridPf);
    plan.figures.insert(QStringLiteral("grid_viewpoints"), static_cast<qlonglong>(gridNodes));
    plan.figures.insert(QStringLiteral("gap_fill_viewpoints"),
                        static_cast<qlonglong>(fill ? r.gapFill.size() : 0));
    return plan;
}

} // namespace geocover::plugins
