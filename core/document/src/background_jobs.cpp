#include "background_jobs.h"

#include "document/reachable_viewpoints.h"
#include "geometry/panel_mesh.h"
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
    const auto keptModel = job.models->model(job.mesh, job.insertion.camera, coverage,
                                             [&](double) { return keepGoing(); });
    const planning::CoverageModel& model = *keptModel;
    // The cell's filter lives as long as the planner runs (the scene holds the placed panel).
    std::unique_ptr<ReachableViewpoints> reachable;
    if (job.reach) {
        geometry::TriangleMesh world = job.mesh->mesh();
        for (geometry::Vec3& p : world.positions)
            p = job.reach->placement.apply(p);
        reachable = std::make_unique<ReachableViewpoints>(
            *job.reach->robot.model, *job.reach->robot.solver, job.reach->options,
            job.reach->placement, &world, job.reach->collision);
    }
    const CoverageRequest request{.model = model,
                                  .criterion = *job.criterion,
                                  .insertion = job.insertion,
                                  .existing = job.existing,
                                  .targetCoverage = job.request.targetCoverage,
                                  .progress =
                                      [&](double fraction, double covered) {
                                          if (!keepGoing())
                                              return false;
                                          progress(fraction, covered);
                                          return true;
                                      },
                                  .admissible = reachable ? reachable->filter()
                                                          : planning::ViewpointFilter{}};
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
