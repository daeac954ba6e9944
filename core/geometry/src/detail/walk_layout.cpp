#include "walk_layout.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <utility>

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

// Sorts the keys by their upper half (30-bit Morton codes) with three stable counting passes of
// 11 bits: linear where std::sort was n log n (~0.3 s of the build at 2M faces). Stable, and the
// lower halves (face numbers) start in order, so ties keep the input order as a full sort did.
void radixSortByCode(std::vector<std::uint64_t>& keys) {
    constexpr int kBits = 11;
    constexpr std::size_t kBuckets = std::size_t{1} << kBits;
    std::vector<std::uint64_t> sorted(keys.size());
    for (int shift = 32; shift < 62; shift += kBits) {
        std::array<std::size_t, kBuckets> start{};
        for (const std::uint64_t key : keys)
            ++start[(key >> shift) & (kBuckets - 1)];
        std::size_t sum = 0;
        for (std::size_t& s : start)
            sum += std::exchange(s, sum);
        for (const std::uint64_t key : keys)
            sorted[start[(key >> shift) & (kBuckets - 1)]++] = key;
        keys.swap(sorted);
    }
}

// Faces sorted by the Morton code of their centroid on a 1024³ grid over the bounding box,
// ties in input order: one 64-bit key a face (code above, face number below). 1024 cells a
// side leave a few faces a cell on a million-triangle surface.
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
    radixSortByCode(keys);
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

    m_faces.resize(faces); // left uninitialised by the allocator: every field is written below
    m_prefetch = faces * sizeof(WalkFace) > (std::size_t{8} << 20);
    // Filled in walk order (the records written in sequence), reading the user's arrays at the
    // faces a few places ahead early: the reads are scattered, each a miss on a large mesh.
    constexpr std::size_t kLookAhead = 8;
    for (std::size_t i = 0; i < faces; ++i) {
        if (i + kLookAhead < faces) {
            const std::int32_t next = order[i + kLookAhead];
            prefetchLine(&mesh.triangles[next]);
            prefetchLine(&faceNormals[next]);
        }
        const std::int32_t f = order[i];
        WalkFace& wf = m_faces[i];
        for (int k = 0; k < 3; ++k) {
            wf.corner[k] = mesh.positions[mesh.triangles[f][k]];
            const std::int32_t twin = topology.twin(3 * f + k);
            wf.twin[k] = twin < 0 ? twin : 3 * m_walkFaceOf[twin / 3] + twin % 3;
        }
        wf.normal = faceNormals[f];
        wf.ahead.fill(0);
        wf.userFace = f;
    }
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
