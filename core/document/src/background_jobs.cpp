#include "background_jobs.h"

#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/inspection_zone.h"
#include "planning/optimised_coverage.h"
#include "planning/saved_node_index.h"

#include <stdexcept>

namespace geocover::document::detail {

PreviewJob::PreviewJob()
    : BackgroundTask(QStringLiteral("computing the preview")) {}

AutoCoverageJob::AutoCoverageJob()
    : BackgroundTask(QStringLiteral("planning coverage")) {}

CoverageJob::CoverageJob()
    : BackgroundTask(QStringLiteral("evaluating coverage")) {}

PreviewResult computePreview(PreviewJob& job) {
    const planning::SavedNodeIndex saved(std::move(job.savedPositions));
    const auto cancelled = [&job] { return job.isCancelled(); };
    return std::make_shared<planning::InsertionResult>(
        planning::insertNodes(*job.mesh, job.start, *job.criterion, saved, job.options, cancelled));
}

namespace {

using Progress = std::function<bool(std::size_t, double)>;

// A set of single viewpoints (no start point: the document names it "gap fill").
planning::AutoSet singlesSet(std::vector<planning::Node> nodes, double coverageAfter) {
    planning::AutoSet set;
    set.insertion.nodes = std::move(nodes);
    set.insertion.stats.nodes = set.insertion.nodes.size();
    set.insertion.stats.leaves = set.insertion.nodes.size();
    set.coverageAfter = coverageAfter;
    return set;
}

AutoCoverageRun runCompleteCoverage(AutoCoverageJob& job, const planning::CoverageModel& model,
                                    const Progress& progress) {
    planning::CompleteCoverageResult complete =
        planning::completeCoverage(model, *job.criterion, job.existing, job.options,
                                   planning::kCompleteCoverageGridPfs, progress);
    AutoCoverageRun run;
    run.result = std::move(complete.grids);
    // The grids leave slivers between them and along rims: single viewpoints close them.
    if (!complete.gapFill.empty())
        run.result.sets.push_back(
            singlesSet(std::move(complete.gapFill), complete.coverage.coverableCoverage));
    run.result.coverage = std::move(complete.coverage);
    run.result.stopReason = complete.stopReason;
    run.gridPf = complete.gridPf;
    return run;
}

AutoCoverageRun runGapFill(const AutoCoverageJob& job, const planning::CoverageModel& model,
                           const Progress& progress) {
    planning::GapFillOptions fill;
    fill.targetCoverage = job.options.targetCoverage;
    planning::GapFillResult filled = planning::fillGaps(model, job.existing, fill, progress);
    AutoCoverageRun run;
    if (!filled.nodes.empty())
        run.result.sets.push_back(
            singlesSet(std::move(filled.nodes), filled.coverage.coverableCoverage));
    run.result.coverage = std::move(filled.coverage);
    run.result.stopReason = filled.stopReason;
    run.result.elapsedMs = filled.elapsedMs;
    return run;
}

AutoCoverageRun runOptimiser(AutoCoverageJob& job, const planning::CoverageModel& model,
                             const std::function<bool(double)>& progress) {
    planning::OptimiseOptions options;
    options.insertion = job.options.insertion;
    options.targetCoverage = job.options.targetCoverage;
    planning::OptimiseResult r =
        planning::optimiseCoverage(model, *job.criterion, job.existing, options, progress);
    AutoCoverageRun run;
    for (planning::OptimisedSet& s : r.sets) {
        planning::AutoSet set = singlesSet(std::move(s.nodes), r.coverage.coverableCoverage);
        set.start.angleDeg = s.startAngleDeg;
        run.result.sets.push_back(std::move(set));
    }
    run.result.coverage = std::move(r.coverage);
    run.result.stopReason = r.stopReason;
    run.result.elapsedMs = r.elapsedMs;
    run.lowerBound = r.lowerBound;
    return run;
}

} // namespace

AutoCoverageRun computeAutoCoverage(AutoCoverageJob& job,
                                    const std::function<void(std::size_t, double)>& progress) {
    planning::CoverageOptions coverage = job.options.coverage;
    coverage.flipOuterSide = job.options.insertion.flipOuterSide;
    // The zone comes with the request (Document::inspectionZone, derived once per panel).
    const auto keepGoing = job.token().keepGoing();
    const planning::CoverageModel model(*job.mesh, job.options.insertion.camera, coverage,
                                        [&](double) { return keepGoing(); });
    const auto report = [&](std::size_t sets, double covered) {
        if (!keepGoing())
            return false;
        progress(sets, covered);
        return true;
    };
    switch (job.request.planner) {
    case CoveragePlanner::Geodesic:
        return runCompleteCoverage(job, model, report);
    case CoveragePlanner::GapFill:
        return runGapFill(job, model, report);
    case CoveragePlanner::Optimise:
        return runOptimiser(job, model, [&](double stage) { return report(0, stage); });
    }
    throw std::logic_error("unknown coverage planner");
}

planning::Node savedNode(const planning::Node& node) {
    planning::Node out = node;
    out.surfacePoint = {};
    out.geodesic.clear();
    out.geodesic.shrink_to_fit();
    out.active = false;
    out.parent = -1;
    return out;
}

} // namespace geocover::document::detail
