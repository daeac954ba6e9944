#include "motion/ladder.h"

#include <limits>

namespace geocover::motion {

Sequence sequenceLadder(std::span<const ViewpointRungs> ladder, const JointVector& home,
                        const JointMotionLimits& limits, const SequenceOptions& options) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Sequence out;
    out.choice.assign(ladder.size(), -1);
    // cost[k]: the cheapest path from home to rung k of the current layer; back[layer][k]: the
    // rung of the previous non-empty layer it came from (−1: from home).
    std::vector<std::vector<int>> back(ladder.size());
    std::vector<double> cost;
    std::vector<JointVector> previous{home};
    std::vector<int> previousConfig{-1};
    std::vector<double> previousCost{0.0};
    std::size_t lastLayer = ladder.size();
    for (std::size_t layer = 0; layer < ladder.size(); ++layer) {
        const std::vector<Rung>& rungs = ladder[layer].rungs;
        if (rungs.empty())
            continue;
        const bool fromHome = lastLayer == ladder.size();
        cost.assign(rungs.size(), kInf);
        back[layer].assign(rungs.size(), -1);
        for (std::size_t k = 0; k < rungs.size(); ++k)
            for (std::size_t p = 0; p < previous.size(); ++p) {
                double c = previousCost[p] + ptpTime(previous[p], rungs[k].q, limits) +
                           options.qualityWeightS * (1.0 - rungs[k].score) +
                           options.deviationWeightS * rungs[k].deviation;
                if (!fromHome && previousConfig[p] != rungs[k].config)
                    c += options.flipPenaltyS;
                if (c < cost[k]) {
                    cost[k] = c;
                    back[layer][k] = fromHome ? -1 : static_cast<int>(p);
                }
            }
        previous.clear();
        previousConfig.clear();
        for (const Rung& r : rungs) {
            previous.push_back(r.q);
            previousConfig.push_back(r.config);
        }
        previousCost = cost;
        lastLayer = layer;
    }
    if (lastLayer == ladder.size())
        return out;
    // Close the loop back home, then walk the choices back.
    int best = -1;
    double bestCost = kInf;
    for (std::size_t k = 0; k < previous.size(); ++k) {
        const double c = previousCost[k] + ptpTime(previous[k], home, limits);
        if (c < bestCost) {
            bestCost = c;
            best = static_cast<int>(k);
        }
    }
    for (std::size_t layer = lastLayer + 1; layer-- > 0 && best >= 0;) {
        if (ladder[layer].rungs.empty())
            continue;
        out.choice[layer] = best;
        best = back[layer][static_cast<std::size_t>(best)];
    }
    // The time and the flips of the path taken.
    JointVector at = home;
    int config = -1;
    for (std::size_t layer = 0; layer < ladder.size(); ++layer) {
        if (out.choice[layer] < 0)
            continue;
        const Rung& r = ladder[layer].rungs[static_cast<std::size_t>(out.choice[layer])];
        out.moveTimeS += ptpTime(at, r.q, limits);
        if (config >= 0 && config != r.config)
            out.flipsAt.push_back(layer);
        at = r.q;
        config = r.config;
    }
    out.moveTimeS += ptpTime(at, home, limits);
    return out;
}

} // namespace geocover::motion
