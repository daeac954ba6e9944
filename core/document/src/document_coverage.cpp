// Coverage evaluation as a Document job: the saved sets' coverage of the inspection zone, kept
// in the Document while what it was computed on stays the same.
#include "background_jobs.h"
#include "document/document.h"
#include "geometry/error.h"
#include "planning/coverage_model.h"

#include <QThreadPool>

namespace geocover::document {

void Document::requestCoverageEvaluation() {
    if (!hasPanel())
        throw InputError("coverage: there is no panel");
    auto job = std::make_shared<detail::CoverageJob>();
    job->poses = plan(PlanFrame::Panel, true).viewpoints();
    if (job->poses.empty())
        throw InputError("coverage: there are no visible saved viewpoints");
    job->models = m_coverageModels;
    job->mesh = m_data.panel.mesh;
    job->camera = m_data.camera;
    job->options.bothSides = false;
    job->options.flipOuterSide = m_data.outerSideFlipped;
    // The zone as planning counts it (docs/algorithms.md, "Inspection zone").
    job->options.faceMask = inspectionZone();
    abandonCoverageEvaluation(tr("superseded by a new evaluation"));
    m_coverageJob = job;
    const auto work = [this, job](detail::CoverageJob& j) {
        const auto keepGoing = j.token().keepGoing();
        const auto progress = [&, this](double fraction) {
            postToThreadOf(this, [this, job, fraction] {
                if (job == m_coverageJob)
                    emit coverageProgress(fraction);
            });
            return keepGoing();
        };
        // The samples of an earlier evaluation of this panel, zone and side when they are kept.
        const auto model = j.models->model(j.mesh, j.camera, j.options, progress);
        return planning::evaluateCoverage(*model, j.poses, progress);
    };
    runInBackground(*m_coveragePool, this, job, work,
                    [this](const std::shared_ptr<detail::CoverageJob>& j) { deliverCoverage(j); });
}

void Document::deliverCoverage(const std::shared_ptr<detail::CoverageJob>& job) {
    if (job != m_coverageJob)
        return; // superseded or cancelled: dropped
    m_coverageJob.reset();
    TaskOutcome<planning::CoverageResult>& outcome = job->outcome();
    if (!outcome.succeeded()) {
        emit coverageEvaluationFinished(false, outcome.cancelled ? tr("cancelled") : outcome.error);
        return;
    }
    setCoverage(std::move(outcome.result));
    emit coverageEvaluationFinished(true, {});
}

void Document::abandonCoverageEvaluation(const QString& reason) {
    if (!m_coverageJob)
        return;
    m_coverageJob->cancel();
    m_coverageJob.reset();
    emit coverageEvaluationFinished(false, reason);
}

void Document::cancelCoverageEvaluation() {
    abandonCoverageEvaluation(tr("cancelled"));
}

bool Document::waitForCoverageEvaluation(int timeoutMs) {
    if (!m_coverageJob)
        return true;
    if (!m_coveragePool->waitForDone(timeoutMs))
        return false;
    if (const auto job = m_coverageJob; job->claim())
        deliverCoverage(job);
    return true;
}

void Document::setCoverage(std::optional<planning::CoverageResult> coverage) {
    m_coverage = std::move(coverage);
    emit coverageChanged();
}

void Document::dropCoverage() {
    abandonCoverageEvaluation(tr("the sets, the panel or the camera changed"));
    if (m_coverage)
        setCoverage(std::nullopt);
}

} // namespace geocover::document
