// The base placement search over pedestal heights (robot::PlacementOptions' z range): a plan
// high above the floor that the KR 16-2 reaches only from a raised pedestal gets a base at a
// height that reaches it, and without a height range the search is the floor search it was.

#include "robot/base_placement.h"
#include "robot/opw_solver.h"
#include "robot_test_support.h"

#include <QTest>
#include <stdexcept>

using namespace geocover;
using namespace geocover::robot;
using namespace geocover::robot::testing;

namespace {

constexpr double kPlanZ = 3200.0; // mm: the cameras' height

/// Nine cameras looking straight down, 3 × 3 at 100 mm spacing around (900, 0, kPlanZ).
std::vector<planning::ViewpointPose> highPlan() {
    std::vector<planning::ViewpointPose> out;
    for (const double dx : {-100.0, 0.0, 100.0})
        for (const double dy : {-100.0, 0.0, 100.0}) {
            planning::ViewpointPose v;
            v.position = Vec3(900 + dx, dy, kPlanZ);
            v.axis = Vec3(0, 0, -1);
            v.right = Vec3(0, 1, 0);
            v.up = Vec3(-1, 0, 0);
            out.push_back(v);
        }
    return out;
}

PlacementOptions coarse() {
    PlacementOptions o;
    o.step = 300.0;
    o.yawStepDeg = 45.0;
    return o;
}

} // namespace

class TestBasePlacement : public QObject {
    Q_OBJECT

private slots:
    void raisedPedestalReachesAHighPlan() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const ReachEvaluator evaluator(model, solver);
        const auto plan = highPlan();
        // A base lower than this leaves every camera outside the reach sphere: no solution.
        const ReachSphere sphere = reachSphere(model);
        const double lowest = kPlanZ - (sphere.center.z() + sphere.radius);
        QVERIFY2(lowest > 400.0, qPrintable(QString("lowest %1").arg(lowest)));

        // On the floor nothing is reachable, wherever the base stands.
        const PlacementResult floor = placeBase(evaluator, plan, coarse());
        QCOMPARE(floor.best.reachable, 0);

        PlacementOptions o = coarse();
        o.zMin = 0.0;
        o.zMax = 3200.0;
        o.zStep = 400.0;
        const PlacementResult raised = placeBase(evaluator, plan, o);
        QCOMPARE(raised.best.reachable, 9);
        QVERIFY2(raised.best.z >= lowest && raised.best.z <= o.zMax,
                 qPrintable(QString("z %1, lowest %2").arg(raised.best.z).arg(lowest)));
        QCOMPARE(raised.base.translation.z(), raised.best.z);
        // The base found reaches every camera when evaluated on its own.
        QCOMPARE(evaluatePlacement(evaluator, plan, raised.best.x, raised.best.y,
                                   raised.best.yawDeg, raised.best.z)
                     .reachable,
                 9);
        // The grid has every height, nine of them, at every (x, y, yaw).
        QCOMPARE(raised.map.size(), 9 * floor.map.size());
        for (std::size_t k = 0; k < raised.map.size(); ++k)
            QCOMPARE(raised.map[k].z, 400.0 * static_cast<double>(k % 9));
        // A range that ends too low does not get there: the search stays in its range.
        o.zMax = std::floor(lowest / 100.0) * 100.0 - 100.0;
        o.zStep = 100.0;
        const PlacementResult low = placeBase(evaluator, plan, o);
        QCOMPARE(low.best.reachable, 0);
        QVERIFY(low.best.z <= o.zMax);
    }

    void withoutAHeightRangeTheBaseStaysAtZ() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const ReachEvaluator evaluator(model, solver);
        auto plan = highPlan();
        for (planning::ViewpointPose& v : plan)
            v.position.z() -= 2700.0; // within reach from the floor
        PlacementOptions o = coarse();
        o.z = 0.0;
        const PlacementResult r = placeBase(evaluator, plan, o);
        QCOMPARE(r.best.reachable, 9);
        QCOMPARE(r.best.z, 0.0);
        QCOMPARE(r.base.translation.z(), 0.0);
        for (const PlacementCandidate& c : r.map)
            QCOMPARE(c.z, 0.0);
        // The same as a range of one height at z.
        o.zMin = o.zMax = 0.0;
        o.zStep = 50.0;
        const PlacementResult one = placeBase(evaluator, plan, o);
        QCOMPARE(one.map.size(), r.map.size());
        QCOMPARE(one.best.x, r.best.x);
        QCOMPARE(one.best.y, r.best.y);
        QCOMPARE(one.best.yawDeg, r.best.yawDeg);
        QCOMPARE(one.best.reachable, r.best.reachable);
        o.zMin = 10.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, placeBase(evaluator, plan, o));
    }
};

QTEST_APPLESS_MAIN(TestBasePlacement)
#include "test_base_placement.moc"
