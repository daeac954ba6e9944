// Large-neighbourhood search on a set-cover solution: a window of the chosen sets (a patch of
// the plan, grown through shared elements), everything outside it fixed, and the window's part
// of the problem solved exactly by CBC under a short time limit. A k-for-(k − j) exchange of any
// shape inside the window, where the 2-for-1 search only tries pairs against one candidate.
#include "planning/set_cover.h"
#include "seconds_since.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <vector>

namespace geocover::planning {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// The sets containing each element, in compressed rows.
struct Containing {
    std::vector<std::uint64_t> offset;
    std::vector<std::uint32_t> sets;

    explicit Containing(const SetCoverProblem& p)
        : offset(p.weight.size() + 1, 0) {
        for (const auto& set : p.sets)
            for (const std::uint32_t e : set)
                ++offset[e + 1];
        std::partial_sum(offset.begin(), offset.end(), offset.begin());
        sets.resize(offset.back());
        std::vector<std::uint64_t> at(offset.begin(), offset.end() - 1);
        for (std::uint32_t s = 0; s < p.sets.size(); ++s)
            for (const std::uint32_t e : p.sets[s])
                sets[at[e]++] = s;
    }
    template <class F> void forEach(std::uint32_t e, F&& f) const {
        for (std::uint64_t k = offset[e]; k < offset[e + 1]; ++k)
            f(sets[k]);
    }
};

// The state of the search: the chosen sets, how many of them cover each element, and the
// weight they cover, kept up to date as windows are exchanged.
struct Incumbent {
    const SetCoverProblem& p;
    std::vector<std::uint8_t> chosen;
    std::vector<std::uint32_t> count;
    double covered = 0.0;

    Incumbent(const SetCoverProblem& problem, const std::vector<std::uint32_t>& sets)
        : p(problem)
        , chosen(problem.sets.size(), 0)
        , count(problem.weight.size(), 0) {
        for (const std::uint32_t s : sets)
            toggle(s, true);
    }
    void toggle(std::uint32_t s, bool in) {
        chosen[s] = in ? 1 : 0;
        for (const std::uint32_t e : p.sets[s]) {
            if (in && count[e]++ == 0)
                covered += p.weight[e];
            else if (!in && --count[e] == 0)
                covered -= p.weight[e];
        }
    }
    // The weight the chosen sets cover more than once: the window seeds, heaviest first.
    double overlapOf(std::uint32_t s) const {
        double w = 0.0;
        for (const std::uint32_t e : p.sets[s])
            if (count[e] > 1)
                w += p.weight[e];
        return w;
    }
};

// Up to `size` chosen sets around `seed`: breadth first through the elements they share, so
// the window is a connected patch of the plan (its footprints overlap its neighbours').
std::vector<std::uint32_t> windowAround(const Incumbent& inc, const Containing& containing,
                                        std::uint32_t seed, std::size_t size,
                                        std::vector<std::uint32_t>& stamp, std::uint32_t mark) {
    std::vector<std::uint32_t> window{seed};
    stamp[seed] = mark;
    for (std::size_t k = 0; k < window.size() && window.size() < size; ++k)
        for (const std::uint32_t e : inc.p.sets[window[k]]) {
            containing.forEach(e, [&](std::uint32_t s) {
                if (inc.chosen[s] && stamp[s] != mark && window.size() < size) {
                    stamp[s] = mark;
                    window.push_back(s);
                }
            });
            if (window.size() >= size)
                break;
        }
    return window;
}

// Per-element scratch, all kNone / 0 between uses (each use resets what it set).
struct Scratch {
    std::vector<std::uint32_t> localOf;  ///< the element's index in the window's problem
    std::vector<std::uint32_t> inWindow; ///< window sets holding it (while counted)
    std::vector<std::uint8_t> free;      ///< no fixed set covers it

