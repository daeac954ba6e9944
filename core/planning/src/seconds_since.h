#pragma once

// Internal: the wall seconds since a steady-clock instant, for the set-cover solvers' time
// limits (one definition instead of a lambda in each).
#include <chrono>

namespace geocover::planning::detail {

inline double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace geocover::planning::detail
