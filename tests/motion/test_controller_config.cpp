// Configuration in programs (docs/design.md, "The robot cell"): KUKA S/T and ABB confdata computed
// from a joint solution and decoded back with the controller's convention give back that very
// solution, turns of A4/A6 included, on the shipped KUKA and ABB arms.

#include "motion/controller_config.h"
#include "robot/arm_configuration.h"
#include "robot/opw_solver.h"

#include <QTest>
#include <random>

using namespace geocover;
using namespace geocover::motion;

namespace {

robot::RobotModel load(const char* id) {
    return robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/" + id + ".urdf");
}

/// Random joints 5° inside the limits, away from the wrist singularity (|A5| ≥ 5°).
std::vector<robot::JointVector> samples(const robot::RobotModel& model, int n) {
    std::mt19937_64 rng(16);
    std::vector<robot::JointVector> out;
    const double margin = 5 * M_PI / 180;
    while (static_cast<int>(out.size()) < n) {
        robot::JointVector q;
        for (std::size_t i = 0; i < robot::kJointCount; ++i) {
            const robot::JointLimits& l = model.joints[i].limits;
            q[i] = std::uniform_real_distribution<double>(l.lower + margin, l.upper - margin)(rng);
        }
        if (std::abs(q[4]) > margin)
            out.push_back(q);
    }
    return out;
}

double largestDifference(const robot::JointVector& a, const robot::JointVector& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < robot::kJointCount; ++i)
        d = std::max(d, std::abs(a[i] - b[i])); // no wrapping: the turn must come back too
    return d;
}

} // namespace

class TestControllerConfig : public QObject {
    Q_OBJECT

private slots:
    void kukaStatusAndTurnGiveBackTheSolution_data() {
        QTest::addColumn<QString>("robot");
        QTest::newRow("kr16") << "kuka-kr16-2";
        QTest::newRow("kr210") << "kuka-kr210-r3100-2";
    }
    void kukaStatusAndTurnGiveBackTheSolution() {
        QFETCH(QString, robot);
        const robot::RobotModel model = load(robot.toLatin1().constData());
        const robot::OpwSolver solver(model);
        int checked = 0;
        for (const robot::JointVector& q : samples(model, 300)) {
            const robot::ArmConfiguration c = robot::armConfiguration(model, q);
            const auto back = decodeKukaStatusTurn(
                model, solver, robot::forwardKinematics(model, q), c.kukaStatus, c.kukaTurn);
            QVERIFY(back.has_value());
            QCOMPARE_LE(largestDifference(*back, q), 1e-6);
            ++checked;
        }
        QCOMPARE(checked, 300);
        // A wrong status gives another solution (or none), never this one.
        const robot::JointVector q = samples(model, 1)[0];
        const robot::ArmConfiguration c = robot::armConfiguration(model, q);
        const auto other = decodeKukaStatusTurn(model, solver, robot::forwardKinematics(model, q),
                                                c.kukaStatus ^ 2, c.kukaTurn);
        QVERIFY(!other || largestDifference(*other, q) > 1e-3);
    }

    void abbConfdataGivesBackTheSolution() {
        const robot::RobotModel model = load("abb-irb4600-60-205");
        const robot::OpwSolver solver(model);
        for (const robot::JointVector& q : samples(model, 300)) {
            const robot::ArmConfiguration c = robot::armConfiguration(model, q);
            const auto back =
                decodeAbbConfdata(model, solver, robot::forwardKinematics(model, q), c.abbConfdata);
            QVERIFY(back.has_value());
            QCOMPARE_LE(largestDifference(*back, q), 1e-6);
        }
    }
};

QTEST_GUILESS_MAIN(TestControllerConfig)
#include "test_controller_config.moc"
