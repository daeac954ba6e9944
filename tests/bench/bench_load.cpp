// Loading large binary STL files (issue #18: a 5-million-triangle file opens in <= 3 s CPU and
// <= 200 bytes a triangle at the peak): reading, clean-up (weld, duplicates, orientation),
// PanelMesh (MeshTopology, then normals, areas and fold angles), the Embree ray index and the
// geodesic walk's layout, at ~1M and ~5M triangles, one phase at a time and all together.
//
//   bench_load --benchmark_counters_tabular=true
//
// The files are the `cylinder-cutouts` sample written as binary STL into GEOCOVER_BENCH_DATA_DIR
// on first use (50 MB and 250 MB), then reused. Times are process CPU time (Embree builds on
// several threads). BM_Load reports the peak resident memory the load adds, in bytes per
// triangle: the kernel's high-water mark of the resident set (VmHWM, what getrusage's maxrss
// reports) is reset (/proc/self/clear_refs) and freed memory given back (malloc_trim) before
// each run, so earlier benchmarks and file generation do not count. The peak is taken up to the
// ray index (what the target is about); the walk layout, built after it on the GUI's worker or
// on the first trace, adds its own 132 bytes a face and is reported apart (walk_B_per_tri).

#include "geometry/mesh_cleanup.h"
#include "geometry/mesh_topology.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "io/mesh_reader.h"
#include "io/stl_writer.h"
#include "ray_index_layout_env.h"
#include "samples/samples.h"

#include <benchmark/benchmark.h>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <malloc.h>
#include <map>
#include <memory>
#include <optional>
#include <string>

using namespace geocover;

namespace {

constexpr double kCylinderNominalTriangles = 10194.0; // the sample at density 1

std::filesystem::path stlFile(std::int64_t triangles) {
    const std::filesystem::path dir(GEOCOVER_BENCH_DATA_DIR);
    const std::filesystem::path file =
        dir / ("cylinder-cutouts-" + std::to_string(triangles) + ".stl");
    if (!std::filesystem::exists(file)) {
        std::filesystem::create_directories(dir);
        const double density = static_cast<double>(triangles) / kCylinderNominalTriangles;
        io::writeStlBinary(samples::makeSample("cylinder-cutouts", {0.0, density}), file);
    }
    return file;
}

double cpuSeconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

/// A value in kB from /proc/self/status ("VmRSS:", "VmHWM:"), or -1.
long statusKb(const std::string& key) {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.starts_with(key))
            return std::stol(line.substr(key.size()));
    return -1;
}

/// Gives freed memory back and starts a new high-water mark; the resident size then, in kB, or
/// nothing where the kernel cannot reset the mark.
std::optional<long> startPeakMeasurement() {
    malloc_trim(0);
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5" << std::flush; // 5: reset the peak resident set size (Linux 4.0)
    const long rss = statusKb("VmRSS:");
    if (!clear || rss < 0 || statusKb("VmHWM:") > rss + 1024)
        return std::nullopt;
    return rss;
}

// Raw (as read) and cleaned meshes for the one-phase benchmarks, one size at a time.
struct Stage {
    std::int64_t triangles = 0;
    geometry::TriangleMesh raw;
    geometry::TriangleMesh clean;
};

std::unique_ptr<Stage>& currentStage() {
    static std::unique_ptr<Stage> current;
    return current;
}

const Stage& stage(std::int64_t triangles) {
    std::unique_ptr<Stage>& current = currentStage();
    if (!current || current->triangles != triangles) {
        current.reset(); // before the next one is read: one at a time
        current = std::make_unique<Stage>();
        current->raw = io::readMeshFile(stlFile(triangles)).mesh;
        current->clean = current->raw;
        geometry::cleanupMesh(current->clean);
        current->triangles = triangles;
    }
    return *current;
}

