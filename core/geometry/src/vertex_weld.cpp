#include "detail/vertex_weld.h"

#include "geometry/large_buffer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>

// The weld in two passes. A uniform grid of cells at least 32 tolerances wide covers the mesh.
// First, with the vertices sorted by cell (a radix sort) and one sweep, the vertices that have
// another vertex in their own cell or in one of the 26 around it are marked: only those can
// weld, and in a mesh whose corners the reader has already shared there are hardly any, so
// this pass, free of random memory access, is most of the work. Then those vertices, in index
// order, are looked up in a flat hash table from cell to the representatives in it (the
// vertices kept). Everything within the tolerance of a point lies in its own cell or, along an
// axis where the point is that close to a cell side, in the neighbour across that side: one
// cell is looked at for most points, eight at the most.

namespace geocover::geometry::detail {
namespace {

// A flat open-addressing table (a power of two of slots, linear probing, at most half full)
// allocates nothing per entry, which is what made the former weld slow on large meshes.
std::size_t tableSizeFor(std::size_t entries) {
    return std::bit_ceil(std::max<std::size_t>(2 * entries, 16));
}

int shiftFor(std::size_t tableSize) {
    return 64 - std::countr_zero(tableSize);
}

// Fibonacci hashing: the top bits of key · 2^64/φ, well spread even for keys that differ only
// in their low bits (neighbouring cells).
std::size_t slotOf(std::uint64_t key, int shift) {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift);
}

// Cells numbered from 1 along each axis (so the neighbour below cell 0 has a number too),
// packed into one key: x in the low bits, then y, then z, each as wide as its axis needs (21
// bits at the most, so bit 63 is never set).
class CellGrid {
public:
    struct Position {
        std::int64_t cell[3];
        int side[3]; ///< -1, 0, +1: the neighbour within the tolerance along each axis
    };

    CellGrid(const Aabb& box, double tolerance);

    Position locate(const Vec3& p) const;
    std::uint64_t key(const std::int64_t (&cell)[3]) const {
        return static_cast<std::uint64_t>(cell[0]) |
               static_cast<std::uint64_t>(cell[1]) << m_shift[1] |
               static_cast<std::uint64_t>(cell[2]) << m_shift[2];
    }
    /// What the key changes by from a cell to its neighbour at (dx, dy, dz).
    std::uint64_t offset(int dx, int dy, int dz) const {
        return static_cast<std::uint64_t>(dx) + (static_cast<std::uint64_t>(dy) << m_shift[1]) +
               (static_cast<std::uint64_t>(dz) << m_shift[2]);
    }
    int keyBits() const { return m_keyBits; }

private:
    static constexpr double kMaxCells = static_cast<double>((1 << 21) - 4);

