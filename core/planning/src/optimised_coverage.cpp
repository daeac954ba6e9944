#include "planning/optimised_coverage.h"

#include "geometry/error.h"
#include "geometry/mesh_topology.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "planning/auto_coverage.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/saved_node_index.h"
#include "planning/set_cover.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <sstream>

namespace geocover::planning {
namespace {

struct Candidate {
    ViewpointPose pose;
    int grid = -1; ///< index into the grids, −1 for a single viewpoint
    Node node;     ///< the viewpoint's node (grid node or single)
};

struct GridSource {
    double pf = 1.0, angleDeg = 0.0;
    int start = 0;  ///< the spread start's index, −1 for the geodesic seed's grids
    int corner = 0; ///< 1, 2, …: a rim corner's aligned grid (angleDeg 0: along its first rim)
};

void checkProgress(const std::function<bool(double)>& progress, double stage) {
    if (progress && !progress(stage))
        throw Cancelled();
}

// Zone samples spread over the zone by farthest-point sampling, from the one nearest the
// area centroid.
std::vector<std::uint32_t> spreadStarts(const CoverageModel& model, std::size_t count,
                                        const std::vector<std::uint8_t>& usable) {
    Vec3 centroid = Vec3::Zero();
    double total = 0.0;
    for (std::uint32_t i = 0; i < model.sampleCount(); ++i)
        if (usable[i]) {
            centroid += model.sampleWeight(i) * model.samplePoint(i);
            total += model.sampleWeight(i);
        }
    std::vector<std::uint32_t> starts;
    if (!(total > 0.0) || count == 0)
        return starts;
    centroid /= total;
    std::vector<double> dist(model.sampleCount(), std::numeric_limits<double>::infinity());
    Vec3 from = centroid;
    for (std::size_t k = 0; k < count; ++k) {
        std::uint32_t best = 0;
        double bestD = -1.0;
        for (std::uint32_t i = 0; i < model.sampleCount(); ++i) {
            if (!usable[i])
                continue;
            const double d = (model.samplePoint(i) - from).squaredNorm();
            if (k == 0) {
                if (bestD < 0.0 || d < bestD) { // nearest the centroid
                    bestD = d;
                    best = i;
                }
                continue;
            }
            dist[i] = std::min(dist[i], d);
            if (dist[i] > bestD) {
                bestD = dist[i];
                best = i;
            }
        }
        if (k == 0)
            for (std::uint32_t i = 0; i < model.sampleCount(); ++i)
                dist[i] = (model.samplePoint(i) - model.samplePoint(best)).squaredNorm();
        starts.push_back(best);
        from = model.samplePoint(best);
    }
    return starts;
}

void addGridCandidates(const CoverageModel& model, const StoppageCriterion& criterion,
                       const std::vector<Node>& existing, const OptimiseOptions& options,
                       const std::vector<std::uint8_t>& usable, std::vector<GridSource>& grids,
                       std::vector<Candidate>& out) {
    const std::vector<std::uint32_t> starts = spreadStarts(model, options.gridStarts, usable);
    std::vector<Vec3> saved;
    for (const Node& n : existing)
        saved.push_back(n.position);
    const SavedNodeIndex savedIndex(saved);
    for (std::size_t s = 0; s < starts.size(); ++s) {
        const Node at =
            viewpointNode(model.mesh(), model.sampleFace(starts[s]), model.samplePoint(starts[s]),
                          aimedPose(model.samplePoint(starts[s]), model.sampleNormal(starts[s]),
                                    1.0, Vec3::UnitX()));
        for (const double pf : options.gridPfs)
            for (const double angle : options.gridAnglesDeg) {
                InsertionOptions insertion = options.insertion;
                insertion.camera.projectionFactor = pf;
                insertion.recordGeodesics = false;
                StartSpec start;
                start.point = at.surfacePoint;
                start.angleDeg = angle;
                InsertionResult grid;
                try {
                    grid = insertNodes(model.mesh(), start, criterion, savedIndex, insertion);
                } catch (const InputError&) {
                    continue; // e.g. the direction is along the normal there
                }
                const int g = static_cast<int>(grids.size());
                grids.push_back({pf, angle, static_cast<int>(s)});
                for (Node& n : grid.nodes) {
                    if (options.admissible && !options.admissible(n.viewpoint))
                        continue;
                    n.active = false;
                    out.push_back({n.viewpoint, g, std::move(n)});
                }
            }
    }
}

// A corner of the mesh's boundary: where the rim turns by more than kCornerTurnDeg at one
// vertex, convex as seen from the panel (a hole's corners are not).
struct RimCorner {
    Vec3 at, alongIn, alongOut, normal; // the corner, its two rims (away from it), the normal
    double turn = 0.0;                  // radians
};
constexpr double kCornerTurnDeg = 30.0;
constexpr std::size_t kMostCorners = 8;

std::vector<RimCorner> rimCorners(const geometry::PanelMesh& mesh) {
    const geometry::MeshTopology& topo = mesh.topology();
    // The boundary half-edge leaving each vertex (a manifold rim has one).
    std::map<std::int32_t, std::int32_t> leaving;
    for (std::int32_t h = 0; h < static_cast<std::int32_t>(3 * mesh.faceCount()); ++h)
        if (topo.twin(h) == geometry::MeshTopology::kBoundary)
            leaving[mesh.triangle(topo.face(h))[h % 3]] = h;
    const auto head = [&](std::int32_t h) {
        return static_cast<std::int32_t>(mesh.triangle(topo.face(h))[(h % 3 + 1) % 3]);
    };
    std::vector<RimCorner> corners;
    for (const auto& [a, h] : leaving) {
        const std::int32_t b = head(h);
        const auto next = leaving.find(b);
        if (next == leaving.end())
            continue;
        const std::int32_t c = head(next->second);
        const Vec3 in = mesh.position(b) - mesh.position(a),
                   out = mesh.position(c) - mesh.position(b);
        const geometry::Triangle& t = mesh.triangle(topo.face(h));
        const Vec3 n = (mesh.position(t[1]) - mesh.position(t[0]))
                           .cross(mesh.position(t[2]) - mesh.position(t[0]))
                           .normalized();
        if (in.norm() < 1e-12 || out.norm() < 1e-12 || !n.allFinite())
            continue;
        const double turn = std::acos(std::clamp(in.normalized().dot(out.normalized()), -1.0, 1.0));
        // The face lies left of its half-edge: a left turn is a convex corner of the panel.
        if (turn * 180.0 / std::numbers::pi < kCornerTurnDeg || in.cross(out).dot(n) <= 0.0)
            continue;
        corners.push_back({mesh.position(b), -in.normalized(), out.normalized(), n, turn});
    }
    std::sort(corners.begin(), corners.end(),
              [](const RimCorner& x, const RimCorner& y) { return x.turn > y.turn; });
    if (corners.size() > kMostCorners)
        corners.resize(kMostCorners);
    return corners;
}

// Grids in phase with the rims: from each convex corner of the boundary, one grid along each
// of its two rims, started half a footprint in from both (its first footprint fills the
// corner), so the grid's columns end on the rims instead of overhanging them — e.g. the flat
// plate's 4 × 11 pf-1 tiling turned 90°, which no start in the panel's middle is in phase with.
void addAlignedGridCandidates(const CoverageModel& model, const StoppageCriterion& criterion,
                              const std::vector<Node>& existing, const OptimiseOptions& options,
                              std::vector<GridSource>& grids, std::vector<Candidate>& out) {
    const geometry::PanelMesh& mesh = model.mesh();
    std::vector<Vec3> saved;
    for (const Node& n : existing)
        saved.push_back(n.position);
    const SavedNodeIndex savedIndex(saved);
    const double halfW = 0.5 * model.camera().footprintWidthMm();
    const double halfH = 0.5 * model.camera().footprintHeightMm();
    int corner = 0;
    for (const RimCorner& k : rimCorners(mesh)) {
        ++corner;
        for (const bool alongFirst : {true, false}) {
            const Vec3 along = alongFirst ? k.alongIn : k.alongOut;
            // Inward, square to that rim in the tangent plane, towards the other rim.
            Vec3 inward = k.normal.cross(along).normalized();
            if (inward.dot(alongFirst ? k.alongOut : k.alongIn) < 0.0)
                inward = -inward;
            for (const double pf : options.gridPfs) {
                InsertionOptions insertion = options.insertion;
                insertion.camera.projectionFactor = pf;
                insertion.recordGeodesics = false;
                StartSpec start;
                start.direction = along;
                InsertionResult grid;
                try {
                    start.point =
                        geometry::locateOnSurface(mesh, k.at + halfW * along + halfH * inward);
                    grid = insertNodes(mesh, start, criterion, savedIndex, insertion);
                } catch (const InputError&) {
                    continue;
                }
                const int g = static_cast<int>(grids.size());
                grids.push_back({pf, alongFirst ? 0.0 : 90.0, 0, corner});
                for (Node& n : grid.nodes) {
                    if (options.admissible && !options.admissible(n.viewpoint))
                        continue;
                    n.active = false;
                    out.push_back({n.viewpoint, g, std::move(n)});
                }
            }
        }
    }
}

// Singles looking along the normal (or the first free probe) at the given samples.
void addSingles(const CoverageModel& model, const std::vector<std::uint32_t>& at,
                const std::vector<double>& rollsDeg, const ViewpointFilter& admissible,
                std::vector<Candidate>& out) {
    std::vector<std::vector<Candidate>> per(at.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, at.size(), 16), [&](const auto& r) {
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
            const std::uint32_t i = at[k];
            const auto pose = model.probePose(i, Vec3::UnitX(), admissible);
            if (!pose)
                continue;
            for (const double roll : rollsDeg) {
                ViewpointPose p = *pose;
                const Eigen::AngleAxisd turn(roll * std::numbers::pi / 180.0, p.axis);
                p.right = turn * p.right;
                p.up = turn * p.up;
                if (roll != 0.0 && admissible && !admissible(p))
                    continue;
                per[k].push_back(
                    {p, -1,
                     viewpointNode(model.mesh(), model.sampleFace(i), model.samplePoint(i), p)});
            }
        }
    });
    for (auto& c : per)
        out.insert(out.end(), c.begin(), c.end());
}

