#pragma once

// The data a geodesic step reads, packed and reordered for locality (issue #18); internal to
// traceGeodesic, never seen outside the walk.

#include "geometry/mesh.h"
#include "geometry/mesh_topology.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geocover::geometry::detail {

/// One face as the walk reads it: a crossing touches this one 64-byte line and the three corner
/// positions, where the user-ordered arrays cost a line each for the triangle, the twins and the
/// normal, scattered over the mesh. Corners keep the user's triangle order, so barycentrics and
/// half-edge numbers within the face (3·f + k) mean the same in both numberings.
struct alignas(64) WalkFace {
    std::array<std::int32_t, 3> corner; ///< walk-order vertex numbers
    /// Walk-order twin half-edges, or MeshTopology::kBoundary / kNonManifold.
    std::array<std::int32_t, 3> twin;
    Vec3 normal;           ///< the face's unit normal (zero when degenerate), as PanelMesh's
    std::int32_t userFace; ///< this face's number in the user's mesh
};

/// Faces ordered along a Morton curve over their centroids (or as given), vertices by first use
/// in that order: faces near each other on the surface are near each other in memory, so a walk
/// over a large mesh finds most of its next face already in cache.
class WalkLayout {
public:
    WalkLayout() = default;
    WalkLayout(const TriangleMesh& mesh, const MeshTopology& topology,
               const std::vector<Vec3>& faceNormals, bool localityOrder);

    const WalkFace& face(std::int32_t walkFace) const { return m_faces[walkFace]; }
    const Vec3& position(std::int32_t walkVertex) const { return m_positions[walkVertex]; }
    const Vec3& corner(std::int32_t walkFace, int k) const {
        return m_positions[m_faces[walkFace].corner[k]];
    }
    std::int32_t twin(std::int32_t walkHalfedge) const {
        return m_faces[walkHalfedge / 3].twin[walkHalfedge % 3];
    }
    std::int32_t userFace(std::int32_t walkFace) const { return m_faces[walkFace].userFace; }
    std::int32_t walkFace(std::int32_t userFace) const { return m_walkFaceOf[userFace]; }

private:
    std::vector<WalkFace> m_faces;
    std::vector<Vec3> m_positions;
    std::vector<std::int32_t> m_walkFaceOf;
};

} // namespace geocover::geometry::detail
