#pragma once

// Internal: connected patches of uncovered faces.

#include "planning/coverage.h"

#include <cstdint>
#include <span>
#include <vector>

namespace geocover::planning::detail {

/// Faces more than half missing (and not masked out) joined across interior edges (twins),
/// largest missing area first (ties: lower seed face first). faceMissing[f] is the fraction of
/// face f's area that belongs to the regions (uncovered, or uncoverable).
std::vector<UncoveredRegion> findUncoveredRegions(const geometry::PanelMesh& mesh,
                                                  std::span<const float> faceMissing,
                                                  const std::vector<std::uint8_t>& faceMask);

} // namespace geocover::planning::detail
