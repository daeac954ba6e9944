// What keeping automatic coverage to the robot's reach costs (issues 12, 15): the filter per
// candidate viewpoint (IK alone, IK and the collision check at the pose), the admissible zone
// (the unreachable area), and gap filling with and without the filter, on a 2.4 m plate with a
// KUKA KR 16-2 at one end (the cell of tests/robot/test_reachable_plan.cpp).

#include "document/reachable_viewpoints.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "robot/opw_solver.h"
#include "robot/reachability_filter.h"
#include "test_meshes.h"

#include <benchmark/benchmark.h>
#include <memory>
#include <string>

using namespace geocover;

namespace {

struct Cell {
    robot::RobotModel model =
        robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/kuka-kr16-2.urdf");
    robot::OpwSolver solver{model};
    planning::CameraModel camera;
    std::unique_ptr<geometry::PanelMesh> mesh;
    std::unique_ptr<planning::CoverageModel> coverage;
    robot::ReachOptions reach;
    std::vector<planning::ViewpointPose> candidates; ///< normal views over the plate

    Cell() {
        geometry::TriangleMesh m = testing::plate(0, 2400, -150, 150, 96, 12);
        geometry::cleanupMesh(m);
        mesh = std::make_unique<geometry::PanelMesh>(std::move(m));
        coverage = std::make_unique<planning::CoverageModel>(*mesh, camera);
        reach.base.translation = geometry::Vec3(-400, 0, 0);
        robot::setCameraDepth(reach, camera.standoffMm, 0.25);
        for (double x = 0; x <= 2400; x += 20)
            for (double y = -150; y <= 150; y += 50)
                candidates.push_back(planning::viewpointAt({x, y, 0}, {0, 0, 1}, {1, 0, 0},
                                                           {0, 1, 0}, camera.standoffMm));
    }
};

const Cell& cell() {
    static const Cell c;
    return c;
}

motion::CollisionOptions collisionOptions(const Cell& c) {
    motion::CollisionOptions o;
    o.base = c.reach.base;
    o.floorZ = c.reach.base.translation.z();
    return o;
}

void runFilter(benchmark::State& state, const planning::ViewpointFilter& filter) {
    const Cell& c = cell();
    std::size_t k = 0, admitted = 0;
    for (auto _ : state) {
        admitted += filter(c.candidates[k++ % c.candidates.size()]) ? 1 : 0;
    }
    state.counters["admitted"] =
        static_cast<double>(admitted) / static_cast<double>(state.iterations());
    state.SetItemsProcessed(state.iterations());
}

/// One candidate through the reach filter: IK of the pose and its 180° roll, best solution.
void BM_FilterIkOnly(benchmark::State& state) {
    const Cell& c = cell();
    const document::ReachableViewpoints filter(c.model, c.solver, c.reach, {}, nullptr, {});
    runFilter(state, filter.filter());
}
BENCHMARK(BM_FilterIkOnly);

/// The same and the collision check at the solution (robot, camera body, panel, floor).
void BM_FilterIkAndCollision(benchmark::State& state) {
    const Cell& c = cell();
    const document::ReachableViewpoints filter(c.model, c.solver, c.reach, {}, &c.mesh->mesh(),
                                               collisionOptions(c));
    runFilter(state, filter.filter());
}
BENCHMARK(BM_FilterIkAndCollision);

/// The same with the camera 200 mm out from the flange (its body clear of the wrist).
void BM_FilterIkAndCollisionMounted(benchmark::State& state) {
    const Cell& c = cell();
    robot::ReachOptions reach = c.reach;
    reach.mount.translation = geometry::Vec3(0, 0, 200);
    motion::CollisionOptions collision = collisionOptions(c);
    collision.mount = reach.mount;
    const document::ReachableViewpoints filter(c.model, c.solver, reach, {}, &c.mesh->mesh(),
                                               collision);
    runFilter(state, filter.filter());
}
BENCHMARK(BM_FilterIkAndCollisionMounted);

/// The unreachable area: the admissible zone of the plate (probe candidates, what they see).
void BM_AdmissibleZone(benchmark::State& state) {
    const Cell& c = cell();
    const document::ReachableViewpoints filter(c.model, c.solver, c.reach, {}, &c.mesh->mesh(),
                                               collisionOptions(c));
    for (auto _ : state) {
        const planning::AdmissibleZone zone =
            planning::admissibleZone(*c.coverage, filter.filter());
        state.counters["probes"] = static_cast<double>(zone.probesTried);
        state.counters["reachable_share"] = zone.admissibleAreaMm2 / zone.coverableAreaMm2;
    }
    state.SetLabel("2.4 m x 0.3 m plate");
}
BENCHMARK(BM_AdmissibleZone)->Unit(benchmark::kMillisecond);

/// Gap filling from nothing, arg 0 without the filter, 1 with it (the zone computed inside).
void BM_GapFill(benchmark::State& state) {
    const Cell& c = cell();
    const document::ReachableViewpoints filter(c.model, c.solver, c.reach, {}, &c.mesh->mesh(),
                                               collisionOptions(c));
    for (auto _ : state) {
        planning::GapFillOptions options;
        std::optional<planning::AdmissibleZone> zone;
        if (state.range(0) == 1) {
            zone = planning::admissibleZone(*c.coverage, filter.filter());
            options.admissible = filter.filter();
            options.zone = &*zone;
            options.targetCoverage = zone->restrictedTarget(options.targetCoverage);
        }
        const planning::GapFillResult r = planning::fillGaps(*c.coverage, {}, options);
        state.counters["viewpoints"] = static_cast<double>(r.nodes.size());
        state.counters["coverable_coverage"] = r.coverage.coverableCoverage;
    }
}
BENCHMARK(BM_GapFill)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
