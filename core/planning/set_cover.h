#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace geocover::planning {

/// Weighted partial set cover: choose the fewest candidate sets whose union weighs at least
/// `target` (elements are area samples or groups of them; weights are areas).
struct SetCoverProblem {
    std::vector<double> weight;                   ///< per element, ≥ 0
    std::vector<std::vector<std::uint32_t>> sets; ///< per candidate: its elements, ascending
    double target = 0.0;                          ///< weight the chosen sets must cover
};

struct SetCoverSolution {
    std::vector<std::uint32_t> chosen; ///< candidate indices (greedy: in the order picked)
    double coveredWeight = 0.0;
    bool reachedTarget = false;
    /// Exact solver only: proven optimal (false when the time limit stopped it first).
    bool optimal = false;
};

/// Lazy greedy (Minoux): repeatedly takes the candidate adding the most uncovered weight, with
/// stale gains re-evaluated only when they reach the top of the queue. Elements whose
/// `covered` entry is set (when given) count as covered from the start and add nothing.
/// Stops at the target or when no candidate adds weight. Deterministic (ties: lower index).
SetCoverSolution lazyGreedyCover(const SetCoverProblem& problem,
                                 const std::vector<std::uint8_t>* covered = nullptr);

/// Drops chosen candidates that the target does not need: repeatedly removes the one whose
/// unique contribution is smallest while the rest still reach the target.
SetCoverSolution pruneCover(const SetCoverProblem& problem, SetCoverSolution solution);

/// 2-for-1 local search: replaces two chosen candidates by one unchosen candidate where the
/// target still holds. Each pass tries every unchosen candidate c against the pairs it could
/// replace (the chosen sets whose own weight c covers again, and the cheapest ones), applying
/// each improvement at once; passes repeat while one improves, at most `maxPasses`. Returns the
/// improved solution (or the same). Linear in the candidates' sizes per pass.
SetCoverSolution swapImprove(const SetCoverProblem& problem, SetCoverSolution solution,
                             int maxPasses = 3);

/// Large-neighbourhood search (set_cover_search.cpp): repeatedly a window of the chosen sets
/// (`windowSets` of them grown from a seed through the elements they share, seeds taken by
/// overlap, heaviest first, and sweeping the plan), every chosen set outside it fixed, and the
/// window's part of the problem — the elements no fixed set covers, the candidates seeing any of
/// those the window covers, the target less what the fixed sets cover — solved by CBC
/// (exactCover) in at most `windowTimeLimitS`. An exchange is taken only when it needs fewer
/// sets and the full problem still reaches its target, so the solution never grows and never
/// misses the target. A round without a gain makes the windows half as large again.
struct NeighbourhoodSearchOptions {
    double timeLimitS = 1.0; ///< wall seconds for the whole search
    double windowTimeLimitS = 0.25;
    std::size_t windowSets = 12;
    /// Of the candidates seeing the window, the ones seeing most of it (and its own sets).
    std::size_t windowCandidates = 120;
    int rounds = 4;
};
struct NeighbourhoodSearchStats {
    int windows = 0, improvedWindows = 0, optimalWindows = 0, rounds = 0;
    int slackWindows = 0; ///< exchanges of as many sets covering more (a plateau move)
    std::size_t removed = 0;                   ///< sets saved in all
    std::size_t largestWindowSets = 0;         ///< candidates of the largest window problem
    std::size_t windowRows = 0;                ///< merged rows of the largest window problem
    double seconds = 0.0, solverSeconds = 0.0; ///< all, and CBC's part
};
SetCoverSolution neighbourhoodSearch(const SetCoverProblem& problem, SetCoverSolution solution,
                                     const NeighbourhoodSearchOptions& options,
                                     NeighbourhoodSearchStats* stats = nullptr);

/// Elements with the same candidate list merged into one (weights added): the same optimum with
/// far fewer rows for the exact solver and the LP.
SetCoverProblem mergeIdenticalElements(const SetCoverProblem& problem);
/// The same, with the merged element each element went to in `atomOf` (UINT32_MAX: dropped, as
/// no set contains it or it weighs nothing).
SetCoverProblem mergeIdenticalElements(const SetCoverProblem& problem,
                                       std::vector<std::uint32_t>* atomOf);
/// The same, the merged sets made from the problem's own (no copy of its sets).
SetCoverProblem mergeIdenticalElements(SetCoverProblem&& problem,
                                       std::vector<std::uint32_t>* atomOf);

/// A relaxation for bounds: elements grouped (groupOf[e], 0..groups-1), a group counted as
/// covered by every set that covers any of its elements, with its members' total weight. Any
/// choice reaching the target in the problem reaches it here too, so the relaxation's optimum
/// (and its LP) is a valid lower bound for the problem, on far fewer rows.
SetCoverProblem relaxByGroups(const SetCoverProblem& problem,
                              const std::vector<std::uint32_t>& groupOf, std::uint32_t groups);

/// The same problem without dominated candidates: a set whose elements all lie in another
/// kept set is dropped (of identical sets the first stays). Neither the optimum nor the LP
/// changes, for a full or a partial target alike: in any solution, integral or fractional,
/// moving a dropped set's x onto the set containing it (capped at 1) keeps every row's cover
/// Σ x ≥ y and never adds to Σ x. `kept` gets the original index of each set left.
SetCoverProblem withoutDominatedSets(const SetCoverProblem& problem,
                                     std::vector<std::uint32_t>* kept = nullptr);

