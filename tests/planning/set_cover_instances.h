#pragma once

// Set-cover instances for the solvers' tests: random problems and the brute-force optimum.

#include "planning/set_cover.h"

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace geocover::testing {

using planning::coveredWeight;
using planning::SetCoverProblem;

// The fewest sets reaching the target, by trying every subset.
inline std::size_t bruteForce(const SetCoverProblem& p) {
    std::size_t best = p.sets.size() + 1;
    for (std::uint32_t mask = 0; mask < (1u << p.sets.size()); ++mask) {
        std::vector<std::uint32_t> chosen;
        for (std::uint32_t s = 0; s < p.sets.size(); ++s)
            if (mask & (1u << s))
                chosen.push_back(s);
        if (chosen.size() < best && coveredWeight(p, chosen) >= p.target * (1 - 1e-12))
            best = chosen.size();
    }
    return best;
}

// Each set holds each element with probability 0.3, and every element is in some set; weights
// in [0.5, 2]; the target `share` of the total.
inline SetCoverProblem randomProblem(std::mt19937& rng, int sets, int elements, double share) {
    SetCoverProblem p;
    std::uniform_real_distribution<double> w(0.5, 2.0), u(0.0, 1.0);
    for (int e = 0; e < elements; ++e)
        p.weight.push_back(w(rng));
    p.sets.resize(static_cast<std::size_t>(sets));
    for (int s = 0; s < sets; ++s)
        for (int e = 0; e < elements; ++e)
            if (u(rng) < 0.3)
                p.sets[static_cast<std::size_t>(s)].push_back(static_cast<std::uint32_t>(e));
    // Every element in at least one set, so the full target is reachable.
    for (int e = 0; e < elements; ++e)
        p.sets[static_cast<std::size_t>(e % sets)].push_back(static_cast<std::uint32_t>(e));
    for (auto& s : p.sets) {
        std::sort(s.begin(), s.end());
        s.erase(std::unique(s.begin(), s.end()), s.end());
    }
    double total = 0;
    for (double x : p.weight)
        total += x;
    p.target = share * total;
    return p;
}

// Trial k of a series mixing targets and weights: a full target, 90 % or 60 % in turn, and
// every fourth a few heavy elements (where the knapsack side of a partial target matters).
inline SetCoverProblem mixedProblem(std::mt19937& rng, int k, int sets, int elements) {
    const double share = k % 3 == 0 ? 1.0 : (k % 3 == 1 ? 0.9 : 0.6);
    SetCoverProblem p = randomProblem(rng, sets, elements, share);
    if (k % 4 == 3)
        for (std::size_t e = 0; e < p.weight.size(); e += 3)
            p.weight[e] *= 10;
    double total = 0;
    for (const double w : p.weight)
        total += w;
    p.target = share * total;
    return p;
}

} // namespace geocover::testing