void computeSets(const CoverageModel& model, const std::vector<Candidate>& candidates,
                 std::size_t from, const std::vector<std::uint8_t>& need,
                 std::vector<std::vector<std::uint32_t>>& sets) {
    sets.resize(candidates.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(from, candidates.size(), 4),
                      [&](const auto& r) {
                          for (std::size_t c = r.begin(); c != r.end(); ++c)
                              model.visibleSamples(candidates[c].pose, sets[c], &need);
                      });
}

// Above this many merged rows the Lagrangian bound starts from a grouped problem's multipliers.
constexpr std::size_t kWarmLagrangianRows = 200000;
// The dual's steps are cut by its time and its convergence test, not by a count: at 1,000 steps
// it stopped on the octant at 87.1 where 4 s of steps reach 87.9.
constexpr int kBoundSteps = 1000000;

// The axis direction (0..5: ±x, ±y, ±z) nearest to n.
std::int64_t normalClass(const Vec3& n) {
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    return 2 * axis + (n[axis] < 0.0 ? 1 : 0);
}

// Spatial cells of the weighted samples (group 0: the weightless ones), grown until at most
// `most` hold weight; returns the number of groups. Samples facing apart (by normalClass) never
// share a cell: the two skins of a thin wing stay apart, or a view of one would count for both.
std::uint32_t cellsFor(const CoverageModel& model, const std::vector<double>& weight,
                       std::size_t most, std::vector<std::uint32_t>& groupOf) {
    double cell =
        std::min(model.camera().footprintWidthMm(), model.camera().footprintHeightMm()) / 8;
    while (true) {
        std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t, std::int64_t>, std::uint32_t>
            ids;
        groupOf.assign(weight.size(), 0);
        for (std::uint32_t i = 0; i < weight.size(); ++i) {
            if (!(weight[i] > 0.0))
                continue;
            const Vec3& p = model.samplePoint(i);
            const auto key = std::make_tuple(static_cast<std::int64_t>(std::floor(p.x() / cell)),
                                             static_cast<std::int64_t>(std::floor(p.y() / cell)),
                                             static_cast<std::int64_t>(std::floor(p.z() / cell)),
                                             normalClass(model.sampleNormal(i)));
            groupOf[i] = ids.emplace(key, static_cast<std::uint32_t>(ids.size() + 1)).first->second;
        }
        if (ids.size() <= most)
            return static_cast<std::uint32_t>(ids.size() + 1);
        cell *= 1.25;
    }
}

