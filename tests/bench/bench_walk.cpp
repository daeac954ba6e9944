// The geodesic walk alone (no path recorded) on a welded cylinder of 10 mm cells at 20k and 2M
// triangles, in the generator's row order and shuffled (the order of a scanner's STL), against
// a plain half-edge walk of the same algorithm (halfedge_baseline.h). Issue #18's targets: the
// rate at 2M within 1.5 × of the rate at 20k, and ≥ 6 × the baseline. walk/crossover runs the
// walk with and without the walk layout at sizes between (40k to 630k triangles), to place the
// layout's threshold (kWalkLayoutMinFaces, docs/performance.md). walk-batch traces the same
// traces through traceGeodesics, `batch` at a time (4: what node insertion hands it, a parent's
// four expansions; 64: a larger caller), the walks interleaved in one thread.
//
//   bench_walk --benchmark_counters_tabular=true
//
// Counters: faces/s (face visits per second), faces/trace, mesh_tris.

#include "bench_workloads.h"
#include "geometry/geodesic_trace.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "halfedge_baseline.h"
#include "test_meshes.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <random>
#include <span>
#include <utility>
#include <vector>

using namespace geocover;
using geometry::PanelMesh;
using geometry::TriangleMesh;
using geometry::Vec3;

namespace {

constexpr std::size_t kTraces = 2000;

struct Trace {
    std::int32_t face;
    double u, v;
    Vec3 direction; // in the start face's plane
    double length;
};

struct Workload {
    std::unique_ptr<PanelMesh> mesh;
    std::unique_ptr<bench::HalfedgeWalkBaseline> baseline;
    std::vector<Trace> traces;
};

// Faces in random order, vertices renumbered by first use: what an STL reader makes of a
// scanner's triangle soup, where neighbours in the file are rarely neighbours on the surface.
TriangleMesh shuffled(const TriangleMesh& in) {
    std::vector<std::size_t> order(in.triangleCount());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937_64(7));
    TriangleMesh out;
    std::vector<std::int32_t> renamed(in.vertexCount(), -1);
    for (const std::size_t f : order) {
        geometry::Triangle t = in.triangles[f];
        for (std::int32_t& v : t) {
            if (renamed[v] < 0) {
                renamed[v] = static_cast<std::int32_t>(out.positions.size());
                out.positions.push_back(in.positions[v]);
            }
            v = renamed[v];
        }
        out.triangles.push_back(t);
    }
    return out;
}

// A closed ring of `cells` × `cells` quads 10 mm on a side, its seam welded by the clean-up;
// layout 1: with the walk layout whatever its size, 0: on the panel's own arrays, -1: as the
// threshold (walkLayoutMinFaces) decides.
Workload makeWorkload(int cells, bool shuffle, int layout) {
    const double size = 10.0 * cells;
    TriangleMesh m = testing::cylinderSheet(size / (2 * std::numbers::pi), 2 * std::numbers::pi,
                                            size, cells, cells);
    m = testing::makePanel(std::move(m))->mesh();
    Workload w;
    const std::size_t threshold = geometry::walkLayoutMinFaces();
    if (layout >= 0)
        geometry::setWalkLayoutMinFaces(layout ? 0 : std::numeric_limits<std::size_t>::max());
    w.mesh = bench::tracePanel(shuffle ? shuffled(m) : std::move(m));
    geometry::setWalkLayoutMinFaces(threshold);
    w.baseline = std::make_unique<bench::HalfedgeWalkBaseline>(w.mesh->mesh());
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> len(200.0, 800.0);
    while (w.traces.size() < kTraces) {
        const bench::FacePoint p = bench::randomFacePoint(*w.mesh, rng);
        Trace t{p.face, p.u, p.v, testing::randomUnit(rng), len(rng)};
        const Vec3& n = w.mesh->faceNormal(t.face);
        t.direction = (t.direction - t.direction.dot(n) * n).normalized();
        w.traces.push_back(t);
    }
    return w;
}

// The last few workloads are kept (a 2M one takes seconds to make), so that rows on different
// meshes can run interleaved (--benchmark_enable_random_interleaving): the figures compared then
// come from the same stretch of time on a shared machine.
Workload& workload(int cells, bool shuffle, int layout = -1) {
    constexpr std::size_t kKept = 4; // both orders at both sizes: 1.5 GB resident
    static std::vector<std::pair<int, std::unique_ptr<Workload>>> kept; // most recent last
    const int wanted = cells * 8 + shuffle * 4 + layout + 1;
    const auto it = std::find_if(kept.begin(), kept.end(),
                                 [&](const auto& entry) { return entry.first == wanted; });
    if (it != kept.end()) {
        std::rotate(it, it + 1, kept.end());
        return *kept.back().second;
    }
    if (kept.size() == kKept)
        kept.erase(kept.begin());
    kept.emplace_back(wanted, std::make_unique<Workload>(makeWorkload(cells, shuffle, layout)));
    return *kept.back().second;
}

void report(benchmark::State& state, std::size_t traces, std::size_t faces, std::size_t tris) {
    using benchmark::Counter;
    state.counters["faces/s"] = Counter(static_cast<double>(faces), Counter::kIsRate);
    state.counters["faces/trace"] =
        Counter(static_cast<double>(faces) / static_cast<double>(traces));
    state.counters["mesh_tris"] = Counter(static_cast<double>(tris));
}

