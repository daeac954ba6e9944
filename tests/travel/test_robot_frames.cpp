// Robot frames: the tool frame convention of docs/design.md, ZYX Euler angles, scalar-first
// quaternions and 5-axis rotary kinematics, against values worked out by hand.

#include "geometry/error.h"
#include "planning/robot_frames.h"

#include <QTest>
#include <cmath>
#include <numbers>

using namespace geocover;
using namespace geocover::planning;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Mat3 rz(double deg) {
    return Eigen::AngleAxisd(deg * kDeg, Vec3::UnitZ()).toRotationMatrix();
}
Mat3 ry(double deg) {
    return Eigen::AngleAxisd(deg * kDeg, Vec3::UnitY()).toRotationMatrix();
}
Mat3 rx(double deg) {
    return Eigen::AngleAxisd(deg * kDeg, Vec3::UnitX()).toRotationMatrix();
}

/// Deterministic rotations spread over SO(3).
std::vector<Mat3> sampleRotations() {
    std::vector<Mat3> out;
    for (int k = 0; k < 400; ++k) {
        const Vec3 axis(std::sin(k * 1.3), std::cos(k * 0.7), std::sin(k * 2.9 + 1.0));
        out.push_back(
            Eigen::AngleAxisd(std::fmod(k * 0.173, 2 * std::numbers::pi) - std::numbers::pi,
                              axis.normalized())
                .toRotationMatrix());
    }
    out.push_back(ry(90.0) * rx(30.0)); // gimbal lock, both signs
    out.push_back(rz(40.0) * ry(-90.0));
    return out;
}

} // namespace

class TestRobotFrames : public QObject {
    Q_OBJECT

private slots:
    void toolFrameFollowsSpec() {
        // Looking straight down at a flat panel: Z = −n = −Z, X = t = X, Y = Z × X = −Y.
        const ViewpointPose down =
            viewpointAt(Vec3(1, 2, 3), Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY(), 300.0);
        const Mat3 r = toolRotation(down);
        QVERIFY((r.col(0) - Vec3::UnitX()).norm() < 1e-15);
        QVERIFY((r.col(1) + Vec3::UnitY()).norm() < 1e-15);
        QVERIFY((r.col(2) + Vec3::UnitZ()).norm() < 1e-15);
        QVERIFY((toolFrame(down).translation - Vec3(1, 2, 303)).norm() < 1e-12);
        // KUKA writes this as A 0, B 0, C 180.
        const EulerZyx e = eulerZyxFromRotation(r);
        QVERIFY(std::abs(e.a) < 1e-9 && std::abs(e.b) < 1e-9 && std::abs(e.c - 180.0) < 1e-9);
        // ABB as [0, 1, 0, 0] (180° about X).
        const Quaternion q = quaternionFromRotation(r);
        QVERIFY(std::abs(q.w) < 1e-12 && std::abs(q.x - 1.0) < 1e-12);
    }

    void viewpointPoseOfToolFrameInvertsToolFrame() {
        // An oblique viewpoint with a right-handed (t, b, n): the round trip gives it back.
        const Vec3 n = Vec3(0.3, -0.2, 1.0).normalized();
        const Vec3 t = (Vec3::UnitX() - n.x() * n).normalized();
        const ViewpointPose planned = viewpointAt(Vec3(10, -20, 5), n, t, n.cross(t), 250.0);
        const ViewpointPose back = viewpointPoseOfToolFrame(toolFrame(planned));
        QVERIFY((back.position - planned.position).norm() < 1e-12);
        QVERIFY((back.axis - planned.axis).norm() < 1e-12);
        QVERIFY((back.right - planned.right).norm() < 1e-12);
        QVERIFY((back.up - planned.up).norm() < 1e-12);
        // Image up is −Y of the tool frame, not +Y: looking down, up is the world's +Y.
        const ViewpointPose down = viewpointPoseOfToolFrame(toolFrame(
            viewpointAt(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY(), 100.0)));
        QVERIFY((down.up - Vec3::UnitY()).norm() < 1e-15);
    }

