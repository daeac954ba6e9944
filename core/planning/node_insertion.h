#pragma once

#include "geometry/surface_point.h"
#include "planning/camera_model.h"
#include "planning/node.h"
#include "planning/saved_node_index.h"
#include "planning/stoppage_criterion.h"

#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::planning {

/// Where and how a set starts: a point on the panel and the start direction. The tangent is the
/// projection of `direction` (default: the global X axis; Y where X is along the normal) on the
/// tangent plane, then turned by `angleDeg` about the normal.
struct StartSpec {
    geometry::SurfacePoint point;
    double angleDeg = 0.0;
    std::optional<Vec3> direction;
};

struct InsertionOptions {
    CameraModel camera;
    double searchAngleDeg = 30.0;  ///< sharp edges (fold above this) end a geodesic
    bool flipOuterSide = false;    ///< view the side opposite to the face normals
    std::size_t maxNodes = 20000;  ///< safety cap for one set
    bool recordGeodesics = true;   ///< keep each node's path from its parent (for display)
    /// A candidate closer than this fraction of min(ph, pv) to a node of the same set that is not
    /// its grid neighbour is rejected: keeps a grid that wraps around a closed surface from
    /// stacking viewpoints on top of each other.
    double selfOverlapFraction = 0.5;
    /// Parents at the front of the expansion whose steps are traced together, ahead of their
    /// turn, on panels where geometry::traceGeodesics interleaves the walks (large ones); the
    /// nodes come out the same. Default: the whole front (bench_planning's insert/cylinder: the
    /// fastest of 8 to 4096 parents at 2M triangles). 0: each step traced when its turn comes.
    std::size_t traceBatchParents = std::numeric_limits<std::size_t>::max();
};

struct InsertionStats {
    std::size_t nodes = 0;
    std::size_t leaves = 0;
    std::size_t rejectedOffMesh = 0;
    std::size_t rejectedNearSaved = 0;
    std::size_t rejectedByCriterion = 0;
    std::size_t rejectedOverlap = 0;
    std::size_t traces = 0;       ///< traces whose result was used
    std::size_t facesCrossed = 0; ///< by those traces
    // The two below say how the walks were scheduled, not what was planned: they are not saved
    // in .cppproj (a project must read the same with the walk layout on or off, which
    // test_document_walk_order compares) and read 0 on a set loaded from a file.
    std::size_t tracesAhead = 0;  ///< of `traces`, those walked ahead in a batch
    /// Traced ahead in a batch and then not needed (the set reached maxNodes first).
    std::size_t tracesDiscarded = 0;
    bool capped = false; ///< stopped at maxNodes
    double elapsedMs = 0.0;
};

struct InsertionResult {
    std::vector<Node> nodes; ///< in insertion order; nodes[0] is the start node (0, 0)
    InsertionStats stats;
};

/// The start node's frame at a surface point (step 1 of docs/algorithms.md, "Node insertion").
/// Throws InputError when the direction has no tangential component.
Node makeStartNode(const geometry::PanelMesh& mesh, const StartSpec& start,
                   const InsertionOptions& options);

/// Paper Algorithm 7 with straightest geodesics: FIFO expansion right, up, left, down from the
/// start, frames carried along the geodesics, off-mesh and near-saved rules, then the
/// criterion. `cancelled`, polled per node, stops early (throws Cancelled). The steps of up to
/// traceBatchParents parents are traced ahead in one batch, each on the first parent that will
/// reach its grid index; a step whose index that one did not fill is traced when its turn comes.
InsertionResult insertNodes(const geometry::PanelMesh& mesh, const StartSpec& start,
                            const StoppageCriterion& criterion, const SavedNodeIndex& saved,
                            const InsertionOptions& options,
                            const std::function<bool()>& cancelled = {});

} // namespace geocover::planning
