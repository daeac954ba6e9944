#pragma once

#include "geometry/mesh.h"

#include <cstdint>
#include <vector>

namespace geocover::geometry::detail {

/// For every vertex, the vertex it welds to: in index order, a vertex within `tolerance` of an
/// earlier kept vertex (a representative) joins it, any other is kept and maps to itself. When
/// a vertex is within the tolerance of several representatives (only with tolerances near the
/// edge length), the one the former 27-cell grid search found first wins. box bounds positions.
std::vector<std::int32_t> weldMap(const std::vector<Vec3>& positions, const Aabb& box,
                                  double tolerance);

} // namespace geocover::geometry::detail
