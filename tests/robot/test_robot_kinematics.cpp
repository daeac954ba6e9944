// Robot models and kinematics: forward kinematics against orocos KDL, the reference poses of
// shared/robots/robots.md §6, the OPW parameters derived from the URDFs against the published
// ones, IK round trips of both solvers, and broken URDF files.

#include "geometry/error.h"
#include "planning/robot_frames.h"
#include "robot/kdl_solver.h"
#include "robot/opw_solver.h"
#include "robot/robot_library.h"
#include "robot_test_support.h"

#include <QTest>

using namespace geocover;
using namespace geocover::robot;
using namespace geocover::robot::testing;

namespace {

struct ReferencePose {
    const char* robot;
    JointVector q;
    Vec3 positionMm;
    Mat3 rotation;
};

Mat3 rpyDeg(double r, double p, double y) {
    return planning::rotationFromEulerZyx({y, p, r});
}
Mat3 quat(double w, double x, double y, double z) {
    return planning::rotationFromQuaternion({w, x, y, z});
}

// robots.md §6 (m → mm), printed there to 4 decimals (m) and 2 decimals (deg).
std::vector<ReferencePose> referencePoses() {
    return {
        {"kuka-kr16-2", degrees(0, 0, 0, 0, 0, 0), {1768.0, 0, 640.0}, rpyDeg(0, 90, 0)},
        {"kuka-kr16-2", degrees(0, -90, 90, 0, 0, 0), {1088.0, 0, 1320.0}, rpyDeg(0, 90, 0)},
        {"kuka-kr16-2",
         degrees(10, -80, 100, 20, 30, 40),
         {1077.5, -217.4, 966.1},
         rpyDeg(-139.60, 14.37, -130.93)},
        {"kuka-kr210-r3100-2", degrees(0, 0, 0, 0, 0, 0), {3340.0, 0, 760.0}, rpyDeg(0, 90, 0)},
        {"kuka-kr210-r3100-2", degrees(0, -90, 90, 0, 0, 0), {1990.0, 0, 2110.0}, rpyDeg(0, 90, 0)},
        {"kuka-kr210-r3100-2",
         degrees(10, -80, 100, 20, 30, 40),
         {2055.9, -404.2, 1419.8},
         rpyDeg(-139.60, 14.37, -130.93)},
        {"abb-irb4600-60-205",
         degrees(0, 0, 0, 0, 0, 0),
         {1270.0, 0, 1570.0},
         quat(0.7071, 0, 0.7071, 0)},
        {"abb-irb4600-60-205",
         degrees(0, 0, 0, 0, 30, 0),
         {1251.9, 0, 1502.5},
         quat(0.5, 0, 0.8660, 0)},
        {"abb-irb4600-60-205",
         degrees(10, 20, -30, 40, 50, 60),
         {1462.8, 325.4, 1616.8},
         quat(0.1358, 0.4402, 0.7344, 0.4984)},
        {"ur10", degrees(0, 0, 0, 0, 0, 0), {1184.3, 256.1, 11.6}, rpyDeg(90, 0, 180)},
        {"ur10",
         degrees(10, -80, 100, 20, 30, 40),
         {553.5, 345.1, 416.0},
         rpyDeg(144.53, -66.76, 113.93)},
    };
}

void expectUrdfError(const std::string& xml, const char* expected) {
    try {
        parseRobotModel(xml, "broken.urdf");
        QFAIL("no error");
    } catch (const InputError& e) {
        const std::string message = e.what();
        QVERIFY2(message.rfind("broken.urdf: ", 0) == 0, message.c_str());
        QVERIFY2(message.find(expected) != std::string::npos, message.c_str());
        QVERIFY(message.find('\n') == std::string::npos);
    }
}

const char* const kTwoJointUrdf = R"(<robot name="short">
  <link name="base_link"/><link name="l1"/><link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="0"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="tool0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="0"/></joint>
</robot>)";

} // namespace

class TestRobotKinematics : public QObject {
    Q_OBJECT

private slots:
    void shippedRobotsAreListed() {
        const auto robots = listRobots({GEOCOVER_ROBOTS_DIR});
        QCOMPARE(robots.size(), std::size(kRobotIds));
        for (const char* id : kRobotIds)
            QVERIFY(!findRobot(id, {GEOCOVER_ROBOTS_DIR}).empty());
        QVERIFY_THROWS_EXCEPTION(InputError, findRobot("kr-nonesuch", {GEOCOVER_ROBOTS_DIR}));
    }

