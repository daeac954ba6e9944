// Complete coverage speed (issue targets): lazy greedy over 10,000 candidates (≤ 1 s), and gap
// filling plus pruning on a ~6 m² panel evaluated on ~1M samples (≤ 5 s wall).

#include "../planning/neighbour_spacing.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "io/mesh_reader.h"
#include "planning/auto_coverage.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/inspection_zone.h"
#include "planning/optimised_coverage.h"
#include "planning/set_cover.h"
#include "planning/set_cover_row_generation.h"
#include "planning/stoppage_criterion.h"
#include "samples/samples.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <random>
#include <string>

using namespace geocover;
using namespace geocover::planning;

namespace {

// 10,000 footprint-like rectangles (40 × 24 cells) at random places on a 1000 × 600 grid of
// elements: the shape of a real candidate set, 960 elements each.
const SetCoverProblem& rectangles() {
    static const SetCoverProblem problem = [] {
        SetCoverProblem p;
        constexpr int nx = 1000, ny = 600, w = 40, h = 24;
        p.weight.assign(nx * ny, 1.0);
        std::mt19937 rng(3);
        std::uniform_int_distribution<int> x(0, nx - w), y(0, ny - h);
        std::vector<std::uint8_t> seen(p.weight.size(), 0);
        for (int s = 0; s < 10000; ++s) {
            const int x0 = x(rng), y0 = y(rng);
            std::vector<std::uint32_t> set;
            for (int j = y0; j < y0 + h; ++j)
                for (int i = x0; i < x0 + w; ++i) {
                    set.push_back(static_cast<std::uint32_t>(j * nx + i));
                    seen[static_cast<std::size_t>(j * nx + i)] = 1;
                }
            p.sets.push_back(std::move(set));
        }
        double reachable = 0;
        for (const std::uint8_t s : seen)
            reachable += s;
        p.target = 0.995 * reachable;
        return p;
    }();
    return problem;
}

void BM_LazyGreedy10kCandidates(benchmark::State& state) {
    const SetCoverProblem& p = rectangles();
    std::size_t chosen = 0;
    for (auto _ : state) {
        const SetCoverSolution s = lazyGreedyCover(p);
        chosen = s.chosen.size();
        benchmark::DoNotOptimize(chosen);
    }
    state.counters["chosen"] = static_cast<double>(chosen);
}
BENCHMARK(BM_LazyGreedy10kCandidates)->Unit(benchmark::kMillisecond)->UseRealTime();

struct Panel {
    std::unique_ptr<geometry::PanelMesh> mesh;
    std::unique_ptr<CoverageModel> model;
    std::vector<Node> grids;
};

// The hemisphere (6.3 m²) with the grids automatic coverage grows at pf 1.1, coverage sampled
// at about 1M points.
const Panel& hemisphere() {
    static const Panel panel = [] {
        Panel p;
        geometry::TriangleMesh m = samples::makeSample("hemisphere", {0.0, 4.0});
        geometry::cleanupMesh(m);
        p.mesh = std::make_unique<geometry::PanelMesh>(std::move(m));
        CameraModel camera;
        camera.projectionFactor = 1.0;
        CoverageOptions options;
        options.sampleSpacingMm = 5.0;
        p.model = std::make_unique<CoverageModel>(*p.mesh, camera, options);
        AutoCoverageOptions grids;
        grids.insertion.camera = camera;
        // Grids at pf 1.1, which leave gaps between footprints by design, so that gap filling
        // has real work; the benchmark times it.
        grids.insertion.camera.projectionFactor = 1.1;
        grids.targetCoverage = 0.95;
        struct Any : StoppageCriterion {
            Verdict evaluate(const Node&, const CriterionContext&) const override {
                return Verdict::Continue;
            }
        } criterion;
        for (const AutoSet& s : autoCover(*p.model, criterion, {}, grids).sets)
            p.grids.insert(p.grids.end(), s.insertion.nodes.begin(), s.insertion.nodes.end());
        return p;
    }();
    return panel;
}

void BM_GapFillAndPrune6m2(benchmark::State& state) {
    const Panel& p = hemisphere();
    std::size_t added = 0, kept = 0;
    for (auto _ : state) {
        const GapFillResult fill = fillGaps(*p.model, p.grids);
        std::vector<ViewpointPose> poses;
        for (const Node& n : p.grids)
            poses.push_back(n.viewpoint);
        for (const Node& n : fill.nodes)
            poses.push_back(n.viewpoint);
        const std::vector<std::uint8_t> keep = prunePoses(*p.model, poses, 0.995);
        added = fill.nodes.size();
        kept = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
    }
    state.counters["samples"] = static_cast<double>(p.model->sampleCount());
    state.counters["grid_viewpoints"] = static_cast<double>(p.grids.size());
    state.counters["added"] = static_cast<double>(added);
    state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_GapFillAndPrune6m2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// Reference panel number state.range(0) of the catalogue, named in the benchmark's label.
std::unique_ptr<geometry::PanelMesh> referencePanel(benchmark::State& state) {
    const std::string name =
        samples::sampleCatalog()[static_cast<std::size_t>(state.range(0))].name;
    state.SetLabel(name);
    geometry::TriangleMesh m = samples::makeSample(name);
    geometry::cleanupMesh(m);
    return std::make_unique<geometry::PanelMesh>(std::move(m));
}

// `plan` on that panel as `geocover-cli results` runs it (direct criterion, pf 0.9 for the
// insertion settings, target 99.5 % of the coverable zone, default sampling), timed; `ideal`
// gets the ideal count (zone area / one pf-1 footprint).
template <class Options, class Plan>
auto planReference(benchmark::State& state, double& ideal, const Plan& plan) {
    Options options;
    options.insertion.camera.projectionFactor = 0.9;
    options.targetCoverage = 0.995;
    const auto mesh = referencePanel(state);
    const CoverageModel model(*mesh, options.insertion.camera);
    const NeighbourSpacing criterion;
    decltype(plan(model, criterion, options)) r;
    for (auto _ : state)
        r = plan(model, criterion, options);
    const CameraModel& c = options.insertion.camera;
    ideal = r.coverage.areaMm2 / (c.footprintWidthMm() * c.footprintHeightMm());
    return r;
}

// The geodesic coverage planner (completeCoverage: grids, gap filling, pruning) on each
// reference panel. Counters: viewpoints, their ratio to the ideal count (zone
// area / one pf-1 footprint), what pruning dropped and the grid pf chosen.
void BM_CompleteCoverageReference(benchmark::State& state) {
    double ideal = 0;
    const CompleteCoverageResult r = planReference<AutoCoverageOptions>(
        state, ideal,
        [](const CoverageModel& model, const StoppageCriterion& criterion,
           const AutoCoverageOptions& options) {
            return completeCoverage(model, criterion, {}, options);
        });
    std::size_t smallest = 0;
    for (const AutoSet& s : r.grids.sets)
        smallest =
            smallest == 0 ? s.insertion.nodes.size() : std::min(smallest, s.insertion.nodes.size());
    state.counters["viewpoints"] = static_cast<double>(r.viewpoints());
    state.counters["x_ideal"] = static_cast<double>(r.viewpoints()) / ideal;
    state.counters["coverable"] = r.coverage.coverableCoverage;
    state.counters["grids"] = static_cast<double>(r.grids.sets.size());
    state.counters["smallest_grid"] = static_cast<double>(smallest);
    state.counters["gap_fill"] = static_cast<double>(r.gapFill.size());
    state.counters["pruned"] = static_cast<double>(r.pruned);
    state.counters["grid_pf"] = r.gridPf;
}
BENCHMARK(BM_CompleteCoverageReference)
    ->DenseRange(0, static_cast<int>(samples::sampleCatalog().size()) - 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// GEOCOVER_SEARCH_SHARE (when set): the neighbourhood search's share of the budget, for A/B
// runs against 0 (none) in the same load.
// GEOCOVER_SEARCH_S (when set): no budget, the search this many seconds (what it can do
// at all, whatever the load leaves).
double searchShare(double fallback) {
    const char* share = std::getenv("GEOCOVER_SEARCH_SHARE");
    return share ? std::atof(share) : fallback;
}
void unbudgetedSearch(OptimiseOptions& options) {
    if (const char* seconds = std::getenv("GEOCOVER_SEARCH_S")) {
        options.timeBudgetS = 0.0;
        options.search.timeLimitS = std::atof(seconds);
        options.boundTimeLimitS = 0.5;
    }
    if (const char* sets = std::getenv("GEOCOVER_WINDOW_SETS"))
        options.search.windowSets = static_cast<std::size_t>(std::atoi(sets));
    if (const char* seconds = std::getenv("GEOCOVER_WINDOW_S"))
        options.search.windowTimeLimitS = std::atof(seconds);
    if (const char* most = std::getenv("GEOCOVER_WINDOW_CANDIDATES"))
        options.search.windowCandidates = static_cast<std::size_t>(std::atoi(most));
}

// The plan before and after the neighbourhood search, and what the search did.
void searchCounters(benchmark::State& state, const OptimiseResult& r) {
    state.counters["before_search"] = static_cast<double>(r.beforeSearchViewpoints);
    state.counters["search_s"] = r.searchMs / 1000;
    state.counters["windows"] = r.search.windows;
    state.counters["windows_better"] = r.search.improvedWindows;
    state.counters["windows_optimal"] = r.search.optimalWindows;
    state.counters["windows_slack"] = r.search.slackWindows;
    state.counters["window_cands"] = static_cast<double>(r.search.largestWindowSets);
    state.counters["window_rows"] = static_cast<double>(r.search.windowRows);
    state.counters["cbc_s"] = r.search.solverSeconds;
    state.counters["elapsed_s"] = r.elapsedMs / 1000;
    state.counters["rim_plans"] = static_cast<double>(r.rimPlans);
}

// The case: plan, gap fill and optimisation (optimiseCoverage from nothing: the geodesic
// seed, candidates, set cover, the bound) on a ~5 m² panel — the hemisphere scaled to 5 m² —
// with coverage sampled at the automatic spacing and at about 1M points, with the optimiser's
// defaults (its time budget). Counters: the viewpoints, the bound and the seconds of each phase.
void BM_Optimise5m2(benchmark::State& state) {
    geometry::TriangleMesh m = samples::makeSample("hemisphere");
    geometry::cleanupMesh(m);
    double area = 0.0;
    for (const auto& t : m.triangles)
        area += 0.5 * (m.positions[t[1]] - m.positions[t[0]])
                          .cross(m.positions[t[2]] - m.positions[t[0]])
                          .norm();
    const double scale = std::sqrt(5.0e6 / area);
    for (geometry::Vec3& p : m.positions)
        p *= scale;
    const geometry::PanelMesh mesh(std::move(m));
    OptimiseOptions options;
    options.insertion.camera.projectionFactor = 0.9;
    CoverageOptions coverage;
    coverage.sampleSpacingMm = static_cast<double>(state.range(0)) / 10.0; // 0: the default
    const CoverageModel model(mesh, options.insertion.camera, coverage);
    const NeighbourSpacing criterion;
    options.searchShare = searchShare(options.searchShare);
    unbudgetedSearch(options);
    OptimiseResult r;
    for (auto _ : state)
        r = optimiseCoverage(model, criterion, {}, options);
    searchCounters(state, r);
    const CameraModel& c = options.insertion.camera;
    const double ideal = r.coverage.areaMm2 / (c.footprintWidthMm() * c.footprintHeightMm());
    state.counters["area_m2"] = r.coverage.areaMm2 / 1e6;
    state.counters["samples"] = static_cast<double>(model.sampleCount());
    state.counters["viewpoints"] = static_cast<double>(r.viewpoints);
    state.counters["seed"] = static_cast<double>(r.seedViewpoints);
    state.counters["x_ideal"] = static_cast<double>(r.viewpoints) / ideal;
    state.counters["x_bound"] = static_cast<double>(r.viewpoints) / r.lowerBound;
    state.counters["coverable"] = r.coverage.coverableCoverage;
    state.counters["candidates"] = static_cast<double>(r.candidates);
    state.counters["rows"] = static_cast<double>(r.elements);
    state.counters["seed_s"] = r.seedMs / 1000;
    state.counters["grids_s"] = r.gridsMs / 1000;
    state.counters["singles_s"] = r.singlesMs / 1000;
    state.counters["vis_s"] = r.visibilityMs / 1000;
    state.counters["merge_s"] = r.mergeMs / 1000;
    state.counters["greedy_s"] = r.greedyMs / 1000;
    state.counters["prune_s"] = r.pruneMs / 1000;
    state.counters["swap_s"] = r.localSearchMs / 1000;
    state.counters["exact_s"] = r.exactMs / 1000;
    state.counters["bound_s"] = r.boundMs / 1000;
    state.counters["cover_samples"] = static_cast<double>(r.coverSamples);
    state.counters["top_up"] = static_cast<double>(r.topUpViewpoints);
    state.counters["cover_model_s"] = r.coverModelMs / 1000;
    state.counters["eval_s"] = r.evaluationMs / 1000;
    // How the budget was split: the seconds left to the bound, its steps, its stop reason.
    state.counters["bound_budget_s"] = r.boundBudgetS;
    state.counters["bound_steps"] = r.boundSteps;
    state.counters["plan_s"] = (r.elapsedMs - r.boundMs) / 1000;
    state.SetLabel("bound stopped: " + r.boundStopReason);
}
// 0: the automatic spacing (~145k samples); 4.0 mm: ~1M samples, the case.
BENCHMARK(BM_Optimise5m2)
    ->Arg(0)
    ->Arg(40)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// The optimiser on each reference panel, with its certified
// lower bound and where the time goes (candidates = seed plan, grids, singles and their
// visible samples; heuristics; exact = CBC; bound = Lagrangian / LP).
void BM_OptimiserReference(benchmark::State& state) {
    double ideal = 0;
    const OptimiseResult r = planReference<OptimiseOptions>(
        state, ideal,
        [](const CoverageModel& model, const StoppageCriterion& criterion,
           OptimiseOptions options) {
            options.searchShare = searchShare(options.searchShare);
            unbudgetedSearch(options);
            return optimiseCoverage(model, criterion, {}, options);
        });
    searchCounters(state, r);
    state.counters["viewpoints"] = static_cast<double>(r.viewpoints);
    state.counters["x_ideal"] = static_cast<double>(r.viewpoints) / ideal;
    state.counters["bound"] = r.lowerBound;
    state.counters["x_bound"] = static_cast<double>(r.viewpoints) / r.lowerBound;
    state.counters["rows"] = static_cast<double>(r.boundElements);
    state.counters["candidates"] = static_cast<double>(r.candidates);
    state.counters["cand_s"] = r.candidatesMs / 1000;
    state.counters["heur_s"] = r.heuristicsMs / 1000;
    state.counters["exact_s"] = r.exactMs / 1000;
    state.counters["bound_s"] = r.boundMs / 1000;
    state.counters["bound_budget_s"] = r.boundBudgetS;
    state.counters["bound_steps"] = r.boundSteps;
    state.SetLabel(samples::sampleCatalog()[static_cast<std::size_t>(state.range(0))].name +
                   ", bound stopped: " + r.boundStopReason);
}
BENCHMARK(BM_OptimiserReference)
    ->DenseRange(0, static_cast<int>(samples::sampleCatalog().size()) - 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// Offline (minutes): the exact LP of a reference panel's set cover — the problem the
// optimiser bounds (its merged rows), dominated candidates removed (withoutDominatedSets: the
// same LP) — by CLP, against the optimiser's Lagrangian bound in its budget. How far the dual
// is from the LP, and how far the plan is from the LP (integrality gap + heuristics).
// The optimiser's run on the reference panel, with the merged problem it bounded in `problem`.
OptimiseResult optimiseCapturing(benchmark::State& state, SetCoverProblem& problem) {
    double ideal = 0;
    return planReference<OptimiseOptions>(
        state, ideal,
        [&problem](const CoverageModel& model, const StoppageCriterion& criterion,
                   OptimiseOptions options) {
            options.inspectProblem = [&problem](const SetCoverProblem& p) { problem = p; };
            return optimiseCoverage(model, criterion, {}, options);
        });
}

// packingLowerBound's log: each LP, named `what`, on stderr.
auto packingLog(const char* what) {
    return [what](int k, double mu, double value, double cert, double slope, double s, int status) {
        std::fprintf(stderr,
                     "  %s %d: price %.6g, LP %.4f, certified %.4f, slope %.3g, %.1f s, "
                     "status %d\n",
                     what, k, mu, value, cert, slope, s, status);
    };
}

void BM_ExactLpOfReference(benchmark::State& state) {
    SetCoverProblem problem;
    const OptimiseResult r = optimiseCapturing(state, problem);
    const SetCoverProblem reduced = withoutDominatedSets(problem);
    const auto began = std::chrono::steady_clock::now();
    // GEOCOVER_EXACT_LP_S: the limit in seconds (default 1800; CLP did not honour 1 s on the
    // original form: the flat plate took 1,772 s to its LP of 39.16).
    // GEOCOVER_EXACT_LP_METHOD: "dual" (default), "primal" or "barrier" — CLP on the packing
    // form, rows = sets (packingLowerBound) — or "original": CLP on the covering form.
    const char* limit = std::getenv("GEOCOVER_EXACT_LP_S");
    const char* method = std::getenv("GEOCOVER_EXACT_LP_METHOD");
    const std::string how = method ? method : "dual";
    const double limitS = limit ? std::atof(limit) : 1800.0;
    double lp = -1, certified = -1;
    if (how == "original") {
        lp = certified = setCoverLowerBound(reduced, limitS);
    } else {
        PackingBoundOptions packing;
        packing.timeLimitS = limitS;
        packing.algorithm = how == "barrier"  ? PackingBoundOptions::Algorithm::Barrier
                            : how == "primal" ? PackingBoundOptions::Algorithm::Primal
                                              : PackingBoundOptions::Algorithm::Dual;
        packing.log = packingLog("LP");
        PackingBoundStats stats;
        certified = packingLowerBound(reduced, packing, &stats);
        lp = stats.lp;
        state.counters["lp_solves"] = stats.solves;
    }
    state.counters["lp_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    state.counters["certified"] = certified;
    state.counters["x_lp"] = static_cast<double>(r.viewpoints) / certified;
    state.counters["rows"] = static_cast<double>(problem.weight.size());
    state.counters["sets"] = static_cast<double>(problem.sets.size());
    state.counters["undominated"] = static_cast<double>(reduced.sets.size());
    state.counters["lp"] = lp;
    state.counters["lagrangian"] = r.lowerBound;
    state.counters["viewpoints"] = static_cast<double>(r.viewpoints);
}
BENCHMARK(BM_ExactLpOfReference)
    ->DenseRange(0, static_cast<int>(samples::sampleCatalog().size()) - 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// The shared real meshes `geocover-cli results --real` compares on, in metres, from the folder
// GEOCOVER_REAL_DIR names.
constexpr const char* kRealMeshes[] = {"straight_wing.stl", "supersonic_wing_body.stl"};

// The optimiser as `results` runs it on real mesh k (metres, the default inspection zone), the
// merged problem it bounded in `problem`; empty when GEOCOVER_REAL_DIR is not set.
OptimiseResult optimiseRealCapturing(benchmark::State& state, std::size_t k,
                                     SetCoverProblem& problem) {
    const char* dir = std::getenv("GEOCOVER_REAL_DIR");
    if (!dir)
        return {};
    state.SetLabel(kRealMeshes[k]);
    io::ReadOptions read;
    read.units = io::LengthUnit::Metre;
    geometry::TriangleMesh m = io::readMeshFile(std::string(dir) + "/" + kRealMeshes[k], read).mesh;
    geometry::cleanupMesh(m);
    const geometry::PanelMesh mesh(std::move(m));
    OptimiseOptions options;
    options.insertion.camera.projectionFactor = 0.9;
    options.targetCoverage = 0.995;
    options.inspectProblem = [&problem](const SetCoverProblem& p) { problem = p; };
    CoverageOptions coverage;
    coverage.faceMask = defaultInspectionZone(mesh);
    const CoverageModel model(mesh, options.insertion.camera, coverage);
    const NeighbourSpacing criterion;
    OptimiseResult r;
    for (auto _ : state)
        r = optimiseCoverage(model, criterion, {}, options);
    return r;
}

// Offline (no budget): the exact LP of the optimiser's set cover by row generation (CLP on the
// rows the last LP's cover leaves short, warm-started), on reference panel range(0) or, past
// the catalogue, the real meshes (GEOCOVER_REAL_DIR). Each round on stderr. Where the gap is:
// x_lp (the plan over the exact LP) against x_lagrangian (over the optimiser's bound in its
// budget). GEOCOVER_ROWGEN_S: the limit (default 3600 s); GEOCOVER_ROWGEN_ROWS: rows added a
// round and in the first LP (default 2000).
void BM_RowGenerationLpOfReference(benchmark::State& state) {
    SetCoverProblem problem;
    const auto k = static_cast<std::size_t>(state.range(0));
    const std::size_t references = samples::sampleCatalog().size();
    const OptimiseResult r = k < references ? optimiseCapturing(state, problem)
                                            : optimiseRealCapturing(state, k - references, problem);
    if (problem.sets.empty()) {
        state.SkipWithError("GEOCOVER_REAL_DIR not set");
        return;
    }
    const SetCoverProblem reduced = withoutDominatedSets(problem);
    RowGenerationOptions options;
    const char* limit = std::getenv("GEOCOVER_ROWGEN_S");
    const char* rows = std::getenv("GEOCOVER_ROWGEN_ROWS");
    options.timeLimitS = limit ? std::atof(limit) : 3600.0;
    options.initialRows = options.rowsPerRound = rows ? std::strtoul(rows, nullptr, 10) : 2000;
    options.log = [](const RowGenerationRound& round) {
        std::fprintf(stderr,
                     "  round %d: %zu rows, LP %.4f, certified %.4f, %zu short, %d iterations, "
                     "%.1f s\n",
                     round.round, round.rows, round.lp, round.certified, round.shortRows,
                     round.iterations, round.seconds);
    };
    // GEOCOVER_ROWGEN_WARM: the first rows those the Lagrangian dual weighs most after this
    // many steps (its CPU counted in cpu_s).
    const std::clock_t began = std::clock();
    std::vector<double> lambda;
    if (const char* steps = std::getenv("GEOCOVER_ROWGEN_WARM")) {
        lagrangianLowerBound(reduced, static_cast<double>(r.viewpoints), 1e9, std::atoi(steps),
                             &lambda);
        options.startMultipliers = &lambda;
    }
    RowGenerationStats stats;
    const double certified = rowGenerationLowerBound(reduced, options, &stats);
    state.counters["cpu_s"] = static_cast<double>(std::clock() - began) / CLOCKS_PER_SEC;
    state.counters["lp_s"] = stats.seconds;
    state.counters["certified"] = certified;
    state.counters["exact"] = stats.exact ? 1 : 0;
    state.counters["rounds"] = static_cast<double>(stats.rounds.size());
    state.counters["rows_used"] = static_cast<double>(stats.rounds.back().rows);
    state.counters["rows"] = static_cast<double>(problem.weight.size());
    state.counters["undominated"] = static_cast<double>(reduced.sets.size());
    state.counters["lagrangian"] = r.lowerBound;
    state.counters["viewpoints"] = static_cast<double>(r.viewpoints);
    state.counters["x_lp"] = static_cast<double>(r.viewpoints) / certified;
    state.counters["x_lagrangian"] = static_cast<double>(r.viewpoints) / r.lowerBound;
}
BENCHMARK(BM_RowGenerationLpOfReference)
    ->DenseRange(0, static_cast<int>(samples::sampleCatalog().size() + std::size(kRealMeshes)) - 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// The Lagrangian dual on a reference panel's merged problem for a fixed number of steps (no
// clock: the same figures at any load), plain and with the packing passes (raisePasses 3): the
// bound each reaches and its CPU seconds.
void BM_DualStepsOfReference(benchmark::State& state) {
    SetCoverProblem problem;
    const OptimiseResult r = optimiseCapturing(state, problem);
    const int steps = static_cast<int>(state.range(1));
    const double upper = static_cast<double>(r.viewpoints);
    for (const int passes : {0, 3}) {
        LagrangianStats stats;
        const std::clock_t began = std::clock();
        const double bound =
            lagrangianLowerBound(problem, upper, 1e9, steps, nullptr, &stats, passes);
        const std::string tag = passes ? "packed" : "plain";
        state.counters[tag] = bound;
        state.counters[tag + "_cpu_s"] = static_cast<double>(std::clock() - began) / CLOCKS_PER_SEC;
        state.counters[tag + "_steps"] = stats.steps;
        if (passes)
            state.counters["end_gain"] = stats.endPassGain;
    }
    state.counters["rows"] = static_cast<double>(problem.weight.size());
    state.counters["viewpoints"] = upper;
}
// Offline: the LP of a reference panel bracketed. Below: the Lagrangian dual after
// state.range(1) steps (certified). Above: a fractional cover from the candidates the dual
// prices cheapest (reduced cost 1 − Σλ smallest; 2 × the plan's size of them) and a greedy,
// pruned and swapped plan's (so it reaches the target), by CLP's barrier
// on that restricted problem's packing form: fewer candidates can only need more, so its cover
// bounds the full LP from above. Where the two meet, the LP is pinned: the gap from plan to
// bound is then the plan's (integrality and heuristics), not the bound's.
void BM_LpBracketOfReference(benchmark::State& state) {
    SetCoverProblem problem;
    const OptimiseResult r = optimiseCapturing(state, problem);
    std::vector<double> lambda;
    const double below = lagrangianLowerBound(problem, static_cast<double>(r.viewpoints), 1e9,
                                              static_cast<int>(state.range(1)), &lambda);
    std::vector<std::pair<double, std::uint32_t>> priced;
    for (std::uint32_t s = 0; s < problem.sets.size(); ++s) {
        double sum = 0;
        for (const std::uint32_t e : problem.sets[s])
            sum += lambda[e];
        priced.emplace_back(1.0 - sum, s);
    }
    const std::size_t keep = std::min(priced.size(), 2 * r.viewpoints);
    std::partial_sort(priced.begin(), priced.begin() + static_cast<std::ptrdiff_t>(keep),
                      priced.end());
    // With a greedy plan's candidates, so the restricted problem reaches the target too.
    std::vector<std::uint8_t> in(problem.sets.size(), 0);
    for (std::size_t k = 0; k < keep; ++k)
        in[priced[k].second] = 1;
    const SetCoverSolution plan =
        pruneCover(problem, swapImprove(problem, pruneCover(problem, lazyGreedyCover(problem))));
    for (const std::uint32_t s : plan.chosen)
        in[s] = 1;
    SetCoverProblem restricted;
    restricted.weight = problem.weight;
    restricted.target = problem.target;
    for (std::uint32_t s = 0; s < problem.sets.size(); ++s)
        if (in[s])
            restricted.sets.push_back(problem.sets[s]);
    PackingBoundOptions packing;
    packing.algorithm = PackingBoundOptions::Algorithm::Barrier;
    packing.timeLimitS = 1200;
    packing.priceTolerance = 1e-2;
    packing.log = packingLog("restricted LP");
    PackingBoundStats stats;
    const double restrictedLp = packingLowerBound(restricted, packing, &stats);
    state.counters["below"] = below;
    state.counters["above"] = stats.upper;
    state.counters["restricted_lp"] = restrictedLp;
    state.counters["restricted_sets"] = static_cast<double>(restricted.sets.size());
    state.counters["rows"] = static_cast<double>(problem.weight.size());
    state.counters["viewpoints"] = static_cast<double>(r.viewpoints);
    state.counters["x_below"] = static_cast<double>(r.viewpoints) / below;
    state.counters["x_above"] = static_cast<double>(r.viewpoints) / stats.upper;
    state.counters["lp_s"] = stats.seconds;
    state.counters["restricted_plan"] = static_cast<double>(plan.chosen.size());
}
BENCHMARK(BM_LpBracketOfReference)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {50, 400}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

BENCHMARK(BM_DualStepsOfReference)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {1, 50, 400}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

} // namespace

BENCHMARK_MAIN();
