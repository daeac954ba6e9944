#include "exact_welder.h"

#include "welder_table.h"

namespace geocover::io::detail {
namespace {

/// Kept at most half full.
bool tooFull(std::size_t used, std::size_t slots) {
    return 2 * used > slots;
}

} // namespace

ExactWelder::ExactWelder(std::vector<geometry::Vec3>& positions, std::size_t expectedVertices,
                         std::string_view name)
    : m_positions(positions)
    , m_name(name)
    , m_mask(welderTableSize(expectedVertices, tooFull) - 1) {
    geometry::assignLarge(m_slots, m_mask + 1, Slot{});
}

std::int32_t ExactWelder::insert(std::size_t slot, std::uint32_t tag, const geometry::Vec3& p) {
    const std::uint32_t vertex = nextVertexNumber(m_positions.size(), m_name);
    m_positions.push_back(p);
    m_slots[slot] = {vertex + 1, tag};
    if (tooFull(m_positions.size(), m_slots.size()))
        grow();
    return static_cast<std::int32_t>(vertex);
}

void ExactWelder::grow() {
    doubleWelderTable(m_slots, m_mask, [this](const Slot& s) {
        return keyOf(m_positions[s.vertexPlusOne - 1]).hash;
    });
}

} // namespace geocover::io::detail
