#pragma once

// What the two corner welders (ExactWelder, FloatCornerWelder) share: their open-addressing
// tables with linear probing differ in what a slot holds, not in how a vertex is numbered or
// how the table grows. A slot type marks an empty slot with vertexPlusOne == 0.

#include "file_access.h"
#include "geometry/large_buffer.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

namespace geocover::io::detail {

/// The first table's size: a power of two, at least 1024, that `tooFull(vertices, size)` accepts.
template <class TooFull> std::size_t welderTableSize(std::size_t vertices, TooFull tooFull) {
    std::size_t size = 1024;
    while (tooFull(vertices, size))
        size *= 2;
    return size;
}

/// The number the next vertex of `file` gets (`vertices` so far); fails past 2^31 − 1, which
/// the mesh's 32-bit signed indices cannot hold.
inline std::uint32_t nextVertexNumber(std::size_t vertices, std::string_view file) {
    if (vertices >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        fail(file, "more than 2^31 vertices, too large to read");
    return static_cast<std::uint32_t>(vertices);
}

/// Doubles the table (`mask` = its size − 1) and places every used slot again at its hash,
/// probing linearly; slots keep their vertex numbers.
template <class Slot, class HashOfSlot>
void doubleWelderTable(std::vector<Slot>& slots, std::size_t& mask, HashOfSlot hashOf) {
    std::vector<Slot> old;
    geometry::assignLarge(old, slots.size() * 2, Slot{});
    old.swap(slots);
    mask = slots.size() - 1;
    for (const Slot& s : old) {
        if (s.vertexPlusOne == 0)
            continue;
        std::size_t slot = hashOf(s) & mask;
        while (slots[slot].vertexPlusOne != 0)
            slot = (slot + 1) & mask;
        slots[slot] = s;
    }
}

} // namespace geocover::io::detail
