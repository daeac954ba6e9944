#pragma once

#include "document/background_task.h"
#include "document/coverage_planner_provider.h"
#include "document/planning_jobs.h"
#include "document/project_data.h"
#include "document/robot_provider.h"
#include "motion/collision_scene.h"
#include "planning/coverage_model_cache.h"
#include "planning/node_insertion.h"
#include "robot/reachability.h"

#include <atomic>
#include <functional>
#include <memory>

namespace geocover::document::detail {

using PreviewResult = std::shared_ptr<const planning::InsertionResult>;

/// One preview computation: its inputs (snapshots, so the document may change meanwhile); the
/// task holds the cancel token node insertion polls and the outcome.
struct PreviewJob : BackgroundTask<PreviewResult> {
    PreviewJob();
    SessionId session = SessionId::None;
    quint64 generation = 0;
    std::shared_ptr<const geometry::PanelMesh> mesh;
    planning::StartSpec start;
    planning::InsertionOptions options;
    std::unique_ptr<planning::StoppageCriterion> criterion;
    std::vector<geometry::Vec3> savedPositions;
};

/// Runs node insertion for the job (in a worker; BackgroundTask::run turns what it throws into
/// the outcome).
PreviewResult computePreview(PreviewJob& job);

/// One automatic coverage run: the planner (through the provider), its validated values, and
/// snapshots of what it plans on.
struct AutoCoverageJob : BackgroundTask<CoveragePlan> {
    AutoCoverageJob();
    const CoveragePlannerProvider* planners = nullptr;
    std::shared_ptr<planning::CoverageModelCache> models; ///< the document's kept samples
    std::shared_ptr<const geometry::PanelMesh> mesh;
    std::unique_ptr<planning::StoppageCriterion> criterion;
    std::vector<planning::Node> existing;
    planning::InsertionOptions insertion;
    planning::CoverageOptions coverage;
    AutoCoverageRequest request; ///< validated
    /// With request.reachableOnly: the cell's robot and what the filter is built from (the
    /// collision scene is built in the worker).
    struct Reach {
        CellRobot robot;
        robot::ReachOptions options;
        robot::RigidTransform placement; ///< panel to world
        motion::CollisionOptions collision;
    };
    std::optional<Reach> reach;
};

/// Runs automatic coverage (in a worker): builds the coverage model and runs the planner;
/// `progress(fraction, coverage)` is called from it.
CoveragePlan computeAutoCoverage(AutoCoverageJob& job,
                                 const std::function<void(double, double)>& progress);

/// One evaluation of the saved sets' coverage.
struct CoverageJob : BackgroundTask<planning::CoverageResult> {
    CoverageJob();
    std::shared_ptr<planning::CoverageModelCache> models; ///< the document's kept samples
    std::shared_ptr<const geometry::PanelMesh> mesh;
    std::vector<planning::ViewpointPose> poses;
    planning::CameraModel camera;
    planning::CoverageOptions options;
};

/// A node as a saved set keeps it: frame and viewpoint, no geodesic, no surface point.
planning::Node savedNode(const planning::Node& node);

} // namespace geocover::document::detail