// The merged rows grouped in the spatial cells of their samples (each row in the cell of one of
// its samples): a grouping of the merged problem's rows, so relaxByGroups on it is a relaxation
// of it — and of the problem, which has the same optimum — and its bound is valid too.
std::uint32_t atomCells(const CoverageModel& model, const std::vector<double>& weight,
                        const std::vector<std::uint32_t>& atomOf, std::size_t atoms,
                        std::size_t most, std::vector<std::uint32_t>& cellOfAtom) {
    std::vector<std::uint32_t> cellOf;
    const std::uint32_t cells = cellsFor(model, weight, most, cellOf);
    cellOfAtom.assign(atoms, 0);
    for (std::size_t e = 0; e < atomOf.size(); ++e)
        if (atomOf[e] != std::numeric_limits<std::uint32_t>::max())
            cellOfAtom[atomOf[e]] = cellOf[e];
    return cells;
}

std::string gridName(const GridSource& g) {
    std::ostringstream s;
    if (g.corner > 0)
        s << "optimised rim grid (corner " << g.corner << ", pf " << g.pf << ", "
          << (g.angleDeg == 0.0 ? "first" : "second") << " rim)";
    else if (g.start < 0)
        s << "optimised geodesic grid (pf " << g.pf << ", " << g.angleDeg << "°)";
    else
        s << "optimised grid (start " << g.start + 1 << ", pf " << g.pf << ", " << g.angleDeg
          << "°)";
    return s.str();
}

