#include "walk_layout.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace geocover::geometry::detail {
namespace {

// Spreads the low 10 bits of x three apart (bit i to bit 3i).
std::uint64_t spreadBits(std::uint64_t x) {
    x &= 0x3ff;
    x = (x | (x << 16)) & 0x30000ff;
    x = (x | (x << 8)) & 0x300f00f;
    x = (x | (x << 4)) & 0x30c30c3;
    x = (x | (x << 2)) & 0x9249249;
    return x;
}

// Faces sorted by the Morton code of their centroid on a 1024³ grid over the bounding box,
// ties in input order: one 64-bit key a face (code above, face number below), so one plain
// sort does it. 1024 cells a side leave a few faces a cell on a million-triangle surface.
std::vector<std::int32_t> mortonOrder(const TriangleMesh& mesh) {
    const Aabb box = boundingBox(mesh);
    const Vec3 scale = (1023.0 / box.size().cwiseMax(1e-300).array()).matrix();
    std::vector<std::uint64_t> keys(mesh.triangleCount());
    for (std::size_t f = 0; f < keys.size(); ++f) {
        const Triangle& t = mesh.triangles[f];
        const Vec3 c = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3;
        const Vec3 cell = (c - box.min).cwiseProduct(scale);
        const auto axis = [&](int i) {
            return spreadBits(static_cast<std::uint64_t>(std::clamp(cell[i], 0.0, 1023.0)));
        };
        const std::uint64_t code = axis(0) | (axis(1) << 1) | (axis(2) << 2);
        keys[f] = (code << 32) | f;
    }
    std::sort(keys.begin(), keys.end());
    std::vector<std::int32_t> order(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i)
        order[i] = static_cast<std::int32_t>(keys[i] & 0xffffffffu);
    return order;
}

} // namespace

WalkLayout::WalkLayout(const TriangleMesh& mesh, const MeshTopology& topology,
                       const std::vector<Vec3>& faceNormals, bool localityOrder) {
    const std::size_t faces = mesh.triangleCount();
    std::vector<std::int32_t> order;
    if (localityOrder) {
        order = mortonOrder(mesh);
    } else {
        order.resize(faces);
        std::iota(order.begin(), order.end(), 0);
    }
    m_walkFaceOf.resize(faces);
    for (std::size_t i = 0; i < faces; ++i)
        m_walkFaceOf[order[i]] = static_cast<std::int32_t>(i);

    m_faces.resize(faces);
    m_prefetch = faces * sizeof(WalkFace) > (std::size_t{8} << 20);
    for (std::size_t i = 0; i < faces; ++i) {
        const std::int32_t f = order[i];
        WalkFace& wf = m_faces[i];
        for (int k = 0; k < 3; ++k) {
            wf.corner[k] = mesh.positions[mesh.triangles[f][k]];
            const std::int32_t twin = topology.twin(3 * f + k);
            wf.twin[k] = twin < 0 ? twin : 3 * m_walkFaceOf[twin / 3] + twin % 3;
        }
        wf.normal = faceNormals[f];
        wf.userFace = f;
    }
    for (std::size_t i = 0; i < faces; ++i)
        for (int k = 0; k < 3; ++k)
            m_faces[i].ahead[2 * k] = m_faces[i].ahead[2 * k + 1] = 0;
    for (std::size_t i = 0; i < faces; ++i)
        setAheadHints(i);
}

void WalkLayout::setAheadHints(std::size_t i) {
    WalkFace& wf = m_faces[i];
    for (int k = 0; k < 3; ++k) {
        const std::int32_t t = wf.twin[k];
        if (t < 0)
            continue;
        const WalkFace& across = m_faces[t / 3];
        const std::array<std::int32_t, 2> beyond{across.twin[(t + 1) % 3],
                                                 across.twin[(t + 2) % 3]};
        for (int j = 0; j < 2; ++j) {
            if (beyond[j] < 0)
                continue;
            const std::int64_t offset = std::int64_t{beyond[j] / 3} - static_cast<std::int64_t>(i);
            if (offset >= INT16_MIN && offset <= INT16_MAX)
                wf.ahead[2 * k + j] = static_cast<std::int16_t>(offset);
        }
    }
}

} // namespace geocover::geometry::detail
