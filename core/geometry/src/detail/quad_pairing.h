#pragma once

// Pairs of triangles that share an edge, handed to Embree as one quad each: its BVH build and
// its leaves scale with the primitive count, and a quad is two triangles for one primitive.

#include "geometry/mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geocover::geometry::detail {

/// Embree's quad v0 v1 v2 v3 is the two triangles (v0, v1, v3) and (v2, v3, v1), its diagonal
/// v1–v3 shared; a quad with v3 = v2 is the one triangle (v0, v1, v2), its second half a line
/// that no ray hits, with the triangle's own parametrisation.
using Quad = std::array<std::uint32_t, 4>;

/// The faces of the quads: quad q's first half is face first(q), its second half face
/// second(q), or no face (-1) for a lone triangle. Both halves keep their face's orientation.
class QuadPairing {
public:
    /// Pairs each face, in face order, with the first face of the next kWindow that is not yet
    /// paired and shares an edge with it (either orientation); faces with a repeated corner stay
    /// alone. Neighbours in the face order are what a mesh written row by row or along a
    /// space-filling curve pairs; a shuffled soup leaves more faces alone, which costs speed,
    /// never an answer.
    explicit QuadPairing(const TriangleMesh& mesh);

    static constexpr std::uint32_t kWindow = 7; // the partner's offset fits in 3 bits

    const std::vector<Quad>& quads() const { return m_quads; }
    std::size_t quadCount() const { return m_quads.size(); }
    std::int32_t first(std::uint32_t q) const { return static_cast<std::int32_t>(m_faces[q] >> 3); }
    std::int32_t second(std::uint32_t q) const {
        const std::uint32_t offset = m_faces[q] & 7u;
        return offset == 0 ? -1 : first(q) + static_cast<std::int32_t>(offset);
    }
    /// The face Embree's hit (u, v) on quad q lies on: the first half where u + v <= 1 (its own
    /// parametrisation), else the second (whose u', v' Embree reports as 1 − u', 1 − v').
    std::int32_t faceAt(std::uint32_t q, float u, float v) const {
        const std::int32_t other = second(q);
        return other >= 0 && u + v > 1.0f ? other : first(q);
    }
    /// Embree's (u, v) on quad q as the weights of face's 2nd and 3rd corner, face being
    /// faceAt(q, u, v).
    std::array<float, 2> faceWeights(const TriangleMesh& mesh, std::uint32_t q, float u,
                                     float v) const;

private:
    std::vector<Quad> m_quads;
    std::vector<std::uint32_t> m_faces; // first face << 3 | offset of the second (0: none)
};

} // namespace geocover::geometry::detail
