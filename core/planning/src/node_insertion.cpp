#include "planning/node_insertion.h"

#include "geometry/error.h"
#include "geometry/geodesic_trace.h"
#include "geometry/panel_mesh.h"
#include "planning/cancel.h"

#include <Eigen/Geometry>
#include <cassert>
#include <chrono>
#include <cmath>
#include <deque>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

namespace geocover::planning {
namespace {

std::uint64_t gridKey(GridIndex g) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(g.i)) << 32) |
           static_cast<std::uint32_t>(g.j);
}

// The four expansion directions in the paper's order: right, up, left, down.
struct Expansion {
    int di, dj;
    bool alongTangent; // step ph along ±t, else pv along ±b
    double sign;
};
constexpr Expansion kExpansions[4] = {
    {1, 0, true, 1.0}, {0, 1, false, 1.0}, {-1, 0, true, -1.0}, {0, -1, false, -1.0}};

// Spatial hash of the current set's node positions, for the self-overlap rule.
class NodeHash {
public:
    explicit NodeHash(double cell) : m_cell(cell) {}
    void insert(const Vec3& p, std::int32_t node) {
        m_cells[key(cellOf(p.x()), cellOf(p.y()), cellOf(p.z()))].push_back(node);
    }
    /// Calls fn for every node closer than `radius` to p (and some farther): those of the cells
    /// the cube of that half-width meets, 8 of them when radius <= cell / 2 (the overlap
    /// rule's default) where the 27 about p's own cell were read before.
    template <class Fn> void forNear(const Vec3& p, double radius, Fn&& fn) const {
        // Widened by a little more than the rounding of the subtraction and the division, so
        // that a node just inside the radius is never in a cell left out.
        // At most the 27 cells about p's own (a radius beyond the cell: the rule's fraction
        // above max / min step, which the hash's cell does not serve).
        const double r = std::min(radius * (1.0 + 1e-12) + 1e-12 * p.cwiseAbs().maxCoeff(), m_cell);
        if (!(r >= 0.0))
            return;
        std::array<std::int64_t, 3> lo, hi;
        for (int a = 0; a < 3; ++a) {
            lo[a] = cellOf(p[a] - r);
            hi[a] = cellOf(p[a] + r);
        }
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
            for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
                for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
                    if (auto it = m_cells.find(key(x, y, z)); it != m_cells.end())
                        for (std::int32_t n : it->second)
                            fn(n);
    }

private:
    std::int64_t cellOf(double x) const {
        return static_cast<std::int64_t>(std::floor(x / m_cell));
    }
    static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
        const auto c = [](std::int64_t v) { return static_cast<std::uint64_t>(v) & 0x1FFFFF; };
        return (c(x) << 42) | (c(y) << 21) | c(z);
    }
    double m_cell;
    std::unordered_map<std::uint64_t, std::vector<std::int32_t>> m_cells;
};

class Insertion final : public CriterionContext {
public:
    Insertion(const geometry::PanelMesh& mesh, const InsertionOptions& options)
        : m_mesh(mesh)
        , m_options(options)
        , m_side(options.flipOuterSide ? -1.0 : 1.0)
        , m_ph(options.camera.stepHorizontalMm())
        , m_pv(options.camera.stepVerticalMm())
        , m_hash(std::max(m_ph, m_pv)) {}

    const Node& startNode() const override { return m_nodes.front(); }
    const Node* nodeAt(GridIndex index) const override {
        const auto it = m_byIndex.find(gridKey(index));
        return it == m_byIndex.end() ? nullptr : &m_nodes[static_cast<std::size_t>(it->second)];
    }
    const CameraModel& camera() const override { return m_options.camera; }
    const geometry::PanelMesh& mesh() const override { return m_mesh; }

    std::int32_t add(Node node) {
        const auto id = static_cast<std::int32_t>(m_nodes.size());
        m_byIndex.emplace(gridKey(node.index), id);
        m_hash.insert(node.position, id);
        m_nodes.push_back(std::move(node));
        return id;
    }

