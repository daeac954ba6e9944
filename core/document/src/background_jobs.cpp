#include "background_jobs.h"

#include "planning/coverage_model.h"
#include "planning/saved_node_index.h"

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

CoveragePlan computeAutoCoverage(AutoCoverageJob& job,
                                 const std::function<void(double, double)>& progress) {
    planning::CoverageOptions coverage = job.coverage;
    coverage.flipOuterSide = job.insertion.flipOuterSide;
    const auto keepGoing = job.token().keepGoing();
    const planning::CoverageModel model(*job.mesh, job.insertion.camera, coverage,
                                        [&](double) { return keepGoing(); });
    const CoverageRequest request{.model = model,
                                  .criterion = *job.criterion,
                                  .insertion = job.insertion,
                                  .existing = job.existing,
                                  .targetCoverage = job.request.targetCoverage,
                                  .progress = [&](double fraction, double covered) {
                                      if (!keepGoing())
                                          return false;
                                      progress(fraction, covered);
                                      return true;
                                  }};
    return job.planners->plan(job.request.plannerId, job.request.plannerParameters, request);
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
