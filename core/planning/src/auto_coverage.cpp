#include "planning/auto_coverage.h"

#include "geometry/panel_mesh.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/set_cover.h"
#include "geometry/ray_caster.h"
#include "geometry/surface_point.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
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

// The grid without the nodes the filter does not admit (their grid neighbours stay).
void keepAdmissible(InsertionResult& grid, const ViewpointFilter& admissible) {
    if (!admissible)
        return;
    std::vector<std::uint8_t> keep(grid.nodes.size(), 0);
    for (std::size_t k = 0; k < grid.nodes.size(); ++k)
        keep[k] = admissible(grid.nodes[k].viewpoint);
    if (dropNodes(grid.nodes, keep) == 0)
        return;
    grid.stats.nodes = grid.nodes.size();
    grid.stats.leaves = static_cast<std::size_t>(
        std::count_if(grid.nodes.begin(), grid.nodes.end(), [](const Node& n) { return n.leaf; }));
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
        keepAdmissible(set.insertion, options.admissible);
        if (!best || set.insertion.nodes.size() > best->insertion.nodes.size())
            best = std::move(set);
    }
    return best;
}

// Whether some admissible probe pose looks at the start point (on the inspected side).
bool admissibleStart(const CoverageModel& model, std::int32_t face,
                     const geometry::SurfacePoint& point, const ViewpointFilter& admissible) {
    const double side = model.options().flipOuterSide ? -1.0 : 1.0;
    return model
        .poseAt(geometry::surfacePosition(model.mesh(), point),
                side * model.mesh().faceNormal(face), Vec3::UnitX(), admissible)
        .has_value();
}

} // namespace

std::size_t dropNodes(std::vector<Node>& nodes, const std::vector<std::uint8_t>& keep) {
    std::vector<std::int32_t> newIndex(nodes.size(), -1);
    std::vector<Node> kept;
    for (std::size_t n = 0; n < nodes.size(); ++n)
        if (keep[n]) {
            newIndex[n] = static_cast<std::int32_t>(kept.size());
            kept.push_back(nodes[n]);
        }
    for (Node& n : kept) {
        std::int32_t p = n.parent;
        while (p >= 0 && newIndex[static_cast<std::size_t>(p)] < 0)
            p = nodes[static_cast<std::size_t>(p)].parent;
        if (p != n.parent)
            n.geodesic.clear(); // the path drawn from the parent no longer applies
        n.parent = p >= 0 ? newIndex[static_cast<std::size_t>(p)] : -1;
    }
    const std::size_t dropped = nodes.size() - kept.size();
    nodes = std::move(kept);
    return dropped;
}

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
            if (options.admissible && !admissibleStart(model, face, point, options.admissible))
                continue; // the robot cannot look here: left to gap filling's candidates
            chosen = bestSetAt(mesh, point, criterion, saved, options);
            if (chosen && chosen->insertion.nodes.size() < options.minGridNodes)
                chosen.reset(); // too small a grid: the region is left to gap filling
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