    void modelsHaveLimitsAndShapes() {
        for (const char* id : kRobotIds) {
            const RobotModel m = loadShipped(id);
            QCOMPARE(m.name, std::string(id));
            for (const RobotJoint& j : m.joints) {
                QVERIFY(j.limits.lower < j.limits.upper);
                QVERIFY(j.limits.velocity > 0);
            }
            QVERIFY(m.shapes.size() >= 12); // a visual and a collision shape per link
        }
        const RobotModel kr16 = loadShipped("kuka-kr16-2");
        QCOMPARE(kr16.joints[1].limits.upper, 35.0 * M_PI / 180.0);
        QCOMPARE(kr16.joints[5].limits.velocity, 615.0 * M_PI / 180.0);
    }

    // Every robot, 10,000 random joint vectors: GeoCover's FK equals KDL's.
    void forwardKinematicsMatchesKdl() {
        std::mt19937_64 rng(7);
        for (const char* id : kRobotIds) {
            const RobotModel model = loadShipped(id);
            const KdlChain kdl(model);
            double worstP = 0, worstR = 0;
            for (int k = 0; k < 10000; ++k) {
                const JointVector q = randomJoints(model, rng);
                const RigidTransform a = forwardKinematics(model, q);
                const RigidTransform b = kdl.forward(q);
                worstP = std::max(worstP, positionError(a, b));
                worstR = std::max(worstR, rotationError(a, b));
            }
            QVERIFY2(worstP <= 1e-9, qPrintable(QString("%1: %2 mm").arg(id).arg(worstP)));
            QVERIFY2(worstR <= 1e-9, qPrintable(QString("%1: %2").arg(id).arg(worstR)));
        }
    }

    void referencePosesOfTheDataSheet() {
        for (const ReferencePose& ref : referencePoses()) {
            const RigidTransform t = forwardKinematics(loadShipped(ref.robot), ref.q);
            const double dp = (t.translation - ref.positionMm).norm();
            QVERIFY2(dp < 0.1, qPrintable(QString("%1: %2 mm").arg(ref.robot).arg(dp)));
            const double dr = planning::rotationAngleDeg(t.rotation, ref.rotation);
            QVERIFY2(dr < 0.02, qPrintable(QString("%1: %2 deg").arg(ref.robot).arg(dr)));
        }
    }

