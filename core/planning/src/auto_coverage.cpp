#include "planning/auto_coverage.h"

#include "geometry/panel_mesh.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "geometry/ray_caster.h"
#include "geometry/surface_point.h"

#include <chrono>
#include <deque>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace geocover::planning {
namespace {

using geometry::MeshTopology;

bool uncoveredFace(const CoverageResult& c, std::int32_t f) { return c.faceCoverage[f] < 0.5f; }

bool counted(const CoverageOptions& o, std::int32_t f) {
    return o.faceMask.empty() || o.faceMask[static_cast<std::size_t>(f)] != 0;
}

// The face of the uncovered patch around `seed` that is farthest (in face hops) from the patch's
// border: a start there has room to grow before it meets covered area or the panel's edge.
std::int32_t deepestFace(const geometry::PanelMesh& mesh, const CoverageResult& coverage,
                         const CoverageOptions& options, std::int32_t seed) {
    const MeshTopology& topo = mesh.topology();
    auto inPatch = [&](std::int32_t f) { return uncoveredFace(coverage, f) && counted(options, f); };
    std::vector<std::int32_t> patch{seed};
    std::unordered_set<std::int32_t> member{seed};
    for (std::size_t k = 0; k < patch.size(); ++k)
        for (int e = 0; e < 3; ++e) {
            const std::int32_t twin = topo.twin(3 * patch[k] + e);
            if (twin >= 0 && inPatch(MeshTopology::face(twin)) &&
                member.insert(MeshTopology::face(twin)).second)
                patch.push_back(MeshTopology::face(twin));
        }
    std::deque<std::int32_t> queue;
    std::unordered_map<std::int32_t, int> depth;
    for (std::int32_t f : patch)
        for (int e = 0; e < 3; ++e) {
            const std::int32_t twin = topo.twin(3 * f + e);
            if (twin < 0 || !member.count(MeshTopology::face(twin))) {
                if (depth.emplace(f, 0).second)
                    queue.push_back(f);
                break;
            }
        }
    std::int32_t best = seed;
    int bestDepth = -1;
    while (!queue.empty()) {
        const std::int32_t f = queue.front();
        queue.pop_front();
        if (depth[f] > bestDepth) {
            bestDepth = depth[f];
            best = f;
        }
        for (int e = 0; e < 3; ++e) {
            const std::int32_t twin = topo.twin(3 * f + e);
            if (twin >= 0 && member.count(MeshTopology::face(twin)) &&
                depth.emplace(MeshTopology::face(twin), depth[f] + 1).second)
                queue.push_back(MeshTopology::face(twin));
        }
    }
    return best;
}

std::vector<ViewpointPose> posesOf(const std::vector<Node>& existing,
                                   const std::vector<AutoSet>& sets) {
    std::vector<ViewpointPose> poses;
    for (const Node& n : existing)
        poses.push_back(n.viewpoint);
    for (const AutoSet& s : sets)
        for (const Node& n : s.insertion.nodes)
            poses.push_back(n.viewpoint);
    return poses;
}

std::vector<Vec3> positionsOf(const std::vector<Node>& existing, const std::vector<AutoSet>& sets) {
    std::vector<Vec3> points;
    for (const Node& n : existing)
        points.push_back(n.position);
    for (const AutoSet& s : sets)
        for (const Node& n : s.insertion.nodes)
            points.push_back(n.position);
    return points;
}

// Node insertion from `point` with each candidate angle; the largest grid wins.
std::optional<AutoSet> bestSetAt(const geometry::PanelMesh& mesh, const geometry::SurfacePoint& point,
                                 const StoppageCriterion& criterion, const SavedNodeIndex& saved,
                                 const AutoCoverageOptions& options) {
    std::optional<AutoSet> best;
    for (double angle : options.candidateAnglesDeg) {
        StartSpec start;
        start.point = point;
        start.angleDeg = angle;
        AutoSet set{start, insertNodes(mesh, start, criterion, saved, options.insertion), 0.0};
        if (!best || set.insertion.nodes.size() > best->insertion.nodes.size())
            best = std::move(set);
    }
    return best;
}

} // namespace

AutoCoverageResult autoCover(const geometry::PanelMesh& mesh, const StoppageCriterion& criterion,
                             const std::vector<Node>& existing, const AutoCoverageOptions& options,
                             const std::function<bool(std::size_t, double)>& progress) {
    const CoverageModel model(mesh, options.insertion.camera, options.coverage);
    return autoCover(model, criterion, existing, options, progress);
}

