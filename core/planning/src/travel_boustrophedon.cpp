#include "planning/travel_path.h"

#include <algorithm>
#include <limits>

namespace geocover::planning {
namespace {

/// A set's boustrophedon sequence, entered at its front (forward) or its back (reversed).
struct SetRun {
    std::vector<TravelStop> stops;
    Vec3 front;
    Vec3 back;
};

struct Choice {
    int set = 0;
    bool reversed = false;
};

Vec3 entryOf(const SetRun& run, bool reversed) {
    return reversed ? run.back : run.front;
}
Vec3 exitOf(const SetRun& run, bool reversed) {
    return reversed ? run.front : run.back;
}

double linkLength(const SetRun& a, bool aReversed, const SetRun& b, bool bReversed) {
    return (entryOf(b, bReversed) - exitOf(a, aReversed)).norm();
}

/// Held–Karp over (set, entry end): the shortest open chain of all sets. 2^m · 2m states.
std::vector<Choice> exactSetOrder(const std::vector<SetRun>& runs) {
    const int m = static_cast<int>(runs.size());
    const int states = 2 * m;
    const std::size_t masks = std::size_t{1} << m;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> cost(masks * states, kInf);
    std::vector<int> parent(masks * states, -1);
    auto at = [states](std::size_t mask, int state) { return mask * states + state; };
    for (int s = 0; s < states; ++s)
        cost[at(std::size_t{1} << (s / 2), s)] = 0.0;
    for (std::size_t mask = 1; mask < masks; ++mask) {
        for (int s = 0; s < states; ++s) {
            const double here = cost[at(mask, s)];
            if (here == kInf)
                continue;
            for (int t = 0; t < states; ++t) {
                const std::size_t bit = std::size_t{1} << (t / 2);
                if (mask & bit)
                    continue;
                const double next =
                    here + linkLength(runs[s / 2], s % 2 == 1, runs[t / 2], t % 2 == 1);
                if (next < cost[at(mask | bit, t)]) {
                    cost[at(mask | bit, t)] = next;
                    parent[at(mask | bit, t)] = s;
                }
            }
        }
    }
    const std::size_t full = masks - 1;
    int best = 0;
    for (int s = 1; s < states; ++s)
        if (cost[at(full, s)] < cost[at(full, best)])
            best = s;
    std::vector<Choice> chain;
    std::size_t mask = full;
    for (int s = best; s >= 0;) {
        chain.push_back(Choice{s / 2, s % 2 == 1});
        const int previous = parent[at(mask, s)];
        mask &= ~(std::size_t{1} << (s / 2));
        s = previous;
    }
    std::reverse(chain.begin(), chain.end());
    // A chain and its mirror (sets in reverse, each entered at its other end) cost the same.
    // Take the one with more sets run as the paper runs them, then the one starting with the
    // lower set, so plan order wins ties.
    const auto reversedRuns = static_cast<std::size_t>(
        std::count_if(chain.begin(), chain.end(), [](const Choice& c) { return c.reversed; }));
    const std::size_t mirrorReversed = chain.size() - reversedRuns;
    if (mirrorReversed < reversedRuns ||
        (mirrorReversed == reversedRuns && chain.back().set < chain.front().set)) {
        std::reverse(chain.begin(), chain.end());
        for (Choice& c : chain)
            c.reversed = !c.reversed;
    }
    return chain;
}

/// Nearest entry next, from the first set entered at its front.
std::vector<Choice> greedySetOrder(const std::vector<SetRun>& runs) {
    const int m = static_cast<int>(runs.size());
    std::vector<bool> used(static_cast<std::size_t>(m), false);
    std::vector<Choice> chain{Choice{0, false}};
    used[0] = true;
    while (static_cast<int>(chain.size()) < m) {
        const Choice last = chain.back();
        Choice best;
        double bestLength = std::numeric_limits<double>::infinity();
        for (int t = 0; t < m; ++t) {
            if (used[static_cast<std::size_t>(t)])
                continue;
            for (bool reversed : {false, true}) {
                const double length = linkLength(runs[last.set], last.reversed, runs[t], reversed);
                if (length < bestLength) {
                    bestLength = length;
                    best = Choice{t, reversed};
                }
            }
        }
        used[static_cast<std::size_t>(best.set)] = true;
        chain.push_back(best);
    }
    return chain;
}

constexpr int kExactSetLimit = 12;

} // namespace

std::vector<TravelStop> boustrophedonSet(std::vector<TravelStop> stops) {
    std::stable_sort(stops.begin(), stops.end(), [](const TravelStop& a, const TravelStop& b) {
        if (a.index.i != b.index.i)
            return a.index.i > b.index.i; // right-most column first
        return a.index.j < b.index.j;
    });
    int column = 0;
    for (auto begin = stops.begin(); begin != stops.end(); ++column) {
        auto end = std::find_if(begin, stops.end(), [i = begin->index.i](const TravelStop& s) {
            return s.index.i != i;
        });
        if (column % 2 == 1)
            std::reverse(begin, end); // every other column runs down
        begin = end;
    }
    return stops;
}

std::vector<TravelStop> boustrophedonOrder(const std::vector<TravelStop>& allStops,
                                           const BoustrophedonOptions& options) {
    const std::vector<TravelStop> stops = withoutRepeatedPoses(allStops);
    std::vector<int> setIds;
    std::vector<std::vector<TravelStop>> groups;
    for (const TravelStop& s : stops) {
        auto it = std::find(setIds.begin(), setIds.end(), s.set);
        if (it == setIds.end()) {
            setIds.push_back(s.set);
            groups.emplace_back();
            it = setIds.end() - 1;
        }
        groups[static_cast<std::size_t>(it - setIds.begin())].push_back(s);
    }
    std::vector<SetRun> runs;
    for (std::vector<TravelStop>& group : groups) {
        SetRun run;
        run.stops = boustrophedonSet(std::move(group));
        run.front = transitPoint(run.stops.front().pose, options.clearanceMm);
        run.back = transitPoint(run.stops.back().pose, options.clearanceMm);
        runs.push_back(std::move(run));
    }

    std::vector<Choice> chain;
    if (!options.optimizeSetOrder || runs.size() < 2) {
        for (int s = 0; s < static_cast<int>(runs.size()); ++s)
            chain.push_back(Choice{s, false});
    } else if (static_cast<int>(runs.size()) <= kExactSetLimit) {
        chain = exactSetOrder(runs);
    } else {
        chain = greedySetOrder(runs);
    }

    std::vector<TravelStop> order;
    order.reserve(stops.size());
    for (const Choice& c : chain) {
        const std::vector<TravelStop>& run = runs[static_cast<std::size_t>(c.set)].stops;
        if (c.reversed)
            order.insert(order.end(), run.rbegin(), run.rend());
        else
            order.insert(order.end(), run.begin(), run.end());
    }
    return order;
}

} // namespace geocover::planning
