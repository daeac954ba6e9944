#pragma once

#include "geometry/mesh.h"

#include <cstddef>

namespace geocover::geometry {

struct CleanupOptions {
    /// Vertices closer than this fraction of the bounding-box diagonal are welded.
    double weldTolerance = 1e-7;
    /// Make the orientation consistent within each connected component.
    bool orient = true;
};

/// What clean-up changed, each step counted so the user can be told.
struct CleanupReport {
    std::size_t weldedVertices = 0;       ///< vertices merged into another
    std::size_t unreferencedVertices = 0; ///< vertices no triangle used, removed
    std::size_t degenerateTriangles = 0;  ///< zero-area or repeated-index triangles removed
    std::size_t duplicateTriangles = 0;   ///< triangles on the same three vertices removed
    std::size_t flippedTriangles = 0;     ///< triangles turned to agree with their neighbours
    std::size_t nonOrientableComponents = 0; ///< components with no consistent orientation

    std::size_t removedTriangles() const { return degenerateTriangles + duplicateTriangles; }
};

/// Largest coordinate magnitude a mesh may have, in millimetres (a million kilometres). Beyond it
/// nothing is a panel, squared lengths lose meaning, and Embree (single precision, rays limited
/// to ±1.8e18) aborts the process on the rays such a mesh leads to.
inline constexpr double kMaxCoordinate = 1e12;

/// Throws InputError naming the first vertex with a NaN or infinite coordinate or one beyond
/// ±kMaxCoordinate, or an index out of range; does nothing for a valid mesh.
void validateMesh(const TriangleMesh& mesh);

/// Validates (see validateMesh), welds, removes degenerate and duplicate triangles and
/// unreferenced vertices, and orients each component consistently (keeping the orientation the
/// larger part of its area already had; closed components are turned to face outward).
/// Throws InputError when nothing is left.
CleanupReport cleanupMesh(TriangleMesh& mesh, const CleanupOptions& options = {});

} // namespace geocover::geometry
