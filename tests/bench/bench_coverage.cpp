// Coverage evaluation speed: a 400-viewpoint plan on a 1M-triangle hemisphere (target < 1 s).
// The viewpoints look at the hemisphere from d0 along a Fibonacci spiral, one per ~1/400 of
// its area, which is about what node insertion produces at pf 1.

#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "planning/camera_model.h"
#include "planning/coverage.h"
#include "planning/coverage_model.h"
#include "planning/footprint.h"
#include "planning/viewpoint.h"
#include "ray_index_layout_env.h"
#include "samples/samples.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <numbers>
#include <oneapi/tbb/global_control.h>

using namespace geocover;
using namespace geocover::planning;

namespace {

constexpr double kHemisphereNominalTriangles = 16000.0; // the sample at density 1

struct Scene {
    std::unique_ptr<geometry::PanelMesh> mesh;
    Vec3 centre = Vec3::Zero();
    double radius = 0.0;
};

// The hemisphere sample with about `triangles` faces, its ray index already built.
const Scene& hemisphere(double triangles) {
    static std::map<double, Scene> scenes;
    auto [it, inserted] = scenes.try_emplace(triangles);
    if (inserted) {
        geometry::TriangleMesh m =
            samples::makeSample("hemisphere", {0.0, triangles / kHemisphereNominalTriangles});
        geometry::cleanupMesh(m);
        Scene& s = it->second;
        s.mesh = std::make_unique<geometry::PanelMesh>(std::move(m));
        const geometry::Aabb& box = s.mesh->bounds();
        s.centre = Vec3(box.center().x(), box.center().y(), box.min.z());
        s.radius = 0.5 * box.size().x();
        s.mesh->rayCaster();
    }
    return it->second;
}

// Poses on a Fibonacci spiral over the upper hemisphere, looking at it from d0.
std::vector<ViewpointPose> spiralPlan(const Scene& scene, int count, double d0) {
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    std::vector<ViewpointPose> poses;
    for (int k = 0; k < count; ++k) {
        const double z = 1.0 - (k + 0.5) / count;
        const double r = std::sqrt(1.0 - z * z);
        const Vec3 n(r * std::cos(golden * k), r * std::sin(golden * k), z);
        Vec3 t = Vec3::UnitX() - Vec3::UnitX().dot(n) * n;
        if (t.norm() < 1e-6)
            t = Vec3::UnitY() - Vec3::UnitY().dot(n) * n;
        t.normalize();
        poses.push_back(viewpointAt(scene.centre + scene.radius * n, n, t, n.cross(t), d0));
    }
    return poses;
}

void coverageBenchmark(benchmark::State& state, bool occlusion) {
    const Scene& scene = hemisphere(static_cast<double>(state.range(0)));
    CameraModel camera;
    camera.projectionFactor = 1.0;
    const auto poses = spiralPlan(scene, static_cast<int>(state.range(1)), camera.standoffMm);
    CoverageOptions options;
    options.checkOcclusion = occlusion;
    CoverageResult result;
    for (auto _ : state) {
        result = evaluateCoverage(*scene.mesh, poses, camera, options);
        // Not DoNotOptimize(result.coverage): benchmark 1.7's read-write constraint on a double
        // lvalue lets GCC 12 leave garbage in it (the coverage counter read 0).
        benchmark::DoNotOptimize(result.faceCoverage.data());
    }
    state.counters["triangles"] = static_cast<double>(scene.mesh->faceCount());
    state.counters["samples"] = static_cast<double>(result.samples);
    state.counters["coverage"] = result.coverage;
    state.counters["overlap"] = result.meanOverlap;
    state.counters["regions"] = static_cast<double>(result.uncovered.size());
}

void BM_Coverage(benchmark::State& state) {
    coverageBenchmark(state, true);
}
void BM_CoverageNoOcclusion(benchmark::State& state) {
    coverageBenchmark(state, false);
}

// A re-evaluation on a kept model (the Document's CoverageModelCache): the view counts and the
// summary only. The model keeps the probe answers it settled, so from the second iteration on
// the summary traces no probe rays for the samples the same plan leaves unseen.
void BM_CoverageOnModel(benchmark::State& state) {
    const Scene& scene = hemisphere(static_cast<double>(state.range(0)));
    CameraModel camera;
    camera.projectionFactor = 1.0;
    const auto poses = spiralPlan(scene, static_cast<int>(state.range(1)), camera.standoffMm);
    const CoverageModel model(*scene.mesh, camera);
    CoverageResult result;
    for (auto _ : state) {
        result = evaluateCoverage(model, poses);
        benchmark::DoNotOptimize(result.faceCoverage.data());
    }
    // 1 when the panel is proved to hide no sample, so no sample ray is traced (the hemisphere).
    state.counters["occlusion_free"] = model.occlusionFree() ? 1.0 : 0.0;
    state.counters["samples"] = static_cast<double>(result.samples);
    state.counters["coverage"] = result.coverage;
    state.counters["overlap"] = result.meanOverlap;
    state.counters["regions"] = static_cast<double>(result.uncovered.size());
}

// The three phases of evaluateCoverage apart: the samples (CoverageModel), the view counts
// (frustum culling and occlusion rays), the summary (probe rays for the unseen samples, the
// per-face figures and the region flood fills).
void BM_CoverageSamples(benchmark::State& state) {
    const Scene& scene = hemisphere(static_cast<double>(state.range(0)));
    CameraModel camera;
    camera.projectionFactor = 1.0;
    for (auto _ : state) {
        const CoverageModel model(*scene.mesh, camera);
        benchmark::DoNotOptimize(model.sampleCount());
    }
}

void BM_CoverageViewCounts(benchmark::State& state) {
    const Scene& scene = hemisphere(static_cast<double>(state.range(0)));
    CameraModel camera;
    camera.projectionFactor = 1.0;
    const auto poses = spiralPlan(scene, static_cast<int>(state.range(1)), camera.standoffMm);
    const CoverageModel model(*scene.mesh, camera);
    for (auto _ : state)
        benchmark::DoNotOptimize(model.viewCounts(poses).data());
}

void BM_CoverageSummary(benchmark::State& state) {
    const Scene& scene = hemisphere(static_cast<double>(state.range(0)));
    CameraModel camera;
    camera.projectionFactor = 1.0;
    const auto poses = spiralPlan(scene, static_cast<int>(state.range(1)), camera.standoffMm);
    const auto views = CoverageModel(*scene.mesh, camera).viewCounts(poses);
    for (auto _ : state) {
        state.PauseTiming(); // a fresh model: the probe states are cached per model
        const auto model = std::make_unique<CoverageModel>(*scene.mesh, camera);
        state.ResumeTiming();
        benchmark::DoNotOptimize(model->summarize(views).coverage);
    }
}

// What a cold start adds: PanelMesh (connectivity, normals) and the Embree index.
void BM_PanelMeshAndRayIndex(benchmark::State& state) {
    geometry::TriangleMesh m = samples::makeSample(
        "hemisphere", {0.0, static_cast<double>(state.range(0)) / kHemisphereNominalTriangles});
    geometry::cleanupMesh(m);
    for (auto _ : state) {
        geometry::PanelMesh mesh(m);
        benchmark::DoNotOptimize(&mesh.rayCaster());
    }
}

void BM_Footprints(benchmark::State& state) {
    const Scene& scene = hemisphere(static_cast<double>(state.range(0)));
    const CameraModel camera;
    const auto poses = spiralPlan(scene, 400, camera.standoffMm);
    for (auto _ : state)
        for (const ViewpointPose& pose : poses)
            benchmark::DoNotOptimize(computeFootprint(*scene.mesh, pose, camera).outline.data());
    state.SetItemsProcessed(state.iterations() * 400);
}

} // namespace

