#include "geometry/mesh_topology.h"

#include "detail/edge_groups.h"
#include "geometry/large_buffer.h"

#include <algorithm>
#include <numeric>

namespace geocover::geometry {
namespace {

struct UnionFind {
    std::vector<std::int32_t> parent;
    explicit UnionFind(std::size_t n) {
        resizeLarge(parent, n);
        std::iota(parent.begin(), parent.end(), 0);
    }
    std::int32_t find(std::int32_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    }
    void unite(std::int32_t a, std::int32_t b) { parent[find(a)] = find(b); }
};

} // namespace

MeshTopology::MeshTopology(const std::vector<Triangle>& triangles, std::size_t vertexCount) {
    const std::size_t faceCount = triangles.size();
    const std::size_t halfedgeCount = 3 * faceCount;
    auto from = [&](std::int32_t h) { return triangles[h / 3][h % 3]; };
    auto to = [&](std::int32_t h) { return triangles[h / 3][(h % 3 + 1) % 3]; };

    assignLarge(m_twin, halfedgeCount, kBoundary);
    assignLarge(m_edgeOfHalfedge, halfedgeCount, -1);
    assignLarge(m_boundaryVertex, vertexCount, std::uint8_t{0});
    UnionFind components(faceCount);
    std::int32_t edgeIndex = 0;
    detail::forEachEdge(triangles, vertexCount, [&](std::span<const std::int32_t> halves) {
        const std::int32_t h0 = halves[0];
        const bool pair = halves.size() == 2;
        if (pair && from(h0) == to(halves[1])) {
            m_twin[h0] = halves[1];
            m_twin[halves[1]] = h0;
        } else if (halves.size() == 1) {
            ++m_boundaryEdges;
        } else {
            ++m_nonManifoldEdges;
        }
        for (const std::int32_t h : halves) {
            m_edgeOfHalfedge[h] = edgeIndex;
            components.unite(face(h), face(h0));
            if (m_twin[h] < 0) {
                if (halves.size() != 1)
                    m_twin[h] = kNonManifold;
                m_boundaryVertex[from(h)] = 1;
                m_boundaryVertex[to(h)] = 1;
            }
        }
        ++edgeIndex;
    });
    m_edgeCount = static_cast<std::size_t>(edgeIndex);

    // Vertex -> faces in compressed rows.
    assignLarge(m_vertexFaceStart, vertexCount + 1, 0);
    for (const Triangle& t : triangles)
        for (std::int32_t v : t)
            ++m_vertexFaceStart[v + 1];
    std::partial_sum(m_vertexFaceStart.begin(), m_vertexFaceStart.end(), m_vertexFaceStart.begin());
    resizeLarge(m_vertexFaces, halfedgeCount);
    std::vector<std::int32_t> fill;
    reserveLarge(fill, vertexCount);
    fill.assign(m_vertexFaceStart.begin(), m_vertexFaceStart.end() - 1);
    for (std::size_t f = 0; f < faceCount; ++f)
        for (std::int32_t v : triangles[f])
            m_vertexFaces[fill[v]++] = static_cast<std::int32_t>(f);

    // Components, numbered densely in order of first appearance. Once every face holds its
    // root, the forest's array serves as the id of each root (no second array of faces).
    resizeLarge(m_component, faceCount);
    for (std::size_t f = 0; f < faceCount; ++f)
        m_component[f] = components.find(static_cast<std::int32_t>(f));
    std::vector<std::int32_t>& idOfRoot = components.parent;
    std::fill(idOfRoot.begin(), idOfRoot.end(), -1);
    for (std::size_t f = 0; f < faceCount; ++f) {
        const std::int32_t root = m_component[f];
        if (idOfRoot[root] < 0)
            idOfRoot[root] = static_cast<std::int32_t>(m_componentCount++);
        m_component[f] = idOfRoot[root];
    }

    // Boundary loops: chain boundary half-edges head to tail. A vertex where two loops touch
    // is resolved by taking any unused outgoing boundary half-edge.
    std::vector<std::pair<std::int32_t, std::int32_t>> outgoing; // (from vertex, half-edge)
    for (std::size_t h = 0; h < halfedgeCount; ++h)
        if (m_twin[h] == kBoundary)
            outgoing.emplace_back(from(static_cast<std::int32_t>(h)), static_cast<std::int32_t>(h));
    std::sort(outgoing.begin(), outgoing.end());
    std::vector<std::uint8_t> used(outgoing.size(), 0);
    auto takeOutgoing = [&](std::int32_t v) -> std::int32_t {
        auto it = std::lower_bound(outgoing.begin(), outgoing.end(), std::make_pair(v, -1));
        for (; it != outgoing.end() && it->first == v; ++it) {
            const auto i = static_cast<std::size_t>(it - outgoing.begin());
            if (!used[i]) {
                used[i] = 1;
                return it->second;
            }
        }
        return -1;
    };
    for (std::size_t i = 0; i < outgoing.size(); ++i) {
        if (used[i])
            continue;
        used[i] = 1;
        ++m_boundaryLoops;
        for (std::int32_t h = outgoing[i].second; h >= 0;)
            h = takeOutgoing(to(h));
    }
}

std::span<const std::int32_t> MeshTopology::vertexFaces(std::int32_t v) const {
    const auto begin = static_cast<std::size_t>(m_vertexFaceStart[v]);
    const auto end = static_cast<std::size_t>(m_vertexFaceStart[v + 1]);
    return {m_vertexFaces.data() + begin, end - begin};
}

} // namespace geocover::geometry
