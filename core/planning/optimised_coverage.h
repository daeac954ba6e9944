#pragma once

#include "planning/coverage.h"
#include "planning/node.h"
#include "planning/node_insertion.h"
#include "planning/set_cover.h"
#include "planning/stoppage_criterion.h"
#include "planning/viewpoint_filter.h"

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace geocover::planning {

class CoverageModel;

struct OptimiseOptions {
    /// Node insertion settings for the candidate grids (camera, search angle, outer side); the
    /// grids are grown at each of `gridPfs` instead of the camera's pf.
    InsertionOptions insertion;
    double targetCoverage = 0.995; ///< of the coverable zone
    std::vector<double> gridPfs = {0.8, 0.9, 1.0};
    std::vector<double> gridAnglesDeg = {0.0, 45.0, 90.0, 135.0};
    std::size_t gridStarts = 3; ///< start points spread over the zone
    /// Grids in phase with the rims too: from each convex corner of the mesh's boundary (up to
    /// 8, the sharpest), along each of its rims at each of `gridPfs`, started half a footprint
    /// in from both; each also seeds a plan of its own (completed by greedy, then improved).
    bool rimAlignedGrids = true;
    /// Normal viewpoints over the zone, this fraction of the footprint's narrow side apart,
    /// each at these rolls from the projected global X axis.
    double normalSpacingFraction = 0.35;
    std::vector<double> normalRollsDeg = {0.0, 90.0};
    /// Seed with the geodesic planner's plan (completeCoverage): its viewpoints join the
    /// candidates and it is the incumbent, so the optimiser never does worse than it.
    bool seedWithGeodesic = true;
    bool exact = true; ///< run CBC on the candidates after the heuristics
    double exactTimeLimitS = 10.0;
    double boundTimeLimitS = 10.0; ///< each lower bound (Lagrangian wall, LP CPU seconds)
    /// Wall seconds the whole run may take, the geodesic seed included (0: no budget). The
    /// stages up to the plan and its evaluation (with the top-up) always run; the bound comes
    /// last, so nothing is left to run after it: CBC and then the bound get what those leave
    /// (each within its own limit above), less a margin for freeing the candidates at return
    /// (1 % of the budget + 5 ms per million candidate–sample entries), and the dual stops
    /// before a step that would pass that, or earlier once it has converged (any of its values is a
    /// valid bound, so a budget makes the bound weaker, never wrong). Planning past the budget
    /// leaves the dual one step (the budget is then overrun by planning alone, reported as such).
    double timeBudgetS = 5.0;
    /// When the run began, if before the call (e.g. the plugin's admissible zone, computed
    /// first): the budget counts from there, so that work is spent from it too. Unset: the call.
    std::optional<std::chrono::steady_clock::time_point> runStart;
    /// CBC stops this much before the budget, so the bound has time left.
    double minBoundS = 0.5;
    /// Large-neighbourhood search on the plan (neighbourhoodSearch: windows of the plan
    /// re-solved by CBC) after the heuristics, in this share of what the budget leaves then
    /// (less minBoundS, and at most `search.timeLimitS`); the bound gets the rest. 0: none —
    /// the default, as it found no smaller plan on the reference panels (docs/results.md) and
    /// its share only weakens the bound.
    double searchShare = 0.0;
    NeighbourhoodSearchOptions search{.timeLimitS = 10.0};
    /// The exact solver runs only on problems up to this size (candidates, sample groups);
    /// beyond it the heuristics' answer stands (CBC's LPs grow too slow).
    std::size_t maxExactCandidates = 3000;
    std::size_t maxExactElements = 2500;
    /// CLP solves the LP bound on at most this many merged rows; beyond it the Lagrangian
    /// bound on every row stands (samples grouped in spatial cells, relaxByGroups, only when
    /// that fails).
    std::size_t maxBoundElements = 1500;
    /// The set cover runs on at most about this many samples: a model sampled finer (e.g. 1M
    /// samples for the figures) gets a coarser one of its own for the candidates, the cover and
    /// the bound; the plan is then evaluated on every sample of the model and topped up by gap
    /// filling there where it falls short. Not with `zone` (its figures are the model's samples).
    std::size_t maxCoverSamples = 150000;
    /// Only candidates it admits are used (empty: any), the geodesic seed's included; with
    /// `zone` (must outlive the call), only the samples some admissible candidate sees are rows
    /// of the problem, so the bound is that of the restricted plan.
    ViewpointFilter admissible;
    const AdmissibleZone* zone = nullptr;
    /// Called with the merged set-cover problem once it is built (offline analysis, e.g. the
    /// exact LP in bench_complete_coverage); empty: not called.
    std::function<void(const SetCoverProblem&)> inspectProblem;
};

/// One set of the optimised plan: the chosen nodes of one candidate grid (keeping its i, j, so
/// the boustrophedon order still applies) or the chosen single viewpoints (i in a
/// nearest-neighbour order, j = 0).
struct OptimisedSet {
    std::string name;
    double startAngleDeg = 0.0;
    std::vector<Node> nodes;
};

struct OptimiseResult {
    std::vector<OptimisedSet> sets;
    CoverageResult coverage; ///< of the existing and the chosen viewpoints together
    std::size_t candidates = 0;
    std::size_t elements = 0; ///< sample groups after merging identical ones
    /// Samples the cover ran on (the model's, or the coarser ones: maxCoverSamples).
    std::size_t coverSamples = 0;
    /// Viewpoints gap filling added on the model's own samples after a cover on coarser ones.
    std::size_t topUpViewpoints = 0;
    std::size_t viewpoints = 0;       ///< chosen (existing ones not counted)
    std::size_t greedyViewpoints = 0; ///< lazy greedy before pruning and local search
    std::size_t seedViewpoints = 0;   ///< the geodesic plan it started from (0: not seeded)
    /// A certified lower bound (the partial-cover LP or its Lagrangian dual): no plan from these
    /// candidates needs fewer viewpoints (−1: not solved).
    double lowerBound = -1.0;
    std::size_t boundElements = 0; ///< rows of the LP the bound came from
    /// How the bound was computed: "LP" (CLP on every merged row), "Lagrangian" (the dual of
    /// that LP by subgradient steps, on every merged row), "grouped LP" (relaxByGroups).
    std::string boundMethod;
    /// How the budget was split: the wall seconds left to the bound (its own limit without a
    /// budget), the dual's steps and why it stopped (LagrangianStats::stopReason; "LP solved"
    /// when CLP's LP made the dual unnecessary).
    double boundBudgetS = 0.0;
    int boundSteps = 0;
    std::string boundStopReason;
    bool optimal = false; ///< CBC proved the choice optimal for these candidates
    /// The plan before the neighbourhood search, and how the search went.
    std::size_t beforeSearchViewpoints = 0;
    NeighbourhoodSearchStats search;
    std::string stopReason;
    double elapsedMs = 0.0;
    /// Where the time went: candidates and their visible samples, greedy + pruning + local
    /// search, the exact solver, the LP bound.
    double candidatesMs = 0.0, heuristicsMs = 0.0, exactMs = 0.0, boundMs = 0.0;
    /// The same finer: candidatesMs is the geodesic seed, the candidate grids, the singles
    /// (probe poses), the visible samples of every candidate and the merge of identical rows;
    /// heuristicsMs is lazy greedy, pruning, the 2-for-1 local search and the rim grids' plans.
    double seedMs = 0.0, gridsMs = 0.0, singlesMs = 0.0, visibilityMs = 0.0, mergeMs = 0.0;
    double greedyMs = 0.0, pruneMs = 0.0, localSearchMs = 0.0;
    double searchMs = 0.0;  ///< the neighbourhood search (in heuristicsMs too)
    double alignedMs = 0.0; ///< the plans seeded by each rim grid (in heuristicsMs too)
    /// Rim grids that seeded a plan (fewer than the rim grids when the budget ran out first).
    std::size_t rimPlans = 0;
    /// The coarser cover samples' model, and the plan's evaluation (and top-up) on the model.
    /// Every phase adds up to elapsedMs: beforeCallMs + coverModelMs + candidatesMs +
    /// heuristicsMs + exactMs + evaluationMs + boundMs, in that order (the bound last).
    double coverModelMs = 0.0, evaluationMs = 0.0;
    double beforeCallMs = 0.0; ///< from OptimiseOptions::runStart to the call (0 without it)
};

/// The optimising coverage planner (paper §7's "alternative method using optimization"):
/// candidates from geodesic grids at several starts, angles and pf plus normal viewpoints over
/// the zone; weighted partial set cover on the model's coverable samples by lazy greedy,
/// redundancy removal and 2-for-1 local search, then CBC within a time limit; the LP
/// relaxation as a lower bound. `existing` viewpoints are kept and what they see counts.
/// progress(stage 0..1) returns false to cancel (throws Cancelled).
OptimiseResult optimiseCoverage(const CoverageModel& model, const StoppageCriterion& criterion,
                                const std::vector<Node>& existing, const OptimiseOptions& options,
                                const std::function<bool(double)>& progress = {});

} // namespace geocover::planning
