#include "planning/set_cover.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <functional>
#include <queue>
#include <utility>

namespace geocover::planning {
namespace {

// Relative slack on the target: sums of many area weights carry rounding.
constexpr double kTargetSlack = 1e-12;

bool reaches(double covered, double target) {
    return covered >= target - kTargetSlack * std::max(1.0, target);
}

double gainOf(const SetCoverProblem& p, std::uint32_t s, const std::vector<std::uint8_t>& cov) {
    double g = 0.0;
    for (const std::uint32_t e : p.sets[s])
        if (!cov[e])
            g += p.weight[e];
    return g;
}

// How many chosen sets cover each element.
std::vector<std::uint32_t> multiplicity(const SetCoverProblem& p,
                                        const std::vector<std::uint32_t>& chosen) {
    std::vector<std::uint32_t> m(p.weight.size(), 0);
    for (const std::uint32_t s : chosen)
        for (const std::uint32_t e : p.sets[s])
            ++m[e];
    return m;
}

double uniqueWeight(const SetCoverProblem& p, std::uint32_t s,
                    const std::vector<std::uint32_t>& m) {
    double w = 0.0;
    for (const std::uint32_t e : p.sets[s])
        if (m[e] == 1)
            w += p.weight[e];
    return w;
}

} // namespace

double coveredWeight(const SetCoverProblem& problem, const std::vector<std::uint32_t>& chosen) {
    std::vector<std::uint8_t> cov(problem.weight.size(), 0);
    double w = 0.0;
    for (const std::uint32_t s : chosen)
        for (const std::uint32_t e : problem.sets[s])
            if (!cov[e]) {
                cov[e] = 1;
                w += problem.weight[e];
            }
    return w;
}

SetCoverSolution lazyGreedyCover(const SetCoverProblem& problem,
                                 const std::vector<std::uint8_t>* covered) {
    std::vector<std::uint8_t> cov =
        covered ? *covered : std::vector<std::uint8_t>(problem.weight.size(), 0);
    SetCoverSolution solution;
    for (std::size_t e = 0; e < cov.size(); ++e)
        if (cov[e])
            solution.coveredWeight += problem.weight[e];
    // (gain, −index): the larger gain first, the lower index on ties.
    using Entry = std::pair<double, std::int64_t>;
    std::priority_queue<Entry> queue;
    for (std::uint32_t s = 0; s < problem.sets.size(); ++s) {
        const double g = gainOf(problem, s, cov);
        if (g > 0.0)
            queue.emplace(g, -static_cast<std::int64_t>(s));
    }
    while (!queue.empty() && !reaches(solution.coveredWeight, problem.target)) {
        const auto [stale, negIndex] = queue.top();
        queue.pop();
        const auto s = static_cast<std::uint32_t>(-negIndex);
        const double g = gainOf(problem, s, cov);
        if (!(g > 0.0))
            continue;
        // Gains only shrink as elements get covered: a fresh gain still at the top is the best.
        if (!queue.empty() && g < queue.top().first) {
            queue.emplace(g, negIndex);
            continue;
        }
        solution.chosen.push_back(s);
        solution.coveredWeight += g;
        for (const std::uint32_t e : problem.sets[s])
            cov[e] = 1;
    }
    solution.reachedTarget = reaches(solution.coveredWeight, problem.target);
    return solution;
}

SetCoverSolution pruneCover(const SetCoverProblem& problem, SetCoverSolution solution) {
    const std::size_t k = solution.chosen.size();
    std::vector<std::uint32_t> m = multiplicity(problem, solution.chosen);
    // The chosen sets containing each element, by position in `chosen`.
    std::vector<std::vector<std::uint32_t>> containing(problem.weight.size());
    for (std::uint32_t c = 0; c < k; ++c)
        for (const std::uint32_t e : problem.sets[solution.chosen[c]])
            containing[e].push_back(c);
    std::vector<double> unique(k, 0.0);
    for (std::uint32_t c = 0; c < k; ++c)
        unique[c] = uniqueWeight(problem, solution.chosen[c], m);
    double covered = coveredWeight(problem, solution.chosen);
    std::vector<std::uint8_t> alive(k, 1);
    // Min-heap of (unique weight, position); entries go stale as unique weights grow. Unique
    // weights only grow and the slack only shrinks, so once the smallest is too large to drop
    // nothing can be dropped any more.
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
    for (std::uint32_t c = 0; c < k; ++c)
        heap.emplace(unique[c], c);
    while (!heap.empty()) {
        const auto [u, c] = heap.top();
        heap.pop();
        if (!alive[c] || u != unique[c])
            continue;
        if (!reaches(covered - u, problem.target))
            break;
        alive[c] = 0;
        covered -= u;
        for (const std::uint32_t e : problem.sets[solution.chosen[c]]) {
            if (--m[e] != 1)
                continue;
            for (const std::uint32_t t : containing[e])
                if (alive[t]) {
                    unique[t] += problem.weight[e];
                    heap.emplace(unique[t], t);
                    break;
                }
        }
    }
    std::vector<std::uint32_t> kept;
    for (std::uint32_t c = 0; c < k; ++c)
        if (alive[c])
            kept.push_back(solution.chosen[c]);
    solution.chosen = std::move(kept);
    solution.coveredWeight = coveredWeight(problem, solution.chosen);
    solution.reachedTarget = reaches(solution.coveredWeight, problem.target);
    return solution;
}

SetCoverSolution swapImprove(const SetCoverProblem& problem, SetCoverSolution solution,
                             std::size_t maxTries) {
    if (!solution.reachedTarget || solution.chosen.size() < 2)
        return solution;
    std::vector<std::uint8_t> isChosen(problem.sets.size(), 0);
    for (const std::uint32_t s : solution.chosen)
        isChosen[s] = 1;
    // Candidates containing each element: a replacement must cover what the pair alone covers.
    std::vector<std::vector<std::uint32_t>> containing(problem.weight.size());
    for (std::uint32_t s = 0; s < problem.sets.size(); ++s)
        for (const std::uint32_t e : problem.sets[s])
            containing[e].push_back(s);
    std::size_t tries = 0;
    bool improved = true;
    while (improved && tries < maxTries) {
        improved = false;
        std::vector<std::uint32_t> m = multiplicity(problem, solution.chosen);
        const double covered = coveredWeight(problem, solution.chosen);
        for (std::size_t a = 0; a < solution.chosen.size() && !improved; ++a)
            for (std::size_t b = a + 1; b < solution.chosen.size() && !improved; ++b) {
                const std::uint32_t sa = solution.chosen[a], sb = solution.chosen[b];
                // Elements only the pair covers: what removing both would lose.
                const auto inSet = [&](std::uint32_t set, std::uint32_t e) {
                    return std::binary_search(problem.sets[set].begin(), problem.sets[set].end(),
                                              e);
                };
                std::vector<std::uint32_t> lostElements;
                double lost = 0.0;
                for (const std::uint32_t e : problem.sets[sa])
                    if (m[e] == 1u + (inSet(sb, e) ? 1u : 0u)) {
                        lostElements.push_back(e);
                        lost += problem.weight[e];
                    }
                for (const std::uint32_t e : problem.sets[sb])
                    if (m[e] == 1u && !inSet(sa, e)) {
                        lostElements.push_back(e);
                        lost += problem.weight[e];
                    }
                if (lostElements.empty())
                    continue;
                // Only candidates that contain the heaviest lost element can make up for it.
                const std::uint32_t pivot = *std::max_element(
                    lostElements.begin(), lostElements.end(),
                    [&](auto x, auto y) { return problem.weight[x] < problem.weight[y]; });
                for (const std::uint32_t c : containing[pivot]) {
                    if (isChosen[c] || ++tries > maxTries)
                        continue;
                    double regained = 0.0;
                    for (const std::uint32_t e : lostElements)
                        if (std::binary_search(problem.sets[c].begin(), problem.sets[c].end(), e))
                            regained += problem.weight[e];
                    if (!reaches(covered - lost + regained, problem.target))
                        continue;
                    isChosen[sa] = isChosen[sb] = 0;
                    isChosen[c] = 1;
                    solution.chosen.erase(solution.chosen.begin() + static_cast<long>(b));
                    solution.chosen[a] = c;
                    improved = true;
                    break;
                }
            }
    }
    solution.coveredWeight = coveredWeight(problem, solution.chosen);
    solution.reachedTarget = reaches(solution.coveredWeight, problem.target);
    return solution;
}

SetCoverProblem relaxByGroups(const SetCoverProblem& problem,
                              const std::vector<std::uint32_t>& groupOf, std::uint32_t groups) {
    SetCoverProblem relaxed;
    relaxed.target = problem.target;
    relaxed.weight.assign(groups, 0.0);
    for (std::size_t e = 0; e < problem.weight.size(); ++e)
        relaxed.weight[groupOf[e]] += problem.weight[e];
    relaxed.sets.resize(problem.sets.size());
    for (std::size_t s = 0; s < problem.sets.size(); ++s) {
        std::vector<std::uint32_t>& out = relaxed.sets[s];
        for (const std::uint32_t e : problem.sets[s])
            out.push_back(groupOf[e]);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }
    return relaxed;
}

SetCoverProblem mergeIdenticalElements(const SetCoverProblem& problem) {
    std::vector<std::vector<std::uint32_t>> containing(problem.weight.size());
    for (std::uint32_t s = 0; s < problem.sets.size(); ++s)
        for (const std::uint32_t e : problem.sets[s])
            containing[e].push_back(s);
    SetCoverProblem merged;
    merged.target = problem.target;
    merged.sets.resize(problem.sets.size());
    std::map<std::vector<std::uint32_t>, std::uint32_t> atomOf;
    for (std::uint32_t e = 0; e < problem.weight.size(); ++e) {
        if (containing[e].empty() || !(problem.weight[e] > 0.0))
            continue; // no candidate sees it: it can never count towards the target
        const auto [it, fresh] =
            atomOf.emplace(containing[e], static_cast<std::uint32_t>(merged.weight.size()));
        if (fresh) {
            merged.weight.push_back(0.0);
            for (const std::uint32_t s : containing[e])
                merged.sets[s].push_back(it->second);
        }
        merged.weight[it->second] += problem.weight[e];
    }
    return merged;
}

} // namespace geocover::planning
