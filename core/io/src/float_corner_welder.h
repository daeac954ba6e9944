#pragma once

#include "geometry/mesh.h"
#include "geometry/prefetch.h"

#include <bit>
#include <cstdint>
#include <string_view>
#include <vector>

namespace geocover::io::detail {

/// ExactWelder for corners given as single-precision floats (binary STL): gives corners at
/// bit-identical positions one shared vertex (+0 and -0 count as equal), numbered in order of
/// first use, exactly as ExactWelder does with the same corners widened to double.
///
/// Each slot holds the corner's three floats next to its vertex number, so a look-up compares
/// within the slot it has prefetched: ExactWelder compares with the welded position, a second
/// cache miss a corner (15M look-ups at 5M triangles) that a prefetch could not hide. Slots are
/// 16 bytes, the table at most 0.7 full: at 2.5M vertices 64 MB, what ExactWelder's table takes.
class FloatCornerWelder {
public:
    /// Appends new vertices to positions (which starts empty); expectedVertices sizes the first
    /// table; name stands for the file in messages.
    FloatCornerWelder(std::vector<geometry::Vec3>& positions, std::size_t expectedVertices,
                      std::string_view name);

    /// Index of the vertex at (x, y, z), appended to positions if new. All finite.
    std::int32_t index(float x, float y, float z) {
        const Key key = keyOf(x, y, z);
        std::size_t slot = hashOf(key) & m_mask;
        while (true) {
            Slot& s = m_slots[slot];
            if (s.vertexPlusOne == 0)
                return insert(slot, key, x, y, z);
            if (s.key == key)
                return static_cast<std::int32_t>(s.vertexPlusOne - 1);
            slot = (slot + 1) & m_mask;
        }
    }

    /// Hints that (x, y, z) will be looked up soon: its slot is fetched meanwhile
    /// (geometry::prefetchLine, which the compiler keeps).
    void prefetch(float x, float y, float z) const {
        geometry::prefetchLine(&m_slots[hashOf(keyOf(x, y, z)) & m_mask]);
    }

private:
    struct Key {
        std::uint32_t x = 0, y = 0, z = 0;
        bool operator==(const Key&) const = default;
    };
    struct alignas(16) Slot {
        Key key;
        std::uint32_t vertexPlusOne = 0; ///< 0 marks an empty slot
    };

    static Key keyOf(float x, float y, float z) {
        // Adding +0.0f turns -0.0f into +0.0f; finite floats are then equal exactly when their
        // bits are.
        const auto bits = [](float v) { return std::bit_cast<std::uint32_t>(v + 0.0f); };
        return {bits(x), bits(y), bits(z)};
    }
    static std::uint64_t hashOf(const Key& k) {
        std::uint64_t h = (std::uint64_t{k.x} | std::uint64_t{k.y} << 32) * 0x9E3779B97F4A7C15ull;
        h ^= (std::uint64_t{k.z} + (h >> 29)) * 0xC2B2AE3D27D4EB4Full;
        h ^= h >> 32;
        h *= 0xD6E8FEB86659FD93ull;
        return h ^ (h >> 32);
    }

    std::int32_t insert(std::size_t slot, const Key& key, float x, float y, float z);
    void grow();

    std::vector<geometry::Vec3>& m_positions;
    std::string_view m_name;
    std::vector<Slot> m_slots;
    std::size_t m_mask = 0;
};

} // namespace geocover::io::detail
