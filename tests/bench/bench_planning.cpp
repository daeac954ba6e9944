// One viewpoint preview (node insertion from one start, direct criterion, pf 1.1) on the
// `cylinder-cutouts` panel at ~10k, ~100k and ~1M triangles, against the paper's O(n² M)
// approach rebuilt in paper_baseline.cpp, in one run.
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

#include <QCoreApplication>

#include <benchmark/benchmark.h>
#include <map>
#include <memory>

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

void BM_Preview(benchmark::State& state) {
    Panel& p = panel(static_cast<double>(state.range(0)) / 100.0);
    const planning::StoppageCriterion& criterion = directCriterion();
    planning::StartSpec start;
    start.point = p.start;
    planning::InsertionOptions options; // pf 1.1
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

// density × 100: 100 ≈ 10k triangles, 1000 ≈ 100k, 10000 ≈ 1M.
BENCHMARK(BM_Preview)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperPreview)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
