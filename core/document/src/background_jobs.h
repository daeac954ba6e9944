#pragma once

#include "document/planning_jobs.h"
#include "document/project_data.h"
#include "planning/auto_coverage.h"

#include <atomic>
#include <functional>
#include <memory>

namespace geocover::document::detail {

/// One preview computation: its inputs (snapshots, so the document may change meanwhile), a
/// cancel flag polled by node insertion, and its output. The worker writes the output, then
/// sets `done`; the document thread reads it only after seeing `done`.
struct PreviewJob {
    SessionId session = 0;
    quint64 generation = 0;
    std::shared_ptr<const geometry::PanelMesh> mesh;
    planning::StartSpec start;
    planning::InsertionOptions options;
    std::unique_ptr<planning::StoppageCriterion> criterion;
    std::vector<geometry::Vec3> savedPositions;
    std::atomic<bool> cancel{false};
    std::atomic<bool> done{false};
    bool delivered = false; // document thread only

    std::shared_ptr<const planning::InsertionResult> result;
    QString error;
    bool cancelled = false;
};

/// Runs node insertion for the job; never throws (errors end up in job.error).
void runPreviewJob(PreviewJob& job) noexcept;

/// One automatic coverage run.
struct AutoCoverageJob {
    std::shared_ptr<const geometry::PanelMesh> mesh;
    std::unique_ptr<planning::StoppageCriterion> criterion;
    std::vector<planning::Node> existing;
    planning::AutoCoverageOptions options;
    AutoCoverageRequest request;
    std::atomic<bool> cancel{false};
    std::atomic<bool> done{false};

    planning::AutoCoverageResult result;
    double gridPf = 1.0;      ///< the grid spacing automatic coverage chose
    double lowerBound = -1.0; ///< the optimiser's
    QString error;
    bool cancelled = false;
};

/// Runs automatic coverage; `progress(sets, coverage)` is called from the worker thread.
void runAutoCoverageJob(AutoCoverageJob& job,
                        const std::function<void(std::size_t, double)>& progress) noexcept;

/// A node as a saved set keeps it: frame and viewpoint, no geodesic, no surface point.
planning::Node savedNode(const planning::Node& node);

} // namespace geocover::document::detail