void BM_Walk(benchmark::State& state) {
    const auto layout = static_cast<int>(state.range(2));
    Workload& w = workload(static_cast<int>(state.range(0)), state.range(1) != 0, layout);
    geometry::TraceOptions options;
    options.recordPolyline = false;
    std::size_t i = 0, faces = 0;
    for (auto _ : state) {
        const Trace& t = w.traces[i++ % kTraces];
        const geometry::SurfacePoint start{t.face, t.u, t.v};
        const geometry::TraceResult r =
            geometry::traceGeodesic(*w.mesh, start, t.direction, t.length, options);
        faces += r.facesCrossed;
        benchmark::DoNotOptimize(r.end.data());
    }
    report(state, i, faces, w.mesh->faceCount());
    state.counters["layout"] = benchmark::Counter(w.mesh->walkLayout() ? 1.0 : 0.0);
}

// The same traces, `batch` consecutive ones a call of traceGeodesics (interleaved walks).
void BM_WalkBatch(benchmark::State& state) {
    Workload& w = workload(static_cast<int>(state.range(0)), state.range(1) != 0);
    const auto batch = static_cast<std::size_t>(state.range(2));
    std::vector<geometry::TraceRequest> requests;
    for (const Trace& t : w.traces)
        requests.push_back({geometry::SurfacePoint{t.face, t.u, t.v}, t.direction, t.length});
    geometry::TraceOptions options;
    options.recordPolyline = false;
    std::size_t i = 0, traces = 0, faces = 0;
    for (auto _ : state) {
        const std::span<const geometry::TraceRequest> some(requests.data() + i, batch);
        i = (i + batch) % (kTraces - kTraces % batch);
        for (const geometry::TraceResult& r : geometry::traceGeodesics(*w.mesh, some, options)) {
            faces += r.facesCrossed;
            benchmark::DoNotOptimize(r.end.data());
        }
        traces += batch;
    }
    report(state, traces, faces, w.mesh->faceCount());
    state.counters["batch"] = benchmark::Counter(static_cast<double>(batch));
}

void BM_HalfedgeBaseline(benchmark::State& state) {
    Workload& w = workload(static_cast<int>(state.range(0)), state.range(1) != 0);
    std::size_t i = 0, faces = 0;
    for (auto _ : state) {
        const Trace& t = w.traces[i++ % kTraces];
        const auto r = w.baseline->walk(t.face, t.u, t.v, t.direction, t.length);
        faces += r.faces;
        benchmark::DoNotOptimize(r.end.data());
    }
    report(state, i, faces, w.mesh->faceCount());
}

// What opening a panel pays (PanelMesh alone), and what building its walk layout adds (on the
// loader's worker, or the first trace): timed apart.
void BM_PanelMeshBuild(benchmark::State& state) {
    const TriangleMesh mesh = workload(static_cast<int>(state.range(0)), true).mesh->mesh();
    for (auto _ : state) {
        const PanelMesh panel(mesh);
        benchmark::DoNotOptimize(&panel);
    }
    state.counters["mesh_tris"] = benchmark::Counter(static_cast<double>(mesh.triangleCount()));
}

void BM_WalkLayoutBuild(benchmark::State& state) {
    const TriangleMesh mesh = workload(static_cast<int>(state.range(0)), true).mesh->mesh();
    for (auto _ : state) {
        state.PauseTiming();
        auto panel = std::make_unique<const PanelMesh>(mesh);
        state.ResumeTiming();
        panel->prepareWalkLayout();
        state.PauseTiming();
        panel.reset();
        state.ResumeTiming();
    }
    state.counters["mesh_tris"] = benchmark::Counter(static_cast<double>(mesh.triangleCount()));
}

void registerAll() {
    for (const std::int64_t shuffle : {0, 1})
        for (const std::int64_t cells : {100, 1000}) {
            for (auto* bm : {&BM_Walk, &BM_HalfedgeBaseline})
                benchmark::RegisterBenchmark(
                    bm == &BM_Walk ? "walk/cylinder" : "halfedge-baseline/cylinder", *bm)
                    ->Args({cells, shuffle, -1})
                    ->ArgNames({"cells", "shuffled", "layout"})
                    ->MinTime(0.5)
                    ->Unit(benchmark::kMicrosecond);
        }
    for (const std::int64_t shuffle : {0, 1})
        for (const std::int64_t cells : {100, 1000})
            for (const std::int64_t batch : {4, 64})
                benchmark::RegisterBenchmark("walk-batch/cylinder", BM_WalkBatch)
                    ->Args({cells, shuffle, batch})
                    ->ArgNames({"cells", "shuffled", "batch"})
                    ->MinTime(0.5)
                    ->Unit(benchmark::kMicrosecond);
    // 40k to 630k triangles (2·cells²), both orders, with and without the layout.
    for (const std::int64_t shuffle : {0, 1})
        for (const std::int64_t cells : {141, 200, 283, 400, 562})
            for (const std::int64_t layout : {0, 1})
                benchmark::RegisterBenchmark("walk-crossover/cylinder", BM_Walk)
                    ->Args({cells, shuffle, layout})
                    ->ArgNames({"cells", "shuffled", "layout"})
                    ->MinTime(0.5)
                    ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("build/panel-mesh", BM_PanelMeshBuild)
        ->Arg(1000)
        ->ArgName("cells")
        ->Iterations(2)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("build/walk-layout", BM_WalkLayoutBuild)
        ->Arg(1000)
        ->ArgName("cells")
        ->Iterations(3)
        ->Unit(benchmark::kMillisecond);
}

} // namespace

int main(int argc, char** argv) {
    registerAll();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
