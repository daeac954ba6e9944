#include "planning/set_cover.h"

#include "seconds_since.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <queue>
#include <unordered_map>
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

// The merge by each element's exact candidate list (compressed rows, compared in full): the
// fallback when the signatures below ever mistake two lists for one.
SetCoverProblem mergeByLists(const SetCoverProblem& problem, std::vector<std::uint32_t>* atomOf) {
    const std::size_t n = problem.weight.size();
    // The candidates containing each element, in compressed rows (ascending: sets in order).
    std::vector<std::uint64_t> offset(n + 1, 0);
    for (const auto& set : problem.sets)
        for (const std::uint32_t e : set)
            ++offset[e + 1];
    for (std::size_t e = 0; e < n; ++e)
        offset[e + 1] += offset[e];
    std::vector<std::uint32_t> containing(offset[n]);
    {
        std::vector<std::uint64_t> at(offset.begin(), offset.end() - 1);
        for (std::uint32_t s = 0; s < problem.sets.size(); ++s)
            for (const std::uint32_t e : problem.sets[s])
                containing[at[e]++] = s;
    }
    const auto listOf = [&](std::size_t e) {
        return std::pair(containing.begin() + static_cast<std::ptrdiff_t>(offset[e]),
                         containing.begin() + static_cast<std::ptrdiff_t>(offset[e + 1]));
    };
    const auto hashOf = [&](std::size_t e) {
        std::uint64_t h = 0x9E3779B97F4A7C15ull ^ (offset[e + 1] - offset[e]);
        for (auto [it, last] = listOf(e); it != last; ++it) {
            h ^= *it + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
            h *= 0xBF58476D1CE4E5B9ull;
        }
        return h;
    };
    std::vector<std::uint64_t> hash(n, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
        for (std::size_t e = r.begin(); e != r.end(); ++e)
            hash[e] = hashOf(e);
    });
    SetCoverProblem merged;
    merged.target = problem.target;
    std::vector<std::uint32_t> atom(n, std::numeric_limits<std::uint32_t>::max());
    // Atoms numbered by their first element, as the lists were met in element order.
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> byHash; // hash -> atoms
    std::vector<std::uint32_t> firstOf; // per atom: its first element
    byHash.reserve(n);
    for (std::uint32_t e = 0; e < n; ++e) {
        if (offset[e + 1] == offset[e] || !(problem.weight[e] > 0.0))
            continue; // no candidate sees it: it can never count towards the target
        auto& bucket = byHash[hash[e]];
        const auto [b, l] = listOf(e);
        for (const std::uint32_t a : bucket) {
            const auto [fb, fl] = listOf(firstOf[a]);
            if (std::equal(b, l, fb, fl)) {
                atom[e] = a;
                break;
            }
        }
        if (atom[e] == std::numeric_limits<std::uint32_t>::max()) {
            atom[e] = static_cast<std::uint32_t>(firstOf.size());
            bucket.push_back(atom[e]);
            firstOf.push_back(e);
            merged.weight.push_back(0.0);
        }
        merged.weight[atom[e]] += problem.weight[e];
    }
    // Each set holds every element of an atom or none, so its atoms are its elements that came
    // first in theirs — ascending, as atoms are numbered in element order. One set per task.
    merged.sets.resize(problem.sets.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, problem.sets.size(), 16),
                      [&](const auto& r) {
                          for (std::size_t s = r.begin(); s != r.end(); ++s)
                              for (const std::uint32_t e : problem.sets[s])
                                  if (atom[e] != std::numeric_limits<std::uint32_t>::max() &&
                                      firstOf[atom[e]] == e)
                                      merged.sets[s].push_back(atom[e]);
                      });
    if (atomOf)
        *atomOf = std::move(atom);
    return merged;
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
                             int maxPasses) {
    if (!solution.reachedTarget || solution.chosen.size() < 2)
        return solution;
    const std::size_t n = problem.weight.size(), m = problem.sets.size();
    // Per element: how many chosen sets cover it and the XOR of their indices (the one set
    // itself where only one does); per chosen set the weight only it covers.
    std::vector<std::uint32_t> count(n, 0), owner(n, 0);
    std::vector<std::uint8_t> isChosen(m, 0);
    std::vector<double> unique(m, 0.0);
    const auto toggle = [&](std::uint32_t s, bool in) {
        isChosen[s] = in ? 1 : 0;
        for (const std::uint32_t e : problem.sets[s]) {
            count[e] = in ? count[e] + 1 : count[e] - 1;
            owner[e] ^= s;
        }
    };
    for (const std::uint32_t s : solution.chosen)
        toggle(s, true);
    double covered = 0.0;
    // The chosen sets by unique weight, smallest first (the cheapest ones to give up).
    std::vector<std::uint32_t> cheapest;
    const auto settle = [&] {
        covered = 0.0;
        for (const std::uint32_t s : solution.chosen)
            unique[s] = 0.0;
        for (std::size_t e = 0; e < n; ++e) {
            if (count[e] > 0)
                covered += problem.weight[e];
            if (count[e] == 1)
                unique[owner[e]] += problem.weight[e];
        }
        cheapest = solution.chosen;
        std::sort(cheapest.begin(), cheapest.end(), [&](std::uint32_t a, std::uint32_t b) {
            return unique[a] < unique[b] || (unique[a] == unique[b] && a < b);
        });
        cheapest.resize(std::min<std::size_t>(cheapest.size(), 4));
    };
    settle();
    std::vector<std::uint32_t> stamp(n, std::numeric_limits<std::uint32_t>::max());
    // Per chosen set: its unique weight the candidate c at hand covers too (when touchedBy = c).
    std::vector<double> back(m, 0.0);
    std::vector<std::uint32_t> touchedBy(m, std::numeric_limits<std::uint32_t>::max());
    std::vector<std::uint32_t> touched;
    std::vector<std::pair<double, std::uint32_t>> pick; // (r, chosen set)
    const auto inSet = [&](std::uint32_t set, std::uint32_t e) {
        return std::binary_search(problem.sets[set].begin(), problem.sets[set].end(), e);
    };
    // What dropping a and b loses once c is in: what only they cover and c does not.
    const auto lossOf = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        double loss = 0.0;
        for (const std::uint32_t e : problem.sets[a])
            if (stamp[e] != c && count[e] == 1u + (inSet(b, e) ? 1u : 0u))
                loss += problem.weight[e];
        for (const std::uint32_t e : problem.sets[b])
            if (stamp[e] != c && count[e] == 1u && !inSet(a, e))
                loss += problem.weight[e];
        return loss;
    };
    // For each unchosen candidate c the pairs it could replace, cheapest first: a pair loses at
    // least the unique weights c does not cover again (r below), so only the few chosen sets
    // with the smallest r are worth the exact count. Any improvement found is applied at once.
    bool improved = true;
    for (int pass = 0; improved && pass < maxPasses; ++pass) {
        improved = false;
        for (std::uint32_t c = 0; c < m; ++c) {
            if (isChosen[c] || problem.sets[c].empty())
                continue;
            double gain = 0.0;
            touched.clear();
            for (const std::uint32_t e : problem.sets[c]) {
                stamp[e] = c;
                if (count[e] == 0)
                    gain += problem.weight[e];
                else if (count[e] == 1) {
                    const std::uint32_t a = owner[e];
                    if (touchedBy[a] != c) {
                        touchedBy[a] = c;
                        back[a] = 0.0;
                        touched.push_back(a);
                    }
                    back[a] += problem.weight[e];
                }
            }
            pick.clear();
            for (const std::uint32_t a : touched)
                pick.emplace_back(unique[a] - back[a], a);
            for (const std::uint32_t a : cheapest)
                if (touchedBy[a] != c)
                    pick.emplace_back(unique[a], a);
            const std::size_t keep = std::min<std::size_t>(pick.size(), 4);
            std::partial_sort(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(keep),
                              pick.end());
            std::uint32_t dropA = 0, dropB = 0;
            bool found = false;
            for (std::size_t i = 0; i < keep && !found; ++i)
                for (std::size_t j = i + 1; j < keep && !found; ++j) {
                    if (!reaches(covered + gain - pick[i].first - pick[j].first, problem.target))
                        break; // the rest of j only costs more

                    const double loss = lossOf(pick[i].second, pick[j].second, c);
                    if (reaches(covered + gain - loss, problem.target)) {
                        dropA = pick[i].second;
                        dropB = pick[j].second;
                        found = true;
                    }
                }
            if (!found)
                continue;
            toggle(dropA, false);
            toggle(dropB, false);
            toggle(c, true);
            std::erase_if(solution.chosen,
                          [&](std::uint32_t s) { return s == dropA || s == dropB; });
            solution.chosen.push_back(c);
            settle();
            improved = true;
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

namespace {
SetCoverProblem mergeBySignatures(const SetCoverProblem& problem,
                                  std::vector<std::vector<std::uint32_t>>* inPlace,
                                  std::vector<std::uint32_t>* atomOf);
} // namespace

SetCoverProblem mergeIdenticalElements(const SetCoverProblem& problem) {
    return mergeIdenticalElements(problem, nullptr);
}

SetCoverProblem mergeIdenticalElements(const SetCoverProblem& problem,
                                       std::vector<std::uint32_t>* atomOf) {
    return mergeBySignatures(problem, nullptr, atomOf);
}

SetCoverProblem mergeIdenticalElements(SetCoverProblem&& problem,
                                       std::vector<std::uint32_t>* atomOf) {
    return mergeBySignatures(problem, &problem.sets, atomOf);
}

namespace {

// The merge; with `inPlace` (the problem's own sets) the merged sets are made by filtering
// those in place, not copied (at 1M samples the copy's fresh memory cost more than the rest).
SetCoverProblem mergeBySignatures(const SetCoverProblem& problem,
                                  std::vector<std::vector<std::uint32_t>>* inPlace,
                                  std::vector<std::uint32_t>* atomOf) {
    const std::size_t n = problem.weight.size(), m = problem.sets.size();
    // Each element's signature: two sums (mod 2^64) of independent random keys of the sets
    // containing it — order-free, so the sets are streamed in parallel into small per-thread
    // arrays instead of building every element's list (32M pairs at 1M samples). Elements with
    // equal signatures are grouped, then the grouping is checked exactly (below), so a
    // collision can cost time, never a wrong merge.
    struct Signature {
        std::uint64_t a = 0, b = 0;
        std::uint32_t sets = 0;
    };
    const auto key = [](std::uint64_t x) { // splitmix64
        x += 0x9E3779B97F4A7C15ull;
        x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
        x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
        return x ^ (x >> 31);
    };
    tbb::enumerable_thread_specific<std::vector<Signature>> partial(
        [n] { return std::vector<Signature>(n); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 64), [&](const auto& r) {
        std::vector<Signature>& sig = partial.local();
        for (std::size_t s = r.begin(); s != r.end(); ++s) {
            const std::uint64_t ka = key(s), kb = key(s ^ 0x5851F42D4C957F2Dull);
            for (const std::uint32_t e : problem.sets[s]) {
                sig[e].a += ka;
                sig[e].b += kb;
                ++sig[e].sets;
            }
        }
    });
    std::vector<Signature> sig(n);
    for (const std::vector<Signature>& part : partial)
        for (std::size_t e = 0; e < n; ++e) {
            sig[e].a += part[e].a;
            sig[e].b += part[e].b;
            sig[e].sets += part[e].sets;
        }
    SetCoverProblem merged;
    merged.target = problem.target;
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> atom(n, kNone);
    std::vector<std::uint32_t> firstOf, size; // per atom: its first element, its elements
    // Atoms by signature a: the first one in `byA`, the others with the same a chained.
    std::unordered_map<std::uint64_t, std::uint32_t> byA;
    std::vector<std::uint32_t> sameA;
    byA.reserve(n);
    firstOf.reserve(n);
    for (std::uint32_t e = 0; e < n; ++e) {
        if (sig[e].sets == 0 || !(problem.weight[e] > 0.0))
            continue; // no candidate sees it: it can never count towards the target
        const auto [it, fresh] = byA.try_emplace(sig[e].a, kNone);
        for (std::uint32_t x = it->second; x != kNone; x = sameA[x]) {
            const Signature& f = sig[firstOf[x]];
            if (f.b == sig[e].b && f.sets == sig[e].sets) {
                atom[e] = x;
                break;
            }
        }
        if (atom[e] == kNone) {
            atom[e] = static_cast<std::uint32_t>(firstOf.size());
            sameA.push_back(it->second);
            it->second = atom[e];
            firstOf.push_back(e);
            size.push_back(0);
            merged.weight.push_back(0.0);
        }
        ++size[atom[e]];
        merged.weight[atom[e]] += problem.weight[e];
    }
    std::atomic<bool> exact = true;
    tbb::enumerable_thread_specific<std::vector<std::uint32_t>> counts(
        [&] { return std::vector<std::uint32_t>(firstOf.size(), 0); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 16), [&](const auto& r) {
        std::vector<std::uint32_t>& count = counts.local();
        std::vector<std::uint32_t> touched;
        for (std::size_t s = r.begin(); s != r.end() && exact.load(std::memory_order_relaxed);
             ++s) {
            touched.clear();
            for (const std::uint32_t e : problem.sets[s])
                if (atom[e] != kNone && count[atom[e]]++ == 0)
                    touched.push_back(atom[e]);
            for (const std::uint32_t x : touched) {
                if (count[x] != size[x])
                    exact = false;
                count[x] = 0;
            }
        }
    });
    if (!exact)
        return mergeByLists(problem, atomOf);
    // Each set holds every element of an atom or none, so its atoms are its elements that came
    // first in theirs — ascending, as atoms are numbered in element order. One set per task.
    const auto first = [&](std::uint32_t e) { return atom[e] != kNone && firstOf[atom[e]] == e; };
    if (inPlace) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 16), [&](const auto& r) {
            for (std::size_t s = r.begin(); s != r.end(); ++s) {
                std::vector<std::uint32_t>& set = (*inPlace)[s];
                std::size_t kept = 0;
                for (const std::uint32_t e : set) // writes never pass the reads
                    if (first(e))
                        set[kept++] = atom[e];
                set.resize(kept);
            }
        });
        merged.sets = std::move(*inPlace);
    } else {
        merged.sets.resize(m);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 16), [&](const auto& r) {
            for (std::size_t s = r.begin(); s != r.end(); ++s) {
                std::vector<std::uint32_t>& out = merged.sets[s];
                out.reserve(static_cast<std::size_t>(
                    std::count_if(problem.sets[s].begin(), problem.sets[s].end(), first)));
                for (const std::uint32_t e : problem.sets[s])
                    if (first(e))
                        out.push_back(atom[e]);
            }
        });
    }
    if (atomOf)
        *atomOf = std::move(atom);
    return merged;
}

