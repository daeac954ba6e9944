#pragma once

#include "planning/coverage.h"
#include "planning/node.h"
#include "planning/node_insertion.h"
#include "planning/stoppage_criterion.h"
#include "planning/viewpoint_filter.h"

#include <QString>
#include <QVariantMap>
#include <functional>
#include <optional>
#include <vector>

namespace geocover::planning {
class CoverageModel;
} // namespace geocover::planning

namespace geocover::document {

/// What a coverage planner is given. The model holds the panel, the inspection zone on the
/// inspected side and the coverage rules (built once by the caller); `insertion` the camera,
/// search angle and outer side for any grids; `existing` the viewpoints already saved, which
/// stay and whose coverage counts. `progress` gets the fraction done (0 to 1) and the coverable
/// coverage reached so far (−1 when the planner does not know it yet) and returns false to
/// cancel: the planner then throws planning::Cancelled. `admissible`, when set, restricts the
/// viewpoints the planner may place (e.g. to those the robot cell reaches, built by the Document
/// or the CLI): the planner computes the admissible zone once (planning::admissibleZone), aims at
/// `targetCoverage` of it, and reports CoveragePlan::admissible.
///
/// These are the coverage planner plugins' request and answer (pluginapi names them too); they
/// live here because the Document runs planners through CoveragePlannerProvider and sits below
/// the plugin API.
struct CoverageRequest {
    const planning::CoverageModel& model;
    const planning::StoppageCriterion& criterion;
    planning::InsertionOptions insertion;
    std::vector<planning::Node> existing;
    double targetCoverage = 0.995; ///< of the zone's coverable part
    std::function<bool(double fraction, double coverage)> progress;
    /// Panel-frame poses it rejects are never placed; empty: any viewpoint (the plan is then bit
    /// for bit the unrestricted one). Called from worker threads: thread-safe.
    planning::ViewpointFilter admissible;
};

/// The geodesic planner's id and the parameters the programs set by name (the plugin declares
/// them, plugins/coverage/geodesic): grids=false is gap filling alone over the saved sets.
inline constexpr char kGeodesicPlannerId[] = "geodesic";
inline constexpr char kGeodesicGridsParameter[] = "grids";
inline constexpr char kGeodesicFillParameter[] = "fill";

/// One set of a coverage plan: a grid (its i, j kept, so the boustrophedon order applies) or
/// single viewpoints.
struct CoveragePlanSet {
    QString name;
    std::vector<planning::Node> nodes;
    double startAngleDeg = 0.0;
    /// false: single viewpoints placed by gap filling, saved without a criterion ("gap-fill").
    bool grid = true;
    /// Node insertion's counts for a grid grown by the criterion; empty otherwise.
    std::optional<planning::InsertionStats> stats;
};

/// A planner's answer: the new sets (the existing viewpoints not repeated), the coverage of
/// everything together, and what the planner can say about its plan.
struct CoveragePlan {
    std::vector<CoveragePlanSet> sets;
    planning::CoverageResult coverage;
    QString stopReason;
    double elapsedMs = 0.0;
    /// A certified lower bound on the viewpoints any plan from the planner's candidates needs;
    /// empty when the planner computes none.
    std::optional<double> lowerBound;
    /// The projection factor the grids were grown at when the planner chose it.
    std::optional<double> gridPf;
    /// Planner-specific figures for listings and `geocover-cli auto` (snake_case keys).
    QVariantMap figures;
    /// With CoverageRequest::admissible: the coverable zone, its admissible part and what the
    /// plan covers of it (the unreachable area is what no admissible candidate sees).
    std::optional<planning::AdmissibleCoverage> admissible;

    std::size_t viewpoints() const {
        std::size_t n = 0;
        for (const CoveragePlanSet& set : sets)
            n += set.nodes.size();
        return n;
    }
    /// The poses the plan's coverage counts: the `existing` viewpoints it was planned over,
    /// then every set's nodes in order.
    std::vector<planning::ViewpointPose> poses(const std::vector<planning::Node>& existing) const {
        std::vector<planning::ViewpointPose> out;
        out.reserve(existing.size() + viewpoints());
        for (const planning::Node& n : existing)
            out.push_back(n.viewpoint);
        for (const CoveragePlanSet& set : sets)
            for (const planning::Node& n : set.nodes)
                out.push_back(n.viewpoint);
        return out;
    }
};

} // namespace geocover::document
