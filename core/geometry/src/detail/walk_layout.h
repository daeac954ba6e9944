#pragma once

// The data a geodesic step reads, packed and reordered for locality (issue #18); internal to
// traceGeodesic, never seen outside the walk.

#include "geometry/huge_page_allocator.h"
#include "geometry/mesh.h"
#include "geometry/mesh_topology.h"
#include "geometry/prefetch.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geocover::geometry::detail {

/// One face as the walk reads it, in one aligned pair of cache lines (which the hardware fetches
/// together): a crossing reads nothing else but the next face's pair. The user-ordered arrays
/// cost a line each for the triangle, the twins, the normal and each corner, scattered over the
/// mesh, and the corners only after the triangle had arrived. Corners keep the user's triangle
/// order, so barycentrics and half-edge numbers within the face (3·f + k) mean the same in both
/// numberings. The positions are the mesh's doubles, copied, so results are bit for bit the same.
struct alignas(128) WalkFace {
    std::array<Vec3, 3> corner; ///< positions of the triangle's corners
    Vec3 normal;                ///< the face's unit normal (zero when degenerate), as PanelMesh's
    /// Walk-order twin half-edges, or MeshTopology::kBoundary / kNonManifold.
    std::array<std::int32_t, 3> twin;
    /// Prefetch hints two faces ahead: for half-edge k, the faces across the other two edges of
    /// the face across k (entries 2k, 2k + 1), as offsets from this face's walk number; 0 where
    /// there is none or the offset does not fit (rare in Morton order: a hint, not a link).
    std::array<std::int16_t, 6> ahead;
    std::int32_t userFace; ///< this face's number in the user's mesh
};
static_assert(sizeof(WalkFace) == 128);

/// Faces ordered along a Morton curve over their centroids (or as given): faces near each other
/// on the surface are near each other in memory, so a walk over a large mesh often finds its
/// next face already in cache, and prefetchAhead() starts loading the faces a walk may reach in
/// one and two steps while it works out the current one (a step is shorter than a load from
/// memory, so one step ahead still waits).
class WalkLayout {
public:
    WalkLayout() = default;
    WalkLayout(const TriangleMesh& mesh, const MeshTopology& topology,
               const std::vector<Vec3>& faceNormals, bool localityOrder);

    const WalkFace& face(std::int32_t walkFace) const { return m_faces[walkFace]; }
    const Vec3& corner(std::int32_t walkFace, int k) const { return m_faces[walkFace].corner[k]; }
    const Vec3& normal(std::int32_t walkFace) const { return m_faces[walkFace].normal; }
    std::int32_t twin(std::int32_t walkHalfedge) const {
        return m_faces[walkHalfedge / 3].twin[walkHalfedge % 3];
    }
    std::int32_t userFace(std::int32_t walkFace) const { return m_faces[walkFace].userFace; }
    std::int32_t walkFace(std::int32_t userFace) const { return m_walkFaceOf[userFace]; }
    /// Starts loading the faces a walk leaving walkFace through its half-edge k may enter next
    /// and the step after.
    void prefetchAhead(std::int32_t walkFace, int k) const {
        if (!m_prefetch)
            return;
        const WalkFace& face = m_faces[walkFace];
        if (face.twin[k] >= 0)
            prefetchRecord(face.twin[k] / 3);
        for (int i = 2 * k; i < 2 * k + 2; ++i)
            if (face.ahead[i] != 0)
                prefetchRecord(walkFace + face.ahead[i]);
    }

    /// Starts loading the walk number of a user face.
    void prefetchWalkFaceOf(std::int32_t userFace) const {
        if (m_prefetch)
            prefetchLine(&m_walkFaceOf[userFace]);
    }
    /// Starts loading the face's record (where the records outgrow the caches).
    void prefetchFace(std::int32_t walkFace) const {
        if (m_prefetch)
            prefetchRecord(walkFace);
    }

private:
    void setAheadHints(std::size_t walkFace);
    void prefetchRecord(std::int32_t walkFace) const {
        const char* line = reinterpret_cast<const char*>(m_faces.data() + walkFace);
        prefetchLine(line);
        prefetchLine(line + 64);
    }

    std::vector<WalkFace, HugePageAllocator<WalkFace>> m_faces;
    std::vector<std::int32_t> m_walkFaceOf;
    /// Only where the records outgrow the caches: on a small mesh they are all there and the
    /// prefetches only cost instructions (~10 % of a step at 10k faces).
    bool m_prefetch = false;
};

} // namespace geocover::geometry::detail
