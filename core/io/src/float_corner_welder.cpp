#include "float_corner_welder.h"

#include "welder_table.h"

namespace geocover::io::detail {
namespace {

/// Kept at most 0.7 full: linear probing stays short, and 16-byte slots four to a cache line
/// keep most probes on the line already fetched.
bool tooFull(std::size_t used, std::size_t slots) {
    return 10 * used > 7 * slots;
}

} // namespace

FloatCornerWelder::FloatCornerWelder(std::vector<geometry::Vec3>& positions,
                                     std::size_t expectedVertices, std::string_view name)
    : m_positions(positions)
    , m_name(name)
    , m_mask(welderTableSize(expectedVertices, tooFull) - 1) {
    geometry::assignLarge(m_slots, m_mask + 1, Slot{});
}

std::int32_t FloatCornerWelder::insert(std::size_t slot, const Key& key, float x, float y,
                                       float z) {
    const std::uint32_t vertex = nextVertexNumber(m_positions.size(), m_name);
    m_positions.emplace_back(x, y, z);
    m_slots[slot] = {key, vertex + 1};
    if (tooFull(m_positions.size(), m_slots.size()))
        grow();
    return static_cast<std::int32_t>(vertex);
}

void FloatCornerWelder::grow() {
    doubleWelderTable(m_slots, m_mask, [](const Slot& s) { return hashOf(s.key); });
}

} // namespace geocover::io::detail