/// The LP relaxation's optimum: no choice from these candidates reaches the target with fewer
/// sets (rounded up). Solved with CLP; negative when the solver failed.
double setCoverLowerBound(const SetCoverProblem& problem, double timeLimitS = 30.0);

/// A certified lower bound on the fewest sets reaching the target, by Lagrangian relaxation of
/// the partial-cover LP (min Σx_s s.t. y_e ≤ Σ_{s∋e} x_s, Σ w_e·y_e ≥ target, 0 ≤ x, y ≤ 1) over
/// every element, with subgradient steps (set_cover.cpp proves that every dual value is a valid
/// bound; the best one is returned). `upperBound` (a known solution's size, or 0) steers the
/// steps. Stops after `maxIterations` or `timeLimitS` wall seconds; never above the LP optimum.
/// Negative when the target cannot be reached by all the sets together.
double lagrangianLowerBound(const SetCoverProblem& problem, double upperBound = 0.0,
                            double timeLimitS = 10.0, int maxIterations = 1000);
/// The Lagrangian dual's value L(λ) at the given multipliers (one per element; λ < 0 read as 0),
/// computed exactly as lagrangianLowerBound does for each step: a certified lower bound on the
/// fewest sets for *any* λ ≥ 0, wherever it came from (an LP solver's duals, a first-order
/// method). −inf when the sizes differ or even every element together misses the target.
double lagrangianValue(const SetCoverProblem& problem, const std::vector<double>& multipliers);

/// How a Lagrangian bound ended: the steps taken, their wall seconds and why they stopped —
/// "time" (the next step would pass the time limit: each step is checked against the last
/// one's duration, so the dual ends inside its limit), "converged" (best value up by < 1e-4
/// relative over 100 steps), "plan size reached" (the bound met `upperBound`), "optimal" (a
/// zero subgradient), "step size exhausted" (the step factor halved below 1e-4), "step limit"
/// (maxIterations) or "unreachable target".
struct LagrangianStats {
    int steps = 0;
    double seconds = 0.0;
    std::string stopReason;
    /// What the raised start and the end's packing pass added to the best step's value.
    double endPassGain = 0.0;
};

/// The same from the multipliers in `multipliers` (one per element, when it has that size),
/// which gets the best multipliers found (a warm start for a finer problem); `stats` (when
/// given) says how it ended. The first step always runs: its value is a valid bound too.
/// `raisePasses`: the cold start raised by that many passes towards a maximal packing (λ_e
/// divided by the largest load of a set holding it) is a floor for the result (the steps start
/// from the plain start), and the best multipliers get one such pass at the end (0: neither, the
/// plain dual).
double lagrangianLowerBound(const SetCoverProblem& problem, double upperBound, double timeLimitS,
                            int maxIterations, std::vector<double>* multipliers,
                            LagrangianStats* stats = nullptr, int raisePasses = 3);

/// A bound through the LP's dual written as a packing over the sets (set_cover_exact.cpp),
/// solved by CLP for a few prices of the target row: offline analysis (minutes on 10⁵ rows).
struct PackingBoundOptions {
    enum class Algorithm { Dual, Primal, Barrier };
    Algorithm algorithm = Algorithm::Dual;
    double timeLimitS = 600.0;
    int maxSolves = 30;
    double priceTolerance = 1e-3; ///< stop when the price is bracketed this closely (relative)
    double startPrice = 0.0;      ///< 0: 2 / the heaviest set's weight (target 1)
    int logLevel = 0;             ///< CLP's
    /// Called after each LP: (solve, price, CLP's LP value at it, certified value, slope,
    /// seconds, CLP status).
    std::function<void(int, double, double, double, double, double, int)> log;
    std::vector<double>* multipliers = nullptr; ///< gets the best λ (one per element)
};
struct PackingBoundStats {
    int solves = 0;
    double price = 0.0; ///< μ of the best certified value
    double lp = 0.0;    ///< CLP's own best LP value (to its tolerances; not certified)
    /// The smallest Σ x of a fractional cover reaching the target (the rows' duals, clipped
    /// to [0, 1], checked): an upper bound on the LP; +inf when none reached it.
    double upper = std::numeric_limits<double>::infinity();
    double seconds = 0.0;
    std::string stopReason;
};
/// The certified value (lagrangianValue at the packing found) — never above the LP, however
/// CLP ended; −1 when the sets cannot reach the target.
double packingLowerBound(const SetCoverProblem& problem, const PackingBoundOptions& options,
                         PackingBoundStats* stats = nullptr);

/// The exact optimum by branch and cut (CBC) within the time limit, started from `incumbent`.
/// Not optimal within the limit: the best solution found (never worse than the incumbent).
/// `mostCovered`: of the fewest sets, one covering the most weight (a secondary objective).
SetCoverSolution exactCover(const SetCoverProblem& problem, const SetCoverSolution& incumbent,
                            double timeLimitS = 10.0, bool mostCovered = false);

/// Weight of the union of the chosen sets (elements in `covered` counted once as well).
double coveredWeight(const SetCoverProblem& problem, const std::vector<std::uint32_t>& chosen);

} // namespace geocover::planning