void BM_ReadStl(benchmark::State& state) {
    const std::filesystem::path file = stlFile(state.range(0));
    std::size_t triangles = 0;
    for (auto _ : state) {
        const io::ReadResult r = io::readMeshFile(file);
        triangles = r.mesh.triangleCount();
    }
    state.counters["triangles"] = static_cast<double>(triangles);
    state.SetBytesProcessed(state.iterations() *
                            static_cast<std::int64_t>(std::filesystem::file_size(file)));
}

void BM_Cleanup(benchmark::State& state) {
    const Stage& s = stage(state.range(0));
    geometry::CleanupReport report;
    for (auto _ : state) {
        state.PauseTiming();
        geometry::TriangleMesh mesh = s.raw;
        state.ResumeTiming();
        report = geometry::cleanupMesh(mesh);
    }
    state.counters["triangles"] = static_cast<double>(s.raw.triangleCount());
    state.counters["vertices"] = static_cast<double>(s.raw.vertexCount());
    state.counters["welded"] = static_cast<double>(report.weldedVertices);
}

void BM_PanelMesh(benchmark::State& state) {
    const Stage& s = stage(state.range(0));
    std::unique_ptr<geometry::PanelMesh> panel;
    for (auto _ : state) {
        state.PauseTiming(); // freeing the last one and copying the input are not building
        panel.reset();
        geometry::TriangleMesh mesh = s.clean;
        state.ResumeTiming();
        panel = std::make_unique<geometry::PanelMesh>(std::move(mesh));
    }
    state.counters["triangles"] = static_cast<double>(s.clean.triangleCount());
}

// MeshTopology's constructor alone: the part of PanelMesh that builds connectivity (the rest
// of BM_PanelMesh is normals, areas and fold angles).
void BM_Topology(benchmark::State& state) {
    const Stage& s = stage(state.range(0));
    for (auto _ : state) {
        const geometry::MeshTopology topology(s.clean.triangles, s.clean.positions.size());
        benchmark::DoNotOptimize(&topology);
    }
    state.counters["triangles"] = static_cast<double>(s.clean.triangleCount());
}

// The walk layout (Morton order, packed records) of a panel already made.
void BM_WalkLayout(benchmark::State& state) {
    const Stage& s = stage(state.range(0));
    std::unique_ptr<geometry::PanelMesh> panel;
    for (auto _ : state) {
        state.PauseTiming();
        panel.reset();
        panel = std::make_unique<geometry::PanelMesh>(geometry::TriangleMesh(s.clean));
        state.ResumeTiming();
        panel->prepareWalkLayout();
    }
    state.counters["triangles"] = static_cast<double>(s.clean.triangleCount());
}

void BM_RayIndex(benchmark::State& state) {
    const Stage& s = stage(state.range(0));
    for (auto _ : state) {
        const geometry::RayCaster caster(s.clean, {geometry::defaultRayIndexLayout()});
        benchmark::DoNotOptimize(&caster);
    }
    state.counters["triangles"] = static_cast<double>(s.clean.triangleCount());
}

