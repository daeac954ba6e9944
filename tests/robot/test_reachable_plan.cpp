// Plans kept to a robot's reach (robot::reachableFilter in the planners) on a constructed cell
// with a known answer: a KUKA KR 16-2 standing at one end of a 2.4 m plate reaches only part of
// it. The reachable plan places only viewpoints the robot reaches, sees at least 99.5 % of what
// reachable viewpoints can see, and nothing farther than the reach sphere plus a footprint; the
// same plan without the filter has viewpoints the robot cannot reach.

#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "planning/auto_coverage.h"
#include "planning/coverage_model.h"
#include "planning/viewpoint_filter.h"
#include "robot/opw_solver.h"
#include "robot/reachability.h"
#include "robot/reachability_filter.h"
#include "robot_test_support.h"
#include "test_meshes.h"

#include <QTest>
#include <memory>

using namespace geocover;
using namespace geocover::robot;

namespace {

class Continue : public planning::StoppageCriterion {
public:
    planning::Verdict evaluate(const planning::Node&,
                               const planning::CriterionContext&) const override {
        return planning::Verdict::Continue;
    }
};

struct Cell {
    RobotModel model = robot::testing::loadShipped("kuka-kr16-2");
    OpwSolver solver{model};
    planning::CameraModel camera;
    std::unique_ptr<geometry::PanelMesh> mesh;
    std::unique_ptr<planning::CoverageModel> coverage;
    std::unique_ptr<ReachEvaluator> evaluator;
    RigidTransform base;

    Cell() {
        camera.projectionFactor = 1.0;
        geometry::TriangleMesh m = geocover::testing::plate(0, 2400, -150, 150, 96, 12);
        geometry::cleanupMesh(m);
        mesh = std::make_unique<geometry::PanelMesh>(std::move(m));
        coverage = std::make_unique<planning::CoverageModel>(*mesh, camera);
        // The base 400 mm before the plate's near end, facing along it.
        base.translation = Vec3(-400, 0, 0);
        ReachOptions options;
        options.base = base;
        setCameraDepth(options, camera.standoffMm, 0.25);
        evaluator = std::make_unique<ReachEvaluator>(model, solver, options);
    }
    std::size_t unreachable(const std::vector<planning::Node>& nodes) const {
        std::size_t n = 0;
        for (const planning::Node& node : nodes)
            n += evaluator->evaluate(node.viewpoint).reachable() ? 0 : 1;
        return n;
    }
};

std::vector<planning::Node> placed(const planning::CompleteCoverageResult& r) {
    std::vector<planning::Node> nodes = r.gapFill;
    for (const planning::AutoSet& s : r.grids.sets)
        nodes.insert(nodes.end(), s.insertion.nodes.begin(), s.insertion.nodes.end());
    return nodes;
}

} // namespace

class TestReachablePlan : public QObject {
    Q_OBJECT
private slots:
    void reachablePlanCoversTheReachablePartOnly() {
        const Cell c;
        const planning::ViewpointFilter filter = reachableFilter(*c.evaluator);
        const planning::AdmissibleZone zone = planning::admissibleZone(*c.coverage, filter);
        const double share = zone.admissibleAreaMm2 / zone.coverableAreaMm2;
        qInfo("reachable share of the plate %.3f (%zu probes, %zu admitted, %.0f ms)", share,
              zone.probesTried, zone.probesAdmitted, zone.elapsedMs);
        QVERIFY2(share > 0.2 && share < 0.8, qPrintable(QString::number(share)));

        const Continue criterion;
        planning::AutoCoverageOptions options;
        options.insertion.camera = c.camera;
        options.targetCoverage = zone.restrictedTarget(0.995);
        options.admissible = filter;
        options.zone = &zone;
        const planning::CompleteCoverageResult r =
            planning::completeCoverage(*c.coverage, criterion, {}, options);
        const std::vector<planning::Node> nodes = placed(r);
        QVERIFY(!nodes.empty());
        QCOMPARE(c.unreachable(nodes), std::size_t(0));
        std::vector<planning::ViewpointPose> poses;
        for (const planning::Node& n : nodes)
            poses.push_back(n.viewpoint);
        const planning::AdmissibleCoverage figures =
            planning::admissibleCoverage(*c.coverage, zone, poses);
        QVERIFY2(figures.admissibleCoverage() >= 0.995,
                 qPrintable(QString::number(figures.admissibleCoverage())));
        QVERIFY(figures.unreachableAreaMm2() > 0.2 * figures.coverableAreaMm2);
        // Nothing is seen beyond the reach sphere's horizontal extent plus a footprint.
        const ReachSphere sphere = reachSphere(c.model);
        const double far = c.base.translation.x() + sphere.center.norm() + sphere.radius +
                           c.camera.footprintWidthMm();
        for (std::int32_t f = 0; f < static_cast<std::int32_t>(c.mesh->faceCount()); ++f) {
            const auto& t = c.mesh->triangle(f);
            if (c.mesh->position(t[0]).x() > far && c.mesh->position(t[1]).x() > far &&
                c.mesh->position(t[2]).x() > far)
                QCOMPARE(r.coverage.faceCoverage[static_cast<std::size_t>(f)], 0.0f);
        }

        // Without the filter: the whole plate, and viewpoints the robot cannot reach.
        planning::AutoCoverageOptions free;
        free.insertion.camera = c.camera;
        free.targetCoverage = 0.995;
        const planning::CompleteCoverageResult all =
            planning::completeCoverage(*c.coverage, criterion, {}, free);
        QVERIFY(all.coverage.coverableCoverage >= 0.995);
        QVERIFY(c.unreachable(placed(all)) > 0);
        QVERIFY(r.coverage.coverableCoverage < all.coverage.coverableCoverage);
    }

    void placedPanelIsCheckedInTheWorld() {
        // The filter carries panel-frame poses by the placement: the plate moved 10 m away is
        // out of reach everywhere, so nothing is admissible.
        const Cell c;
        RigidTransform away;
        away.translation = Vec3(10000, 0, 0);
        const planning::ViewpointFilter filter = reachableFilter(*c.evaluator, away);
        const planning::AdmissibleZone zone = planning::admissibleZone(*c.coverage, filter);
        QCOMPARE(zone.admissibleAreaMm2, 0.0);
        QCOMPARE(zone.probesAdmitted, std::size_t(0));
        QVERIFY(zone.probesTried > 0);
        QCOMPARE(zone.restrictedTarget(0.995), 0.0);
    }
};

QTEST_APPLESS_MAIN(TestReachablePlan)
#include "test_reachable_plan.moc"
