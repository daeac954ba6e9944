#include "quad_pairing.h"

#include "geometry/large_buffer.h"

#include <stdexcept>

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

} // namespace

QuadPairing::QuadPairing(const TriangleMesh& mesh) {
    const std::vector<Triangle>& tris = mesh.triangles;
    const std::size_t faces = tris.size();
    if (faces >= (std::size_t{1} << 29))
        throw std::length_error("too many faces for the quad ray index");
    // At most one quad a face; the room a well-paired mesh leaves unused is never written, so
    // it is never resident.
    reserveLarge(m_quads, faces);
    reserveLarge(m_faces, faces);
    std::uint32_t taken = 0; // bit i: face f + i is already the second half of a quad
    for (std::size_t f = 0; f < faces; ++f, taken >>= 1) {
        if (taken & 1u)
            continue;
        const Triangle& a = tris[f];
        const auto face = static_cast<std::uint32_t>(f);
        std::uint32_t offset = 0;
        int k = -1;
        if (!hasRepeatedCorner(a))
            for (std::uint32_t i = 1; i <= kWindow && f + i < faces && k < 0; ++i)
                if (!(taken >> i & 1u) && !hasRepeatedCorner(tris[f + i]) &&
                    (k = sharedEdge(a, tris[f + i])) >= 0)
                    offset = i;
        if (k < 0) {
            const auto c = [&](int j) { return static_cast<std::uint32_t>(a[j]); };
            m_quads.push_back({c(0), c(1), c(2), c(2)});
            m_faces.push_back(face << 3);
            continue;
        }
        // (v0, v1, v3) = a turned so that its shared edge is v1 v3; v2 = b's third corner.
        const std::int32_t p = a[k], q = a[(k + 1) % 3], opposite = a[(k + 2) % 3];
        m_quads.push_back({static_cast<std::uint32_t>(opposite), static_cast<std::uint32_t>(p),
                           cornerOff(tris[f + offset], p, q), static_cast<std::uint32_t>(q)});
        m_faces.push_back(face << 3 | offset);
        taken |= 1u << offset;
    }
}

std::array<float, 2> QuadPairing::faceWeights(const TriangleMesh& mesh, std::uint32_t q, float u,
                                              float v) const {
    const std::int32_t face = faceAt(q, u, v);
    if (second(q) < 0)
        return {u, v}; // a lone triangle: (v0, v1, v3) is the face itself
    // Each half's corners in Embree's order, with their weights; the second half's own (u', v')
    // are 1 − u, 1 − v.
    const Quad& quad = m_quads[q];
    const bool firstHalf = face == first(q);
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
