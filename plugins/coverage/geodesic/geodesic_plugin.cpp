#include "geodesic_plugin.h"

#include "geometry/error.h"
#include "planning/auto_coverage.h"
#include "planning/camera_model.h"
#include "planning/gap_filling.h"

#include <algorithm>
#include <optional>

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

// Progress of a stage that reports coverage, as the fraction of the target reached.
std::function<bool(std::size_t, double)>
coverageProgress(const pluginapi::CoverageRequest& request) {
    const double target = request.targetCoverage;
    return [&request, target](std::size_t, double coverage) {
        return !request.progress ||
               request.progress(std::clamp(coverage / target, 0.0, 1.0), coverage);
    };
}

// With the request's filter, the admissible zone (computed once) that every stage is told
// about, and the target as a share of it.
struct Restriction {
    std::optional<planning::AdmissibleZone> zone;
    double target = 1.0;

    Restriction(const pluginapi::CoverageRequest& request)
        : target(request.targetCoverage) {
        if (!request.admissible)
            return;
        zone = planning::admissibleZone(request.model, request.admissible, 0.25, [&request] {
            return !request.progress || request.progress(0.0, -1.0);
        });
        target = zone->restrictedTarget(request.targetCoverage);
    }
    const planning::AdmissibleZone* zonePtr() const { return zone ? &*zone : nullptr; }
    // The plan's figures against the zone (existing viewpoints and the plan's together).
    void report(const pluginapi::CoverageRequest& request, pluginapi::CoveragePlan& plan) const {
        if (!zone)
            return;
        plan.admissible =
            planning::admissibleCoverage(request.model, *zone, plan.poses(request.existing));
    }
};

// The paper's method: grids from automatic starts at one spacing, as far as they go (the
// target would stop them early; every grid is kept, however small).
pluginapi::CoveragePlan gridsOnly(const pluginapi::CoverageRequest& request,
                                  planning::AutoCoverageOptions options, double pf,
                                  const Restriction& restriction) {
    options.insertion.camera.projectionFactor = pf;
    options.targetCoverage = 1.0;
    const planning::AutoCoverageResult r = planning::autoCover(
        request.model, request.criterion, request.existing, options, coverageProgress(request));
    pluginapi::CoveragePlan plan;
    std::size_t gridNodes = 0;
    for (const planning::AutoSet& set : r.sets) {
        plan.sets.push_back(gridSet(set, plan.sets.size() + 1));
        gridNodes += set.insertion.nodes.size();
    }
    plan.coverage = r.coverage;
    plan.stopReason = QString::fromStdString(r.stopReason);
    plan.elapsedMs = r.elapsedMs;
    plan.gridPf = pf;
    restriction.report(request, plan);
    plan.figures.insert(QStringLiteral("grid_pf"), pf);
    plan.figures.insert(QStringLiteral("grid_viewpoints"), static_cast<qlonglong>(gridNodes));
    plan.figures.insert(QStringLiteral("gap_fill_viewpoints"), 0);
    return plan;
}

// Gap filling alone: single viewpoints into what the existing plan leaves (no pruning: the
// saved sets are the engineer's and stay).
pluginapi::CoveragePlan gapFillOnly(const pluginapi::CoverageRequest& request, bool fill) {
    if (!fill)
        throw InputError("geodesic: grids=false and fill=false leave nothing to plan");
    const Restriction restriction(request);
    planning::GapFillOptions options;
    options.targetCoverage = restriction.target;
    options.admissible = request.admissible;
    options.zone = restriction.zonePtr();
    planning::GapFillResult r =
        planning::fillGaps(request.model, request.existing, options, coverageProgress(request));
    pluginapi::CoveragePlan plan;
    if (!r.nodes.empty()) {
        pluginapi::CoveragePlanSet gaps;
        gaps.name = QStringLiteral("gap fill");
        gaps.nodes = std::move(r.nodes);
        gaps.grid = false;
        plan.sets.push_back(std::move(gaps));
    }
    plan.coverage = std::move(r.coverage);
    plan.stopReason = QString::fromStdString(r.stopReason);
    plan.elapsedMs = r.elapsedMs;
    plan.figures.insert(QStringLiteral("grid_viewpoints"), 0);
    plan.figures.insert(QStringLiteral("gap_fill_viewpoints"),
                        static_cast<qlonglong>(plan.viewpoints()));
    restriction.report(request, plan);
    return plan;
}

} // namespace

