#pragma once

#include "planning/coverage.h"
#include "planning/node_insertion.h"
#include "planning/viewpoint_filter.h"

#include <QString>
#include <QVariantMap>
#include <memory>
#include <optional>

namespace geocover::document {

/// Where a session's preview stands.
enum class PreviewState {
    None,    ///< never computed, cancelled, or the session cannot be planned (no start point)
    Pending, ///< being computed in the background (an older result may still be shown)
    Ready,   ///< result matches the session and the document as they are now
    Stale,   ///< result is from before the last change; not computed again yet
    Failed,  ///< the last computation failed: see error
};

/// A session's preview: the nodes node insertion produced for it (derived, not saved).
struct Preview {
    PreviewState state = PreviewState::None;
    std::shared_ptr<const planning::InsertionResult> result; ///< may be null; kept while stale
    QString error;                                           ///< for Failed
};

/// What automatic coverage should do (docs/algorithms.md, "Complete coverage"): which coverage
/// planner plugin runs (through the document's CoveragePlannerProvider) with which values. The
/// camera, search angle and outer side come from the document; the sets it finds are added as
/// one undo step.
struct AutoCoverageRequest {
    /// "geodesic": grids from automatic starts, their spacing chosen, then gap filling (its
    /// value grids=false: only gap filling over the saved sets); "optimise": set cover over
    /// grid and normal candidates, with a lower bound; or any other planner plugin.
    QString plannerId = QStringLiteral("geodesic");
    QVariantMap plannerParameters; ///< validated by the document's CoveragePlannerProvider
    QString criterionId;
    QVariantMap criterionParameters; ///< validated by the document's CriterionProvider
    /// The camera's pf for anything the planner does not space itself (the geodesic planner
    /// chooses its grids' own).
    double projectionFactor = 1.1;
    double targetCoverage = 0.995; ///< of the zone's coverable part
    planning::CoverageOptions coverage;
    /// Only viewpoints the project's robot cell reaches (IK with the cell's tolerances, and
    /// collision-free there): CoverageRequest::admissible built from the cell (needs a cell
    /// and a robot provider). The target is then a share of what reachable viewpoints see.
    bool reachableOnly = false;
};

/// The outcome of the last automatic coverage run.
struct AutoCoverageOutcome {
    bool finished = false; ///< false: cancelled, failed or superseded
    QString message;       ///< stop reason, or why it did not finish
    int setsAdded = 0;
    int viewpointsAdded = 0;
    planning::CoverageResult coverage; ///< of all saved sets afterwards (when finished)
    double lowerBound = -1.0;          ///< the planner's certified bound (−1: not computed)
    QVariantMap figures;               ///< the planner's own figures (CoveragePlan::figures)
    bool reachableOnly = false;        ///< the run kept to the cell's reachable viewpoints
    /// With reachableOnly: the coverable zone, its reachable part and what the plan covers.
    std::optional<planning::AdmissibleCoverage> reachable;
};

} // namespace geocover::document