    // The trace of `parent`'s step in direction e: it depends on the parent alone.
    geometry::TraceRequest request(std::int32_t parentId, const Expansion& e) const {
        const Node& parent = m_nodes[static_cast<std::size_t>(parentId)];
        const Vec3 dir = e.sign * (e.alongTangent ? parent.tangent : parent.binormal);
        return {parent.surfacePoint, dir, e.alongTangent ? m_ph : m_pv};
    }
    geometry::TraceOptions traceOptions() const {
        geometry::TraceOptions options;
        options.searchAngleDeg = m_options.searchAngleDeg;
        options.recordPolyline = m_options.recordGeodesics;
        return options;
    }
    geometry::TraceResult trace(std::int32_t parentId, const Expansion& e) const {
        const geometry::TraceRequest r = request(parentId, e);
        return geometry::traceGeodesic(m_mesh, r.start, r.direction, r.length, traceOptions());
    }

    // The candidate node `trace` (parent's step e) reaches, with its frame, or nothing when
    // the geodesic left the surface.
    std::optional<Node> candidate(std::int32_t parentId, const Expansion& e,
                                  const geometry::TraceResult& trace, InsertionStats& stats) {
        const Node& parent = m_nodes[static_cast<std::size_t>(parentId)];
        ++stats.traces;
        stats.facesCrossed += trace.facesCrossed;
        if (!trace.onSurface)
            return std::nullopt;

        Node node;
        node.index = {parent.index.i + e.di, parent.index.j + e.dj};
        node.surfacePoint = trace.endPoint;
        node.position = geometry::surfacePosition(m_mesh, trace.endPoint);
        node.normal = m_side * geometry::tessellationNormal(m_mesh, trace.endPoint);
        // The arrival direction lies in the last face; re-project it onto the tangent plane of
        // the (averaged) tessellation normal so the frame is exactly orthonormal.
        Vec3 d = trace.endDirection - trace.endDirection.dot(node.normal) * node.normal;
        if (d.norm() < 1e-12)
            d = e.sign * (e.alongTangent ? parent.tangent : parent.binormal);
        d.normalize();
        if (e.alongTangent) {
            node.tangent = e.sign * d;
            node.binormal = node.normal.cross(node.tangent).normalized();
        } else {
            node.binormal = e.sign * d;
            node.tangent = node.binormal.cross(node.normal).normalized();
        }
        node.parent = parentId;
        if (m_options.recordGeodesics) {
            node.geodesic.reserve(trace.polyline.size());
            for (const geometry::TraceCrossing& c : trace.polyline)
                node.geodesic.push_back(c.position);
        }
        node.viewpoint = viewpointAt(node.position, node.normal, node.tangent, node.binormal,
                                     m_options.camera.standoffMm);
        return node;
    }

    // A candidate on top of a node of this set that is not its grid neighbour.
    bool overlapsSet(const Node& node) const {
        const double limit = m_options.selfOverlapFraction * std::min(m_ph, m_pv);
        bool overlaps = false;
        m_hash.forNear(node.position, limit, [&](std::int32_t other) {
            const Node& o = m_nodes[static_cast<std::size_t>(other)];
            const int manhattan =
                std::abs(o.index.i - node.index.i) + std::abs(o.index.j - node.index.j);
            if (manhattan > 1 && (o.position - node.position).norm() < limit)
                overlaps = true;
        });
        return overlaps;
    }

    std::vector<Node> takeNodes() { return std::move(m_nodes); }
    Node& node(std::int32_t id) { return m_nodes[static_cast<std::size_t>(id)]; }
    const Node& node(std::int32_t id) const { return m_nodes[static_cast<std::size_t>(id)]; }
    std::size_t size() const { return m_nodes.size(); }
    double pv() const { return m_pv; }

private:
    const geometry::PanelMesh& m_mesh;
    const InsertionOptions& m_options;
    double m_side;
    double m_ph;
    double m_pv;
    std::vector<Node> m_nodes;
    std::unordered_map<std::uint64_t, std::int32_t> m_byIndex;
    NodeHash m_hash;
};