std::vector<OptimisedSet> groupIntoSets(const std::vector<Candidate>& candidates,
                                        const std::vector<GridSource>& grids,
                                        const std::vector<std::uint32_t>& chosen,
                                        const std::vector<Node>& existing) {
    std::map<int, OptimisedSet> byGrid;
    std::vector<const Candidate*> singles;
    for (const std::uint32_t c : chosen) {
        const Candidate& cand = candidates[c];
        if (cand.grid < 0) {
            singles.push_back(&cand);
            continue;
        }
        OptimisedSet& set = byGrid[cand.grid];
        set.name = gridName(grids[static_cast<std::size_t>(cand.grid)]);
        set.startAngleDeg = grids[static_cast<std::size_t>(cand.grid)].angleDeg;
        set.nodes.push_back(cand.node);
    }
    std::vector<OptimisedSet> sets;
    for (auto& [g, set] : byGrid)
        sets.push_back(std::move(set));
    if (!singles.empty()) {
        std::vector<Vec3> points;
        for (const Candidate* c : singles)
            points.push_back(c->node.position);
        const Vec3* from = existing.empty() ? nullptr : &existing.back().position;
        OptimisedSet set;
        set.name = "optimised singles";
        int i = 0;
        for (const std::size_t k : nearestNeighbourOrder(points, from)) {
            Node n = singles[k]->node;
            n.index = {i++, 0};
            set.nodes.push_back(std::move(n));
        }
        sets.push_back(std::move(set));
    }
    return sets;
}

// Wall time since the start (the run's, when it began before the call) and since the last lap
// (the first lap from the call).
class Stopwatch {
public:
    explicit Stopwatch(std::optional<std::chrono::steady_clock::time_point> began)
        : m_began(began.value_or(m_lap))
        , m_beforeMs(
              std::max(0.0, std::chrono::duration<double, std::milli>(m_lap - m_began).count())) {}
    double beforeMs() const { return m_beforeMs; } // from the run's start to the call
    double lapMs() {
        const auto now = std::chrono::steady_clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - m_lap).count();
        m_lap = now;
        return ms;
    }
    double elapsedS() const { return elapsedMs() / 1000.0; }
    double elapsedMs() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - m_began)
            .count();
    }

private:
    // In this order: m_began defaults to m_lap.
    std::chrono::steady_clock::time_point m_lap = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point m_began;
    double m_beforeMs = 0.0;
};

