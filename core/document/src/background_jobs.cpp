#include "background_jobs.h"

#include "planning/cancel.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/optimised_coverage.h"
#include "planning/inspection_zone.h"
#include "planning/saved_node_index.h"

#include <exception>
#include <new>

namespace geocover::document::detail {

void runPreviewJob(PreviewJob& job) noexcept {
    try {
        const planning::SavedNodeIndex saved(std::move(job.savedPositions));
        auto result = std::make_shared<planning::InsertionResult>(
            planning::insertNodes(*job.mesh, job.start, *job.criterion, saved, job.options,
                                  [&job] { return job.cancel.load(std::memory_order_relaxed); }));
        job.result = std::move(result);
    } catch (const planning::Cancelled&) {
        job.cancelled = true;
    } catch (const std::bad_alloc&) {
        job.error = QStringLiteral("out of memory while computing the preview");
    } catch (const std::exception& e) {
        job.error = QString::fromStdString(e.what());
    } catch (...) {
        job.error = QStringLiteral("unknown error while computing the preview");
    }
    job.done.store(true, std::memory_order_release);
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

void runCompleteCoverage(AutoCoverageJob& job, const planning::CoverageModel& model,
                         const Progress& progress) {
    planning::CompleteCoverageResult complete = planning::completeCoverage(
        model, *job.criterion, job.existing, job.options, planning::kCompleteCoverageGridPfs,
        progress);
    job.result = std::move(complete.grids);
    // The grids leave slivers between them and along rims: single viewpoints close them.
    if (!complete.gapFill.empty())
        job.result.sets.push_back(
            singlesSet(std::move(complete.gapFill), complete.coverage.coverableCoverage));
    job.result.coverage = std::move(complete.coverage);
    job.result.stopReason = complete.stopReason;
    job.gridPf = complete.gridPf;
}

void runGapFill(AutoCoverageJob& job, const planning::CoverageModel& model,
                const Progress& progress) {
    planning::GapFillOptions fill;
    fill.targetCoverage = job.options.targetCoverage;
    planning::GapFillResult filled = planning::fillGaps(model, job.existing, fill, progress);
    job.result = {};
    if (!filled.nodes.empty())
        job.result.sets.push_back(
            singlesSet(std::move(filled.nodes), filled.coverage.coverableCoverage));
    job.result.coverage = std::move(filled.coverage);
    job.result.stopReason = filled.stopReason;
    job.result.elapsedMs = filled.elapsedMs;
}

void runOptimiser(AutoCoverageJob& job, const planning::CoverageModel& model,
                  const std::function<bool(double)>& progress) {
    planning::OptimiseOptions options;
    options.insertion = job.options.insertion;
    options.targetCoverage = job.options.targetCoverage;
    planning::OptimiseResult r =
        planning::optimiseCoverage(model, *job.criterion, job.existing, options, progress);
    job.result = {};
    for (planning::OptimisedSet& s : r.sets) {
        planning::AutoSet set = singlesSet(std::move(s.nodes), r.coverage.coverableCoverage);
        set.start.angleDeg = s.startAngleDeg;
        job.result.sets.push_back(std::move(set));
    }
    job.result.coverage = std::move(r.coverage);
    job.result.stopReason = r.stopReason;
    job.result.elapsedMs = r.elapsedMs;
    job.lowerBound = r.lowerBound;
}

} // namespace

void runAutoCoverageJob(AutoCoverageJob& job,
                        const std::function<void(std::size_t, double)>& progress) noexcept {
    try {
        planning::CoverageOptions coverage = job.options.coverage;
        coverage.flipOuterSide = job.options.insertion.flipOuterSide;
        // The zone comes with the request (Document::inspectionZone, derived once per panel).
        const auto keepGoing = [&job] { return !job.cancel.load(std::memory_order_relaxed); };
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
            runCompleteCoverage(job, model, report);
            break;
        case CoveragePlanner::GapFill:
            runGapFill(job, model, report);
            break;
        case CoveragePlanner::Optimise:
            runOptimiser(job, model, [&](double stage) { return report(0, stage); });
            break;
        }
    } catch (const planning::Cancelled&) {
        job.cancelled = true;
    } catch (const std::bad_alloc&) {
        job.error = QStringLiteral("out of memory during automatic coverage");
    } catch (const std::exception& e) {
        job.error = QString::fromStdString(e.what());
    } catch (...) {
        job.error = QStringLiteral("unknown error during automatic coverage");
    }
    job.done.store(true, std::memory_order_release);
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
