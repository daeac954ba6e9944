#include "background_jobs.h"

#include "planning/cancel.h"
#include "planning/coverage_model.h"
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

void runAutoCoverageJob(AutoCoverageJob& job,
                        const std::function<void(std::size_t, double)>& progress) noexcept {
    try {
        planning::CoverageOptions coverage = job.options.coverage;
        coverage.flipOuterSide = job.options.insertion.flipOuterSide;
        if (coverage.faceMask.empty()) {
            planning::ZoneOptions zone;
            zone.flipOuterSide = coverage.flipOuterSide;
            zone.sharpAngleDeg = job.options.insertion.searchAngleDeg;
            coverage.faceMask = planning::defaultInspectionZone(*job.mesh, zone);
        }
        const auto keepGoing = [&job] { return !job.cancel.load(std::memory_order_relaxed); };
        const planning::CoverageModel model(*job.mesh, job.options.insertion.camera, coverage,
                                            [&](double) { return keepGoing(); });
        planning::CompleteCoverageResult complete = planning::completeCoverage(
            model, *job.criterion, job.existing, job.options, {1.0, 0.95, 0.9},
            [&](std::size_t sets, double covered) {
                if (!keepGoing())
                    return false;
                progress(sets, covered);
                return true;
            });
        job.result = std::move(complete.grids);
        // The grids leave slivers between them and along rims: single viewpoints close them.
        if (!complete.gapFill.empty()) {
            planning::AutoSet gaps; // no start point: the document names it "gap fill"
            gaps.insertion.nodes = std::move(complete.gapFill);
            gaps.insertion.stats.nodes = gaps.insertion.nodes.size();
            gaps.insertion.stats.leaves = gaps.insertion.nodes.size();
            gaps.coverageAfter = complete.coverage.coverableCoverage;
            job.result.sets.push_back(std::move(gaps));
        }
        job.result.coverage = std::move(complete.coverage);
        job.result.stopReason = complete.stopReason;
        job.gridPf = complete.gridPf;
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