// A model of the same panel on about options.maxCoverSamples samples when `full` has more
// (null: plan on `full`). The cover's cost grows with its samples (visibility rays, rows, local
// search) while its plan hardly moves: the automatic spacing already meets SPEC §9's
// convergence rule, and what the coarser samples miss gap filling tops up on the full ones.
std::unique_ptr<CoverageModel> coverModel(const CoverageModel& full, const OptimiseOptions& options,
                                          const std::function<bool(double)>& progress) {
    const std::size_t n = full.sampleCount();
    if (options.zone || options.maxCoverSamples == 0 || n <= options.maxCoverSamples)
        return nullptr;
    const CameraModel& c = full.camera();
    const double automatic = std::min(c.footprintWidthMm(), c.footprintHeightMm()) / 8.0;
    const double spacing =
        full.options().sampleSpacingMm > 0.0 ? full.options().sampleSpacingMm : automatic;
    CoverageOptions coarse = full.options();
    coarse.sampleSpacingMm =
        spacing * std::sqrt(static_cast<double>(n) / static_cast<double>(options.maxCoverSamples));
    auto model = std::make_unique<CoverageModel>(
        full.mesh(), c, coarse, [&](double) { return !progress || progress(0.0); });
    // Faces smaller than the spacing keep one sample each: no gain, plan on the full model.
    if (4 * model->sampleCount() > 3 * n)
        return nullptr;
    return model;
}

} // namespace

