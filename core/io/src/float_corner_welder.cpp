#include "float_corner_welder.h"

#include "file_access.h"
#include "geometry/large_buffer.h"

#include <limits>

namespace geocover::io::detail {
namespace {

/// Kept at most 0.7 full: linear probing stays short, and 16-byte slots four to a cache line
/// keep most probes on the line already fetched.
bool tooFull(std::size_t used, std::size_t slots) {
    return 10 * used > 7 * slots;
}

std::size_t tableSizeFor(std::size_t vertices) {
    std::size_t size = 1024;
    while (tooFull(vertices, size))
        size *= 2;
    return size;
}

} // namespace

FloatCornerWelder::FloatCornerWelder(std::vector<geometry::Vec3>& positions,
                                     std::size_t expectedVertices, std::string_view name)
    : m_positions(positions)
    , m_name(name)
    , m_mask(tableSizeFor(expectedVertices) - 1) {
    geometry::assignLarge(m_slots, m_mask + 1, Slot{});
}

std::int32_t FloatCornerWelder::insert(std::size_t slot, const Key& key, float x, float y,
                                       float z) {
    const std::size_t vertex = m_positions.size();
    if (vertex >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        fail(m_name, "more than 2^31 vertices, too large to read");
    m_positions.emplace_back(x, y, z);
    m_slots[slot] = {key, static_cast<std::uint32_t>(vertex + 1)};
    if (tooFull(m_positions.size(), m_slots.size()))
        grow();
    return static_cast<std::int32_t>(vertex);
}

void FloatCornerWelder::grow() {
    std::vector<Slot> old;
    geometry::assignLarge(old, m_slots.size() * 2, Slot{});
    old.swap(m_slots);
    m_mask = m_slots.size() - 1;
    for (const Slot& s : old) {
        if (s.vertexPlusOne == 0)
            continue;
        std::size_t slot = hashOf(s.key) & m_mask;
        while (m_slots[slot].vertexPlusOne != 0)
            slot = (slot + 1) & m_mask;
        m_slots[slot] = s;
    }
}

} // namespace geocover::io::detail
