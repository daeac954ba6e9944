// Robot motion speed (issue 16 targets): one robot pose against a 100k-triangle panel,
// collision or clearance, ≤ 0.2 ms (the yes/no check with the margin; measuring the exact
// clearance far from the panel is slower, docs/motion.md); sequencing plus collision checking
// of a 500-viewpoint program ≤ 2 s wall.

#include "motion/collision_scene.h"
#include "motion/simulation.h"
#include "planning/robot_frames.h"
#include "robot/opw_solver.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <string>
#include <vector>

using namespace geocover;
using namespace geocover::motion;

namespace {

constexpr double kStandOffMm = 300.0;

/// A wavy skin facing the robot: x = 1100 + 30·sin, over y −1000..1000 and z 0..1500, cut into
/// 224 × 224 quads (100,352 triangles).
geometry::TriangleMesh wavyPanel() {
    constexpr int n = 224;
    geometry::TriangleMesh m;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const double y = -1000.0 + 2000.0 * i / n;
            const double z = 1500.0 * j / n;
            m.positions.emplace_back(1100.0 + 30.0 * std::sin(y / 300.0) * std::cos(z / 400.0), y,
                                     z);
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int a = i * (n + 1) + j, b = a + n + 1;
            m.triangles.push_back({a, b, a + 1});
            m.triangles.push_back({a + 1, b, b + 1});
        }
    return m;
}

struct Cell {
    robot::RobotModel model =
        robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/kuka-kr16-2.urdf");
    CollisionOptions options;
    geometry::TriangleMesh panel = wavyPanel();
    /// Joint solutions with the camera looking at the panel from `standOff` mm.
    std::vector<robot::JointVector> poses(double standOff) const {
        const robot::OpwSolver solver(model);
        std::vector<robot::JointVector> out;
        for (int k = 0; k < 64; ++k) {
            const double y = -500.0 + 1000.0 * (k % 8) / 7.0;
            const double z = 400.0 + 700.0 * (k / 8) / 7.0;
            planning::ViewpointPose v;
            v.position = Vec3(1100.0 - standOff, y, z);
            v.axis = Vec3(1, 0, 0);
            v.right = Vec3(0, 1, 0);
            v.up = Vec3(0, 0, 1);
            const RigidTransform tool0 =
                options.base.inverse() * planning::toolFrame(v) * options.mount.inverse();
            for (robot::JointVector q : robot::solveIk(solver, tool0))
                if (robot::fitToLimits(model, q, 0.02)) {
                    out.push_back(q);
                    break;
                }
        }
        return out;
    }
    Cell() {
        options.base.translation = Vec3(0, 0, 0);
        options.mount.translation = Vec3(0, 0, 150);
        options.floorZ = -10.0;
    }
};

const Cell& cell() {
    static const Cell c;
    return c;
}

void runChecks(benchmark::State& state, double standOff, bool measure) {
    const CollisionScene scene(cell().model, cell().panel, cell().options);
    const std::vector<robot::JointVector> poses = cell().poses(standOff);
    std::size_t k = 0, collisions = 0;
    for (auto _ : state) {
        const CollisionReport r = scene.check(poses[k++ % poses.size()], measure);
        collisions += r.collision ? 1 : 0;
        benchmark::DoNotOptimize(r.minClearanceMm);
    }
    state.counters["poses"] = static_cast<double>(poses.size());
    state.counters["collide_share"] =
        static_cast<double>(collisions) / static_cast<double>(state.iterations());
}

/// Camera 300 mm from the skin: collision with the 10 mm margin, yes or no.
void BM_CheckPoseClear(benchmark::State& state) {
    runChecks(state, kStandOffMm, false);
}
BENCHMARK(BM_CheckPoseClear)->Unit(benchmark::kMicrosecond);

/// The same with the exact clearance of every shape measured (FCL distance).
void BM_MeasurePoseClear(benchmark::State& state) {
    runChecks(state, kStandOffMm, true);
}
BENCHMARK(BM_MeasurePoseClear)->Unit(benchmark::kMicrosecond);

/// Camera 20 mm from the skin (within the 100 mm watch distance): clearance measured.
void BM_MeasurePoseNear(benchmark::State& state) {
    runChecks(state, 20.0, true);
}
BENCHMARK(BM_MeasurePoseNear)->Unit(benchmark::kMicrosecond);

/// Camera 80 mm into the skin: the contact and its depth.
void BM_CheckPoseInContact(benchmark::State& state) {
    runChecks(state, -80.0, false);
}
BENCHMARK(BM_CheckPoseInContact)->Unit(benchmark::kMicrosecond);

/// Building the scene: the panel's OBBRSS tree (done once a simulation).
void BM_BuildScene(benchmark::State& state) {
    for (auto _ : state) {
        const CollisionScene scene(cell().model, cell().panel, cell().options);
        benchmark::DoNotOptimize(scene.shapeCount());
    }
}
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMillisecond);

/// 500 viewpoints 300 mm off the skin, row by row (25 × 20 over y −600..600, z 300..1200):
/// every solution checked, the ladder sequenced, each leg built and checked along its joints.
void BM_Simulate500(benchmark::State& state) {
    const bool measureEvery = state.range(0) != 0;
    const Cell& c = cell();
    const CollisionScene scene(c.model, c.panel, c.options);
    const robot::OpwSolver solver(c.model);
    robot::ReachOptions reach;
    reach.base = c.options.base;
    reach.mount = c.options.mount;
    const robot::ReachEvaluator evaluator(c.model, solver, reach);
    std::vector<planning::ViewpointPose> viewpoints;
    for (int row = 0; row < 20; ++row)
        for (int k = 0; k < 25; ++k) {
            const int col = row % 2 == 0 ? k : 24 - k;
            planning::ViewpointPose v;
            v.position = Vec3(1100.0 - kStandOffMm, -600.0 + 50.0 * col, 300.0 + 45.0 * row);
            v.axis = Vec3(1, 0, 0);
            v.right = Vec3(0, 1, 0);
            v.up = Vec3(0, 0, 1);
            viewpoints.push_back(v);
        }
    SimulationSettings settings;
    settings.home = {0, -M_PI / 2, M_PI / 2, 0, M_PI / 4, 0};
    settings.limits = motionLimits(c.model);
    settings.measureEveryViewpoint = measureEvery;
    SimulationResult r;
    for (auto _ : state) {
        // (DoNotOptimize on a double member garbles it with GCC 12 and benchmark 1.7: the
        // whole result is kept instead.)
        r = simulate(evaluator, solver, scene, viewpoints, settings);
        benchmark::DoNotOptimize(r.moves.data());
    }
    std::size_t samples = 0, rungs = 0, visited = 0;
    for (const MoveReport& m : r.moves)
        samples += static_cast<std::size_t>(m.samples);
    for (std::size_t k = 0; k < r.ladder.size(); ++k) {
        rungs += r.ladder[k].rungs.size();
        visited += r.chosen(k) ? 1 : 0;
    }
    state.counters["visited"] = static_cast<double>(visited);
    state.counters["rungs"] = static_cast<double>(rungs);
    state.counters["samples"] = static_cast<double>(samples);
    state.counters["collisions"] = r.collisions;
    state.counters["flips"] = static_cast<double>(r.sequence.flipsAt.size());
    state.counters["cycle_s"] = r.cycleTimeS;
    state.counters["moves"] = static_cast<double>(r.moves.size());
}
// Arg 1: the exact clearance at every viewpoint; 0: only where something comes within 100 mm.
BENCHMARK(BM_Simulate500)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

} // namespace

BENCHMARK_MAIN();
