// Collision checks (core/motion) against analytic answers: a box link at known distances from a
// plane triangle and the floor, the camera body, contacts with their depth, self-collision.

#include "motion/collision_scene.h"
#include "motion_test_support.h"
#include "planning/robot_frames.h"

#include <QTest>

using namespace geocover;
using namespace geocover::motion;
using namespace geocover::motion::testing;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// A 200 mm box on link 6 at the origin, the base 500 mm above the world origin.
robot::RobotModel boxRobot() {
    return stackedRobot({"", "", "", "", "", boxShape(0.2)});
}

CollisionOptions cell(double baseZ = 500.0) {
    CollisionOptions o;
    o.base.translation = Vec3(0, 0, baseZ);
    o.withCamera = false;
    o.floorZ = 0.0;
    return o;
}

} // namespace

class TestCollision : public QObject {
    Q_OBJECT

private slots:
    void clearanceToAPlane() {
        // Box z 400..600, x −100..100: a plane at z = 700 is 100 away, the floor 400.
        const CollisionScene scene(boxRobot(), planeTriangle(2, 700.0), cell());
        const CollisionReport r = scene.check({});
        QVERIFY(!r.collision);
        QCOMPARE_LE(std::abs(r.minClearanceMm - 100.0), 1e-6);
        QCOMPARE(r.obstacle, Obstacle::Panel);
        QCOMPARE(r.link, std::string("link_6"));
        QCOMPARE_LE(std::abs(r.where.z() - 700.0), 1e-6);
    }

    void turnedBoxReachesNearer() {
        // A wall at x = 300; turning joint 6 by 45° brings the box's edge to 100·√2.
        const CollisionScene scene(boxRobot(), planeTriangle(0, 300.0), cell());
        QCOMPARE_LE(std::abs(scene.check({}).minClearanceMm - 200.0), 1e-6);
        const CollisionReport r = scene.check({0, 0, 0, 0, 0, 45 * kDeg});
        QCOMPARE_LE(std::abs(r.minClearanceMm - (300.0 - 100.0 * std::sqrt(2.0))), 1e-6);
        // The same through joint 1: every link turns with it.
        QCOMPARE_LE(std::abs(scene.check({45 * kDeg, 0, 0, 0, 0, 0}).minClearanceMm -
                             (300.0 - 100.0 * std::sqrt(2.0))),
                    1e-6);
    }

    void withinTheMarginIsACollision() {
        CollisionOptions o = cell();
        o.marginMm = 10.0;
        const CollisionScene near(boxRobot(), planeTriangle(2, 605.0), o);
        const CollisionReport r = near.check({});
        QVERIFY(r.collision);
        QCOMPARE_LE(std::abs(r.minClearanceMm - 5.0), 1e-6);
        QCOMPARE(r.depthMm, 0.0);
        const CollisionScene clear(boxRobot(), planeTriangle(2, 615.0), o);
        QVERIFY(!clear.check({}).collision);
    }

    void penetrationIsCaughtWithItsDepth() {
        // The plane cuts the box 50 mm below its top: the box must move 50 mm down to be free.
        const CollisionScene scene(boxRobot(), planeTriangle(2, 550.0), cell());
        const CollisionReport r = scene.check({});
        QVERIFY(r.collision);
        QCOMPARE(r.obstacle, Obstacle::Panel);
        QCOMPARE(r.minClearanceMm, 0.0);
        QCOMPARE_LE(std::abs(r.depthMm - 50.0), 1.0);
        QCOMPARE_LE(std::abs(r.where.z() - 550.0), 50.0);
    }

