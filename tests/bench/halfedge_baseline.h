#pragma once
// A geometry-central-style baseline for the walk benchmarks (not product code). It is NOT
// geometry-central: it is the same straightest-geodesic edge walk as traceGeodesic's inner loop
// over the data structure geometry-central's SurfaceMesh uses: separate arrays for each
// half-edge attribute (next, twin, vertex, face), a face's first half-edge, positions by vertex,
// all in the input order. It walks face interiors and edges only and stops at a boundary, a
// sharp edge or a vertex (random traces hit no vertex), without recording the path.

#include "geometry/mesh.h"

#include <cstdint>
#include <vector>

namespace geocover::bench {

class HalfedgeWalkBaseline {
public:
    explicit HalfedgeWalkBaseline(const geometry::TriangleMesh& mesh);

    struct Walk {
        std::size_t faces = 0; ///< face visits, the start face included
        geometry::Vec3 end = geometry::Vec3::Zero();
    };

    /// Walks `length` from barycentrics (1 - u - v, u, v) of face f along the in-plane unit
    /// direction dir; stops early at a boundary, at a fold of more than 30° or at a vertex.
    Walk walk(std::int32_t f, double u, double v, geometry::Vec3 dir, double length) const;

private:
    std::vector<std::int32_t> m_heNext, m_heTwin, m_heVertex, m_heFace, m_faceHalfedge;
    std::vector<geometry::Vec3> m_position, m_faceNormal;
    double m_cosFoldLimit;
};

} // namespace geocover::bench