// The fractional knapsack min { Σ λ_e·y_e : 0 ≤ y ≤ 1, Σ w_e·y_e ≥ 1 } over the elements in
// `order` (those with weight; reordered), exactly: the cheapest λ per weight first. Only the
// cheapest prefix that reaches the target is needed in order: halves are split off by selection
// (linear on average) while the cheaper half alone does not reach it, then the rest is sorted.
// `y` (when given, sized to every element) gets the minimiser.
double cheapestKnapsack(const std::vector<double>& lambda, const std::vector<double>& w,
                        std::vector<std::uint32_t>& order, std::vector<double>* y) {
    const auto cheaper = [&](std::uint32_t a, std::uint32_t b) {
        const double ra = lambda[a] / w[a], rb = lambda[b] / w[b];
        return ra < rb || (ra == rb && a < b);
    };
    std::size_t lo = 0, hi = order.size();
    double before = 0.0; // weight of order[0, lo), all of it taken
    while (hi - lo > 64) {
        const std::size_t mid = lo + (hi - lo) / 2;
        const auto at = [&](std::size_t k) { return order.begin() + static_cast<long>(k); };
        std::nth_element(at(lo), at(mid), at(hi), cheaper);
        double half = 0.0;
        for (std::size_t k = lo; k < mid; ++k)
            half += w[order[k]];
        if (before + half >= 1.0) {
            hi = mid;
        } else {
            before += half;
            lo = mid;
        }
    }
    std::sort(order.begin() + static_cast<long>(lo), order.begin() + static_cast<long>(hi),
              cheaper);
    if (y)
        std::fill(y->begin(), y->end(), 0.0);
    double filled = 0.0, value = 0.0;
    for (std::size_t k = 0; k < hi; ++k) {
        const std::uint32_t e = order[k];
        if (filled >= 1.0)
            break;
        const double take = std::min(1.0, (1.0 - filled) / w[e]);
        if (y)
            (*y)[e] = take;
        filled += take * w[e];
        value += take * lambda[e];
    }
    return value;
}

