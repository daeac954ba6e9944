// Timing and sequencing (core/motion): the trapezoid against its closed form, the ladder's
// shortest path preferring no configuration change, and whole programs on a KR 16 cell where a
// move needs a via point and a viewpoint pushed into the panel is caught.

#include "motion/simulation.h"
#include "motion_test_support.h"

#include <QTest>

using namespace geocover;
using namespace geocover::motion;
using namespace geocover::motion::testing;

namespace {

Rung rung(double q1, int config) {
    Rung r;
    r.q[0] = q1;
    r.config = config;
    return r;
}

ViewpointRungs layer(std::vector<Rung> rungs) {
    ViewpointRungs v;
    v.rungs = std::move(rungs);
    v.status = robot::ReachStatus::Reachable;
    return v;
}

} // namespace

class TestSequencing : public QObject {
    Q_OBJECT

private slots:
    void trapezoidAgainstClosedForm() {
        // v²/a = 1: a 1 rad move just reaches full speed, d/v + v/a = 0.5 + 0.5.
        QCOMPARE(trapezoidTime(1.0, 2.0, 4.0), 1.0);
        QCOMPARE(trapezoidTime(-3.0, 2.0, 4.0), 3.0 / 2.0 + 0.5);
        // Too short for full speed: triangular, 2·√(d/a).
        QCOMPARE(trapezoidTime(0.25, 2.0, 4.0), 0.5);
        QCOMPARE(trapezoidTime(0.0, 2.0, 4.0), 0.0);
    }

    void synchronisedPtpTakesTheSlowestJoint() {
        // velocity 1 rad/s, no acceleration in the URDF: a = v / 0.5 s = 2 rad/s².
        const robot::RobotModel model = stackedRobot({"", "", "", "", "", ""}, 1.0);
        const JointMotionLimits limits = motionLimits(model);
        QCOMPARE(limits.acceleration[0], 1.0 / kDefaultRampS);
        const JointVector a{}, b{0.2, 3.0, 0, -0.5, 0, 0};
        QCOMPARE(ptpTime(a, b, limits), 3.0 / 1.0 + 1.0 / 2.0);
        // Half speed: v 0.5, a 0.5 → 3/0.5 + 0.5/0.5.
        QCOMPARE(ptpTime(a, b, motionLimits(model, 0.5)), 7.0);
        // A user acceleration replaces the default: a = 4 → 3 + 0.25.
        std::array<double, 6> accel;
        accel.fill(4.0);
        QCOMPARE(ptpTime(a, b, motionLimits(model, 1.0, accel)), 3.25);
    }

    void flipFreePathWinsOverAFasterOneWithFlips() {
        // Config 4 is quick through viewpoints 0 and 1 but viewpoint 2 has only config 0: the
        // quick way flips once, the flip-free way (config 0 throughout) is slower and must win.
        const robot::RobotModel model = stackedRobot({"", "", "", "", "", ""}, 1.0);
        const std::vector<ViewpointRungs> ladder{layer({rung(0.1, 4), rung(0.1, 0)}),
                                                 layer({rung(0.2, 4), rung(2.0, 0)}),
                                                 layer({rung(0.3, 0)})};
        const Sequence s = sequenceLadder(ladder, JointVector{}, motionLimits(model));
        QCOMPARE(s.choice, (std::vector<int>{1, 1, 0}));
        QVERIFY(s.flipsAt.empty());
        // Without the penalty the fast way with its flip is shorter.
        SequenceOptions free;
        free.flipPenaltyS = 0.0;
        const Sequence fast = sequenceLadder(ladder, JointVector{}, motionLimits(model), free);
        QCOMPARE(fast.choice, (std::vector<int>{0, 0, 0}));
        QCOMPARE(fast.flipsAt, (std::vector<std::size_t>{2}));
        QVERIFY(fast.moveTimeS < s.moveTimeS);
    }

