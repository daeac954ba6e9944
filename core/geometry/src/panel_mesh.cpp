#include "geometry/panel_mesh.h"

#include "detail/run_both.h"
#include "detail/walk_layout.h"
#include "geometry/large_buffer.h"
#include "geometry/ray_caster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

namespace geocover::geometry {
namespace {

std::atomic<WalkOrder> g_defaultWalkOrder{WalkOrder::Locality};
std::atomic<std::size_t> g_walkLayoutMinFaces{kWalkLayoutMinFaces};

// Below this many faces a panel is made in well under a millisecond: a second thread would
// cost more than it saves.
constexpr std::size_t kParallelMinFaces = 20000;

} // namespace

WalkOrder defaultWalkOrder() {
    return g_defaultWalkOrder.load(std::memory_order_relaxed);
}

void setDefaultWalkOrder(WalkOrder order) {
    g_defaultWalkOrder.store(order, std::memory_order_relaxed);
}

std::size_t walkLayoutMinFaces() {
    return g_walkLayoutMinFaces.load(std::memory_order_relaxed);
}

void setWalkLayoutMinFaces(std::size_t faces) {
    g_walkLayoutMinFaces.store(faces, std::memory_order_relaxed);
}

PanelMesh::PanelMesh(TriangleMesh mesh, WalkOrder walkOrder, RayIndexBuild rayIndex)
    : m_mesh(std::move(mesh))
    , m_bounds(boundingBox(m_mesh))
    , m_walkOrder(walkOrder)
    , m_hasWalkLayout(m_mesh.triangles.size() >= walkLayoutMinFaces()) {
    // The topology and the per-face quantities (or the ray index) only read the mesh: each
    // pair is independent, and each piece is the same code, in the same order, as alone.
    const bool parallel = m_mesh.triangles.size() >= kParallelMinFaces;
    auto buildTopology = [this] {
        m_topology = MeshTopology(m_mesh.triangles, m_mesh.positions.size());
    };
    auto buildRayIndex = [this] { rayCaster(); };
    auto buildFaceQuantities = [this] { computeFaceQuantities(); };
    if (rayIndex == RayIndexBuild::WithPanel) {
        detail::runBoth(parallel, buildRayIndex, buildTopology);
        computeFaceQuantities();
    } else {
        detail::runBoth(parallel, buildFaceQuantities, buildTopology);
    }
    computeFoldAngles();
}

void PanelMesh::computeFaceQuantities() {
    const std::size_t faces = m_mesh.triangles.size();
    resizeLarge(m_faceNormal, faces);
    resizeLarge(m_faceArea, faces);
    double edgeLengthSum = 0.0;
    for (std::size_t f = 0; f < faces; ++f) {
        const Vec3 n = faceAreaVector(m_mesh, f);
        const double len = n.norm();
        m_faceNormal[f] = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
        m_faceArea[f] = 0.5 * len;
        m_area += m_faceArea[f];
        const Triangle& t = m_mesh.triangles[f];
        for (int k = 0; k < 3; ++k)
            edgeLengthSum += (m_mesh.positions[t[(k + 1) % 3]] - m_mesh.positions[t[k]]).norm();
    }
    m_meanEdgeLength = faces > 0 ? edgeLengthSum / (3.0 * static_cast<double>(faces)) : 0.0;
}

void PanelMesh::computeFoldAngles() {
    const std::size_t faces = m_mesh.triangles.size();

    assignLarge(m_fold, m_topology.edgeCount(), std::numbers::pi);
    for (std::int32_t h = 0; h < static_cast<std::int32_t>(3 * faces); ++h) {
        const std::int32_t twin = m_topology.twin(h);
        if (twin < h)
            continue; // boundary, non-manifold, or the other half already done
        const double c =
            m_faceNormal[MeshTopology::face(h)].dot(m_faceNormal[MeshTopology::face(twin)]);
        m_fold[m_topology.edge(h)] = std::acos(std::clamp(c, -1.0, 1.0));
    }
}

PanelMesh::~PanelMesh() = default;

std::size_t PanelMesh::sharpEdgeCount(double angle) const {
    std::size_t count = 0;
    for (std::int32_t h = 0; h < static_cast<std::int32_t>(3 * faceCount()); ++h)
        if (m_topology.twin(h) > h && foldAngle(h) > angle)
            ++count;
    return count;
}

const RayCaster& PanelMesh::rayCaster() const {
    std::call_once(m_rayOnce, [this] {
        m_rayCaster = std::make_unique<RayCaster>(m_mesh, RayIndexOptions{defaultRayIndexLayout()});
    });
    return *m_rayCaster;
}

const detail::WalkLayout* PanelMesh::walkLayout() const {
    if (!m_hasWalkLayout)
        return nullptr;
    std::call_once(m_walkOnce, [this] {
        m_walkLayout = std::make_unique<const detail::WalkLayout>(
            m_mesh, m_topology, m_faceNormal, m_walkOrder == WalkOrder::Locality);
    });
    return m_walkLayout.get();
}

} // namespace geocover::geometry