    void opwParametersAsPublished() {
        constexpr double d = M_PI / 180.0;
        const OpwParameters kr16 = deriveOpwParameters(loadShipped("kuka-kr16-2"));
        const double expectKr16[] = {260, 35, 0, 675, 680, 670, 158};
        const double gotKr16[] = {kr16.a1, kr16.a2, kr16.b, kr16.c1, kr16.c2, kr16.c3, kr16.c4};
        for (int i = 0; i < 7; ++i)
            QVERIFY(std::abs(gotKr16[i] - expectKr16[i]) < 1e-9);
        const JointVector kukaOffsets{0, -90 * d, 0, 0, 0, 0};
        const JointVector kukaSigns{-1, 1, 1, -1, 1, -1};
        for (std::size_t i = 0; i < 6; ++i) {
            QVERIFY(std::abs(wrapAngle(kr16.offsets[i] - kukaOffsets[i])) < 1e-12);
            QCOMPARE(kr16.signs[i], kukaSigns[i]);
        }
        const OpwParameters kr210 = deriveOpwParameters(loadShipped("kuka-kr210-r3100-2"));
        QVERIFY(std::abs(kr210.a2 + 115) < 1e-9 && std::abs(kr210.c3 - 1420) < 1e-9 &&
                std::abs(kr210.c4 - 240) < 1e-9 && std::abs(kr210.a1 - 330) < 1e-9);
        const OpwParameters abb = deriveOpwParameters(loadShipped("abb-irb4600-60-205"));
        const double expectAbb[] = {175, -175, 0, 495, 900, 960, 135};
        const double gotAbb[] = {abb.a1, abb.a2, abb.b, abb.c1, abb.c2, abb.c3, abb.c4};
        for (int i = 0; i < 7; ++i)
            QVERIFY(std::abs(gotAbb[i] - expectAbb[i]) < 1e-9);
        QVERIFY(std::abs(wrapAngle(abb.offsets[2] + 90 * d)) < 1e-12);
        for (std::size_t i = 0; i < 6; ++i)
            QCOMPARE(abb.signs[i], 1.0);
        // The UR10's wrist is offset: no closed form, one clear message.
        try {
            deriveOpwParameters(loadShipped("ur10"));
            QFAIL("the UR10 was taken for an OPW arm");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find("spherical wrist") != std::string::npos);
        }
    }

    // Random in-limit vectors: every OPW solution reproduces the pose; the original is found.
    void opwRoundTrip() {
        std::mt19937_64 rng(11);
        for (const char* id : kOpwRobotIds) {
            const RobotModel model = loadShipped(id);
            const OpwSolver solver(model);
            std::vector<JointVector> solutions;
            for (int k = 0; k < 5000; ++k) {
                const JointVector q = randomJoints(model, rng);
                const RigidTransform pose = forwardKinematics(model, q);
                solutions.clear();
                solver.solve(pose, nullptr, solutions);
                QVERIFY(solutions.size() <= 8);
                bool found = false;
                for (const JointVector& s : solutions) {
                    const RigidTransform back = forwardKinematics(model, s);
                    QVERIFY2(positionError(back, pose) < 1e-6 && rotationError(back, pose) < 1e-9,
                             id);
                    found = found || sameJoints(s, q, 1e-6);
                }
                QVERIFY2(found, id);
            }
        }
    }

    void opwWristSingularity() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const OpwSolver solver(model);
        const JointVector q = degrees(0, -90, 90, 30, 0, 40); // only A4 + A6 is defined
        const RigidTransform pose = forwardKinematics(model, q);
        const auto solutions = solveIk(solver, pose);
        QVERIFY(solutions.size() >= 4);
        for (const JointVector& s : solutions) {
            const RigidTransform back = forwardKinematics(model, s);
            QVERIFY(positionError(back, pose) < 1e-6 && rotationError(back, pose) < 1e-9);
        }
    }

    // KDL on every robot (the UR10's offset wrist included): every solution reproduces the pose;
    // seeded near the original it finds the original, unseeded it finds it from its restarts in
    // most cases.
    void kdlRoundTrip() {
        std::mt19937_64 rng(13);
        for (const char* id : kRobotIds) {
            const RobotModel model = loadShipped(id);
            const KdlSolver solver(model);
            int foundUnseeded = 0;
            constexpr int kTrials = 100;
            for (int k = 0; k < kTrials; ++k) {
                const JointVector q = randomJoints(model, rng, 0.2);
                const RigidTransform pose = forwardKinematics(model, q);
                JointVector seed = q;
                for (double& v : seed)
                    v += 0.05;
                const auto seeded = solveIk(solver, pose, &seed);
                bool found = false;
                for (const JointVector& s : seeded) {
                    const RigidTransform back = forwardKinematics(model, s);
                    QVERIFY(positionError(back, pose) < 1e-6 && rotationError(back, pose) < 1e-9);
                    found = found || sameJoints(s, q, 1e-6);
                }
                QVERIFY2(found, id);
                const auto unseeded = solveIk(solver, pose);
                QVERIFY2(!unseeded.empty(), id);
                for (const JointVector& s : unseeded)
                    if (sameJoints(s, q, 1e-6)) {
                        ++foundUnseeded;
                        break;
                    }
            }
            qInfo("%s: unseeded KDL found the original in %d of %d", id, foundUnseeded, kTrials);
        }
    }

    void brokenUrdfIsOneMessage() {
        expectUrdfError("this is not xml", "not a valid URDF");
        expectUrdfError("<robot name='x'><link name='base_link'/></robot>", "no link 'tool0'");
        expectUrdfError(kTwoJointUrdf, "2 revolute joints, six are needed");
        expectUrdfError("<robot name='x'><link name='base_link'/><link name='tool0'/>"
                        "<joint name='j' type='revolute'><parent link='base_link'/>"
                        "<child link='tool0'/></joint></robot>",
                        "not a valid URDF");
        try {
            loadRobotModel("/nonexistent/robot.urdf");
            QFAIL("no error");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find("cannot read") != std::string::npos);
        }
    }
};

QTEST_APPLESS_MAIN(TestRobotKinematics)
#include "test_robot_kinematics.moc"