// Each set's load Σ_{e∈s} λ_e, one set per task (deterministic: no shared sums).
std::vector<double> loadsOf(const SetCoverProblem& problem, const std::vector<double>& lambda) {
    std::vector<double> load(problem.sets.size(), 0.0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, load.size(), 64), [&](const auto& r) {
        for (std::size_t s = r.begin(); s != r.end(); ++s) {
            double sum = 0.0;
            for (const std::uint32_t e : problem.sets[s])
                sum += lambda[e];
            load[s] = sum;
        }
    });
    return load;
}

// One pass towards a packing: λ_e ← λ_e / (the largest load Σ_{f∈s} λ_f of a set s holding e).
// Whatever λ ≥ 0 was, every set's load is ≤ 1 after it (each of its elements is divided by at
// least the set's own load), so no reduced cost is negative and L(λ) is the knapsack alone;
// from a packing the pass only raises λ (every divisor ≤ 1), so repeated passes climb towards
// a maximal packing — each element in a set at load 1. Elements in no set keep their λ.
void scaleToPacking(const SetCoverProblem& problem, std::vector<double>& lambda) {
    const std::size_t n = lambda.size(), m = problem.sets.size();
    const std::vector<double> load = loadsOf(problem, lambda);
    tbb::enumerable_thread_specific<std::vector<double>> partial(
        [n] { return std::vector<double>(n, 0.0); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 64), [&](const auto& r) {
        std::vector<double>& most = partial.local();
        for (std::size_t s = r.begin(); s != r.end(); ++s)
            for (const std::uint32_t e : problem.sets[s])
                most[e] = std::max(most[e], load[s]);
    });
    std::vector<double> most(n, 0.0);
    for (const std::vector<double>& part : partial)
        for (std::size_t e = 0; e < n; ++e)
            most[e] = std::max(most[e], part[e]);
    for (std::size_t e = 0; e < n; ++e)
        if (most[e] > 0.0)
            lambda[e] /= most[e];
}
} // namespace