    explicit Scratch(std::size_t n)
        : localOf(n, kNone)
        , inWindow(n, 0)
        , free(n, 0) {}
};

// The window's part of the problem: the elements no set outside the window covers (covered by
// the window only, or by nothing), the candidates seeing any the window covers (restricted to
// such elements), and the target less what the fixed sets cover. `candidates` gets each
// sub-set's original index.
SetCoverProblem windowProblem(const Incumbent& inc, const Containing& containing,
                              const std::vector<std::uint32_t>& window, std::size_t most,
                              std::vector<std::uint32_t>& candidates, Scratch& scratch,
                              std::vector<std::uint32_t>& stamp, std::uint32_t mark) {
    const SetCoverProblem& p = inc.p;
    std::vector<std::uint32_t> touched, windowOnly;
    for (const std::uint32_t s : window)
        for (const std::uint32_t e : p.sets[s])
            if (scratch.inWindow[e]++ == 0)
                touched.push_back(e);
    double windowOnlyWeight = 0.0;
    for (const std::uint32_t e : touched) {
        if (scratch.inWindow[e] == inc.count[e]) {
            windowOnly.push_back(e);
            windowOnlyWeight += p.weight[e];
        }
        scratch.inWindow[e] = 0;
    }
    candidates.clear();
    for (const std::uint32_t e : windowOnly) {
        scratch.free[e] = 1;
        containing.forEach(e, [&](std::uint32_t s) {
            if (stamp[s] != mark) {
                stamp[s] = mark;
                candidates.push_back(s);
            }
        });
    }
    // The candidates that see most of the window's own elements (each seen by hundreds of
    // overlapping candidates: CBC's LP on all of them took seconds), the window's sets among them.
    if (candidates.size() > most) {
        std::vector<double> inside(candidates.size(), 0.0);
        for (std::size_t c = 0; c < candidates.size(); ++c)
            for (const std::uint32_t e : p.sets[candidates[c]])
                if (scratch.free[e] || inc.count[e] == 0)
                    inside[c] += p.weight[e];
        std::vector<std::uint32_t> order(candidates.size());
        std::iota(order.begin(), order.end(), 0u);
        std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(most),
                          order.end(), [&](std::uint32_t a, std::uint32_t b) {
                              return inside[a] > inside[b] || (inside[a] == inside[b] && a < b);
                          });
        std::vector<std::uint32_t> kept;
        for (std::size_t k = 0; k < most; ++k)
            kept.push_back(candidates[order[k]]);
        for (const std::uint32_t s : window)
            if (std::find(kept.begin(), kept.end(), s) == kept.end())
                kept.push_back(s);
        candidates = std::move(kept);
    }
    std::sort(candidates.begin(), candidates.end());
    SetCoverProblem sub;
    sub.sets.resize(candidates.size());
    std::vector<std::uint32_t> numbered;
    for (std::size_t c = 0; c < candidates.size(); ++c)
        for (const std::uint32_t e : p.sets[candidates[c]]) {
            if (!scratch.free[e] && inc.count[e] > 0)
                continue; // a fixed set covers it: it counts for nothing here
            if (scratch.localOf[e] == kNone) {
                scratch.localOf[e] = static_cast<std::uint32_t>(sub.weight.size());
                sub.weight.push_back(p.weight[e]);
                numbered.push_back(e);
            }
            sub.sets[c].push_back(scratch.localOf[e]);
        }
    for (const std::uint32_t e : numbered)
        scratch.localOf[e] = kNone;
    for (const std::uint32_t e : windowOnly)
        scratch.free[e] = 0;
    for (auto& set : sub.sets)
        std::sort(set.begin(), set.end());
    sub.target = p.target - (inc.covered - windowOnlyWeight);
    return sub;
}

// The chosen sets by overlap, heaviest first (the window seeds of a round).
std::vector<std::uint32_t> seedsByOverlap(const Incumbent& inc) {
    std::vector<std::uint32_t> seeds;
    std::vector<double> overlap(inc.p.sets.size(), 0.0);
    for (std::uint32_t s = 0; s < inc.p.sets.size(); ++s)
        if (inc.chosen[s]) {
            seeds.push_back(s);
            overlap[s] = inc.overlapOf(s);
        }
    std::stable_sort(seeds.begin(), seeds.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return overlap[a] > overlap[b]; });
    return seeds;
}

// The window's problem solved by CBC in `seconds`: the sets (original indices) that replace
// the window's, or nothing when CBC found no smaller choice.
std::optional<std::vector<std::uint32_t>> solveWindow(const Incumbent& inc, SetCoverProblem sub,
                                                      const std::vector<std::uint32_t>& candidates,
                                                      std::size_t windowSize, double seconds,
                                                      NeighbourhoodSearchStats& report) {
    // A little above the window's share (not above all it can reach): CBC's tolerances on the
    // target row must not let a solution through that the full problem refuses.
    const double reachable = std::accumulate(sub.weight.begin(), sub.weight.end(), 0.0);
    sub.target =
        std::min(reachable, std::max(0.0, sub.target) * (1.0 + 2e-7) + 1e-12 * inc.p.target);
    std::vector<std::uint32_t> kept;
    const SetCoverProblem lean = withoutDominatedSets(mergeIdenticalElements(sub), &kept);
    // The window's own sets as the incumbent, where they survived the dominance test (a
    // dropped one lies in a kept set, which does at least as well).
    SetCoverSolution start;
    for (std::uint32_t k = 0; k < kept.size(); ++k)
        if (inc.chosen[candidates[kept[k]]])
            start.chosen.push_back(k);
    start.coveredWeight = coveredWeight(lean, start.chosen);
    start.reachedTarget = start.coveredWeight >= lean.target;
    ++report.windows;
    report.largestWindowSets = std::max(report.largestWindowSets, lean.sets.size());
    report.windowRows = std::max(report.windowRows, lean.weight.size());
    const auto began = std::chrono::steady_clock::now();
    const SetCoverSolution found = exactCover(lean, start, seconds, true);
    report.solverSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    report.optimalWindows += found.optimal ? 1 : 0;
    // Fewer sets, or as many covering more (slack the next windows can spend).
    const bool fewer = found.chosen.size() < windowSize;
    const bool slack = found.chosen.size() == windowSize && start.reachedTarget &&
                       start.chosen.size() == windowSize &&
                       found.coveredWeight > start.coveredWeight * (1.0 + 1e-9);
    if (!found.reachedTarget || !(fewer || slack))
        return std::nullopt;
    std::vector<std::uint32_t> replacement;
    for (const std::uint32_t k : found.chosen)
        replacement.push_back(candidates[kept[k]]);
    return replacement;
}

