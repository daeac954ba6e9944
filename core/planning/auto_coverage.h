#pragma once

#include "planning/coverage.h"
#include "planning/node_insertion.h"
#include "planning/viewpoint_filter.h"

#include <functional>
#include <string>
#include <vector>

namespace geocover::planning {

class CoverageModel;

struct AutoCoverageOptions {
    InsertionOptions insertion;
    CoverageOptions coverage;
    double targetCoverage = 0.95; ///< stop once this fraction of the coverable zone is seen
    std::size_t maxSets = 40;
    /// Start directions tried at each new start (degrees about the normal, from the projected
    /// global X axis); the one giving the most nodes wins.
    std::vector<double> candidateAnglesDeg = {0.0, 45.0, 90.0, 135.0};
    /// Regions smaller than this fraction of one footprint are not worth a new start.
    double minRegionFootprints = 0.15;
    /// A grid with fewer nodes than this is dropped (its seed counts as tried): hemmed in by
    /// saved viewpoints, e.g. in the strips a pf-1.1 plan leaves, a start grows only a few
    /// nodes, which single viewpoints place better. completeCoverage raises it (gap filling
    /// follows there); 1 keeps every grid.
    std::size_t minGridNodes = 1;
    /// Only viewpoints it admits are kept (empty: any): a grid's inadmissible nodes are dropped
    /// (the others keep their i, j; the holes are left to gap filling), the start direction
    /// giving the most admissible nodes wins, and a start with no admissible probe pose is not
    /// tried. completeCoverage hands it and `zone` on to gap filling (GapFillOptions).
    ViewpointFilter admissible;
    const AdmissibleZone* zone = nullptr;
};

/// One set chosen by the automatic mode.
struct AutoSet {
    StartSpec start;
    InsertionResult insertion;
    double coverageAfter = 0.0;
};

struct AutoCoverageResult {
    std::vector<AutoSet> sets;
    CoverageResult coverage; ///< of all sets together (plus the existing viewpoints)
    std::string stopReason;  ///< "target reached", "no uncovered region left", ...
    double elapsedMs = 0.0;
};

/// Automatic coverage (docs/algorithms.md): repeatedly starts node insertion in the largest
/// uncovered region (at its point farthest from the region's border), trying several start
/// directions, until the target coverage is reached, no region worth a start is left, or maxSets.
/// `existing` are viewpoints/nodes already saved. `progress` gets (sets, coverage) and returns
/// false to cancel (throws Cancelled).
AutoCoverageResult autoCover(const geometry::PanelMesh& mesh, const StoppageCriterion& criterion,
                             const std::vector<Node>& existing, const AutoCoverageOptions& options,
                             const std::function<bool(std::size_t, double)>& progress = {});
/// The same on a coverage model built once (its options replace options.coverage); the target
/// is a fraction of the zone's coverable part.
AutoCoverageResult autoCover(const CoverageModel& model, const StoppageCriterion& criterion,
                             const std::vector<Node>& existing, const AutoCoverageOptions& options,
                             const std::function<bool(std::size_t, double)>& progress = {});

/// Drops the nodes of a grid where keep[k] is 0: the others keep their i, j and are re-linked
/// to their nearest kept ancestor (a node whose parent went loses its drawn geodesic).
/// Returns how many were dropped.
std::size_t dropNodes(std::vector<Node>& nodes, const std::vector<std::uint8_t>& keep);

/// The geodesic coverage planner's complete plan: grids by autoCover, then gap filling.
struct CompleteCoverageResult {
    AutoCoverageResult grids;  ///< the grid sets (their stop reason)
    std::vector<Node> gapFill; ///< the gap-filling viewpoints (one set)
    double gridPf = 1.0;       ///< the grid spacing that gave the fewest viewpoints
    CoverageResult coverage;   ///< of everything together
    std::string stopReason;    ///< why the last stage stopped
    double elapsedMs = 0.0;
    /// Viewpoints (grid nodes and gap fill) that pruning dropped at the end.
    std::size_t pruned = 0;
    std::size_t viewpoints() const;
};

/// The smallest grid completeCoverage keeps (AutoCoverageOptions::minGridNodes), and the
/// smallest region, in footprints, it starts one in.
inline constexpr std::size_t kCompleteCoverageMinGridNodes = 8;
inline constexpr double kCompleteCoverageMinRegionFootprints = 1.0;

/// The grid spacings the geodesic coverage planner tries (see completeCoverage). 1.02 comes
/// last, so it wins only with strictly fewer viewpoints: a grid spaced 2 % past its footprints
/// on a convex surface of revolution (the nose cone, 146 against 154 at pf 1) meets itself
/// along its seam with less overlap; on the other reference panels it never wins.
inline const std::vector<double> kCompleteCoverageGridPfs = {1.0, 0.95, 0.9, 1.02};

/// Automatic coverage to the target (a fraction of the coverable zone): for each grid pf in
/// `gridPfs` (the camera's pf when empty) grows grids (autoCover, grids under
/// kCompleteCoverageMinGridNodes nodes and regions under one footprint left to gap filling),
/// closes what they leave by gap filling and prunes what the target does not need (the
/// `existing` viewpoints always stay); keeps the plan with the fewest viewpoints (ties: the
/// earlier pf). The grid spacing is the mode's own choice: a pf above 1 leaves gaps by design
/// and would hand most of the work to gap filling. progress(stage, coverage) returns false to
/// cancel.
CompleteCoverageResult
completeCoverage(const CoverageModel& model, const StoppageCriterion& criterion,
                 const std::vector<Node>& existing, const AutoCoverageOptions& options,
                 const std::vector<double>& gridPfs = kCompleteCoverageGridPfs,
                 const std::function<bool(std::size_t, double)>& progress = {});

} // namespace geocover::planning
