// One viewpoint preview (node insertion from one start, direct criterion, pf 1.1) on the
// `cylinder-cutouts` panel at ~10k, ~100k, ~1M and ~2M triangles, against the paper's O(n² M)
// approach rebuilt in paper_baseline.cpp, in one run; the same previews with every step traced
// when its turn comes (BM_PreviewOneAtATime: InsertionOptions::traceBatchParents = 0). And
// insert/cylinder: node insertion with no stopping rule over bench_walk's closed cylinder of
// 10 mm cells at 20k and 2M triangles, the grid filling it (~50 and ~5,300 nodes): faces
// crossed per second of the whole insertion, issue #18's tracing rate from the product's own
// tracer, in batches of the whole front (batch:-1, the default) or of 64 parents, and one trace
// at a time (batch:0).
//
//   bench_planning --benchmark_counters_tabular=true

#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "geometry/surface_point.h"
#include "host/plugin_manager.h"
#include "paper_baseline.h"
#include "planning/node_insertion.h"
#include "pluginapi/criterion_plugin.h"
#include "samples/samples.h"
#include "test_meshes.h"

#include <QCoreApplication>
#include <benchmark/benchmark.h>
#include <map>
#include <memory>
#include <numbers>

using namespace geocover;

namespace {

struct Panel {
    std::unique_ptr<geometry::PanelMesh> mesh;
    geometry::SurfacePoint start;
};

// Loading (generation, BVH) happens once, outside the timed loop: the targets are "after load".
Panel& panel(double density) {
    static std::map<double, Panel> cache;
    Panel& p = cache[density];
    if (!p.mesh) {
        samples::SampleOptions options;
        options.density = density;
        p.mesh = std::make_unique<geometry::PanelMesh>(samples::makeSample("cylinder-cutouts", options));
        const geometry::Vec3 c = p.mesh->bounds().center();
        const auto hit = p.mesh->rayCaster().intersect({c.x(), c.y(), 2000.0}, {0, 0, -1}); // between the cut-outs
        p.start = geometry::classifySurfacePoint(*p.mesh, hit->face, hit->u, hit->v);
    }
    return p;
}

const planning::StoppageCriterion& directCriterion() {
    static host::PluginManager manager(
        QStringList{QStringLiteral(GEOCOVER_PLUGIN_DIR)});
    static std::unique_ptr<planning::StoppageCriterion> criterion = [] {
        manager.discover();
        for (const auto& [record, plugin] : manager.instancesOf<pluginapi::CriterionPlugin>())
            if (record->meta.id == QLatin1String("direct"))
                return plugin->create(pluginapi::withDefaults(plugin->parameters()));
        return std::unique_ptr<planning::StoppageCriterion>();
    }();
    return *criterion;
}

void preview(benchmark::State& state, std::size_t batchParents) {
    Panel& p = panel(static_cast<double>(state.range(0)) / 100.0);
    const planning::StoppageCriterion& criterion = directCriterion();
    planning::StartSpec start;
    start.point = p.start;
    planning::InsertionOptions options; // pf 1.1
    options.traceBatchParents = batchParents;
    std::size_t nodes = 0, faces = 0;
    for (auto _ : state) {
        const planning::InsertionResult r =
            planning::insertNodes(*p.mesh, start, criterion, planning::SavedNodeIndex{}, options);
        nodes = r.nodes.size();
        faces = r.stats.facesCrossed;
        benchmark::DoNotOptimize(r.nodes.data());
    }
    state.counters["triangles"] = static_cast<double>(p.mesh->faceCount());
    state.counters["nodes"] = static_cast<double>(nodes);
    state.counters["faces_crossed"] = static_cast<double>(faces);
}

void BM_Preview(benchmark::State& state) {
    preview(state, planning::InsertionOptions{}.traceBatchParents);
}
void BM_PreviewOneAtATime(benchmark::State& state) {
    preview(state, 0);
}

struct AlwaysContinue final : planning::StoppageCriterion {
    planning::Verdict evaluate(const planning::Node&,
                               const planning::CriterionContext&) const override {
        return planning::Verdict::Continue;
    }
};

// bench_walk's workload: a closed ring of cells × cells quads 10 mm on a side, welded along its
// seam, the walk layout built before the timing (the panel's default order).
const geometry::PanelMesh& cylinder(int cells) {
    static std::map<int, std::unique_ptr<geometry::PanelMesh>> cache;
    std::unique_ptr<geometry::PanelMesh>& p = cache[cells];
    if (!p) {
        const double size = 10.0 * cells;
        p = std::make_unique<geometry::PanelMesh>(
            testing::makePanel(testing::cylinderSheet(size / (2 * std::numbers::pi),
                                                      2 * std::numbers::pi, size, cells, cells))
                ->mesh());
        p->prepareWalkLayout();
    }
    return *p;
}

void BM_InsertionRate(benchmark::State& state) {
    const geometry::PanelMesh& mesh = cylinder(static_cast<int>(state.range(0)));
    planning::StartSpec start;
    start.point = geometry::locateOnSurface(mesh, {0.0, 0.0, mesh.bounds().max.z()});
    planning::InsertionOptions options; // pf 1.1, the path from each parent recorded
    if (state.range(1) >= 0)            // -1: the default, the whole front
        options.traceBatchParents = static_cast<std::size_t>(state.range(1));
    std::size_t faces = 0, nodes = 0, traces = 0, ahead = 0;
    for (auto _ : state) {
        const planning::InsertionResult r = planning::insertNodes(
            mesh, start, AlwaysContinue{}, planning::SavedNodeIndex{}, options);
        faces += r.stats.facesCrossed;
        traces += r.stats.traces;
        ahead += r.stats.tracesAhead;
        nodes = r.nodes.size();
        benchmark::DoNotOptimize(r.nodes.data());
    }
    using benchmark::Counter;
    state.counters["faces/s"] = Counter(static_cast<double>(faces), Counter::kIsRate);
    state.counters["faces/trace"] =
        Counter(static_cast<double>(faces) / static_cast<double>(traces));
    state.counters["nodes"] = Counter(static_cast<double>(nodes));
    state.counters["mesh_tris"] = Counter(static_cast<double>(mesh.faceCount()));
    // The share of the traces used that were walked ahead in batches.
    state.counters["ahead"] = Counter(static_cast<double>(ahead) / static_cast<double>(traces));
}

void BM_PaperPreview(benchmark::State& state) {
    Panel& p = panel(static_cast<double>(state.range(0)) / 100.0);
    const planning::CameraModel camera;
    const geometry::Vec3 start = geometry::surfacePosition(*p.mesh, p.start);
    std::size_t nodes = 0;
    for (auto _ : state)
        nodes = bench::baselinePreview(*p.mesh, start, camera.stepHorizontalMm(),
                                       camera.stepVerticalMm());
    state.counters["triangles"] = static_cast<double>(p.mesh->faceCount());
    state.counters["nodes"] = static_cast<double>(nodes);
}

} // namespace

// density × 100: 100 ≈ 10k triangles, 1000 ≈ 100k, 10000 ≈ 1M, 20000 ≈ 2M.
BENCHMARK(BM_Preview)->Arg(100)->Arg(1000)->Arg(10000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PreviewOneAtATime)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(20000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InsertionRate)
    ->Name("insert/cylinder")
    ->ArgsProduct({{100, 1000}, {0, 64, -1}})
    ->ArgNames({"cells", "batch"})
    ->MinTime(0.5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperPreview)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
