// Complete coverage speed (issue targets): lazy greedy over 10,000 candidates (≤ 1 s), and gap
// filling plus pruning on a ~6 m² panel evaluated on ~1M samples (≤ 5 s wall).

#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "planning/auto_coverage.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/set_cover.h"
#include "samples/samples.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <memory>
#include <random>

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

} // namespace

BENCHMARK_MAIN();