AutoCoverageResult autoCover(const CoverageModel& model, const StoppageCriterion& criterion,
                             const std::vector<Node>& existing, const AutoCoverageOptions& options,
                             const std::function<bool(std::size_t, double)>& progress) {
    const auto began = std::chrono::steady_clock::now();
    const geometry::PanelMesh& mesh = model.mesh();
    const auto evaluate = [&model](const std::vector<ViewpointPose>& poses) {
        CoverageResult r = model.summarize(model.viewCounts(poses));
        r.viewpoints = poses.size();
        return r;
    };
    const CameraModel& camera = options.insertion.camera;
    const double footprintArea = camera.footprintWidthMm() * camera.footprintHeightMm();
    const double pv = camera.stepVerticalMm();
    AutoCoverageResult result;
    std::unordered_set<std::int32_t> triedSeeds;
    result.coverage = evaluate(posesOf(existing, result.sets));
    while (true) {
        if (progress && !progress(result.sets.size(), result.coverage.coverableCoverage))
            throw Cancelled();
        if (result.coverage.coverableCoverage >= options.targetCoverage) {
            result.stopReason = "target coverage reached";
            break;
        }
        if (result.sets.size() >= options.maxSets) {
            result.stopReason = "maximum number of sets reached";
            break;
        }
        const SavedNodeIndex saved(positionsOf(existing, result.sets));
        std::optional<AutoSet> chosen;
        for (const UncoveredRegion& region : result.coverage.uncovered) {
            if (region.areaMm2 < options.minRegionFootprints * footprintArea)
                break; // sorted largest first: the rest are smaller still
            const std::int32_t face = deepestFace(mesh, result.coverage, model.options(),
                                                  region.seedFace);
            if (!triedSeeds.insert(face).second)
                continue;
            const geometry::SurfacePoint point = geometry::classifySurfacePoint(mesh, face, 1.0 / 3, 1.0 / 3);
            if (saved.anyWithin(geometry::surfacePosition(mesh, point), pv))
                continue;
            chosen = bestSetAt(mesh, point, criterion, saved, options);
            if (chosen)
                break;
        }
        if (!chosen) {
            result.stopReason = "no uncovered region large enough for a new start";
            break;
        }
        result.sets.push_back(std::move(*chosen));
        CoverageResult after = evaluate(posesOf(existing, result.sets));
        if (after.coverage <= result.coverage.coverage + 1e-6) {
            // A start that adds nothing: drop it; its seed is marked tried, so the next region
            // gets its turn.
            result.sets.pop_back();
            continue;
        }
        result.sets.back().coverageAfter = after.coverableCoverage;
        result.coverage = std::move(after);
    }
    result.elapsedMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    return result;
}

std::size_t CompleteCoverageResult::viewpoints() const {
    std::size_t n = gapFill.size();
    for (const AutoSet& s : grids.sets)
        n += s.insertion.nodes.size();
    return n;
}

CompleteCoverageResult completeCoverage(const CoverageModel& model,
                                        const StoppageCriterion& criterion,
                                        const std::vector<Node>& existing,
                                        const AutoCoverageOptions& options,
                                        const std::vector<double>& gridPfs,
                                        const std::function<bool(std::size_t, double)>& progress) {
    const auto began = std::chrono::steady_clock::now();
    const std::vector<double> pfs =
        gridPfs.empty() ? std::vector<double>{options.insertion.camera.projectionFactor} : gridPfs;
    std::optional<CompleteCoverageResult> best;
    for (const double pf : pfs) {
        AutoCoverageOptions o = options;
        o.insertion.camera.projectionFactor = pf;
        o.insertion.camera.validate();
        CompleteCoverageResult r;
        r.gridPf = pf;
        r.grids = autoCover(model, criterion, existing, o, progress);
        std::vector<Node> all = existing;
        for (const AutoSet& s : r.grids.sets)
            all.insert(all.end(), s.insertion.nodes.begin(), s.insertion.nodes.end());
        GapFillOptions fill;
        fill.targetCoverage = options.targetCoverage;
        const std::size_t sets = r.grids.sets.size();
        GapFillResult filled = fillGaps(model, all, fill, [&](std::size_t, double covered) {
            return !progress || progress(sets, covered);
        });
        r.gapFill = std::move(filled.nodes);
        r.coverage = std::move(filled.coverage);
        r.stopReason = filled.stopReason;
        const bool reached = r.coverage.coverableCoverage >= options.targetCoverage;
        const bool bestReached = best && best->coverage.coverableCoverage >= options.targetCoverage;
        if (!best || (reached && !bestReached) ||
            (reached == bestReached && r.viewpoints() < best->viewpoints()))
            best = std::move(r);
    }
    best->elapsedMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    return std::move(*best);
}

} // namespace geocover::planning