SetCoverProblem withoutDominatedSets(const SetCoverProblem& problem,
                                     std::vector<std::uint32_t>* kept) {
    const std::size_t n = problem.weight.size(), m = problem.sets.size();
    std::vector<std::vector<std::uint32_t>> containing(n);
    for (std::uint32_t s = 0; s < m; ++s)
        for (const std::uint32_t e : problem.sets[s])
            containing[e].push_back(s);
    // A is dropped when a set B holds all of it and more, or the same and B comes first: every
    // dropped set then lies in one that is not dropped (follow the chain to a maximal one).
    std::vector<std::uint8_t> dominated(m, 0);
    tbb::parallel_for(
        tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(m), 8), [&](const auto& r) {
            for (std::uint32_t a = r.begin(); a != r.end(); ++a) {
                const auto& A = problem.sets[a];
                if (A.empty()) {
                    dominated[a] = 1;
                    continue;
                }
                std::uint32_t rarest = A.front();
                for (const std::uint32_t e : A)
                    if (containing[e].size() < containing[rarest].size())
                        rarest = e;
                for (const std::uint32_t b : containing[rarest]) {
                    const auto& B = problem.sets[b];
                    if (b == a || B.size() < A.size() || (B.size() == A.size() && b > a))
                        continue;
                    if (std::includes(B.begin(), B.end(), A.begin(), A.end())) {
                        dominated[a] = 1;
                        break;
                    }
                }
            }
        });
    SetCoverProblem out;
    out.weight = problem.weight;
    out.target = problem.target;
    if (kept)
        kept->clear();
    for (std::uint32_t s = 0; s < m; ++s)
        if (!dominated[s]) {
            out.sets.push_back(problem.sets[s]);
            if (kept)
                kept->push_back(s);
        }
    return out;
}