GridIndex stepTarget(const Node& parent, const Expansion& e) {
    return {parent.index.i + e.di, parent.index.j + e.dj};
}

// The steps of the next parents at the front of the expansion, traced ahead in one batch: a
// step's trace depends on its parent alone, so it can be walked before its turn. A grid index
// free when the batch is made is traced for the first of its parents to step there (in the
// order they are expanded), the one whose turn finds it still free. Steps not traced here (an
// earlier parent's node was rejected there, or the batch stopped at the nodes still allowed)
// are traced when their turn comes.
class TraceBatch {
public:
    /// Traces ahead the steps of the first `count` parents in `active`, at most `limit`.
    void prepare(const Insertion& grid, const std::deque<std::int32_t>& active, std::size_t count,
                 std::size_t limit, InsertionStats& stats) {
        stats.tracesDiscarded += unused();
        m_parents.assign(active.begin(), active.begin() + static_cast<std::ptrdiff_t>(count));
        m_slots.assign(4 * count, -1);
        m_claimed.clear();
        std::vector<geometry::TraceRequest> requests;
        for (std::size_t k = 0; k < count; ++k)
            for (std::size_t e = 0; e < 4 && requests.size() < limit; ++e) {
                const GridIndex index = stepTarget(grid.node(m_parents[k]), kExpansions[e]);
                if (grid.nodeAt(index) || !m_claimed.insert(gridKey(index)).second)
                    continue;
                m_slots[4 * k + e] = static_cast<std::int32_t>(requests.size());
                requests.push_back(grid.request(m_parents[k], kExpansions[e]));
            }
        m_results = geometry::traceGeodesics(grid.mesh(), requests, grid.traceOptions());
        m_used = 0;
        m_next = 0;
    }
    bool exhausted() const { return m_next == m_parents.size(); }
    /// Moves to the batch's next parent, the one the expansion has just taken from the front.
    void beginParent([[maybe_unused]] std::int32_t parent) {
        assert(m_parents[m_next] == parent);
        m_current = m_next++;
    }
    /// The current parent's step e if it was traced ahead, else null.
    const geometry::TraceResult* ahead(std::size_t e) {
        const std::int32_t slot = m_slots[4 * m_current + e];
        if (slot < 0)
            return nullptr;
        ++m_used;
        return &m_results[static_cast<std::size_t>(slot)];
    }
    std::size_t unused() const { return m_results.size() - m_used; }

private:
    std::vector<std::int32_t> m_parents;
    std::vector<std::int32_t> m_slots; // 4 a parent: index into m_results, -1 not traced
    std::unordered_set<std::uint64_t> m_claimed;
    std::vector<geometry::TraceResult> m_results;
    std::size_t m_used = 0;
    std::size_t m_next = 0;
    std::size_t m_current = 0;
};

// Algorithm 7's loop: parents taken from the front, each expanded right, up, left, down.
class Expander {
public:
    Expander(Insertion& grid, const StoppageCriterion& criterion, const SavedNodeIndex& saved,
             const InsertionOptions& options, InsertionStats& stats)
        : m_grid(grid)
        , m_criterion(criterion)
        , m_saved(saved)
        , m_options(options)
        , m_stats(stats) {}

