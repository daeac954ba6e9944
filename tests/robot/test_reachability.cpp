// Reachability of viewpoints and base placement on constructed cases with known answers.

#include "planning/robot_frames.h"
#include "robot/base_placement.h"
#include "robot/opw_solver.h"
#include "robot/reachability.h"
#include "robot_test_support.h"

#include <Eigen/Geometry>
#include <QTest>

using namespace geocover;
using namespace geocover::robot;
using namespace geocover::robot::testing;

namespace {

/// Cameras on a sphere looking at its centre, the directions d (from the camera to the centre)
/// on a Fibonacci lattice, kept where d·keep ≥ minDot.
std::vector<planning::ViewpointPose> sphereViewpoints(const Vec3& centre, double radius, int n,
                                                      const Vec3& keep, double minDot) {
    std::vector<planning::ViewpointPose> out;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < n; ++k) {
        const double z = 1.0 - 2.0 * (k + 0.5) / n;
        const double r = std::sqrt(1.0 - z * z);
        const Vec3 d(r * std::cos(golden * k), r * std::sin(golden * k), z);
        if (d.dot(keep) < minDot)
            continue;
        planning::ViewpointPose v;
        v.position = centre - radius * d;
        v.axis = d;
        const Vec3 helper = std::abs(d.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
        v.right = helper.cross(d).normalized();
        v.up = d.cross(v.right);
        out.push_back(v);
    }
    return out;
}

/// The KR 16-2 with A2 and A3 held within 1° of kTightPose: moving the camera by a few
/// centimetres leaves their limits.
const JointVector kTightPose = degrees(10, -80, 100, 20, 50, 30);
RobotModel tightKr16() {
    RobotModel model = loadShipped("kuka-kr16-2");
    for (const std::size_t i : {std::size_t(1), std::size_t(2)}) {
        model.joints[i].limits.lower = kTightPose[i] - M_PI / 180;
        model.joints[i].limits.upper = kTightPose[i] + M_PI / 180;
    }
    return model;
}

RigidTransform frame(double x, double y, double z, double a, double b, double c) {
    return planning::frameFromXyzAbc(Vec3(x, y, z), {a, b, c});
}

} // namespace