OptimiseResult optimiseCoverage(const CoverageModel& full, const StoppageCriterion& criterion,
                                const std::vector<Node>& existing, const OptimiseOptions& options,
                                const std::function<bool(double)>& progress) {
    Stopwatch watch(options.runStart);
    OptimiseResult result;
    result.beforeCallMs = watch.beforeMs();
    if (!(options.targetCoverage > 0.0 && options.targetCoverage <= 1.0))
        throw InputError("optimiser: the target coverage must lie in (0, 1]");
    checkProgress(progress, 0.0);
    const std::unique_ptr<CoverageModel> coarse = coverModel(full, options, progress);
    const CoverageModel& model = coarse ? *coarse : full;
    result.coverSamples = model.sampleCount();
    result.coverModelMs = watch.lapMs();
    std::vector<ViewpointPose> fixed;
    for (const Node& n : existing)
        fixed.push_back(n.viewpoint);
    const std::vector<std::uint32_t> views = model.viewCounts(fixed);
    const CoverageResult before = model.summarize(views);
    std::vector<std::uint8_t> need(model.sampleCount(), 0), usable(model.sampleCount(), 0);
    for (std::uint32_t i = 0; i < model.sampleCount(); ++i) {
        usable[i] =
            views[i] > 0 || (model.probeCoverable(i) && (!options.zone || options.zone->seen[i]));
        need[i] = views[i] == 0 && usable[i];
    }

    // Candidates: the geodesic planner's plan (the incumbent), grids, then singles over the zone.
    std::vector<Candidate> candidates;
    std::vector<GridSource> grids;
    std::vector<std::uint32_t> seedPlan;
    if (options.seedWithGeodesic) {
        AutoCoverageOptions geodesic;
        geodesic.insertion = options.insertion;
        geodesic.targetCoverage = options.targetCoverage;
        geodesic.admissible = options.admissible;
        geodesic.zone = options.zone;
        const CompleteCoverageResult seed = completeCoverage(model, criterion, existing, geodesic);
        for (const AutoSet& set : seed.grids.sets) {
            const int g = static_cast<int>(grids.size());
            grids.push_back({seed.gridPf, set.start.angleDeg, -1});
            for (Node n : set.insertion.nodes) {
                seedPlan.push_back(static_cast<std::uint32_t>(candidates.size()));
                n.active = false;
                n.geodesic.clear();
                candidates.push_back({n.viewpoint, g, std::move(n)});
            }
        }
        for (const Node& n : seed.gapFill) {
            seedPlan.push_back(static_cast<std::uint32_t>(candidates.size()));
            candidates.push_back({n.viewpoint, -1, n});
        }
    }
    result.seedMs = watch.lapMs();
    addGridCandidates(model, criterion, existing, options, usable, grids, candidates);
    const std::size_t firstAligned = grids.size();
    if (options.rimAlignedGrids)
        addAlignedGridCandidates(model, criterion, existing, options, grids, candidates);
    result.gridsMs = watch.lapMs();
    checkProgress(progress, 0.2);
    const double narrow =
        std::min(model.camera().footprintWidthMm(), model.camera().footprintHeightMm());
    addSingles(model, model.thinnedSamples(need, options.normalSpacingFraction * narrow),
               options.normalRollsDeg, options.admissible, candidates);
    if (options.zone) // the poses the admissible zone was found with
        for (const AdmissibleZone::Candidate& z : options.zone->candidates)
            candidates.push_back({z.pose, -1,
                                  viewpointNode(model.mesh(), model.sampleFace(z.sample),
                                                model.samplePoint(z.sample), z.pose)});
    result.singlesMs = watch.lapMs();
    std::vector<std::vector<std::uint32_t>> sets;
    computeSets(model, candidates, 0, need, sets);
    result.visibilityMs = watch.lapMs();
    checkProgress(progress, 0.4);
    // Needed samples no candidate sees get a probe candidate of their own (pockets, slivers).
    for (int pass = 0; pass < 3; ++pass) {
        std::vector<std::uint8_t> unseen = need;
        for (const auto& s : sets)
            for (const std::uint32_t i : s)
                unseen[i] = 0;
        const std::vector<std::uint32_t> seeds =
            model.thinnedSamples(unseen, 0.1 * narrow / (pass + 1));
        if (seeds.empty())
            break;
        const std::size_t from = candidates.size();
        addSingles(model, seeds, {0.0}, options.admissible, candidates);
        result.singlesMs += watch.lapMs();
        computeSets(model, candidates, from, need, sets);
        result.visibilityMs += watch.lapMs();
    }
    checkProgress(progress, 0.5);

    SetCoverProblem problem;
    double needed = 0.0;
    problem.weight = model.maskedWeights(need, needed);
    problem.sets = std::move(sets);
    double alreadyCovered = before.coveredAreaMm2;
    if (options.zone) { // the target is a share of the zone: count what is covered of it
        alreadyCovered = 0.0;
        for (std::uint32_t i = 0; i < model.sampleCount(); ++i)
            if (views[i] > 0 && options.zone->seen[i])
                alreadyCovered += model.sampleWeight(i);
    }
    problem.target =
        std::clamp(options.targetCoverage * before.coverableAreaMm2 - alreadyCovered, 0.0, needed);
    std::vector<std::uint32_t> atomOf;
    const std::vector<double> sampleWeight = problem.weight;
    // The problem's sets become the merged ones (no copy: 32M entries at 1M samples).
    const SetCoverProblem merged = mergeIdenticalElements(std::move(problem), &atomOf);
    if (options.inspectProblem)
        options.inspectProblem(merged);
    result.mergeMs = watch.lapMs();
    result.candidatesMs =
        result.seedMs + result.gridsMs + result.singlesMs + result.visibilityMs + result.mergeMs;

    result.candidates = candidates.size();
    result.elements = merged.weight.size();
    SetCoverSolution solution = lazyGreedyCover(merged);
    result.greedyViewpoints = solution.chosen.size();
    result.greedyMs = watch.lapMs();
    solution = pruneCover(merged, solution);
    result.pruneMs = watch.lapMs();
    // A 2-for-1 exchange can leave a third viewpoint redundant: pruned again.
    solution = pruneCover(merged, swapImprove(merged, solution));
    result.localSearchMs = watch.lapMs();
    if (!seedPlan.empty()) {
        SetCoverSolution seeded;
        seeded.chosen = seedPlan;
        seeded.coveredWeight = coveredWeight(merged, seeded.chosen);
        seeded = pruneCover(merged, seeded);
        result.pruneMs += watch.lapMs();
        seeded = pruneCover(merged, swapImprove(merged, seeded));
        result.localSearchMs += watch.lapMs();
        result.seedViewpoints = seedPlan.size();
        if (seeded.reachedTarget &&
            (!solution.reachedTarget || seeded.chosen.size() <= solution.chosen.size()))
            solution = std::move(seeded);
    }
    // The wall seconds the budget leaves now (no budget: +inf), less a margin for what the
    // call still does after the bound: returning frees the candidates' visible samples (32M
    // entries at 1M samples, ~10 ms), so 1 % of the budget and 5 ms per million entries.
    std::size_t entries = 0;
    for (const auto& set : merged.sets)
        entries += set.size();
    const double margin = 0.01 * options.timeBudgetS + 5e-3 * static_cast<double>(entries) / 1e6;
    const auto left = [&] {
        return options.timeBudgetS > 0.0 ? options.timeBudgetS - margin - watch.elapsedS()
                                         : std::numeric_limits<double>::infinity();
    };
    // Each rim grid as a start of its own: its nodes, completed by lazy greedy and pruned; the
    // two smallest of these plans then get the 2-for-1 search (the costly part). A grid in
    // phase with the rims is rarely what greedy picks node by node (its rim nodes see less
    // than an overhanging one), but as a whole it can need fewer. These plans are the optional
    // part of the heuristics: once the budget is down to what the bound needs, the rest are
    // skipped (at load 6-8 the stages before the bound ran the call to 5.5-9.5 s).
    const auto spent = [&] { return left() < options.minBoundS; };
    std::vector<SetCoverSolution> fromRims;
    for (std::size_t g = firstAligned; g < grids.size() && !spent(); ++g) {
        ++result.rimPlans;
        SetCoverSolution start;
        std::vector<std::uint8_t> covered(merged.weight.size(), 0);
        for (std::uint32_t c = 0; c < candidates.size(); ++c)
            if (candidates[c].grid == static_cast<int>(g)) {
                start.chosen.push_back(c);
                for (const std::uint32_t e : merged.sets[c])
                    covered[e] = 1;
            }
        const SetCoverSolution rest = lazyGreedyCover(merged, &covered);
        start.chosen.insert(start.chosen.end(), rest.chosen.begin(), rest.chosen.end());
        start = pruneCover(merged, std::move(start));
        if (start.reachedTarget)
            fromRims.push_back(std::move(start));
    }
    std::sort(fromRims.begin(), fromRims.end(),
              [](const auto& x, const auto& y) { return x.chosen.size() < y.chosen.size(); });
    for (std::size_t k = 0; k < std::min<std::size_t>(fromRims.size(), 2) && !spent(); ++k) {
        SetCoverSolution improved = pruneCover(merged, swapImprove(merged, fromRims[k]));
        if (improved.reachedTarget &&
            (!solution.reachedTarget || improved.chosen.size() < solution.chosen.size()))
            solution = std::move(improved);
    }
    result.alignedMs = watch.lapMs();
    checkProgress(progress, 0.7);
    result.beforeSearchViewpoints = solution.chosen.size();
    if (const double searchS =
            std::min(options.search.timeLimitS, options.searchShare * (left() - options.minBoundS));
        searchS > 0.0 && solution.reachedTarget) {
        NeighbourhoodSearchOptions search = options.search;
        search.timeLimitS = searchS;
        solution =
            pruneCover(merged, neighbourhoodSearch(merged, solution, search, &result.search));
    }
    result.searchMs = watch.lapMs();
    result.heuristicsMs = result.greedyMs + result.pruneMs + result.localSearchMs +
                          result.alignedMs + result.searchMs;
    // CBC leaves the bound at least minBoundS.
    if (const double exactS = std::min(options.exactTimeLimitS, left()) - options.minBoundS;
        options.exact && exactS > 0.0 && candidates.size() <= options.maxExactCandidates &&
        merged.weight.size() <= options.maxExactElements && !merged.sets.empty())
        solution = exactCover(merged, solution, exactS);
    result.exactMs = watch.lapMs();
    checkProgress(progress, 0.8);

    // The plan, judged (and topped up) on the model's own samples before the bound: the bound
    // is the last stage, so the budget it is given is all that is left of the run.
    result.sets = groupIntoSets(candidates, grids, solution.chosen, existing);
    result.viewpoints = solution.chosen.size();
    for (const std::uint32_t c : solution.chosen)
        fixed.push_back(candidates[c].pose);
    result.coverage = full.summarize(full.viewCounts(fixed));
    result.coverage.viewpoints = fixed.size();
    if (coarse && result.coverage.coverableCoverage < options.targetCoverage) {
        // What the coarser samples did not see of the full ones: gap filling on the full model.
        std::vector<Node> plan = existing;
        for (const std::uint32_t c : solution.chosen)
            plan.push_back(candidates[c].node);
        GapFillOptions fill;
        fill.targetCoverage = options.targetCoverage;
        fill.admissible = options.admissible;
        GapFillResult topUp = fillGaps(full, plan, fill);
        if (!topUp.nodes.empty()) {
            result.topUpViewpoints = topUp.nodes.size();
            result.viewpoints += topUp.nodes.size();
            result.coverage = topUp.coverage;
            result.coverage.viewpoints = fixed.size() + topUp.nodes.size();
            result.sets.push_back({"optimised gap filling", 0.0, std::move(topUp.nodes)});
        }
    }
    result.optimal = solution.optimal;
    result.stopReason = solution.reachedTarget
                            ? "target coverage reached"
                            : "the candidates cannot reach the target: every coverable point "
                              "they see is covered";
    result.evaluationMs = watch.lapMs();
    checkProgress(progress, 0.85);

    // The bound on every (merged) row: CLP's LP itself where it is small enough (then the
    // dual, never above the LP, is not needed), else the Lagrangian dual of the same LP
    // (set_cover.cpp: every dual value is a valid bound, ≤ the LP). The grouped LP
    // (relaxByGroups) is the fallback only when the Lagrangian cannot run.
    result.boundElements = merged.weight.size();
    const double upper = solution.reachedTarget ? static_cast<double>(solution.chosen.size()) : 0.0;
    double bound = -1.0;
    result.boundBudgetS = std::max(0.0, std::min(options.boundTimeLimitS, left()));
    LagrangianStats stats;
    if (merged.weight.size() <= options.maxBoundElements) {
        // Small: CLP solves it in milliseconds; half the time at most, the dual keeps the rest.
        bound = setCoverLowerBound(merged, 0.5 * result.boundBudgetS);
        if (bound >= 0.0) {
            result.boundMethod = "LP";
            stats.stopReason = "LP solved";
        }
    }
    if (bound < 0.0 && merged.weight.size() > kWarmLagrangianRows) {
        // Too many rows for enough subgradient steps in the time: first on samples grouped in
        // cells (a relaxation, so its bound is valid too), then its multipliers spread over the
        // cells' atoms by weight (λ_atom = Σ_{e∈atom} λ_cell(e)·w_e / W_cell(e), which makes
        // L_full ≥ L_grouped: every reduced cost grows or stays, the knapsack sees the same
        // ratios merged) as the start on every row.
        std::vector<std::uint32_t> cellOf;
        const std::uint32_t cells = atomCells(model, sampleWeight, atomOf, merged.weight.size(),
                                              kWarmLagrangianRows / 4, cellOf);
        const SetCoverProblem grouped = relaxByGroups(merged, cellOf, cells);
        std::vector<double> cellLambda;
        const double rest = std::max(0.0, std::min(options.boundTimeLimitS, left()));
        bound = lagrangianLowerBound(grouped, upper, 0.5 * rest, kBoundSteps, &cellLambda);
        std::vector<double> lambda(merged.weight.size(), 0.0);
        if (cellLambda.size() == grouped.weight.size())
            for (std::size_t a = 0; a < merged.weight.size(); ++a)
                if (grouped.weight[cellOf[a]] > 0.0)
                    lambda[a] =
                        cellLambda[cellOf[a]] * merged.weight[a] / grouped.weight[cellOf[a]];
        bound = std::max(
            bound, lagrangianLowerBound(merged, upper,
                                        std::max(0.0, std::min(options.boundTimeLimitS, left())),
                                        kBoundSteps, &lambda, &stats));
        result.boundMethod = "Lagrangian";
    } else if (bound < 0.0) {
        bound = lagrangianLowerBound(merged, upper,
                                     std::max(0.0, std::min(options.boundTimeLimitS, left())),
                                     kBoundSteps, nullptr, &stats);
        result.boundMethod = "Lagrangian";
    }
    if (bound < 0.0 && merged.weight.size() > options.maxBoundElements) {
        std::vector<std::uint32_t> cellOf;
        const std::uint32_t cells = atomCells(model, sampleWeight, atomOf, merged.weight.size(),
                                              options.maxBoundElements, cellOf);
        const SetCoverProblem grouped =
            mergeIdenticalElements(relaxByGroups(merged, cellOf, cells));
        result.boundElements = grouped.weight.size();
        bound =
            setCoverLowerBound(grouped, std::max(0.0, std::min(options.boundTimeLimitS, left())));
        result.boundMethod = "grouped LP";
    }
    result.lowerBound = bound;
    result.boundSteps = stats.steps;
    result.boundStopReason = stats.stopReason;
    result.boundMs = watch.lapMs();
    result.elapsedMs = watch.elapsedMs();
    checkProgress(progress, 1.0);
    return result;
}

} // namespace geocover::planning