pluginapi::ParameterSchema GeodesicCoveragePlugin::parameters() const {
    using namespace pluginapi::param;
    return {
        number("grid_pf", 0.0, 0.0, 10.0, "",
               QStringLiteral("Projection factor of the grids; 0: the one of 1.0, 0.95, 0.9 and "
                              "1.02 that needs fewest viewpoints")),
        whole("max_sets", 40, 1, 10000, QStringLiteral("Most grid sets to add")),
        flag(document::kGeodesicFillParameter, true,
             QStringLiteral("Close what the grids leave with single viewpoints and prune; off: "
                            "the grids alone, as far as they go (the paper's method)")),
        flag(document::kGeodesicGridsParameter, true,
             QStringLiteral("Grow new grids; off: only gap filling over the saved viewpoints "
                            "(Plan > Fill Gaps)")),
    };
}

pluginapi::CoveragePlan
GeodesicCoveragePlugin::plan(const pluginapi::CoverageRequest& request,
                             const pluginapi::ParameterValues& values) const {
    const bool fill = values.value(QLatin1String(document::kGeodesicFillParameter)).toBool();
    if (!values.value(QLatin1String(document::kGeodesicGridsParameter)).toBool())
        return gapFillOnly(request, fill);
    planning::AutoCoverageOptions options;
    options.insertion = request.insertion;
    const Restriction restriction(request);
    options.targetCoverage = restriction.target;
    options.admissible = request.admissible;
    options.zone = restriction.zonePtr();
    options.maxSets = static_cast<std::size_t>(values.value(QStringLiteral("max_sets")).toInt());
    std::vector<double> gridPfs = planning::kCompleteCoverageGridPfs;
    if (const double pf = values.value(QStringLiteral("grid_pf")).toDouble(); pf > 0.0) {
        planning::CameraModel check = request.insertion.camera;
        check.projectionFactor = pf;
        check.validate(); // InputError for a pf the camera cannot use
        gridPfs = {pf};
    }
    if (!fill)
        return gridsOnly(request, options,
                         gridPfs.size() == 1 ? gridPfs.front()
                                             : request.insertion.camera.projectionFactor,
                         restriction);
    const planning::CompleteCoverageResult r =
        planning::completeCoverage(request.model, request.criterion, request.existing, options,
                                   gridPfs, coverageProgress(request));

    pluginapi::CoveragePlan plan;
    for (const planning::AutoSet& set : r.grids.sets)
        plan.sets.push_back(gridSet(set, plan.sets.size() + 1));
    std::size_t gridNodes = 0;
    for (const pluginapi::CoveragePlanSet& set : plan.sets)
        gridNodes += set.nodes.size();
    if (!r.gapFill.empty()) {
        pluginapi::CoveragePlanSet gaps;
        gaps.name = QStringLiteral("gap fill");
        gaps.nodes = r.gapFill;
        gaps.grid = false;
        plan.sets.push_back(std::move(gaps));
    }
    plan.coverage = r.coverage;
    plan.stopReason = QString::fromStdString(r.stopReason);
    plan.elapsedMs = r.elapsedMs;
    plan.gridPf = r.gridPf;
    plan.figures.insert(QStringLiteral("grid_pf"), r.gridPf);
    plan.figures.insert(QStringLiteral("grid_viewpoints"), static_cast<qlonglong>(gridNodes));
    plan.figures.insert(QStringLiteral("gap_fill_viewpoints"),
                        static_cast<qlonglong>(r.gapFill.size()));
    restriction.report(request, plan);
    return plan;
}

} // namespace geocover::plugins