// Coverage (TBB loops) and Embree's build run on several threads: CPU time is the process's.
BENCHMARK(BM_Coverage)
    ->Args({1'000'000, 400})
    ->Args({100'000, 400})
    ->Args({1'000'000, 50})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_CoverageNoOcclusion)
    ->Args({1'000'000, 400})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_CoverageOnModel)
    ->Args({1'000'000, 400})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_CoverageSamples)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_CoverageViewCounts)
    ->Args({1'000'000, 400})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_CoverageSummary)
    ->Args({1'000'000, 400})
    ->Args({1'000'000, 50})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_PanelMeshAndRayIndex)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_Footprints)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

[[maybe_unused]] const bool layoutFromEnvironment = bench::applyRayIndexLayoutFromEnvironment();

// GEOCOVER_BENCH_THREADS=n caps TBB at n threads for the run: the CPU time of one thread against
// that of the default shows how much of it the parallel loops' splitting and idle workers cost.
const std::unique_ptr<tbb::global_control> threadLimit = [] {
    const char* n = std::getenv("GEOCOVER_BENCH_THREADS");
    return n ? std::make_unique<tbb::global_control>(
                   tbb::global_control::max_allowed_parallelism,
                   static_cast<std::size_t>(std::max(1, std::atoi(n))))
             : nullptr;
}();

BENCHMARK_MAIN();