// What opening a panel costs, as `geocover-cli` and the GUI do it: read, clean up, PanelMesh
// with its ray index (RayIndexBuild::WithPanel: Embree beside the topology), then the walk
// layout. Counters: CPU and wall seconds per phase (rayindex_s is what rayCaster() still takes
// after the panel: nothing), the open's wall time, and the memory at the peak and once loaded.
void BM_Load(benchmark::State& state) {
    const std::filesystem::path file = stlFile(state.range(0));
    currentStage().reset(); // the one-phase benchmarks' meshes would blur the baseline
    constexpr int kPhases = 5;
    double phase[kPhases] = {0, 0, 0, 0, 0};
    double phaseWall[kPhases] = {0, 0, 0, 0, 0};
    double wall = 0.0;
    double peakKb = 0.0, residentKb = 0.0, walkKb = 0.0;
    std::size_t triangles = 0;
    std::unique_ptr<geometry::PanelMesh> panel;
    for (auto _ : state) {
        state.PauseTiming(); // freeing the last panel is not loading
        panel.reset();
        const std::optional<long> base = startPeakMeasurement();
        state.ResumeTiming();
        if (!base) {
            state.SkipWithError("cannot reset the peak resident size (/proc/self/clear_refs)");
            break;
        }
        const auto wallStart = std::chrono::steady_clock::now();
        double t = cpuSeconds();
        auto lapWall = wallStart;
        auto lap = [&](int k) {
            const double now = cpuSeconds();
            const auto nowWall = std::chrono::steady_clock::now();
            phase[k] += now - t;
            phaseWall[k] += std::chrono::duration<double>(nowWall - lapWall).count();
            t = now;
            lapWall = nowWall;
        };
        io::ReadResult read = io::readMeshFile(file);
        lap(0);
        geometry::cleanupMesh(read.mesh);
        lap(1);
        triangles = read.mesh.triangleCount();
        panel = std::make_unique<geometry::PanelMesh>(std::move(read.mesh),
                                                      geometry::RayIndexBuild::WithPanel);
        lap(2);
        benchmark::DoNotOptimize(&panel->rayCaster());
        lap(3);
        wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        const long peak = statusKb("VmHWM:");
        peakKb = std::max(peakKb, static_cast<double>(peak - *base));
        residentKb = static_cast<double>(statusKb("VmRSS:") - *base);
        panel->prepareWalkLayout(); // what a traceable panel adds after the target's figure
        lap(4);
        walkKb = std::max(walkKb, static_cast<double>(statusKb("VmHWM:") - peak));
    }
    const auto runs =
        static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
    const char* names[kPhases] = {"read_s", "cleanup_s", "panel_s", "rayindex_s", "walk_s"};
    // Each phase's wall time beside its CPU time: more CPU than wall is threads working (or
    // spinning), less is the process waiting for a core on a loaded machine.
    const char* wallNames[kPhases] = {"read_wall_s", "cleanup_wall_s", "panel_wall_s", "",
                                      "walk_wall_s"};
    for (int k = 0; k < kPhases; ++k) {
        state.counters[names[k]] = phase[k] / runs;
        if (*wallNames[k])
            state.counters[wallNames[k]] = phaseWall[k] / runs;
    }
    state.counters["open_wall_s"] = wall / runs; // read to ray index, wall-clock
    state.counters["walk_B_per_tri"] = walkKb * 1024.0 / std::max<double>(triangles, 1.0);
    const double n = static_cast<double>(std::max<std::size_t>(triangles, 1));
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["peak_MB"] = peakKb / 1024.0;
    state.counters["peak_B_per_tri"] = peakKb * 1024.0 / n;
    state.counters["resident_B_per_tri"] = residentKb * 1024.0 / n;
}

// Registered by hand, size by size, so that each size's meshes are made once.
bool registerAll() {
    for (const std::int64_t tris : {1'000'000, 5'000'000}) {
        const std::pair<const char*, void (*)(benchmark::State&)> phases[] = {
            {"BM_ReadStl", BM_ReadStl},
            {"BM_Cleanup", BM_Cleanup},
            {"BM_PanelMesh", BM_PanelMesh},
            {"BM_Topology", BM_Topology},
            {"BM_RayIndex", BM_RayIndex},
            {"BM_WalkLayout", BM_WalkLayout},
            {"BM_Load", BM_Load}};
        for (const auto& [name, function] : phases)
            benchmark::RegisterBenchmark(name, function)
                ->Arg(tris)
                ->ArgName("tris")
                ->Iterations(tris > 1'000'000 ? 1 : 2)
                ->MeasureProcessCPUTime()
                ->Unit(benchmark::kMillisecond);
    }
    return true;
}

[[maybe_unused]] const bool registered = registerAll();

} // namespace

[[maybe_unused]] const bool layoutFromEnvironment = bench::applyRayIndexLayoutFromEnvironment();

BENCHMARK_MAIN();
