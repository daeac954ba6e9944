// Arm configurations: the controllers' names for known poses (robots.md §7) and, for poses with
// all eight OPW solutions, eight distinct configurations, so a configuration decodes back to
// exactly one solution.

#include "robot/arm_configuration.h"
#include "robot/opw_solver.h"
#include "robot_test_support.h"

#include <QTest>
#include <set>
#include <tuple>

using namespace geocover;
using namespace geocover::robot;
using namespace geocover::robot::testing;

class TestArmConfiguration : public QObject {
    Q_OBJECT

private slots:
    void kukaHome() {
        // HOME {A1 0, A2 -90, A3 90, A4 0, A5 0, A6 0}: S 'B010' (elbow up), T 'B000010' (A2 < 0).
        const RobotModel kr16 = loadShipped("kuka-kr16-2");
        const ArmConfiguration c = armConfiguration(kr16, degrees(0, -90, 90, 0, 0, 0));
        QCOMPARE(c.kukaStatus, 2);
        QCOMPARE(c.kukaTurn, 2);
        QVERIFY(!c.shoulderBack && !c.elbowDown && !c.wristFlipped);
        // A5 negative sets S bit 2 and T bit 4; A1 negative sets T bit 0.
        const ArmConfiguration f = armConfiguration(kr16, degrees(-10, -90, 90, 0, -30, 0));
        QCOMPARE(f.kukaStatus, 2 | 4);
        QCOMPARE(f.kukaTurn, 1 | 2 | 16);
        QCOMPARE(controllerFamily(kr16), std::string("kuka"));
    }

    void abbConfdata() {
        const RobotModel abb = loadShipped("abb-irb4600-60-205");
        QCOMPARE(armConfiguration(abb, degrees(0, 0, 0, 0, 30, 0)).abbConfdata,
                 (std::array<int, 4>{0, 0, 0, 0}));
        // Quadrants ⌊θ/90°⌋ of axes 1, 4, 6; axis 5 negative adds 1 to cfx.
        QCOMPARE(armConfiguration(abb, degrees(100, 0, 0, -10, -30, 185)).abbConfdata,
                 (std::array<int, 4>{1, -1, 2, 1}));
        QCOMPARE(controllerFamily(abb), std::string("abb"));
    }

    void eightSolutionsEightConfigurations() {
        std::mt19937_64 rng(17);
        for (const char* id : kOpwRobotIds) {
            const RobotModel model = loadShipped(id);
            const OpwSolver solver(model);
            int poses = 0;
            for (int k = 0; k < 2000 && poses < 200; ++k) {
                const auto solutions =
                    solveIk(solver, forwardKinematics(model, randomJoints(model, rng)));
                if (solutions.size() != 8)
                    continue;
                ++poses;
                std::set<std::tuple<bool, bool, bool>> seen;
                for (const JointVector& q : solutions) {
                    const ArmConfiguration c = armConfiguration(model, q);
                    seen.insert({c.shoulderBack, c.elbowDown, c.wristFlipped});
                }
                QCOMPARE(seen.size(), std::size_t{8});
            }
            QVERIFY2(poses >= 50, id);
        }
    }
};

QTEST_APPLESS_MAIN(TestArmConfiguration)
#include "test_arm_configuration.moc"