// The Lagrangian bound. Write the partial-cover LP as
//
//     LP = min Σ_s x_s  s.t.  y_e − Σ_{s∋e} x_s ≤ 0 (every e),  Σ_e w_e·y_e ≥ T,  0 ≤ x, y ≤ 1.
//
// For multipliers λ ≥ 0 on the coupling rows let
//
//     L(λ) = min { Σ_s x_s + Σ_e λ_e·(y_e − Σ_{s∋e} x_s) : 0 ≤ x, y ≤ 1, Σ_e w_e·y_e ≥ T }.
//
// Validity: any plan reaching the target gives an (x, y) (x_s = chosen, y_e = covered) that lies
// in the set minimised over and makes every bracket ≤ 0, so L(λ) ≤ Σ_s x_s = the plan's size;
// with OPT the fewest sets of any such plan, L(λ) ≤ LP ≤ OPT for every λ ≥ 0 (weak duality). The
// minimum separates: Σ_s min(0, 1 − Σ_{e∈s} λ_e) (each x_s alone at 0 or 1) plus the fractional
// knapsack min { Σ λ_e·y_e : 0 ≤ y ≤ 1, Σ w_e·y_e ≥ T }, solved exactly by taking the elements
// in ascending λ_e / w_e until their weight reaches T (the last one in part). Both terms are
// computed exactly for the λ at hand, so whatever the subgradient steps do, the best value seen
// is a certified bound; only its tightness depends on them. The value returned is shaded by a
// relative 1e-9 for the rounding of those sums.
double lagrangianValue(const SetCoverProblem& problem, const std::vector<double>& multipliers) {
    const std::size_t n = problem.weight.size();
    if (!(problem.target > 0.0))
        return 0.0;
    if (multipliers.size() != n)
        return -std::numeric_limits<double>::infinity();
    std::vector<double> w(n, 0.0), lambda(n, 0.0);
    std::vector<std::uint32_t> order;
    double total = 0.0;
    for (std::size_t e = 0; e < n; ++e) {
        lambda[e] = std::max(0.0, multipliers[e]); // λ < 0 is not a multiplier: read as 0
        if (problem.weight[e] > 0.0) {
            w[e] = problem.weight[e] / problem.target;
            total += w[e];
            order.push_back(static_cast<std::uint32_t>(e));
        }
    }
    if (!reaches(total, 1.0))
        return -std::numeric_limits<double>::infinity(); // no y reaches the target: L = +inf
    double value = 0.0;
    for (const double load : loadsOf(problem, lambda))
        value += std::min(0.0, 1.0 - load);
    value += cheapestKnapsack(lambda, w, order, nullptr);
    return value - 1e-9 * std::max(1.0, std::abs(value));
}