    void floorClearanceAndContact() {
        const geometry::TriangleMesh none;
        const CollisionScene high(boxRobot(), none, cell(500.0));
        QCOMPARE_LE(std::abs(high.check({}).minClearanceMm - 400.0), 1e-9);
        QCOMPARE(high.check({}).obstacle, Obstacle::Floor);
        const CollisionScene low(boxRobot(), none, cell(50.0));
        const CollisionReport r = low.check({});
        QVERIFY(r.collision);
        QCOMPARE(r.obstacle, Obstacle::Floor);
        QCOMPARE_LE(std::abs(r.depthMm - 50.0), 1e-9);
        QCOMPARE_LE(std::abs(r.where.z() + 50.0), 1e-9);
        // A box tilted by 90° about x lies the same: the floor sees its lowest corner.
        CollisionOptions tilted = cell(500.0);
        tilted.base.rotation = planning::rotationFromEulerZyx({0, 0, 45});
        const CollisionScene t(boxRobot(), none, tilted);
        QCOMPARE_LE(std::abs(t.check({}).minClearanceMm - (400.0 - 100.0 * (std::sqrt(2.0) - 1))),
                    1e-9);
    }

    void cameraBodyIsChecked() {
        // Camera frame 300 mm out along tool0's z; its body reaches back from z 300 to 150
        // there, so 650..800 in the world: a plane at z = 825 is 25 mm from the camera, 225
        // from the link.
        CollisionOptions o = cell();
        o.withCamera = true;
        o.mount.translation = Vec3(0, 0, 300);
        const CollisionScene scene(boxRobot(), planeTriangle(2, 825.0), o);
        const CollisionReport r = scene.check({});
        QCOMPARE(r.link, std::string("camera"));
        QCOMPARE_LE(std::abs(r.minClearanceMm - 25.0), 1e-6);
        QCOMPARE(scene.shapeCount(), std::size_t(2));
    }

    void selfCollisionOfNonAdjacentLinks() {
        // Link 1's box at x = +500 mm, link 3's at −500 mm: apart at q = 0, overlapping when
        // joint 2 turns link 3 half a turn. Link 5's box overlaps link 1's at q = 0: exempt.
        const robot::RobotModel model = stackedRobot(
            {boxShape(0.2, 0.5), "", boxShape(0.2, -0.5), "", boxShape(0.1, 0.5, 0, 0), ""});
        CollisionOptions o = cell();
        o.withFloor = false;
        const geometry::TriangleMesh none;
        const CollisionScene scene(model, none, o);
        QCOMPARE(scene.exemptPairs().size(), std::size_t(1));
        QCOMPARE(scene.exemptPairs()[0].second, std::string("link_5"));
        QVERIFY(!scene.check({}).collision);
        const CollisionReport r = scene.check({0, 3.0, 0, 0, 0, 0});
        QVERIFY(r.collision);
        QCOMPARE(r.obstacle, Obstacle::Link);
        QCOMPARE(r.link, std::string("link_1"));
        QCOMPARE(r.otherLink, std::string("link_3"));
        // Without self-collision the same pose is free.
        o.selfCollision = false;
        const CollisionScene off(model, none, o);
        QVERIFY(!off.check({0, 3.0, 0, 0, 0, 0}).collision);
    }

    void shippedRobotHomeIsFreeAndAPushedPoseCollides() {
        const robot::RobotModel model =
            robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/kuka-kr16-2.urdf");
        CollisionOptions o;
        o.mount.translation = Vec3(0, 0, 150);
        const robot::JointVector home{0, -90 * kDeg, 90 * kDeg, 0, 45 * kDeg, 0};
        const geometry::TriangleMesh none;
        const CollisionScene free(model, none, o);
        QVERIFY2(!free.check(home).collision, free.check(home).link.c_str());
        // A wall through the camera's position at home: that pose must collide with it.
        const Vec3 camera = (robot::forwardKinematics(model, home) * o.mount).translation;
        const CollisionScene wall(model, planeTriangle(0, camera.x()), o);
        const CollisionReport r = wall.check(home);
        QVERIFY(r.collision);
        QCOMPARE(r.obstacle, Obstacle::Panel);
        QVERIFY(r.depthMm > 0);
    }
};

QTEST_GUILESS_MAIN(TestCollision)
#include "test_collision.moc"
