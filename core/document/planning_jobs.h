#pragma once

#include "planning/coverage.h"
#include "planning/node_insertion.h"

#include <QString>
#include <QVariantMap>
#include <memory>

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

/// What automatic coverage should do (docs/algorithms.md). The camera, search angle and outer side
/// come from the document; the sets it finds are added as one undo step.
/// Which coverage planner automatic coverage runs (docs/algorithms.md, "Complete coverage").
enum class CoveragePlanner {
    Geodesic, ///< grids from automatic starts, their spacing chosen, then gap filling
    GapFill,  ///< only gap filling: single viewpoints into what the saved sets leave
    Optimise, ///< set cover over grid and normal candidates (with a lower bound)
};

struct AutoCoverageRequest {
    CoveragePlanner planner = CoveragePlanner::Geodesic;
    QString criterionId;
    QVariantMap criterionParameters; ///< validated by the document's CriterionProvider
    double projectionFactor = 1.1;
    double targetCoverage = 0.995; ///< of the zone's coverable part
    std::size_t maxSets = 40;
    planning::CoverageOptions coverage;
};

/// The outcome of the last automatic coverage run.
struct AutoCoverageOutcome {
    bool finished = false; ///< false: cancelled, failed or superseded
    QString message;       ///< stop reason, or why it did not finish
    int setsAdded = 0;
    planning::CoverageResult coverage; ///< of all saved sets afterwards (when finished)
    double lowerBound = -1.0;          ///< the optimiser's (−1: not computed)
};

} // namespace geocover::document