    void run(const std::function<bool()>& cancelled) {
        // Below the walk layout a batch would trace one at a time: nothing to gain, and holding
        // its results costs (BM_Preview at 10k triangles, docs/performance.md).
        const bool batched =
            m_options.traceBatchParents > 0 && geometry::tracesInterleaved(m_grid.mesh());
        while (!m_active.empty()) {
            if (cancelled && cancelled())
                throw Cancelled();
            if (batched && m_batch.exhausted())
                m_batch.prepare(
                    m_grid, m_active, std::min(m_options.traceBatchParents, m_active.size()),
                    m_options.maxNodes - std::min(m_options.maxNodes, m_grid.size()), m_stats);
            const std::int32_t parent = m_active.front();
            m_active.pop_front();
            if (batched)
                m_batch.beginParent(parent);
            expand(parent, batched);
            m_grid.node(parent).active = false;
        }
        m_stats.tracesDiscarded += m_batch.unused();
    }

private:
    void expand(std::int32_t parent, bool batched) {
        for (std::size_t k = 0; k < 4; ++k) {
            const Expansion& e = kExpansions[k];
            if (m_grid.nodeAt(stepTarget(m_grid.node(parent), e)))
                continue;
            if (m_grid.size() >= m_options.maxNodes) {
                m_stats.capped = true;
                break;
            }
            const geometry::TraceResult* ahead = batched ? m_batch.ahead(k) : nullptr;
            std::optional<Node> node =
                ahead ? m_grid.candidate(parent, e, *ahead, m_stats)
                      : m_grid.candidate(parent, e, m_grid.trace(parent, e), m_stats);
            m_stats.tracesAhead += ahead ? 1 : 0;
            if (!node)
                ++m_stats.rejectedOffMesh;
            else if (accept(*node)) {
                const std::int32_t id = m_grid.add(std::move(*node));
                if (m_grid.node(id).active)
                    m_active.push_back(id);
            }
        }
    }

    // The rules after the trace: near a saved set, on top of this set, then the criterion,
    // which marks the node active or a leaf.
    bool accept(Node& node) {
        if (m_saved.anyWithin(node.position, m_grid.pv())) {
            ++m_stats.rejectedNearSaved;
            return false;
        }
        if (m_grid.overlapsSet(node)) {
            ++m_stats.rejectedOverlap;
            return false;
        }
        const Verdict verdict = m_criterion.evaluate(node, m_grid);
        if (verdict == Verdict::Reject) {
            ++m_stats.rejectedByCriterion;
            return false;
        }
        node.active = verdict == Verdict::Continue;
        node.leaf = !node.active;
        m_stats.leaves += node.leaf ? 1 : 0;
        return true;
    }

    Insertion& m_grid;
    const StoppageCriterion& m_criterion;
    const SavedNodeIndex& m_saved;
    const InsertionOptions& m_options;
    InsertionStats& m_stats;
    std::deque<std::int32_t> m_active{0};
    TraceBatch m_batch;
};

} // namespace

Node makeStartNode(const geometry::PanelMesh& mesh, const StartSpec& start,
                   const InsertionOptions& options) {
    Node node;
    node.surfacePoint = start.point;
    node.position = geometry::surfacePosition(mesh, start.point);
    node.normal = (options.flipOuterSide ? -1.0 : 1.0) * geometry::tessellationNormal(mesh, start.point);
    Vec3 reference = start.direction.value_or(Vec3::UnitX());
    if (!start.direction && std::abs(reference.dot(node.normal)) > 0.999)
        reference = Vec3::UnitY();
    Vec3 t = reference - reference.dot(node.normal) * node.normal;
    if (t.norm() < 1e-9 * std::max(1.0, reference.norm()))
        throw InputError("the start direction is along the surface normal: it has no direction "
                         "on the surface");
    t.normalize();
    const double angle = start.angleDeg * std::numbers::pi / 180.0;
    node.tangent = Eigen::AngleAxisd(angle, node.normal) * t;
    node.binormal = node.normal.cross(node.tangent).normalized();
    node.viewpoint = viewpointAt(node.position, node.normal, node.tangent, node.binormal,
                                 options.camera.standoffMm);
    return node;
}

InsertionResult insertNodes(const geometry::PanelMesh& mesh, const StartSpec& start,
                            const StoppageCriterion& criterion, const SavedNodeIndex& saved,
                            const InsertionOptions& options,
                            const std::function<bool()>& cancelled) {
    options.camera.validate();
    const auto began = std::chrono::steady_clock::now();
    InsertionResult result;
    InsertionStats& stats = result.stats;
    Insertion grid(mesh, options);
    grid.add(makeStartNode(mesh, start, options));

    Expander(grid, criterion, saved, options, stats).run(cancelled);
    result.nodes = grid.takeNodes();
    stats.nodes = result.nodes.size();
    stats.elapsedMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    return result;
}

} // namespace geocover::planning