class TestReachability : public QObject {
    Q_OBJECT

private slots:
    void sphereOutsideTheReach() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const ReachEvaluator eval(model, solver);
        // The reach sphere of the KR 16-2 is 1769 mm around A2's height on A1.
        for (const double radius : {2000.0, 2600.0}) {
            const auto vps = sphereViewpoints(Vec3(0, 0, 675), radius, 200, Vec3::UnitX(), -2.0);
            for (const ViewpointReach& r : eval.evaluateAll(vps))
                QCOMPARE(r.status, ReachStatus::OutOfReach);
        }
    }

    void sphereInsideTheReachWithAMountedCamera() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        ReachOptions options;
        options.base = frame(200, -100, 300, 15, 0, 0);
        options.mount = frame(0, 40, 180, 0, 10, 0); // the camera 180 mm out, tilted 10°
        const ReachEvaluator eval(model, solver, options);
        // A 250 mm sphere in front of the robot, seen from the robot's side and above, within
        // 40° of looking forward and 30° down.
        const Vec3 centre = options.base.apply(Vec3(1150, 0, 500));
        const Vec3 forward = options.base.rotation * Vec3(0.866, 0, -0.5);
        const auto vps = sphereViewpoints(centre, 250, 600, forward, std::cos(40 * M_PI / 180));
        QVERIFY(vps.size() > 50);
        const auto results = eval.evaluateAll(vps);
        for (std::size_t k = 0; k < vps.size(); ++k) {
            const ViewpointReach& r = results[k];
            QVERIFY2(r.reachable(), qPrintable(QString("%1 looking along (%2, %3, %4)")
                                                   .arg(reachStatusName(r.status).data())
                                                   .arg(vps[k].axis.x())
                                                   .arg(vps[k].axis.y())
                                                   .arg(vps[k].axis.z())));
            QVERIFY(r.rollDeg == 0.0 || r.rollDeg == 180.0);
            // The camera frame reached is the viewpoint's, turned by the roll chosen.
            RigidTransform wanted = planning::toolFrame(vps[k]);
            if (r.rollDeg == 180.0)
                wanted.rotation = wanted.rotation * Eigen::Vector3d(-1, -1, 1).asDiagonal();
            QVERIFY(positionError(r.tool, wanted) < 1e-6);
            QVERIFY(rotationError(r.tool, wanted) < 1e-9);
            QVERIFY(withinLimits(model, r.joints, options.limitMarginDeg * M_PI / 180.0 - 1e-12));
            QVERIFY(r.quality.score > 0 && r.quality.score <= 1);
            QVERIFY(r.quality.wristDeg >= options.wristSingularDeg);
        }
    }

    void wristSingularPoseIsSingular() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const ReachEvaluator eval(model, solver);
        // A5 = 0 and the elbow-down solutions beyond the A2/A3 limits: only singular ones remain.
        const RigidTransform tool0 = forwardKinematics(model, degrees(0, -120, -95, 0, 0, 0));
        QCOMPARE(eval.evaluate(planning::viewpointPoseOfToolFrame(tool0)).status,
                 ReachStatus::Singular);
        // The same arm with A5 at 30°: reachable.
        const RigidTransform ok = forwardKinematics(model, degrees(0, -120, -95, 0, 30, 0));
        QCOMPARE(eval.evaluate(planning::viewpointPoseOfToolFrame(ok)).status,
                 ReachStatus::Reachable);
    }

    void shoulderSingularPoseIsSingular() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const ReachEvaluator eval(model, solver);
        // The wrist centre on A1's axis (tool0 pointing up, 158 mm above the wrist centre).
        RigidTransform tool0;
        tool0.translation = Vec3(0, 0, 1500 + 158);
        const ViewpointReach r = eval.evaluate(planning::viewpointPoseOfToolFrame(tool0));
        QCOMPARE(r.status, ReachStatus::Singular);
    }

    void outOfLimitPoseIsJointLimits() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const ReachEvaluator eval(model, solver);
        // A2 = 50° is beyond its +35° limit and every other solution is too.
        const RigidTransform tool0 = forwardKinematics(model, degrees(0, 50, 0, 0, 60, 0));
        QCOMPARE(eval.evaluate(planning::viewpointPoseOfToolFrame(tool0)).status,
                 ReachStatus::JointLimits);
    }

    void rollChoiceMatters() {
        // With A4 and A6 held to ±10° (and A2, A3 near the pose, which rules out the other arm
        // configurations), a pose needing A6 = 175° is reachable only turned by 180°.
        RobotModel model = loadShipped("kuka-kr16-2");
        const double d = M_PI / 180;
        const double limits[6][2] = {{-185, 185}, {-90, -70},  {90, 110},
                                     {-10, 10},   {-130, 130}, {-10, 10}};
        for (std::size_t i = 0; i < 6; ++i) {
            model.joints[i].limits.lower = limits[i][0] * d;
            model.joints[i].limits.upper = limits[i][1] * d;
        }
        const OpwSolver solver(model);
        const RigidTransform tool0 = forwardKinematics(model, degrees(10, -80, 100, 0, 40, 175));
        ReachOptions options;
        const ReachEvaluator withRoll(model, solver, options);
        const ViewpointReach r = withRoll.evaluate(planning::viewpointPoseOfToolFrame(tool0));
        QCOMPARE(r.status, ReachStatus::Reachable);
        QCOMPARE(r.rollDeg, 180.0);
        options.allowRoll180 = false;
        const ReachEvaluator withoutRoll(model, solver, options);
        QCOMPARE(withoutRoll.evaluate(planning::viewpointPoseOfToolFrame(tool0)).status,
                 ReachStatus::JointLimits);
    }

    // The viewpoint's freedom (SPEC §10): a pose just out of the joint limits as planned becomes
    // reachable with a stand-off or a tilt tolerance, and the answer says which offset it used.
    void standoffToleranceReachesAPoseJustOutOfLimits() {
        const RobotModel model = tightKr16();
        const OpwSolver solver(model);
        const RigidTransform reachable = forwardKinematics(model, kTightPose);
        // As planned, the camera stands 60 mm nearer the surface than the arm can put it.
        PoseOffset needed;
        needed.standoffMm = 60.0;
        const auto planned =
            planning::viewpointPoseOfToolFrame(reachable * needed.frame(0.0).inverse());
        ReachOptions options;
        options.limitMarginDeg = 0.0;
        const ReachEvaluator strict(model, solver, options);
        const ViewpointReach nominal = strict.evaluate(planned);
        QCOMPARE(nominal.status, ReachStatus::JointLimits);
        QVERIFY(!nominal.offset.any());

        options.tolerance.standoffMm = 60.0;
        const ReachEvaluator free(model, solver, options);
        const ViewpointReach r = free.evaluate(planned);
        QCOMPARE(r.status, ReachStatus::Reachable);
        // Half the tolerance (30 mm) is not enough: the whole ring's +60 mm is the one.
        QCOMPARE(r.offset.standoffMm, 60.0);
        QCOMPARE(r.offset.rollDeg, 0.0);
        QCOMPARE(r.offset.tiltDeg, 0.0);
        QVERIFY(positionError(r.tool, reachable) < 1e-6);
        // The camera is 60 mm farther back along the same optical axis.
        const RigidTransform p = planning::toolFrame(planned);
        QVERIFY(std::abs((r.tool.translation - p.translation).dot(-p.rotation.col(2)) - 60.0) <
                1e-6);
        QVERIFY(planning::angleBetweenDeg(r.tool.rotation.col(2), p.rotation.col(2)) < 1e-6);

        // The depth band bounds the stand-off: ±20 mm cannot make up 60 mm.
        options.depthBandMm = 20.0;
        const ReachEvaluator banded(model, solver, options);
        QCOMPARE(banded.evaluate(planned).status, ReachStatus::JointLimits);
        QCOMPARE(banded.offsetRings().back().back().standoffMm, 20.0);
    }

    void tiltToleranceTurnsAboutTheSurfacePoint() {
        const RobotModel model = tightKr16();
        const OpwSolver solver(model);
        const RigidTransform reachable = forwardKinematics(model, kTightPose);
        // As planned, the axis is tilted 10° (azimuth 60°, one of the six sampled) from what the
        // arm can do, about the surface point 300 mm ahead.
        PoseOffset needed;
        needed.tiltDeg = 10.0;
        needed.tiltAzimuthDeg = 60.0;
        const auto planned =
            planning::viewpointPoseOfToolFrame(reachable * needed.frame(300.0).inverse());
        ReachOptions options;
        options.limitMarginDeg = 0.0;
        QCOMPARE(ReachEvaluator(model, solver, options).evaluate(planned).status,
                 ReachStatus::JointLimits);
        options.tolerance.tiltDeg = 10.0;
        options.pivotMm = 300.0;
        const ReachEvaluator free(model, solver, options);
        const ViewpointReach r = free.evaluate(planned);
        QCOMPARE(r.status, ReachStatus::Reachable);
        QCOMPARE(r.offset.tiltDeg, 10.0);
        QCOMPARE(r.offset.tiltAzimuthDeg, 60.0);
        QCOMPARE(r.offset.standoffMm, 0.0);
        QVERIFY(positionError(r.tool, reachable) < 1e-6);
        const RigidTransform p = planning::toolFrame(planned);
        QVERIFY(std::abs(planning::angleBetweenDeg(r.tool.rotation.col(2), p.rotation.col(2)) -
                         10.0) < 1e-6);
        // Still looking at the same surface point, from the same distance.
        const Vec3 target = p.apply(Vec3(0, 0, 300));
        QVERIFY((r.tool.apply(Vec3(0, 0, 300)) - target).norm() < 1e-6);
    }

    // With the freedom off, and for every viewpoint reachable as planned, the answers are the
    // ones without it: the freedom is tried only after the planned pose and its 180° roll fail.
    void toleranceChangesNothingThatIsReachableAsPlanned() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const auto vps = sphereViewpoints(Vec3(900, 0, 400), 300, 400, Vec3(1, 0, -1).normalized(),
                                          std::cos(80 * M_PI / 180));
        ReachOptions options;
        const auto plain = ReachEvaluator(model, solver, options).evaluateAll(vps);
        QVERIFY(ReachEvaluator(model, solver, options).offsetRings().empty());
        options.tolerance = {5.0, 5.0, 30.0};
        options.pivotMm = 300.0;
        const ReachEvaluator free(model, solver, options);
        QCOMPARE(free.offsetRings().size(), std::size_t(2));
        QCOMPARE(free.offsetRings()[0].size(), std::size_t(3 * 7 * 3 - 1));
        int planned = 0, gained = 0;
        for (std::size_t k = 0; k < vps.size(); ++k) {
            // Unseeded, so each answer depends on its viewpoint alone.
            const ViewpointReach a = ReachEvaluator(model, solver).evaluate(vps[k]);
            const ViewpointReach b = free.evaluate(vps[k]);
            QVERIFY(!a.offset.any());
            QCOMPARE(plain[k].status, a.status);
            if (a.reachable()) {
                ++planned;
                QVERIFY(!b.offset.any());
                QCOMPARE(b.joints, a.joints);
                QCOMPARE(b.quality.score, a.quality.score);
            } else if (b.reachable()) {
                ++gained;
                QVERIFY(b.offset.any());
            } else {
                QCOMPARE(b.status, a.status);
            }
        }
        QVERIFY(planned > 0);
        qInfo("%d reachable as planned, %d more with the freedom", planned, gained);
    }

    // Viewpoints made reachable from a known base: the search finds a base reaching them.
    void basePlacementFindsAKnownGoodBase() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const RigidTransform known = frame(1600, -700, 0, 40, 0, 0);
        ReachOptions atKnown;
        atKnown.base = known;
        const ReachEvaluator knownEval(model, solver, atKnown);
        std::mt19937_64 rng(5);
        std::vector<planning::ViewpointPose> vps;
        const JointVector nominal = degrees(20, -60, 80, 0, 50, 0);
        while (vps.size() < 80) {
            JointVector q = nominal;
            for (double& v : q)
                v += std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
            const auto v = planning::viewpointPoseOfToolFrame(known * forwardKinematics(model, q));
            if (knownEval.evaluate(v).reachable())
                vps.push_back(v);
        }
        const ReachEvaluator eval(model, solver); // its base is ignored by the search
        QCOMPARE(evaluatePlacement(eval, vps, 1600, -700, 40, 0).reachable, 80);
        PlacementOptions options;
        options.xMin = 0;
        options.xMax = 3000;
        options.yMin = -2000;
        options.yMax = 500;
        options.step = 250;
        options.yawStepDeg = 30;
        const PlacementResult result = placeBase(eval, vps, options);
        QVERIFY2(result.best.reachable >= 76, qPrintable(QString("%1 of 80 at (%2, %3, %4°)")
                                                             .arg(result.best.reachable)
                                                             .arg(result.best.x)
                                                             .arg(result.best.y)
                                                             .arg(result.best.yawDeg)));
        QVERIFY(result.evaluated > static_cast<int>(result.map.size()));
        QCOMPARE(evaluatePlacement(eval, vps, result.best.x, result.best.y, result.best.yawDeg, 0)
                     .reachable,
                 result.best.reachable);
    }
};

QTEST_APPLESS_MAIN(TestReachability)
#include "test_reachability.moc"