// The window's sets exchanged for the replacement when the full problem still reaches its
// target (else undone); says which.
bool exchange(Incumbent& inc, const std::vector<std::uint32_t>& window,
              const std::vector<std::uint32_t>& replacement) {
    for (const std::uint32_t s : window)
        inc.toggle(s, false);
    for (const std::uint32_t s : replacement)
        inc.toggle(s, true);
    if (inc.covered >= inc.p.target * (1.0 - 1e-12))
        return true;
    for (const std::uint32_t s : replacement)
        inc.toggle(s, false);
    for (const std::uint32_t s : window)
        inc.toggle(s, true);
    return false;
}

} // namespace

SetCoverSolution neighbourhoodSearch(const SetCoverProblem& problem, SetCoverSolution solution,
                                     const NeighbourhoodSearchOptions& options,
                                     NeighbourhoodSearchStats* stats) {
    const auto began = std::chrono::steady_clock::now();
    NeighbourhoodSearchStats local;
    NeighbourhoodSearchStats& report = stats ? *stats : local;
    report = {};
    if (!solution.reachedTarget || solution.chosen.size() < 2 || !(options.timeLimitS > 0.0))
        return solution;
    const Containing containing(problem);
    Incumbent inc(problem, solution.chosen);
    std::vector<std::uint32_t> stamp(problem.sets.size(), 0), candidates;
    Scratch scratch(problem.weight.size());
    std::uint32_t mark = 0;
    // A window's CBC run is cut to what is left; below this it is not worth starting one.
    constexpr double kShortestWindowS = 0.02;
    std::size_t windowSets = std::max<std::size_t>(2, options.windowSets);
    for (int round = 0; round < options.rounds; ++round) {
        // A set already in a window this round seeds none, so the windows sweep the plan.
        std::vector<std::uint8_t> visited(problem.sets.size(), 0);
        bool improvedThisRound = false;
        for (const std::uint32_t seed : seedsByOverlap(inc)) {
            const double left = options.timeLimitS - detail::secondsSince(began);
            if (left < kShortestWindowS)
                break;
            if (!inc.chosen[seed] || visited[seed])
                continue;
            const std::vector<std::uint32_t> window =
                windowAround(inc, containing, seed, windowSets, stamp, ++mark);
            for (const std::uint32_t s : window)
                visited[s] = 1;
            SetCoverProblem sub = windowProblem(inc, containing, window, options.windowCandidates,
                                                candidates, scratch, stamp, ++mark);
            // What is left once the window's problem is built, which takes time too.
            const double solveS = std::min(options.windowTimeLimitS,
                                           options.timeLimitS - detail::secondsSince(began));
            if (solveS < kShortestWindowS)
                break;
            const auto replacement =
                solveWindow(inc, std::move(sub), candidates, window.size(), solveS, report);
            if (!replacement || !exchange(inc, window, *replacement))
                continue;
            report.removed += window.size() - replacement->size();
            if (replacement->size() == window.size()) {
                ++report.slackWindows;
                continue;
            }
            ++report.improvedWindows;
            improvedThisRound = true;
            for (const std::uint32_t s : *replacement)
                visited[s] = 1;
        }
        report.rounds = round + 1;
        // The same windows would find nothing again: larger ones (when the plan has more).
        if (!improvedThisRound) {
            if (windowSets >= solution.chosen.size())
                break;
            windowSets += windowSets / 2;
        }
    }
    report.seconds = detail::secondsSince(began);
    if (report.removed == 0 && report.slackWindows == 0)
        return solution; // nothing exchanged: the plan as it came
    SetCoverSolution searched;
    for (std::uint32_t s = 0; s < problem.sets.size(); ++s)
        if (inc.chosen[s])
            searched.chosen.push_back(s);
    searched.coveredWeight = coveredWeight(problem, searched.chosen);
    searched.reachedTarget = searched.coveredWeight >= problem.target * (1.0 - 1e-12);
    // The exchanges were taken on the running total; recounted from scratch it could in theory
    // fall short by rounding, and then the plan as it came is the answer.
    return searched.reachedTarget ? searched : solution;
}

} // namespace geocover::planning
