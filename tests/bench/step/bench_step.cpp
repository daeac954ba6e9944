// Opening a STEP wing skin: two sewn B-spline faces, about 2.5 x 3 m (tests/plugins'
// fixtures::wingSkin), written once to a temporary file, then
//   BM_StepOpen         importPanel through the STEP/IGES plugin with its defaults: read,
//                       parallel BRepMesh at the deflection chosen for the panel, the area
//                       check, weld and clean-up (what File > Import Panel does);
//   BM_StepOpenFine     the same at the former 0.1 mm / 10° (parallel now), area check off;
//   BM_StepMeshBefore   what the plugin did before: read, then a sequential BRepMesh at an
//                       absolute 0.1 mm and 10°, without the weld.
// Counters: triangles and the area error against the exact B-rep area (BRepGProp), in %.
//
//   bench_step --benchmark_counters_tabular=true

#include "geometry/mesh.h"
#include "host/panel_import.h"
#include "host/plugin_manager.h"
#include "occt_fixtures.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <benchmark/benchmark.h>
#include <cmath>
#include <memory>
#include <numbers>

using namespace geocover;

namespace {

struct Input {
    QTemporaryDir dir;
    QString file;
    double exactArea = 0.0;
    double fileBytes = 0.0;
};

const Input& input() {
    static const std::unique_ptr<Input> in = [] {
        auto made = std::make_unique<Input>();
        made->file = made->dir.filePath(QStringLiteral("wing-skin.step"));
        const TopoDS_Shape skin = fixtures::wingSkin();
        made->exactArea = fixtures::cadArea(skin);
        if (!fixtures::writeStep(skin, made->file))
            made->file.clear();
        made->fileBytes = double(QFile(made->file).size());
        return made;
    }();
    return *in;
}

const host::PluginManager& plugins() {
    static const std::unique_ptr<host::PluginManager> manager = [] {
        auto m = std::make_unique<host::PluginManager>(
            QStringList{QStringLiteral(GEOCOVER_PLUGIN_DIR)});
        m->discover();
        return m;
    }();
    return *manager;
}

void setCounters(benchmark::State& state, std::size_t triangles, double area) {
    state.counters["triangles"] = double(triangles);
    state.counters["area_err_pct"] = 100.0 * std::abs(area - input().exactArea) / input().exactArea;
    state.counters["file_KB"] = input().fileBytes / 1024.0;
}

void openThroughPlugin(benchmark::State& state, const pluginapi::ParameterValues& values) {
    if (input().file.isEmpty()) {
        state.SkipWithError("could not write the wing skin STEP file");
        return;
    }
    host::PanelImportOptions options;
    options.importerParameters = values;
    geometry::TriangleMesh mesh;
    for (auto _ : state) {
        mesh = host::importPanel(input().file, plugins(), options).mesh;
        benchmark::DoNotOptimize(mesh.triangles.data());
    }
    setCounters(state, mesh.triangleCount(), geometry::totalArea(mesh));
}

void BM_StepOpen(benchmark::State& state) {
    openThroughPlugin(state, {});
}

void BM_StepOpenFine(benchmark::State& state) {
    openThroughPlugin(state, {{QStringLiteral("linear_deflection"), 0.1},
                              {QStringLiteral("relative_deflection"), 0.0},
                              {QStringLiteral("angular_deflection"), 10.0},
                              {QStringLiteral("area_tolerance"), 0.0}});
}

// The former tessellation, called directly: the plugin no longer offers a sequential mesher.
void BM_StepMeshBefore(benchmark::State& state) {
    if (input().file.isEmpty()) {
        state.SkipWithError("could not write the wing skin STEP file");
        return;
    }
    std::size_t triangles = 0;
    double area = 0.0;
    for (auto _ : state) {
        STEPControl_Reader reader;
        reader.ReadFile(QFile::encodeName(input().file).constData());
        reader.TransferRoots();
        const TopoDS_Shape shape = reader.OneShape();
        BRepMesh_IncrementalMesh mesher(shape, 0.1, Standard_False, 10.0 * std::numbers::pi / 180,
                                        Standard_False);
        triangles = 0;
        area = 0.0;
        for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next()) {
            TopLoc_Location location;
            const auto tri = BRep_Tool::Triangulation(TopoDS::Face(it.Current()), location);
            if (tri.IsNull())
                continue;
            triangles += std::size_t(tri->NbTriangles());
            for (int t = 1; t <= tri->NbTriangles(); ++t) {
                int a = 0, b = 0, c = 0;
                tri->Triangle(t).Get(a, b, c);
                area += 0.5 * gp_Vec(tri->Node(a), tri->Node(b))
                                  .Crossed(gp_Vec(tri->Node(a), tri->Node(c)))
                                  .Magnitude();
            }
        }
    }
    setCounters(state, triangles, area);
}

} // namespace

BENCHMARK(BM_StepOpen)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(5);
BENCHMARK(BM_StepOpenFine)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_StepMeshBefore)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv); // the plugin loader wants one
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