namespace {
// `lambda` given `passes` packing passes (the later ones while `more` says there is time), kept
// with its value as the best when its exact value beats `best`.
void keepIfHigher(const SetCoverProblem& problem, std::vector<double> lambda, int passes,
                  const std::function<bool()>& more, double& best,
                  std::vector<double>& bestLambda) {
    for (int pass = 0; pass < passes && (pass == 0 || more()); ++pass)
        scaleToPacking(problem, lambda);
    const double value = lagrangianValue(problem, lambda);
    if (value > best) {
        best = value;
        bestLambda = std::move(lambda);
    }
}
} // namespace

double lagrangianLowerBound(const SetCoverProblem& problem, double upperBound, double timeLimitS,
                            int maxIterations) {
    return lagrangianLowerBound(problem, upperBound, timeLimitS, maxIterations, nullptr);
}

double lagrangianLowerBound(const SetCoverProblem& problem, double upperBound, double timeLimitS,
                            int maxIterations, std::vector<double>* multipliers,
                            LagrangianStats* stats, int raisePasses) {
    const auto began = std::chrono::steady_clock::now();
    using detail::secondsSince;
    LagrangianStats local;
    LagrangianStats& report = stats ? *stats : local;
    report = {};
    report.stopReason = "step limit";
    const std::size_t n = problem.weight.size(), m = problem.sets.size();
    if (!(problem.target > 0.0)) {
        report.stopReason = "no target";
        return 0.0;
    }
    double total = 0.0;
    for (const double w : problem.weight)
        total += std::max(0.0, w);
    // Elements in no set cannot count (y_e ≤ Σ x = 0): what the sets can reach at most.
    std::vector<std::uint8_t> inSome(n, 0);
    for (const auto& set : problem.sets)
        for (const std::uint32_t e : set)
            inSome[e] = 1;
    double reachable = 0.0;
    for (std::size_t e = 0; e < n; ++e)
        if (inSome[e])
            reachable += std::max(0.0, problem.weight[e]);
    if (!reaches(reachable, problem.target)) {
        report.stopReason = "unreachable target";
        return -1.0;
    }
    // Weights in units of the target (T = 1), elements with weight only.
    const double scale = 1.0 / problem.target;
    std::vector<double> w(n, 0.0);
    std::vector<std::uint32_t> weighted;
    for (std::size_t e = 0; e < n; ++e)
        if (problem.weight[e] > 0.0) {
            w[e] = problem.weight[e] * scale;
            weighted.push_back(static_cast<std::uint32_t>(e));
        }
    // Start at λ_e = w_e / (the heaviest set containing e): every set's multipliers then sum
    // to at most its own weight over itself, 1, so no reduced cost is negative, and L is the
    // knapsack alone — at least the area bound T / (heaviest set's weight), which λ_e = w_e /
    // (heaviest of all) gives, and more where parts of the panel are seen only by smaller sets
    // (rims, pockets). Elements in no set keep the global ratio (any λ ≥ 0 is valid).
    std::vector<double> heaviestOf(n, 0.0);
    double heaviest = 0.0;
    for (const auto& set : problem.sets) {
        double sw = 0.0;
        for (const std::uint32_t e : set)
            sw += w[e];
        heaviest = std::max(heaviest, sw);
        for (const std::uint32_t e : set)
            heaviestOf[e] = std::max(heaviestOf[e], sw);
    }
    std::vector<double> lambda(n, 0.0);
    if (multipliers && multipliers->size() == n)
        for (std::size_t e = 0; e < n; ++e)
            lambda[e] = std::max(0.0, (*multipliers)[e]);
    else
        for (std::size_t e = 0; e < n; ++e)
            lambda[e] = w[e] / (heaviestOf[e] > 0.0 ? heaviestOf[e] : heaviest);
    // The cold start, for a copy raised towards a maximal packing after the steps.
    const bool cold = !(multipliers && multipliers->size() == n);
    const std::vector<double> start = raisePasses > 0 && cold ? lambda : std::vector<double>{};
    std::vector<double> bestLambda;
    std::vector<double> reduced(m, 0.0), g(n, 0.0), y(n, 0.0);
    std::vector<std::uint32_t> order = weighted;
    double best = -std::numeric_limits<double>::infinity();
    // Warm multipliers are near the optimum already: smaller steps.
    double mu = multipliers && multipliers->size() == n ? 0.1 : 2.0;
    int sinceBest = 0;
    // Converged: the best value rose by less than kConvergedGain (relative) over the last
    // kConvergedWindow steps. Stopping there is as valid as at any step.
    constexpr int kConvergedWindow = 100;
    constexpr double kConvergedGain = 1e-4;
    std::vector<double> bestAt; // the best value after each step
    double lastStepS = 0.0;
    // After the steps, the raised start and one scaleToPacking pass on the best multipliers
    // (each a pass and an evaluation, about three steps' work): the steps stop that much earlier.
    const double kEndPassSteps = raisePasses > 0 ? 6.0 : 0.0;
    for (int it = 0; it < maxIterations; ++it) {
        // Stop before a step that would end past the limit (1.5 × the last step's duration as
        // its estimate: steps vary on a loaded machine), so the dual ends inside its time; the
        // first step always runs.
        const auto stepBegan = std::chrono::steady_clock::now();
        if (it > 0 && secondsSince(began) + (1.5 + kEndPassSteps) * lastStepS > timeLimitS) {
            report.stopReason = "time";
            break;
        }
        report.steps = it + 1;
        // Reduced costs, one set per task (deterministic: no shared sums).
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 64), [&](const auto& r) {
            for (std::size_t s = r.begin(); s != r.end(); ++s) {
                double sum = 0.0;
                for (const std::uint32_t e : problem.sets[s])
                    sum += lambda[e];
                reduced[s] = 1.0 - sum;
            }
        });
        double value = 0.0;
        std::fill(g.begin(), g.end(), 0.0);
        for (std::size_t s = 0; s < m; ++s)
            if (reduced[s] < 0.0) {
                value += reduced[s];
                for (const std::uint32_t e : problem.sets[s])
                    g[e] -= 1.0;
            }
        value += cheapestKnapsack(lambda, w, order, &y);
        if (it == 0 || value > best + 1e-12 * std::max(1.0, std::abs(best))) {
            best = value;
            sinceBest = 0;
            if (multipliers || raisePasses > 0)
                bestLambda = lambda;
        } else if (++sinceBest >= 20) {
            mu /= 2.0;
            sinceBest = 0;
        }
        // The known plan's size is as high as any bound can go.
        if (upperBound > 0.0 && best >= upperBound - 1e-9) {
            report.stopReason = "plan size reached";
            break;
        }
        bestAt.push_back(best);
        if (it >= kConvergedWindow &&
            best - bestAt[static_cast<std::size_t>(it - kConvergedWindow)] <
                kConvergedGain * std::max(1.0, std::abs(best))) {
            report.stopReason = "converged";
            break;
        }
        double norm = 0.0;
        for (std::size_t e = 0; e < n; ++e) {
            g[e] += y[e];
            // λ_e at 0 with a negative subgradient stays at 0: no direction there.
            if (lambda[e] <= 0.0 && g[e] < 0.0)
                g[e] = 0.0;
            norm += g[e] * g[e];
        }
        if (!(norm > 1e-18)) {
            report.stopReason = "optimal"; // a zero subgradient: λ is optimal, L(λ) = LP
            break;
        }
        if (mu < 1e-4) {
            report.stopReason = "step size exhausted";
            break;
        }
        const double aim = upperBound > best ? upperBound : 1.05 * best + 1e-3;
        const double step = mu * (aim - value) / norm;
        for (std::size_t e = 0; e < n; ++e)
            lambda[e] = std::max(0.0, lambda[e] + step * g[e]);
        lastStepS = secondsSince(stepBegan);
    }
    // The steps' best, shaded for rounding, against the raised start and the best multipliers
    // given one more packing pass (overloaded sets scaled down, slack ones' elements up): each
    // value is exact for its λ (lagrangianValue, shaded already), so the largest is certified.
    double result = best - 1e-9 * std::max(1.0, std::abs(best));
    const double stepsBest = result;
    // Each in the time the steps left for it; none when there was none (a spent budget: one
    // step). The raised start is a floor only: steps started from it improved on it less often,
    // halved their factor sooner and ended lower (nose cone 107.1 after 400 steps, not 109.6).
    const auto fits = [&] {
        return timeLimitS > 0.0 && secondsSince(began) + 3.0 * lastStepS <= timeLimitS;
    };
    if (!start.empty() && fits())
        keepIfHigher(problem, start, raisePasses, fits, result, bestLambda);
    if (raisePasses > 0 && bestLambda.size() == n && fits())
        keepIfHigher(problem, bestLambda, 1, fits, result, bestLambda);
    report.endPassGain = result - stepsBest;
    report.seconds = secondsSince(began);
    if (multipliers)
        *multipliers = std::move(bestLambda);
    return result;
}

} // namespace geocover::planning
