#include "document/cell_reachability.h"

#include <cmath>
#include <map>

namespace geocover::document {

const robot::ViewpointReach* CellReachability::find(SetId set, std::size_t node) const {
    const auto it = sets.find(set);
    if (it == sets.end() || node >= it->second.viewpoints.size())
        return nullptr;
    return &it->second.viewpoints[node];
}

BaseMap baseMapFromPlacement(const robot::PlacementResult& placed, double step, double z,
                             int viewpoints) {
    BaseMap map;
    map.step = step;
    map.z = z;
    map.viewpoints = viewpoints;
    map.best = placed.best;
    map.evaluated = placed.evaluated;
    // Grid candidates share x and y exactly (computed from the same index), so they key a map.
    std::map<std::pair<double, double>, robot::PlacementCandidate> best;
    for (const robot::PlacementCandidate& c : placed.map) {
        auto [it, inserted] = best.try_emplace({c.x, c.y}, c);
        if (!inserted && c.betterThan(it->second))
            it->second = c;
    }
    map.cells.reserve(best.size());
    for (const auto& [xy, c] : best)
        map.cells.push_back({c.x, c.y, c.yawDeg, c.z,
                             viewpoints > 0 ? static_cast<double>(c.reachable) / viewpoints : 0.0,
                             c.meanScore});
    return map;
}

} // namespace geocover::document