namespace {

// Pruning of what completeCoverage added (grids and gap fill; `existing` stays): drops the
// viewpoints the target does not need, smallest own contribution first (pruneCover), and
// re-links each kept grid node to its nearest kept ancestor. Returns how many were dropped.
std::size_t pruneAdded(const CoverageModel& model, const std::vector<Node>& existing,
                       double targetCoverage, const AdmissibleZone* zone,
                       CompleteCoverageResult& r) {
    std::vector<ViewpointPose> fixed;
    for (const Node& n : existing)
        fixed.push_back(n.viewpoint);
    std::vector<const Node*> added;
    for (const AutoSet& s : r.grids.sets)
        for (const Node& n : s.insertion.nodes)
            added.push_back(&n);
    for (const Node& n : r.gapFill)
        added.push_back(&n);
    if (added.empty())
        return 0;
    const std::vector<std::uint32_t> before = model.viewCounts(fixed);
    // What the existing viewpoints see counts from the start; the rest must come from `added`
    // (with a zone, only within it: the target is a share of the zone).
    std::vector<std::uint8_t> open(before.size(), 0);
    for (std::size_t i = 0; i < before.size(); ++i)
        open[i] = before[i] == 0 && (!zone || zone->seen[i]);
    SetCoverProblem problem;
    double openWeight = 0.0;
    problem.weight = model.maskedWeights(open, openWeight);
    problem.sets.resize(added.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, added.size(), 4), [&](const auto& rg) {
        for (std::size_t k = rg.begin(); k != rg.end(); ++k)
            model.visibleSamples(added[k]->viewpoint, problem.sets[k], &open);
    });
    // As prunePoses: the target of the coverable zone, or all the full plan sees when less.
    const CoverageResult& full = r.coverage;
    const CoverageResult fixedCoverage = model.summarize(before);
    problem.target = std::max(0.0, std::min(targetCoverage * full.coverableAreaMm2,
                                            full.coveredAreaMm2) -
                                       fixedCoverage.coveredAreaMm2);
    SetCoverSolution all;
    for (std::uint32_t k = 0; k < added.size(); ++k)
        all.chosen.push_back(k);
    all.coveredWeight = coveredWeight(problem, all.chosen);
    if (zone) { // the zone's share, or all the plan sees of the zone when less
        double fixedInZone = 0.0;
        for (std::uint32_t i = 0; i < before.size(); ++i)
            if (before[i] > 0 && zone->seen[i])
                fixedInZone += model.sampleWeight(i);
        problem.target = std::clamp(targetCoverage * full.coverableAreaMm2 - fixedInZone, 0.0,
                                    all.coveredWeight);
    }
    std::vector<std::uint8_t> keep(added.size(), 0);
    for (const std::uint32_t k : pruneCover(problem, all).chosen)
        keep[k] = 1;
    std::size_t dropped = 0, k = 0;
    for (AutoSet& s : r.grids.sets) {
        std::vector<Node>& nodes = s.insertion.nodes;
        const std::vector<std::uint8_t> keepHere(keep.begin() + static_cast<std::ptrdiff_t>(k),
                                                 keep.begin() +
                                                     static_cast<std::ptrdiff_t>(k + nodes.size()));
        k += nodes.size();
        dropped += dropNodes(nodes, keepHere);
        s.insertion.stats.nodes = nodes.size();
    }
    std::erase_if(r.grids.sets, [](const AutoSet& s) { return s.insertion.nodes.empty(); });
    std::vector<Node> fill;
    for (Node& n : r.gapFill)
        if (keep[k++])
            fill.push_back(std::move(n));
    dropped += r.gapFill.size() - fill.size();
    for (std::size_t i = 0; i < fill.size(); ++i)
        fill[i].index = {static_cast<int>(i), 0};
    r.gapFill = std::move(fill);
    if (dropped > 0) {
        for (const AutoSet& s : r.grids.sets)
            for (const Node& n : s.insertion.nodes)
                fixed.push_back(n.viewpoint);
        for (const Node& n : r.gapFill)
            fixed.push_back(n.viewpoint);
        r.coverage = model.summarize(model.viewCounts(fixed));
        r.coverage.viewpoints = fixed.size();
        // The grids' own figures without what pruning dropped (their sets changed).
        std::vector<ViewpointPose> grids;
        for (const Node& n : existing)
            grids.push_back(n.viewpoint);
        for (const AutoSet& s : r.grids.sets)
            for (const Node& n : s.insertion.nodes)
                grids.push_back(n.viewpoint);
        r.grids.coverage = model.summarize(model.viewCounts(grids));
        r.grids.coverage.viewpoints = grids.size();
    }
    return dropped;
}

} // namespace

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
        o.minGridNodes = std::max(o.minGridNodes, kCompleteCoverageMinGridNodes);
        o.minRegionFootprints =
            std::max(o.minRegionFootprints, kCompleteCoverageMinRegionFootprints);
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
        fill.admissible = options.admissible;
        fill.zone = options.zone;
        const std::size_t sets = r.grids.sets.size();
        GapFillResult filled = fillGaps(model, all, fill, [&](std::size_t, double covered) {
            return !progress || progress(sets, covered);
        });
        r.gapFill = std::move(filled.nodes);
        r.coverage = std::move(filled.coverage);
        r.stopReason = filled.stopReason;
        r.pruned = pruneAdded(model, existing, options.targetCoverage, options.zone, r);
        const bool reached = r.coverage.coverableCoverage >= options.targetCoverage;
        const bool bestReached = best && best->coverage.coverableCoverage >= options.targetCoverage;
        // Under a filter the target may be out of reach for every pf: then the most coverage
        // wins, not the fewest viewpoints (without a filter the choice is as it always was).
        const bool moreCoverage = best && options.admissible && !reached && !bestReached &&
                                  r.coverage.coveredAreaMm2 > best->coverage.coveredAreaMm2;
        const bool lessCoverage = best && options.admissible && !reached && !bestReached &&
                                  r.coverage.coveredAreaMm2 < best->coverage.coveredAreaMm2;
        if (!best || (reached && !bestReached) || moreCoverage ||
            (reached == bestReached && !lessCoverage && r.viewpoints() < best->viewpoints()))
            best = std::move(r);
    }
    best->elapsedMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    return std::move(*best);
}

} // namespace geocover::planning
