#include "optimise_plugin.h"

#include "planning/optimised_coverage.h"

#include <chrono>
#include <optional>

namespace geocover::plugins {

pluginapi::ParameterSchema OptimiseCoveragePlugin::parameters() const {
    using namespace pluginapi::param;
    const planning::OptimiseOptions defaults;
    return {
        flag("seed_geodesic", defaults.seedWithGeodesic,
             QStringLiteral("Start from the geodesic planner's plan (never worse than it)")),
        flag("exact", defaults.exact,
             QStringLiteral("Run CBC on the candidates after the heuristics, where they are few "
                            "enough")),
        number("exact_time_limit", defaults.exactTimeLimitS, 0.0, 3600.0, "s",
               QStringLiteral("Time limit of the exact solver")),
        number("bound_time_limit", defaults.boundTimeLimitS, 0.0, 3600.0, "s",
               QStringLiteral("Time limit of each lower bound")),
        number("time_budget", defaults.timeBudgetS, 0.0, 3600.0, "s",
               QStringLiteral("Wall time of the whole run (0: none): the exact solver and the "
                              "lower bound get what planning leaves")),
    };
}

pluginapi::CoveragePlan
OptimiseCoveragePlugin::plan(const pluginapi::CoverageRequest& request,
                             const pluginapi::ParameterValues& values) const {
    planning::OptimiseOptions options;
    // The budget is the user's wall time for the whole run: from here, the zone included.
    options.runStart = std::chrono::steady_clock::now();
    options.insertion = request.insertion;
    options.targetCoverage = request.targetCoverage;
    options.seedWithGeodesic = values.value(QStringLiteral("seed_geodesic")).toBool();
    options.exact = values.value(QStringLiteral("exact")).toBool();
    options.exactTimeLimitS = values.value(QStringLiteral("exact_time_limit")).toDouble();
    options.boundTimeLimitS = values.value(QStringLiteral("bound_time_limit")).toDouble();
    options.timeBudgetS = values.value(QStringLiteral("time_budget")).toDouble();
    const auto progress = [&request](double fraction) {
        return !request.progress || request.progress(fraction, -1.0);
    };
    // With a filter: the admissible zone once; the target is a share of it.
    std::optional<planning::AdmissibleZone> zone;
    if (request.admissible) {
        zone = planning::admissibleZone(request.model, request.admissible, 0.25,
                                        [&progress] { return progress(0.0); });
        options.targetCoverage = zone->restrictedTarget(request.targetCoverage);
        options.admissible = request.admissible;
        options.zone = &*zone;
    }
    const planning::OptimiseResult r = planning::optimiseCoverage(
        request.model, request.criterion, request.existing, options, progress);

    pluginapi::CoveragePlan plan;
    for (const planning::OptimisedSet& s : r.sets) {
        pluginapi::CoveragePlanSet set;
        set.name = QString::fromStdString(s.name);
        set.nodes = s.nodes;
        set.startAngleDeg = s.startAngleDeg;
        plan.sets.push_back(std::move(set));
    }
    plan.coverage = r.coverage;
    plan.stopReason = QString::fromStdString(r.stopReason);
    plan.elapsedMs = r.elapsedMs;
    if (r.lowerBound >= 0.0)
        plan.lowerBound = r.lowerBound;
    plan.figures.insert(QStringLiteral("lower_bound"), r.lowerBound);
    plan.figures.insert(QStringLiteral("lower_bound_rows"),
                        static_cast<qlonglong>(r.boundElements));
    plan.figures.insert(QStringLiteral("candidates"), static_cast<qlonglong>(r.candidates));
    plan.figures.insert(QStringLiteral("greedy_viewpoints"),
                        static_cast<qlonglong>(r.greedyViewpoints));
    plan.figures.insert(QStringLiteral("optimal"), r.optimal);
    // How the time budget was split: planning (everything before the bound, the admissible zone
    // included), the bound's share and how its dual stopped; the zone's own share.
    plan.figures.insert(QStringLiteral("planning_s"), (r.elapsedMs - r.boundMs) / 1000.0);
    plan.figures.insert(QStringLiteral("lower_bound_s"), r.boundMs / 1000.0);
    plan.figures.insert(QStringLiteral("zone_s"), r.beforeCallMs / 1000.0);
    plan.figures.insert(QStringLiteral("lower_bound_budget_s"), r.boundBudgetS);
    plan.figures.insert(QStringLiteral("lower_bound_stop"),
                        QString::fromStdString(r.boundStopReason));
    if (zone)
        plan.admissible =
            planning::admissibleCoverage(request.model, *zone, plan.poses(request.existing));
    return plan;
}

} // namespace geocover::plugins