    Vec3 m_origin;
    Vec3 m_limit; ///< highest cell coordinate along each axis
    double m_inverseCell = 1.0;
    double m_reach = 0.0; ///< the tolerance in cells, with a margin for rounding
    int m_shift[3] = {0, 0, 0};
    int m_keyBits = 0;
};

CellGrid::CellGrid(const Aabb& box, double tolerance)
    : m_origin(box.min) {
    // Cells far wider than the tolerance need fewer neighbour looks and cost nothing while
    // vertices are much farther apart than 32 tolerances (3·10⁻⁶ of the model size by default).
    const double reach = std::abs(tolerance); // a negative one welds like its size, as before
    double cell = std::max(32.0 * reach, box.size().maxCoeff() / kMaxCells);
    if (!(cell > 0.0) || !std::isfinite(cell))
        cell = 1.0; // a single point, or coordinates too large to matter; clamping keeps it exact
    m_inverseCell = 1.0 / cell;
    m_reach = reach * m_inverseCell + 1e-3;
    for (int axis = 0; axis < 3; ++axis) {
        m_limit[axis] = std::min(kMaxCells, std::ceil(box.size()[axis] * m_inverseCell));
        const int bits = std::bit_width(static_cast<std::uint64_t>(m_limit[axis]) + 2);
        if (axis < 2)
            m_shift[axis + 1] = m_shift[axis] + bits;
        m_keyBits = m_shift[axis] + bits;
    }
}

CellGrid::Position CellGrid::locate(const Vec3& p) const {
    Position pos;
    for (int axis = 0; axis < 3; ++axis) {
        // Clamping is 1-Lipschitz: points within reach of each other stay so.
        const double f = std::clamp((p[axis] - m_origin[axis]) * m_inverseCell, 0.0, m_limit[axis]);
        const double whole = std::floor(f);
        const double frac = f - whole;
        pos.cell[axis] = static_cast<std::int64_t>(whole) + 1;
        pos.side[axis] = frac < m_reach ? -1 : (frac > 1.0 - m_reach ? 1 : 0);
    }
    return pos;
}

struct Keyed {
    std::uint64_t key;
    std::int32_t vertex;
};

// LSD radix sort on the key, 11 bits a pass, passing over digits that every key shares.
void radixSort(std::vector<Keyed>& items, int keyBits) {
    constexpr int kDigit = 11;
    constexpr std::uint64_t kMask = (1u << kDigit) - 1;
    std::vector<Keyed> buffer;
    resizeLarge(buffer, items.size());
    std::vector<std::size_t> start(std::size_t{1} << kDigit);
    for (int shift = 0; shift < keyBits; shift += kDigit) {
        std::fill(start.begin(), start.end(), 0);
        for (const Keyed& k : items)
            ++start[(k.key >> shift) & kMask];
        if (std::find(start.begin(), start.end(), items.size()) != start.end())
            continue;
        std::exclusive_scan(start.begin(), start.end(), start.begin(), std::size_t{0});
        for (const Keyed& k : items)
            buffer[start[(k.key >> shift) & kMask]++] = k;
        items.swap(buffer);
    }
}

struct Crowded {
    std::vector<std::uint8_t> vertex; ///< 1: another vertex in its own or an adjacent cell
    std::size_t cells = 0;            ///< cells holding such vertices
};

// The first pass. One cursor for each of the 13 neighbours that come later in key order walks
// forward with the sweep; a pair of cells found marks the vertices of both.
Crowded crowdedVertices(const std::vector<Vec3>& positions, const CellGrid& grid) {
    const std::size_t n = positions.size();
    std::vector<Keyed> sorted;
    resizeLarge(sorted, n);
    for (std::size_t i = 0; i < n; ++i)
        sorted[i] = {grid.key(grid.locate(positions[i]).cell), static_cast<std::int32_t>(i)};
    radixSort(sorted, grid.keyBits());

    std::array<std::uint64_t, 13> offsets{};
    std::size_t count = 0;
    for (int dz = 0; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (dz > 0 || dy > 0 || (dy == 0 && dx > 0))
                    offsets[count++] = grid.offset(dx, dy, dz);
    auto runEnd = [&](std::size_t begin) {
        std::size_t end = begin + 1;
        while (end < n && sorted[end].key == sorted[begin].key)
            ++end;
        return end;
    };
    Crowded crowded;
    assignLarge(crowded.vertex, n, std::uint8_t{0});
    auto mark = [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            crowded.vertex[static_cast<std::size_t>(sorted[i].vertex)] = 1;
    };
    std::array<std::size_t, 13> cursor{};
    for (std::size_t begin = 0; begin < n;) {
        const std::size_t end = runEnd(begin);
        if (end - begin > 1)
            mark(begin, end);
        for (std::size_t d = 0; d < offsets.size(); ++d) {
            const std::uint64_t wanted = sorted[begin].key + offsets[d];
            std::size_t& c = cursor[d];
            while (c < n && sorted[c].key < wanted)
                ++c;
            if (c < n && sorted[c].key == wanted) {
                mark(begin, end);
                mark(c, runEnd(c));
            }
        }
        begin = end;
    }
    for (std::size_t begin = 0; begin < n; begin = runEnd(begin))
        crowded.cells += crowded.vertex[static_cast<std::size_t>(sorted[begin].vertex)];
    return crowded;
}

// The second pass: representatives by cell, the newest first in each cell's chain (`next`).
//
// Ties (a point within the tolerance of two representatives) go as they went with the former
// search over the 27 cells, one tolerance wide, around a point, so that no result changes: the
// representative in the first of those cells in x-y-z order wins, then the lower index.
class WeldTable {
public:
    /// Room for representatives in `cells` cells.
    WeldTable(const CellGrid& grid, double tolerance, std::size_t cells, std::size_t vertices)
        : m_grid(grid)
        , m_tolerance2(tolerance * tolerance)
        , m_legacyCell(tolerance > 0.0 ? tolerance : 1.0)
        , m_shift(shiftFor(tableSizeFor(cells)))
        , m_slots(tableSizeFor(cells))
        , m_next(vertices, -1) {}

    /// The representative within the tolerance of p that wins ties, or -1.
    std::int32_t find(const std::vector<Vec3>& positions, const Vec3& p) const;
    /// Makes vertex v at p a representative.
    void insert(std::int32_t v, const Vec3& p);

private:
    static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
    struct Slot {
        std::uint64_t key = kEmpty;
        std::int32_t head = -1; ///< newest representative in the cell
    };

    std::size_t slotFor(std::uint64_t key) const {
        std::size_t slot = slotOf(key, m_shift);
        while (m_slots[slot].key != kEmpty && m_slots[slot].key != key)
            slot = (slot + 1) & (m_slots.size() - 1);
        return slot;
    }
    /// The former search's cell of p (floating-point cell numbers, to compare only).
    Vec3 legacyCell(const Vec3& p) const { return (p / m_legacyCell).array().floor().matrix(); }

    const CellGrid& m_grid;
    double m_tolerance2;
    double m_legacyCell;
    int m_shift;
    std::vector<Slot> m_slots;
    std::vector<std::int32_t> m_next;
};

std::int32_t WeldTable::find(const std::vector<Vec3>& positions, const Vec3& p) const {
    const CellGrid::Position pos = m_grid.locate(p);
    std::int32_t best = -1;
    Vec3 bestCell, home;
    for (int corner = 0; corner < 8; ++corner) {
        std::int64_t cell[3];
        bool skip = false;
        for (int axis = 0; axis < 3; ++axis) {
            const bool across = (corner >> axis) & 1;
            skip = skip || (across && pos.side[axis] == 0);
            cell[axis] = pos.cell[axis] + (across ? pos.side[axis] : 0);
        }
        if (skip)
            continue;
        for (std::int32_t v = m_slots[slotFor(m_grid.key(cell))].head; v >= 0; v = m_next[v]) {
            if ((positions[v] - p).squaredNorm() > m_tolerance2)
                continue;
            if (best < 0)
                home = legacyCell(p);
            const Vec3 c = legacyCell(positions[v]);
            // Outside the former 27 cells only through rounding: it was not found then either.
            if ((c - home).cwiseAbs().maxCoeff() > 1.0)
                continue;
            const bool earlierCell =
                std::lexicographical_compare(c.begin(), c.end(), bestCell.begin(), bestCell.end());
            if (best < 0 || earlierCell || (c == bestCell && v < best)) {
                best = v;
                bestCell = c;
            }
        }
    }
    return best;
}

void WeldTable::insert(std::int32_t v, const Vec3& p) {
    const std::uint64_t key = m_grid.key(m_grid.locate(p).cell);
    Slot& slot = m_slots[slotFor(key)];
    slot.key = key;
    m_next[v] = slot.head;
    slot.head = v;
}

} // namespace

std::vector<std::int32_t> weldMap(const std::vector<Vec3>& positions, const Aabb& box,
                                  double tolerance) {
    if (std::isinf(tolerance)) // a bounding box too large for doubles: everything is "near"
        return std::vector<std::int32_t>(positions.size(), 0);
    const CellGrid grid(box, tolerance);
    const Crowded crowded = crowdedVertices(positions, grid);
    std::vector<std::int32_t> target;
    resizeLarge(target, positions.size());
    std::iota(target.begin(), target.end(), 0);
    if (crowded.cells == 0)
        return target;
    WeldTable table(grid, tolerance, crowded.cells, positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!crowded.vertex[i])
            continue; // nothing within a cell of it: nothing within the tolerance
        const std::int32_t found = table.find(positions, positions[i]);
        if (found >= 0)
            target[i] = found;
        else
            table.insert(static_cast<std::int32_t>(i), positions[i]);
    }
    return target;
}

} // namespace geocover::geometry::detail
