#pragma once

#include "geometry/large_buffer.h"
#include "geometry/mesh.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

namespace geocover::geometry::detail {

/// Items 0..count-1 grouped by a key in 0..keyCount-1 (a counting sort, stable): the items
/// with key k are order[start[k]] .. order[start[k + 1] - 1], in ascending order. Linear time
/// and 4 bytes an item; when keys follow the items' order loosely, as vertex numbers follow
/// triangle order in a mesh, it touches memory almost in sequence.
struct Buckets {
    std::vector<std::int32_t> start;
    std::vector<std::int32_t> order;

    template <class KeyOf> Buckets(std::size_t count, std::size_t keyCount, KeyOf keyOf) {
        assignLarge(start, keyCount + 1, 0);
        resizeLarge(order, count);
        for (std::size_t i = 0; i < count; ++i)
            ++start[static_cast<std::size_t>(keyOf(i)) + 1];
        std::partial_sum(start.begin(), start.end(), start.begin());
        std::vector<std::int32_t> fill;
        reserveLarge(fill, keyCount);
        fill.assign(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < count; ++i)
            order[fill[static_cast<std::size_t>(keyOf(i))]++] = static_cast<std::int32_t>(i);
    }
};

/// Calls visit(std::span<const std::int32_t>) once for every undirected edge with the
/// half-edges on it (h = 3·f + k runs from triangles[f][k] to triangles[f][(k + 1) % 3]) in
/// ascending order; edges come in (lower vertex, upper vertex) order. That is the order a sort
/// of all half-edges on (edge, half-edge) gives, here reached by bucketing the half-edges by
/// their lower vertex and ordering each small bucket: linear time and 4 bytes a half-edge,
/// where the sort took O(n log n) and 16 bytes (240 MB at 5M triangles).
/// Shared by MeshTopology and by clean-up's orientation pass.
template <class Visit>
void forEachEdge(const std::vector<Triangle>& triangles, std::size_t vertexCount, Visit&& visit) {
    auto from = [&](std::size_t h) { return triangles[h / 3][h % 3]; };
    auto to = [&](std::size_t h) { return triangles[h / 3][(h % 3 + 1) % 3]; };
    const Buckets byLower(3 * triangles.size(), vertexCount,
                          [&](std::size_t h) { return std::min(from(h), to(h)); });
    const std::vector<std::int32_t>& start = byLower.start;
    const std::vector<std::int32_t>& order = byLower.order;

    // A bucket holds twice the vertex's edges to higher vertices, a handful, already in
    // half-edge order: a stable insertion sort by the upper vertex groups them.
    std::vector<std::pair<std::int32_t, std::int32_t>> bucket; // (upper vertex, half-edge)
    std::vector<std::int32_t> group;
    for (std::size_t v = 0; v < vertexCount; ++v) {
        bucket.clear();
        for (std::int32_t i = start[v]; i < start[v + 1]; ++i) {
            const auto h = static_cast<std::size_t>(order[i]);
            bucket.emplace_back(std::max(from(h), to(h)), order[i]);
        }
        for (std::size_t i = 1; i < bucket.size(); ++i)
            for (std::size_t j = i; j > 0 && bucket[j - 1].first > bucket[j].first; --j)
                std::swap(bucket[j - 1], bucket[j]);
        for (std::size_t i = 0; i < bucket.size();) {
            group.clear();
            std::size_t j = i;
            for (; j < bucket.size() && bucket[j].first == bucket[i].first; ++j)
                group.push_back(bucket[j].second);
            visit(std::span<const std::int32_t>(group));
            i = j;
        }
    }
}

} // namespace geocover::geometry::detail