    void eulerZyxMatchesTheDefinition() {
        const EulerZyx e{30.0, -20.0, 75.0};
        const Mat3 expected = rz(30.0) * ry(-20.0) * rx(75.0);
        QVERIFY((rotationFromEulerZyx(e) - expected).norm() < 1e-14);
        const EulerZyx back = eulerZyxFromRotation(expected);
        QVERIFY(std::abs(back.a - 30.0) < 1e-9);
        QVERIFY(std::abs(back.b + 20.0) < 1e-9);
        QVERIFY(std::abs(back.c - 75.0) < 1e-9);
    }

    void eulerZyxRoundTrips() {
        for (const Mat3& r : sampleRotations()) {
            const EulerZyx e = eulerZyxFromRotation(r);
            QVERIFY(e.b >= -90.0 - 1e-9 && e.b <= 90.0 + 1e-9);
            QVERIFY(e.a > -180.0 - 1e-9 && e.a <= 180.0 + 1e-9);
            QVERIFY(e.c > -180.0 - 1e-9 && e.c <= 180.0 + 1e-9);
            QVERIFY2(rotationAngleDeg(rotationFromEulerZyx(e), r) < 1e-6,
                     qPrintable(QString("A %1 B %2 C %3").arg(e.a).arg(e.b).arg(e.c)));
        }
    }

    void quaternionsAreScalarFirstAndNormalised() {
        const Quaternion q = quaternionFromRotation(rz(90.0));
        QVERIFY(std::abs(q.w - std::sqrt(0.5)) < 1e-12);
        QVERIFY(std::abs(q.z - std::sqrt(0.5)) < 1e-12);
        QVERIFY(std::abs(q.x) < 1e-12 && std::abs(q.y) < 1e-12);
        for (const Mat3& r : sampleRotations()) {
            const Quaternion p = quaternionFromRotation(r);
            QVERIFY(std::abs(p.w * p.w + p.x * p.x + p.y * p.y + p.z * p.z - 1.0) < 1e-12);
            QVERIFY(p.w >= 0.0);
            QVERIFY(rotationAngleDeg(rotationFromQuaternion(p), r) < 1e-9);
        }
        // Not normalised on input: still the rotation.
        QVERIFY(rotationAngleDeg(rotationFromQuaternion({2.0, 0.0, 0.0, 2.0}), rz(90.0)) < 1e-9);
        QVERIFY_THROWS_EXCEPTION(InputError, rotationFromQuaternion({0, 0, 0, 0}));
    }

    void framesCompose() {
        const RigidTransform wobj = frameFromXyzAbc(Vec3(1000, 200, 50), {90.0, 0.0, 0.0});
        QVERIFY((wobj.apply(Vec3(10, 0, 0)) - Vec3(1000, 210, 50)).norm() < 1e-12);
        const RigidTransform round = wobj.inverse() * wobj;
        QVERIFY((round.rotation - Mat3::Identity()).norm() < 1e-14);
        QVERIFY(round.translation.norm() < 1e-12);
        QVERIFY(std::abs(angleBetweenDeg(Vec3::UnitX(), Vec3(1, 1, 0)) - 45.0) < 1e-12);
        QVERIFY(std::abs(rotationAngleDeg(rz(10.0), rz(10.01)) - 0.01) < 1e-9);
    }

    void rotaryForwardMatchesHandFormulas() {
        const RotaryAngles a{30.0, 60.0};
        const double s30 = 0.5, c30 = std::sqrt(3.0) / 2, s60 = c30, c60 = 0.5;
        struct Case {
            RotaryLayout layout;
            Vec3 k;
        } cases[] = {
            {RotaryLayout::AcHead, Vec3(s60 * s30, -c60 * s30, c30)},
            {RotaryLayout::BcHead, Vec3(s30 * c60, s30 * s60, c30)},
            {RotaryLayout::AcTable, Vec3(s30 * s60, s30 * c60, c30)},
            {RotaryLayout::BcTable, Vec3(-s30 * c60, s30 * s60, c30)},
        };
        for (const Case& c : cases)
            QVERIFY((rotaryToolDirection(c.layout, a) - c.k).norm() < 1e-12);
        // A table carries the workpiece: the tool direction is brought onto the machine Z.
        for (RotaryLayout layout : {RotaryLayout::AcTable, RotaryLayout::BcTable}) {
            const Vec3 k = rotaryToolDirection(layout, a);
            QVERIFY((rotaryMachinePosition(layout, a, k) - Vec3::UnitZ()).norm() < 1e-12);
        }
        QVERIFY(
            (rotaryMachinePosition(RotaryLayout::AcHead, a, Vec3(1, 2, 3)) - Vec3(1, 2, 3)).norm() <
            1e-15);
    }

