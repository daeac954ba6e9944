#include "quad_pairing.h"

#include "geometry/large_buffer.h"

namespace geocover::geometry::detail {
namespace {

bool hasRepeatedCorner(const Triangle& t) {
    return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
}

// The corner k of a such that the edge a[k] a[k+1] is an edge of b (in either direction), or -1.
int sharedEdge(const Triangle& a, const Triangle& b) {
    for (int k = 0; k < 3; ++k) {
        const std::int32_t p = a[k], q = a[(k + 1) % 3];
        for (int j = 0; j < 3; ++j) {
            const std::int32_t r = b[j], s = b[(j + 1) % 3];
            if ((p == s && q == r) || (p == r && q == s))
                return k;
        }
    }
    return -1;
}

std::uint32_t cornerOff(const Triangle& b, std::int32_t p, std::int32_t q) {
    for (int j = 0; j < 3; ++j)
        if (b[j] != p && b[j] != q)
            return static_cast<std::uint32_t>(b[j]);
    return static_cast<std::uint32_t>(b[0]); // not reached: b has three distinct corners
}

// Face a as the first half and b as the second of one quad: (v0, v1, v3) is a turned so that
// the edge it shares with b, from corner k, is v1 v3; v2 is b's third corner.
Quad pairOf(const Triangle& a, int k, const Triangle& b) {
    const std::int32_t p = a[k], q = a[(k + 1) % 3], opposite = a[(k + 2) % 3];
    return {static_cast<std::uint32_t>(opposite), static_cast<std::uint32_t>(p), cornerOff(b, p, q),
            static_cast<std::uint32_t>(q)};
}

} // namespace

QuadPairing::QuadPairing(const TriangleMesh& mesh) {
    const std::vector<Triangle>& tris = mesh.triangles;
    const std::size_t faces = tris.size();
    m_unusedVertex = static_cast<std::uint32_t>(mesh.positions.size());
    resizeLarge(m_quads, faces);
    m_paired.assign((faces + 63) / 64, 0);
    for (std::size_t f = 0; f < faces; ++f) {
        const Triangle& a = tris[f];
        const int k = f + 1 < faces && !hasRepeatedCorner(a) && !hasRepeatedCorner(tris[f + 1])
                          ? sharedEdge(a, tris[f + 1])
                          : -1;
        if (k < 0) {
            const auto c = [&](int j) { return static_cast<std::uint32_t>(a[j]); };
            m_quads[f] = {c(0), c(1), c(2), c(2)};
            continue;
        }
        m_quads[f] = pairOf(a, k, tris[f + 1]);
        m_quads[f + 1] = {m_unusedVertex, m_unusedVertex, m_unusedVertex, m_unusedVertex};
        m_paired[f >> 6] |= std::uint64_t{1} << (f & 63);
        ++m_pairs;
        ++f;
    }
}

std::array<float, 2> QuadPairing::faceWeights(const TriangleMesh& mesh, std::uint32_t q, float u,
                                              float v) const {
    const std::int32_t face = faceAt(q, u, v);
    if (!paired(q))
        return {u, v}; // a lone triangle: (v0, v1, v3) is the face itself
    // Each half's corners in Embree's order, with their weights; the second half's own (u', v')
    // are 1 − u, 1 − v.
    const Quad& quad = m_quads[q];
    const bool firstHalf = face == static_cast<std::int32_t>(q);
    const std::uint32_t corners[3] = {quad[firstHalf ? 0 : 2], quad[firstHalf ? 1 : 3],
                                      quad[firstHalf ? 3 : 1]};
    const float hu = firstHalf ? u : 1.0f - u, hv = firstHalf ? v : 1.0f - v;
    const float weights[3] = {1.0f - hu - hv, hu, hv};
    std::array<float, 2> out{0.0f, 0.0f};
    const Triangle& t = mesh.triangles[static_cast<std::size_t>(face)];
    for (int k = 1; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            if (corners[j] == static_cast<std::uint32_t>(t[k]))
                out[k - 1] = weights[j];
    return out;
}

} // namespace geocover::geometry::detail
