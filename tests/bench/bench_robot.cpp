// Robot kinematics speed (issue 15 targets): OPW all solutions of one pose ≤ 5 µs, KDL ≤ 1 ms a
// pose, reachability of 1,000 viewpoints with the 0°/180° roll choice ≤ 50 ms on one core, base
// placement over ≥ 1,000 candidates for 500 viewpoints ≤ 2 s wall.

#include "robot/base_placement.h"
#include "robot/kdl_solver.h"
#include "robot/opw_solver.h"
#include "robot/reachability.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace geocover;
using namespace geocover::robot;

namespace {

RobotModel load(const char* id) {
    return loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/" + id + ".urdf");
}

std::vector<JointVector> randomJoints(const RobotModel& model, int n, double margin) {
    std::mt19937_64 rng(3);
    std::vector<JointVector> out;
    for (int k = 0; k < n; ++k) {
        JointVector q;
        for (std::size_t i = 0; i < kJointCount; ++i) {
            const JointLimits& l = model.joints[i].limits;
            q[i] = std::uniform_real_distribution<double>(l.lower + margin, l.upper - margin)(rng);
        }
        out.push_back(q);
    }
    return out;
}

/// Cameras on a sphere in front of the robot, looking at its centre from the robot's side.
std::vector<planning::ViewpointPose> sphereViewpoints(const Vec3& centre, double radius, int n) {
    std::vector<planning::ViewpointPose> out;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    const Vec3 forward = Vec3(0.866, 0, -0.5);
    for (int k = 0; out.size() < static_cast<std::size_t>(n); ++k) {
        const double z = 1.0 - 2.0 * (k + 0.5) / (8 * n);
        const double r = std::sqrt(1.0 - z * z);
        const Vec3 d(r * std::cos(golden * k), r * std::sin(golden * k), z);
        if (d.dot(forward) < std::cos(40 * M_PI / 180))
            continue;
        planning::ViewpointPose v;
        v.position = centre - radius * d;
        v.axis = d;
        v.right = Vec3::UnitZ().cross(d).normalized();
        v.up = d.cross(v.right);
        out.push_back(v);
    }
    return out;
}

void BM_OpwAllSolutions(benchmark::State& state) {
    const RobotModel model = load("kuka-kr16-2");
    const OpwSolver solver(model);
    std::vector<RigidTransform> poses;
    for (const JointVector& q : randomJoints(model, 1000, 0.0))
        poses.push_back(forwardKinematics(model, q));
    std::vector<JointVector> solutions;
    std::size_t k = 0, total = 0;
    for (auto _ : state) {
        solutions.clear();
        solver.solve(poses[k++ % poses.size()], nullptr, solutions);
        total += solutions.size();
        benchmark::DoNotOptimize(solutions.data());
    }
    state.counters["solutions"] =
        benchmark::Counter(static_cast<double>(total) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_OpwAllSolutions)->Unit(benchmark::kMicrosecond);

/// KDL, one pose: seeded near the answer (as from the previous viewpoint) or from its restarts.
void BM_KdlPose(benchmark::State& state, const char* id, bool seeded) {
    const RobotModel model = load(id);
    const KdlSolver solver(model);
    const std::vector<JointVector> joints = randomJoints(model, 200, 0.2);
    std::vector<JointVector> solutions;
    std::size_t k = 0, total = 0;
    for (auto _ : state) {
        const JointVector& q = joints[k++ % joints.size()];
        state.PauseTiming();
        const RigidTransform pose = forwardKinematics(model, q);
        JointVector seed = q;
        for (double& v : seed)
            v += 0.05;
        state.ResumeTiming();
        solutions.clear();
        solver.solve(pose, seeded ? &seed : nullptr, solutions);
        total += solutions.size();
    }
    state.counters["solutions"] =
        benchmark::Counter(static_cast<double>(total) / static_cast<double>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_KdlPose, ur10_seeded, "ur10", true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KdlPose, ur10_restarts, "ur10", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KdlPose, kr16_restarts, "kuka-kr16-2", false)->Unit(benchmark::kMicrosecond);

void BM_Reach1000(benchmark::State& state) {
    const RobotModel model = load("kuka-kr16-2");
    const OpwSolver solver(model);
    ReachOptions options;
    options.mount = planning::frameFromXyzAbc(Vec3(0, 40, 180), {0, 10, 0});
    const ReachEvaluator eval(model, solver, options);
    const auto vps = sphereViewpoints(Vec3(1150, 0, 500), 250, 1000);
    int reachable = 0;
    for (auto _ : state) {
        const auto r = eval.evaluateAll(vps);
        reachable = static_cast<int>(
            std::count_if(r.begin(), r.end(), [](const auto& x) { return x.reachable(); }));
    }
    state.counters["reachable"] = reachable;
}
BENCHMARK(BM_Reach1000)->Unit(benchmark::kMillisecond);

// 500 viewpoints on a sphere around (1150, 0, 500 + lift) and a base grid over x, y and yaw
// (36° steps) with `options`' step and pedestal heights, then refinement.
void placeBaseFor(benchmark::State& state, double lift, PlacementOptions options) {
    const RobotModel model = load("kuka-kr16-2");
    const OpwSolver solver(model);
    const ReachEvaluator eval(model, solver);
    auto vps = sphereViewpoints(Vec3(1150, 0, 500), 250, 500);
    for (planning::ViewpointPose& v : vps)
        v.position.z() += lift;
    options.xMin = -400;
    options.xMax = 1400;
    options.yMin = -900;
    options.yMax = 900;
    options.yawStepDeg = 36;
    PlacementResult result;
    for (auto _ : state)
        result = placeBase(eval, vps, options);
    state.counters["candidates"] = result.evaluated;
    state.counters["grid"] = static_cast<double>(result.map.size());
    state.counters["reachable"] = result.best.reachable;
    state.counters["z"] = result.best.z;
}

// A 10 × 10 × 10 grid (x, y, yaw) on the floor.
void BM_BasePlacement(benchmark::State& state) {
    PlacementOptions options;
    options.step = 200;
    placeBaseFor(state, 0.0, options);
}
BENCHMARK(BM_BasePlacement)->Unit(benchmark::kMillisecond)->UseRealTime();

// The viewpoints 600 mm higher; a 7 × 7 × 10 grid at three pedestal heights (0, 400, 800 mm),
// refined in all four.
void BM_BasePlacementHeights(benchmark::State& state) {
    PlacementOptions options;
    options.step = 300;
    options.zMin = 0;
    options.zMax = 800;
    options.zStep = 400;
    placeBaseFor(state, 600.0, options);
}
BENCHMARK(BM_BasePlacementHeights)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