    void rotaryInverseRoundTrips() {
        const RotaryLimits limits;
        for (RotaryLayout layout : {RotaryLayout::AcHead, RotaryLayout::BcHead,
                                    RotaryLayout::AcTable, RotaryLayout::BcTable}) {
            for (int k = 0; k < 200; ++k) {
                const Vec3 dir =
                    Vec3(std::sin(k * 0.9), std::cos(k * 1.7), 0.2 + std::abs(std::sin(k * 0.3)))
                        .normalized();
                const auto angles = solveRotary(layout, dir, RotaryAngles{}, limits);
                QVERIFY(angles.has_value());
                QVERIFY(angleBetweenDeg(rotaryToolDirection(layout, *angles), dir) < 1e-9);
            }
        }
    }

    void cIsUnwoundAcrossTheHalfTurn() {
        // A tool tilted 45° going round and round: C keeps counting past ±180° instead of
        // jumping a whole turn back, and it never moves more than the step.
        RotaryAngles previous{45.0, 0.0};
        const RotaryLimits endless;
        for (int step = 1; step <= 30; ++step) {
            const double az = step * 25.0 * kDeg;
            const Vec3 k = Vec3(std::sin(az) * std::sin(45 * kDeg),
                                -std::cos(az) * std::sin(45 * kDeg), std::cos(45 * kDeg));
            const auto a = solveRotary(RotaryLayout::AcHead, k, previous, endless);
            QVERIFY(a.has_value());
            QVERIFY(std::abs(a->cDeg - previous.cDeg - 25.0) < 1e-9);
            previous = *a;
        }
        QVERIFY(std::abs(previous.cDeg - 750.0) < 1e-9);
        QVERIFY(std::abs(unwindNear(-170.0, 175.0) - 190.0) < 1e-12);
    }

    void cLimitForcesTheOtherWinding() {
        RotaryLimits limits;
        limits.cLimitDeg = 200.0;
        limits.tiltMinDeg = 0.0; // one tilt sign only: no (−θ, C + 180°) way out
        const Vec3 k = rotaryToolDirection(RotaryLayout::AcHead, {30.0, -150.0});
        const auto a = solveRotary(RotaryLayout::AcHead, k, RotaryAngles{30.0, 190.0}, limits);
        QVERIFY(a.has_value());
        QVERIFY(std::abs(a->cDeg - (-150.0)) < 1e-9); // 210 would be nearer but beyond ±200
        limits.tiltMinDeg = -120.0;
        const auto flipped =
            solveRotary(RotaryLayout::AcHead, k, RotaryAngles{30.0, 190.0}, limits);
        QVERIFY(flipped.has_value());
        QVERIFY(std::abs(flipped->tiltDeg + 30.0) < 1e-9); // −θ with C = 30 moves C less
        QVERIFY(std::abs(flipped->cDeg - 30.0) < 1e-9);
    }

    void tiltLimitsAreRespected() {
        RotaryLimits limits;
        limits.tiltMinDeg = -30.0;
        limits.tiltMaxDeg = 30.0;
        const Vec3 steep = rotaryToolDirection(RotaryLayout::BcTable, {60.0, 10.0});
        QVERIFY(!solveRotary(RotaryLayout::BcTable, steep, {}, limits).has_value());
        const auto pole = solveRotary(RotaryLayout::BcTable, Vec3::UnitZ(), {0.0, 77.0}, limits);
        QVERIFY(pole.has_value());
        QVERIFY(std::abs(pole->cDeg - 77.0) < 1e-12); // C stays where it was at the pole
    }
};

QTEST_GUILESS_MAIN(TestRobotFrames)
#include "test_robot_frames.moc"
