#pragma once

#include "geometry/mesh.h"
#include "geometry/mesh_topology.h"

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace geocover::geometry {

class RayCaster;
namespace detail {
class WalkLayout;
}

/// The order of the copy of the mesh data a geodesic step reads (built once, with the panel):
/// faces along a space-filling curve over the surface (the default; fast on large meshes) or
/// as given. Every result is the same either way, bit for bit; the choice only moves memory
/// traffic, and exists for the tests and benchmarks that show that.
enum class WalkOrder { Locality, Input };
/// The order new panels use unless told (process-wide; Locality unless changed).
WalkOrder defaultWalkOrder();
void setDefaultWalkOrder(WalkOrder order);
/// Panels of at least this many faces get the walk's packed copy (process-wide, read when a
/// panel is made; kWalkLayoutMinFaces unless changed, by the tests that check both sides).
/// Below it the walk reads the panel's own arrays, which then fit the caches: a second copy
/// would only crowd them, and cost its build.
std::size_t walkLayoutMinFaces();
void setWalkLayoutMinFaces(std::size_t faces);
/// 64k faces: about 4 MB of user-ordered arrays a step reads (the L2 holds 0.5 MB, the L3 a few
/// MB). bench_walk's walk-crossover (docs/performance.md): in a mesh's own row order the layout
/// loses at 40k faces and wins from 80k; in a shuffled (scanner's) order it wins from 40k. At
/// 2M it is about 1.2-2 times faster in row order and 3-7 times in the shuffled order only.
inline constexpr std::size_t kWalkLayoutMinFaces = std::size_t{1} << 16;

/// When PanelMesh builds its Embree ray index: on the first rayCaster() call (what a panel that
/// is only traced or measured wants), or while the panel itself is made (what opening a panel
/// for planning wants: the index is built beside the topology, on a second thread, and before
/// the per-face arrays exist, so Embree's build buffers never add to all of the panel).
enum class RayIndexBuild { OnFirstUse, WithPanel };

/// An immutable, cleaned panel mesh with everything derived from it computed once: face normals
/// and areas, connectivity, fold angles of edges, and (built on first use) the ray index.
/// Shared between threads read-only.
class PanelMesh {
public:
    /// Takes a mesh that has been through cleanupMesh().
    explicit PanelMesh(TriangleMesh mesh, WalkOrder walkOrder = defaultWalkOrder(),
                       RayIndexBuild rayIndex = RayIndexBuild::OnFirstUse);
    PanelMesh(TriangleMesh mesh, RayIndexBuild rayIndex)
        : PanelMesh(std::move(mesh), defaultWalkOrder(), rayIndex) {}
    ~PanelMesh();
    PanelMesh(const PanelMesh&) = delete;
    PanelMesh& operator=(const PanelMesh&) = delete;

    const TriangleMesh& mesh() const { return m_mesh; }
    const MeshTopology& topology() const { return m_topology; }
    const Vec3& position(std::int32_t v) const { return m_mesh.positions[v]; }
    const Triangle& triangle(std::int32_t f) const { return m_mesh.triangles[f]; }
    std::size_t faceCount() const { return m_mesh.triangles.size(); }
    std::size_t vertexCount() const { return m_mesh.positions.size(); }

    const Vec3& faceNormal(std::int32_t f) const { return m_faceNormal[f]; }
    double faceArea(std::int32_t f) const { return m_faceArea[f]; }
    double area() const { return m_area; }
    const Aabb& bounds() const { return m_bounds; }
    /// Mean edge length: the natural length scale for tolerances.
    double meanEdgeLength() const { return m_meanEdgeLength; }

    /// Fold angle across the edge of half-edge h in radians: 0 where the two faces are coplanar,
    /// up to π for a knife edge; π for boundary and non-manifold edges.
    double foldAngle(std::int32_t halfedge) const { return m_fold[m_topology.edge(halfedge)]; }
    /// Number of interior edges whose fold exceeds the given angle (radians).
    std::size_t sharpEdgeCount(double angle) const;

    /// The Embree ray index, built on first call (thread-safe).
    const RayCaster& rayCaster() const;
    /// The walk's packed copy of faces, twins, normals and positions (geodesic tracing only),
    /// built on first call (thread-safe, once), so that opening a panel does not pay for it;
    /// null on a panel below walkLayoutMinFaces().
    const detail::WalkLayout* walkLayout() const;
    /// Builds the walk layout now if the panel has one (e.g. on a worker right after loading,
    /// so the first trace finds it ready); a trace that comes first waits for the one build.
    void prepareWalkLayout() const { walkLayout(); }

private:
    void computeFaceQuantities();
    void computeFoldAngles();

    TriangleMesh m_mesh;
    MeshTopology m_topology;
    std::vector<Vec3> m_faceNormal;
    std::vector<double> m_faceArea;
    std::vector<double> m_fold;
    Aabb m_bounds;
    double m_area = 0.0;
    double m_meanEdgeLength = 0.0;
    WalkOrder m_walkOrder;
    bool m_hasWalkLayout = false;
    mutable std::once_flag m_walkOnce;
    mutable std::unique_ptr<const detail::WalkLayout> m_walkLayout;
    mutable std::once_flag m_rayOnce;
    mutable std::unique_ptr<RayCaster> m_rayCaster;
};

} // namespace geocover::geometry
