#pragma once

// GEOCOVER_RAY_INDEX_LAYOUT=copied|compact|bvh4|morton|quads sets the ray index layout new panels
// use (geometry::setDefaultRayIndexLayout) for a whole benchmark run, so that the build and the
// rays of each layout are timed by the same benchmarks (docs/performance.md, issue #18).

#include "geometry/ray_caster.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace geocover::bench {

inline bool applyRayIndexLayoutFromEnvironment() {
    using geometry::RayIndexLayout;
    const char* name = std::getenv("GEOCOVER_RAY_INDEX_LAYOUT");
    if (!name)
        return false;
    const std::pair<const char*, RayIndexLayout> layouts[] = {{"copied", RayIndexLayout::Copied},
                                                              {"compact", RayIndexLayout::Compact},
                                                              {"bvh4", RayIndexLayout::Bvh4},
                                                              {"morton", RayIndexLayout::Morton},
                                                              {"quads", RayIndexLayout::Quads}};
    for (const auto& [key, layout] : layouts)
        if (std::strcmp(name, key) == 0) {
            geometry::setDefaultRayIndexLayout(layout);
            return true;
        }
    throw std::invalid_argument("GEOCOVER_RAY_INDEX_LAYOUT: not a layout");
}

} // namespace geocover::bench
