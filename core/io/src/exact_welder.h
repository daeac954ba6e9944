#pragma once

#include "geometry/mesh.h"

#include <bit>
#include <cstdint>
#include <string_view>
#include <vector>

namespace geocover::io::detail {

/// Gives corners at bit-identical positions one shared vertex (+0 and -0 count as equal).
/// Formats like STL store every corner separately; welding exact duplicates here makes the mesh
/// about three times smaller without changing its topology (no tolerance involved).
/// Open addressing over a table of (vertex, hash tag) pairs, kept at most half full.
class ExactWelder {
public:
    /// Appends new vertices to positions (which starts empty); expectedVertices sizes the first
    /// table; name stands for the file in messages.
    ExactWelder(std::vector<geometry::Vec3>& positions, std::size_t expectedVertices,
                std::string_view name);

    /// Index of the vertex at p, appended to positions if new. p must be finite.
    std::int32_t index(const geometry::Vec3& p) {
        const Key key = keyOf(p);
        std::size_t slot = key.hash & m_mask;
        while (true) {
            Slot& s = m_slots[slot];
            if (s.vertexPlusOne == 0)
                return insert(slot, key.tag, p);
            if (s.tag == key.tag && m_positions[s.vertexPlusOne - 1] == p)
                return static_cast<std::int32_t>(s.vertexPlusOne - 1);
            slot = (slot + 1) & m_mask;
        }
    }

private:
    struct Slot {
        std::uint32_t vertexPlusOne = 0; ///< 0 marks an empty slot
        std::uint32_t tag = 0;           ///< high hash bits, to skip most position loads
    };
    struct Key {
        std::uint64_t hash;
        std::uint32_t tag;
    };

    static Key keyOf(const geometry::Vec3& p) {
        // Adding +0.0 turns -0.0 into +0.0, so both hash alike (they compare equal).
        const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v + 0.0); };
        std::uint64_t h = bits(p.x()) * 0x9E3779B97F4A7C15ull;
        h ^= bits(p.y()) * 0xC2B2AE3D27D4EB4Full + (h >> 29);
        h ^= bits(p.z()) * 0x165667B19E3779F9ull + (h >> 31);
        h ^= h >> 32;
        h *= 0xD6E8FEB86659FD93ull;
        h ^= h >> 32;
        return {h, static_cast<std::uint32_t>(h >> 40) | 1u};
    }

    std::int32_t insert(std::size_t slot, std::uint32_t tag, const geometry::Vec3& p);
    void grow();

    std::vector<geometry::Vec3>& m_positions;
    std::string_view m_name;
    std::vector<Slot> m_slots;
    std::size_t m_mask = 0;
};

} // namespace geocover::io::detail
