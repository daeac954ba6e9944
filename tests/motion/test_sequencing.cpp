// Timing and sequencing (core/motion): the trapezoid against its closed form, the ladder's
// shortest path preferring no configuration change, and whole programs on a KR 16 cell where a
// move needs a via point and a viewpoint pushed into the panel is caught.

#include "motion/simulation.h"
#include "motion_test_support.h"
#include "planning/robot_frames.h"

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

/// The viewpoint pose of a camera frame (Z the optical axis, X image right, Y down the image).
planning::ViewpointPose poseOfCamera(const RigidTransform& camera) {
    planning::ViewpointPose v;
    v.position = camera.translation;
    v.axis = camera.rotation.col(2);
    v.right = camera.rotation.col(0);
    v.up = -camera.rotation.col(1);
    return v;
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

    // A viewpoint reachable only with the roll tolerance (A6 held within 1° of 30°, the plan
    // turned 10° about the optical axis from what the arm can do, A2 and A3 held near their
    // pose so no other arm configuration gets there): without the tolerance it has no rung and
    // the simulation passes it over; with ±20° the ladder offers the half ring's +10° (as reach
    // does), the simulation visits it, and its move reports the pose reached and the deviation.
    void rollToleranceReachesAViewpointOnlyWithinIt() {
        robot::RobotModel model =
            robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/kuka-kr16-2.urdf");
        const double deg = M_PI / 180.0;
        const JointVector pose{10 * deg, -80 * deg, 100 * deg, 20 * deg, 50 * deg, 30 * deg};
        for (const std::size_t i : {std::size_t(1), std::size_t(2), std::size_t(5)}) {
            const double half = (i == 5 ? 1.0 : 5.0) * deg;
            model.joints[i].limits.lower = pose[i] - half;
            model.joints[i].limits.upper = pose[i] + half;
        }
        const robot::OpwSolver solver(model);
        robot::ReachOptions reach;
        reach.mount.translation = Vec3(0, 0, 150);
        reach.limitMarginDeg = 0.0;
        const RigidTransform reached = robot::forwardKinematics(model, pose) * reach.mount;
        robot::PoseOffset turn;
        turn.rollDeg = -10.0;
        const std::vector<planning::ViewpointPose> viewpoints{
            poseOfCamera(reached * turn.frame(0.0))};
        CollisionOptions collision;
        collision.mount = reach.mount;
        collision.floorZ = -50.0;
        const CollisionScene scene(model, planeTriangle(0, 5000.0), collision);
        SimulationSettings settings;
        settings.home = {0, -M_PI / 2, M_PI / 2, 0, M_PI / 4, 0};
        settings.limits = motionLimits(model);

        const robot::ReachEvaluator strict(model, solver, reach);
        const ViewpointRungs none = viewpointRungs(strict, solver, viewpoints[0], &scene);
        QVERIFY(none.rungs.empty());
        QCOMPARE(none.status, robot::ReachStatus::JointLimits);
        const SimulationResult skipped = simulate(strict, solver, scene, viewpoints, settings);
        QVERIFY(!skipped.chosen(0));
        QCOMPARE(skipped.moves.size(), std::size_t(1)); // home → home

        reach.tolerance.rollDeg = 20.0;
        const robot::ReachEvaluator free(model, solver, reach);
        QVERIFY(free.evaluate(viewpoints[0]).reachable());
        QCOMPARE(free.evaluate(viewpoints[0]).offset.rollDeg, 10.0);
        const ViewpointRungs rungs = viewpointRungs(free, solver, viewpoints[0], &scene);
        QCOMPARE(rungs.status, robot::ReachStatus::Reachable);
        QVERIFY(!rungs.rungs.empty());
        for (const Rung& r : rungs.rungs) {
            QCOMPARE(r.offset.rollDeg, 10.0);
            QCOMPARE(r.offset.tiltDeg, 0.0);
            QCOMPARE(r.offset.standoffMm, 0.0);
            QCOMPARE(r.deviation, 0.5);
            QVERIFY(std::abs(r.q[5] - pose[5]) < 1e-6);
        }
        const SimulationResult r = simulate(free, solver, scene, viewpoints, settings);
        QVERIFY(r.chosen(0));
        QCOMPARE(r.moves.size(), std::size_t(2));
        const MoveReport& in = r.moves[0];
        QCOMPARE(in.to, 0);
        QCOMPARE(in.offset.rollDeg, 10.0);
        QVERIFY(!r.moves[1].offset.any());
        // The pose reached is the arm's, not the plan's: same place and axis, turned 10°.
        const RigidTransform at = robot::forwardKinematics(model, in.joints) * reach.mount;
        QVERIFY((in.camera.translation - reached.translation).norm() < 1e-6);
        QVERIFY((at.translation - reached.translation).norm() < 1e-6);
        QVERIFY(planning::rotationAngleDeg(in.camera.rotation, reached.rotation) < 1e-6);
        QVERIFY(std::abs(planning::angleBetweenDeg(in.camera.rotation.col(0),
                                                   viewpoints[0].right) -
                         10.0) < 1e-6);
        // The approach ends the move along the reached pose's axis, from 50 mm back.
        QVERIFY(in.path.size() >= 2);
        QCOMPARE(in.path.back().kind, MoveSegment::Kind::Approach);
        const RigidTransform transit =
            robot::forwardKinematics(model, in.path[in.path.size() - 2].q) * reach.mount;
        QVERIFY((transit.translation -
                 (reached.translation - settings.approachMm * reached.rotation.col(2)))
                    .norm() < 1e-6);
        QVERIFY(!in.collision);
        // Deviation costs: of two otherwise equal rungs, the one nearer the plan wins.
        Rung planned = rung(0.0, 0), offset = rung(0.0, 0);
        offset.deviation = 0.5;
        offset.offset.rollDeg = 10.0;
        const std::vector<ViewpointRungs> ladder{layer({offset, planned})};
        QCOMPARE(sequenceLadder(ladder, JointVector{}, settings.limits).choice[0], 1);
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
