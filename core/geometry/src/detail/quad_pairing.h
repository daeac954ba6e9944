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

/// One quad slot a face, so that Embree's primitive number is a face number and a hit needs no
/// table to find its face (a table of quads' faces cost a cache miss a ray: 12 % of the
/// footprints' time at 1M faces). Slot f holds face f, paired with face f + 1 when the two
/// share an edge (either orientation; faces with a repeated corner stay alone, as the quad
/// a b c c); the slot of a face that is a quad's second half names only unusedVertex(), which
/// the ray caster's vertex buffer holds as NaN: Embree leaves primitives with a NaN corner out of
/// its tree (documented in rtcCommitScene; out-of-range indices are merely skipped by its build
/// today, and rejected by its verify()).
class QuadPairing {
public:
    /// Pairs each face, in face order, with the next one when they share an edge: what a mesh
    /// written quad by quad, row by row or along a space-filling curve pairs; a shuffled soup
    /// leaves more faces alone, which costs speed, never an answer.
    explicit QuadPairing(const TriangleMesh& mesh);

    /// One past the mesh's vertices: the corner of every second half's slot.
    std::uint32_t unusedVertex() const { return m_unusedVertex; }

    const std::vector<Quad>& quads() const { return m_quads; }
    std::size_t slotCount() const { return m_quads.size(); }
    std::size_t pairCount() const { return m_pairs; }
    /// Whether slot q's quad holds faces q and q + 1.
    bool paired(std::uint32_t q) const { return m_paired[q >> 6] >> (q & 63) & 1u; }
    /// The face Embree's hit (u, v) on quad q lies on: the first half (face q) where u + v <= 1
    /// (its own parametrisation), else the second (whose u', v' Embree reports as 1 − u', 1 − v').
    std::int32_t faceAt(std::uint32_t q, float u, float v) const {
        const auto face = static_cast<std::int32_t>(q);
        return u + v > 1.0f && paired(q) ? face + 1 : face;
    }
    /// Embree's (u, v) on quad q as the weights of face's 2nd and 3rd corner, face being
    /// faceAt(q, u, v).
    std::array<float, 2> faceWeights(const TriangleMesh& mesh, std::uint32_t q, float u,
                                     float v) const;

private:
    std::vector<Quad> m_quads;
    std::vector<std::uint64_t> m_paired; // a bit a slot: 1 for a pair (0.6 MB at 5M faces)
    std::size_t m_pairs = 0;
    std::uint32_t m_unusedVertex = 0;
};

} // namespace geocover::geometry::detail