    void unavoidableFlipIsReportedWhereItHappens() {
        const robot::RobotModel model = stackedRobot({"", "", "", "", "", ""}, 1.0);
        const std::vector<ViewpointRungs> ladder{layer({rung(0.1, 0)}), layer({}),
                                                 layer({rung(0.2, 4)}), layer({rung(0.3, 4)})};
        const Sequence s = sequenceLadder(ladder, JointVector{}, motionLimits(model));
        QCOMPARE(s.choice, (std::vector<int>{0, -1, 0, 0}));
        QCOMPARE(s.flipsAt, (std::vector<std::size_t>{2}));
        // home → 0.1 → 0.2 → 0.3 → home on joint 1: triangles of 0.1, 0.1, 0.1, then 0.3.
        const double t = 3 * trapezoidTime(0.1, 1.0, 2.0) + trapezoidTime(0.3, 1.0, 2.0);
        QCOMPARE_LE(std::abs(s.moveTimeS - t), 1e-12);
    }

    void moveOverAFinNeedsAViaPoint() {
        const Kr16Cell kr16;
        const CollisionScene scene(kr16.model, fin(), kr16.collision);
        const std::vector<planning::ViewpointPose> viewpoints = acrossTheFin();
        SimulationSettings settings = kr16.settings();
        const SimulationResult r = kr16.simulate(scene, viewpoints, settings);
        QVERIFY(r.chosen(0) && r.chosen(1));
        QCOMPARE(r.moves.size(), std::size_t(3));
        QCOMPARE(r.moves[1].from, 0);
        QCOMPARE(r.moves[1].to, 1);
        QVERIFY2(r.moves[1].viaLiftMm.has_value(), "the direct move over the fin must collide");
        QVERIFY(!r.moves[1].collision);
        QCOMPARE(r.collisions, 0);
        QVERIFY(r.minClearanceMm >= kr16.collision.marginMm);
        // Without via points the same move is reported with the link that hits the fin.
        settings.viaLiftsMm.clear();
        const SimulationResult blocked = kr16.simulate(scene, viewpoints, settings);
        QVERIFY(blocked.moves[1].collision.has_value());
        QCOMPARE(blocked.moves[1].collision->obstacle, Obstacle::Panel);
        QCOMPARE(blocked.collisions, 1);
        // Cycle time: moves plus dwell and trigger at both viewpoints.
        double moves = 0.0;
        for (const MoveReport& m : r.moves)
            moves += m.timeS;
        QCOMPARE_LE(std::abs(r.cycleTimeS - (moves + 2 * (settings.dwellS + settings.triggerS))),
                    1e-9);
    }

    void viewpointPushedIntoThePanelIsCaught() {
        const Kr16Cell kr16;
        // A plate at z = 595 under the camera (x 800..1200, y −200..200): the camera 5 mm
        // above it is within the 10 mm margin.
        geometry::TriangleMesh plate;
        plate.positions = {Vec3(800, -200, 595), Vec3(1200, -200, 595), Vec3(1200, 200, 595),
                           Vec3(800, 200, 595)};
        plate.triangles = {{0, 1, 2}, {0, 2, 3}};
        const CollisionScene scene(kr16.model, plate, kr16.collision);
        const planning::ViewpointPose v = lookingDown(Vec3(1000, 0, 600));
        const ViewpointRungs rungs = viewpointRungs(kr16.evaluator, kr16.solver, v, &scene);
        QVERIFY(rungs.rungs.empty());
        QVERIFY(rungs.colliding > 0);
        QCOMPARE(rungs.status, robot::ReachStatus::Reachable);
        // Lifted to 200 mm it is free, with every turn variant of each solution.
        const ViewpointRungs free =
            viewpointRungs(kr16.evaluator, kr16.solver, lookingDown(Vec3(1000, 0, 795)), &scene);
        QVERIFY(!free.rungs.empty());
        for (const Rung& r : free.rungs)
            QVERIFY(!scene.check(r.q, false).collision);
    }
};

QTEST_GUILESS_MAIN(TestSequencing)
#include "test_sequencing.moc"
