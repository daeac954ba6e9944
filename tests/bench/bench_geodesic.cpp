// Geodesic tracing throughput: GeoCover's straightest geodesics over the mesh connectivity
// against a baseline that does what the paper's Algorithm 3 does, searching the whole mesh
// for the faces around the current point at every step.
//
//   bench_geodesic --benchmark_counters_tabular=true
//
// Counters: traces/s and faces/s (faces crossed per second, the cost measure that should not
// depend on the mesh size), faces/trace. trace-batch: the same traces through traceGeodesics,
// 64 a call (walks interleaved in one thread), on the million-triangle panels, which have the
// walk layout (below it a batch is traced one at a time).

#include "bench_workloads.h"
#include "geometry/geodesic_trace.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "paper_baseline.h"
#include "samples/samples.h"
#include "test_meshes.h"

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

using namespace geocover;
using geometry::PanelMesh;
using geometry::SurfacePoint;
using geometry::TraceResult;
using geometry::Vec3;

namespace {

struct Workload {
    std::unique_ptr<PanelMesh> mesh;
    std::vector<SurfacePoint> starts;
    std::vector<Vec3> directions;
};

// Random starts on faces whose centroid lies in the middle half of the panel's footprint (so
// short traces mostly stay on the surface), each with a random direction.
void addStarts(Workload& w, std::size_t count) {
    const PanelMesh& mesh = *w.mesh;
    const geometry::Aabb box = mesh.bounds();
    std::mt19937_64 rng(42);
    while (w.starts.size() < count) {
        const bench::FacePoint p = bench::randomFacePoint(mesh, rng);
        const geometry::Triangle& t = mesh.triangle(p.face);
        const Vec3 c = (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
        const Vec3 rel = (c - box.min).cwiseQuotient(box.size().cwiseMax(1e-9));
        if (std::abs(rel.x() - 0.5) > 0.25 || std::abs(rel.y() - 0.5) > 0.25)
            continue;
        w.starts.push_back(geometry::classifySurfacePoint(mesh, p.face, p.u, p.v));
        w.directions.push_back(testing::randomUnit(rng));
    }
}

// One mesh at a time is kept (the million-triangle panels are large).
Workload& workload(const std::string& sample, double targetTriangles) {
    static std::string key;
    static Workload current;
    const std::string wanted = sample + "@" + std::to_string(targetTriangles);
    if (key != wanted) {
        current = Workload{};
        const double nominal = static_cast<double>(samples::makeSample(sample).triangleCount());
        // The samples are clean by construction (shared vertices, no degenerate triangles,
        // consistent orientation), so cleanupMesh is skipped to keep set-up short.
        current.mesh =
            bench::tracePanel(samples::makeSample(sample, {0.0, targetTriangles / nominal}));
        addStarts(current, 4096);
        key = wanted;
    }
    return current;
}

void reportRates(benchmark::State& state, std::size_t traces, std::size_t faces,
                 std::size_t meshFaces) {
    using benchmark::Counter;
    state.counters["traces/s"] = Counter(static_cast<double>(traces), Counter::kIsRate);
    state.counters["faces/s"] = Counter(static_cast<double>(faces), Counter::kIsRate);
    state.counters["faces/trace"] =
        Counter(static_cast<double>(faces) / static_cast<double>(traces));
    state.counters["mesh_tris"] = Counter(static_cast<double>(meshFaces));
}

void BM_Trace(benchmark::State& state, const std::string& sample) {
    const double triangles = static_cast<double>(state.range(0));
    const double length = static_cast<double>(state.range(1));
    Workload& w = workload(sample, triangles);
    std::size_t i = 0, faces = 0;
    for (auto _ : state) {
        const std::size_t k = i++ % w.starts.size();
        const TraceResult r =
            geometry::traceGeodesic(*w.mesh, w.starts[k], w.directions[k], length);
        faces += r.facesCrossed;
        benchmark::DoNotOptimize(r.end.data());
    }
    reportRates(state, i, faces, w.mesh->faceCount());
}

void BM_TraceBatch(benchmark::State& state, const std::string& sample) {
    const double triangles = static_cast<double>(state.range(0));
    const double length = static_cast<double>(state.range(1));
    const auto batch = static_cast<std::size_t>(state.range(2));
    Workload& w = workload(sample, triangles);
    std::vector<geometry::TraceRequest> requests;
    for (std::size_t k = 0; k < w.starts.size(); ++k)
        requests.push_back({w.starts[k], w.directions[k], length});
    std::size_t i = 0, traces = 0, faces = 0;
    for (auto _ : state) {
        const std::span<const geometry::TraceRequest> some(requests.data() + i, batch);
        i = (i + batch) % (requests.size() - requests.size() % batch);
        for (const TraceResult& r : geometry::traceGeodesics(*w.mesh, some)) {
            faces += r.facesCrossed;
            benchmark::DoNotOptimize(r.end.data());
        }
        traces += batch;
    }
    reportRates(state, traces, faces, w.mesh->faceCount());
}

void BM_BaselineTrace(benchmark::State& state, const std::string& sample) {
    const double triangles = static_cast<double>(state.range(0));
    const double length = static_cast<double>(state.range(1));
    Workload& w = workload(sample, triangles);
    std::vector<std::int32_t> around;
    around.reserve(64);
    std::size_t i = 0, faces = 0;
    for (auto _ : state) {
        const std::size_t k = i++ % w.starts.size();
        const Vec3 p = geometry::surfacePosition(*w.mesh, w.starts[k]);
        faces += bench::baselineTrace(*w.mesh, p, w.directions[k], length, around).steps;
    }
    reportRates(state, i, faces, w.mesh->faceCount());
}

// Equal triangle size (10 mm grid cells), growing panel (20k to 2M triangles), 200 mm traces:
// the cost of a trace must not change.
void BM_TraceEqualTriangleSize(benchmark::State& state) {
    static std::map<int, Workload> grids;
    const int cells = static_cast<int>(state.range(0));
    Workload& w = grids[cells];
    if (!w.mesh) {
        w.mesh = bench::tracePanel(testing::flatGrid(cells, cells, 10.0 * cells, 10.0 * cells));
        addStarts(w, 4096);
    }
    std::size_t i = 0, faces = 0;
    for (auto _ : state) {
        const std::size_t k = i++ % w.starts.size();
        Vec3 d = w.directions[k];
        d.z() = 0;
        const TraceResult r = geometry::traceGeodesic(*w.mesh, w.starts[k], d, 200.0);
        faces += r.facesCrossed;
        benchmark::DoNotOptimize(r.end.data());
    }
    reportRates(state, i, faces, w.mesh->faceCount());
    if (state.range(0) == 1000)
        grids.clear();
}

// Along grid lines from grid vertices: every step passes through a vertex (what a planner
// does from a start snapped onto a vertex of a structured panel, heading along its X axis).
void BM_TraceThroughVertices(benchmark::State& state) {
    static std::unique_ptr<PanelMesh> grid;
    if (!grid)
        grid = std::make_unique<PanelMesh>(testing::flatGrid(100, 100, 1000.0, 1000.0));
    std::vector<SurfacePoint> starts;
    for (int j = 30; j < 70; ++j) {
        const geometry::Vec3 p(300.0, 10.0 * j, 0.0);
        starts.push_back(geometry::locateOnSurface(*grid, p));
    }
    std::size_t i = 0, faces = 0;
    for (auto _ : state) {
        const TraceResult r =
            geometry::traceGeodesic(*grid, starts[i++ % starts.size()], Vec3::UnitX(), 400.0);
        faces += r.facesCrossed;
        benchmark::DoNotOptimize(r.end.data());
    }
    reportRates(state, i, faces, grid->faceCount());
}

void registerAll() {
    const std::vector<std::string> panels = {"cylinder-cutouts", "hemisphere", "saddle"};
    for (const std::string& panel : panels) {
        for (const std::int64_t tris : {10'000, 100'000, 1'000'000}) {
            for (const std::int64_t length : {100, 1000})
                benchmark::RegisterBenchmark(("trace/" + panel).c_str(), BM_Trace, panel)
                    ->Args({tris, length})
                    ->ArgNames({"tris", "L"})
                    ->MinTime(0.3)
                    ->Unit(benchmark::kMicrosecond);
            if (tris == 1'000'000) {
                for (const std::int64_t length : {100, 1000})
                    benchmark::RegisterBenchmark(("trace-batch/" + panel).c_str(), BM_TraceBatch,
                                                 panel)
                        ->Args({tris, length, 64})
                        ->ArgNames({"tris", "L", "batch"})
                        ->MinTime(0.3)
                        ->Unit(benchmark::kMicrosecond);
                continue;
            }
            // The baseline costs O(mesh) per step: a few traces are enough.
            for (const std::int64_t length : {100, 1000}) {
                if (tris == 100'000 && length == 1000)
                    continue;
                benchmark::RegisterBenchmark(("baseline/" + panel).c_str(), BM_BaselineTrace, panel)
                    ->Args({tris, length})
                    ->ArgNames({"tris", "L"})
                    ->Iterations(tris == 10'000 ? 20 : 3)
                    ->Unit(benchmark::kMillisecond);
            }
        }
    }
    benchmark::RegisterBenchmark("trace/flat-grid-10mm-cells", BM_TraceEqualTriangleSize)
        ->Arg(100)
        ->Arg(300)
        ->Arg(1000)
        ->ArgName("cells")
        ->MinTime(0.3)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("trace/flat-grid-through-vertices", BM_TraceThroughVertices)
        ->MinTime(0.3)
        ->Unit(benchmark::kMicrosecond);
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
