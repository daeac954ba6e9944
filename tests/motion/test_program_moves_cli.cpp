// The programs `export --robot` writes are the programs `simulate` timed and checked (issue 16):
// read back move by move, the KRL and RAPID files have simulate's moves (PTP home, then each
// leg's retract, PTP or via and PTP, approach), in the same order, of the same kind (LIN along
// the optical axis, PTP otherwise), each target decoding (S/T, E6AXIS, confdata, jointtarget)
// to the joints simulate's segment ends at.

#include "motion/controller_config.h"
#include "program_text.h"
#include "robot/opw_solver.h"
#include "support/cli_runner.h"
#include "support/plate_plan.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <optional>

using namespace geocover;
using namespace geocover::testing::program;
using testing::CliRun;
using testing::readFile;
using testing::readJson;
using testing::runCli;

namespace {

/// One motion of a program: PTP or LIN, and the joints of its target (degrees).
struct Motion {
    QString kind;
    std::optional<robot::JointVector> q;
};

/// simulate's moves as a program runs them: PTP home, then every segment of every move.
std::vector<std::pair<QString, QJsonArray>> simulatedMotions(const QJsonObject& sim) {
    std::vector<std::pair<QString, QJsonArray>> out;
    out.emplace_back("PTP", sim.value("settings").toObject().value("home_deg").toArray());
    for (const auto& move : sim.value("moves").toArray())
        for (const auto& v : move.toObject().value("segments").toArray()) {
            const QJsonObject s = v.toObject();
            const QString kind = s.value("kind").toString();
            const bool lin = kind == "retract" || kind == "approach";
            out.emplace_back(lin ? "LIN" : "PTP", s.value("joints_deg").toArray());
        }
    return out;
}

robot::JointVector radians(const std::vector<double>& deg, std::size_t first, std::size_t step) {
    robot::JointVector q{};
    for (std::size_t i = 0; i < robot::kJointCount; ++i)
        q[i] = deg[first + step * i] * M_PI / 180.0;
    return q;
}

void compareMoveByMove(const std::vector<Motion>& program, const QJsonObject& sim) {
    const auto expected = simulatedMotions(sim);
    QCOMPARE(program.size(), expected.size());
    for (std::size_t k = 0; k < program.size(); ++k) {
        QCOMPARE(program[k].kind, expected[k].first);
        QVERIFY2(program[k].q.has_value(), qPrintable(QString("motion %1 not decoded").arg(k)));
        // Targets are written to 1e-3 mm and 1e-4°: far below the 0.01° asked, while another
        // configuration or turn would differ by tens of degrees or 360°.
        QVERIFY2(largestJointDifferenceDeg(*program[k].q, expected[k].second) < 0.01,
                 qPrintable(QString("motion %1").arg(k)));
    }
}

} // namespace

class TestProgramMovesCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;

    QJsonObject simulate(const QStringList& cell) {
        const QString out = m_dir.filePath("sim.json");
        const CliRun r = runCli(QStringList{"simulate", m_path} + cell + QStringList{"-o", out});
        return r.status == 0 ? readJson(out) : QJsonObject();
    }

    /// The KRL program's motions: PTP/LIN lines of the .src, their targets from the .dat.
    std::vector<Motion> krlMotions(const QString& stem, const robot::RobotModel& model,
                                   const robot::KinematicsSolver& solver) {
        const QStringList src = QString::fromLatin1(readFile(stem + ".src")).split("\r\n");
        const QStringList dat = QString::fromLatin1(readFile(stem + ".dat")).split("\r\n");
        const planning::RigidTransform wobj =
            krlFrame(numbers(lineStarting(dat, "DECL FRAME WOBJ=")));
        const planning::RigidTransform tcp =
            krlFrame(numbers(lineStarting(dat, "DECL FRAME TCP=")));
        static const QRegularExpression move(QStringLiteral("^(PTP|LIN) (XP\\d+)$"));
        static const QRegularExpression st(QStringLiteral(",S (\\d+),T (\\d+)\\}$"));
        std::vector<Motion> out;
        for (const QString& line : src) {
            const auto m = move.match(line);
            if (!m.hasMatch())
                continue;
            Motion motion{m.captured(1), std::nullopt};
            const QString axis = lineStarting(dat, "DECL E6AXIS " + m.captured(2) + "={");
            const QString pos = lineStarting(dat, "DECL E6POS " + m.captured(2) + "={");
            if (!axis.isEmpty()) {
                motion.q = radians(numbers(axis.section('=', 1)), 1, 2); // A1 v1 A2 v2 …
            } else if (const auto c = st.match(pos); c.hasMatch()) {
                const planning::RigidTransform tool0 =
                    wobj * krlFrame(numbers(pos.section('=', 1))) * tcp.inverse();
                motion.q = motion::decodeKukaStatusTurn(model, solver, tool0, c.captured(1).toInt(),
                                                        c.captured(2).toInt());
            }
            out.push_back(motion);
        }
        return out;
    }

private slots:
    void initTestCase() {
        QVERIFY(testing::writePlate(m_dir.filePath("plate.stl")));
        const QString plan = m_dir.filePath("moves.plan.json");
        testing::writePlatePlan({testing::plateNode(900, -100, 0), testing::plateNode(1000, 50, 1),
                                 testing::plateNode(1100, 150, 2)},
                                plan);
        m_path = m_dir.filePath("moves.path.json");
        QCOMPARE(runCli({"travel", plan, "-o", m_path}).status, 0);
    }

    void krlIsSimulatesMoves() {
        const QStringList cell{"--robot", "kuka-kr16-2",  "--base", "100,-50,-400,20,0,0",
                               "--tool",  "0,0,150,0,0,0"};
        const QJsonObject sim = simulate(cell);
        QCOMPARE(sim.value("moves").toArray().size(), 4);
        const robot::RobotModel model =
            robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/kuka-kr16-2.urdf");
        const robot::OpwSolver solver(model);
        for (const char* axis : {"false", "true"}) {
            const QString stem = m_dir.filePath(QString("krl_") + axis);
            const CliRun r =
                runCli(QStringList{"export", m_path, "--post", "kuka-krl", "--param",
                                   QString("axis_targets=") + axis, "-o", stem + ".src"} +
                       cell);
            QVERIFY2(r.status == 0, r.err.constData());
            const std::vector<Motion> program = krlMotions(stem, model, solver);
            // home, 3 × (PTP to the approach start, LIN approach), 3 retracts, home.
            QCOMPARE(program.size(), std::size_t(1 + 3 * 2 + 3 + 1));
            compareMoveByMove(program, sim);
            if (QTest::currentTestFailed())
                return;
        }
    }

    void rapidIsSimulatesMoves() {
        const QStringList cell{"--robot", "abb-irb4600-60-205", "--base", "0,0,-300,0,0,0",
                               "--tool",  "0,0,150,0,0,0"};
        const QJsonObject sim = simulate(cell);
        const QString mod = m_dir.filePath("moves.mod");
        const CliRun r =
            runCli(QStringList{"export", m_path, "--post", "abb-rapid", "-o", mod} + cell);
        QVERIFY2(r.status == 0, r.err.constData());
        const QStringList lines = QString::fromLatin1(readFile(mod)).split('\n');
        const planning::RigidTransform tool =
            rapidPose(numbers(lineStarting(lines, "LOCAL PERS tooldata tCamera")), 0);
        const planning::RigidTransform wobj = rapidPose(
            numbers(lineStarting(lines, "LOCAL PERS wobjdata wPanel").section("\"\"", 1)), 0);
        const robot::RobotModel model =
            robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/abb-irb4600-60-205.urdf");
        const robot::OpwSolver solver(model);
        // The controller keeps to the configuration given.
        QVERIFY(lines.contains("        ConfJ \\On;"));
        QVERIFY(lines.contains("        ConfL \\On;"));
        static const QRegularExpression move(QStringLiteral("^\\s*(MoveAbsJ|MoveJ|MoveL) (\\w+),"));
        std::vector<Motion> program;
        for (const QString& line : lines) {
            const auto m = move.match(line);
            if (!m.hasMatch())
                continue;
            Motion motion{m.captured(1) == "MoveL" ? "LIN" : "PTP", std::nullopt};
            if (m.captured(1) == "MoveAbsJ") {
                const QString decl =
                    lineStarting(lines, "LOCAL CONST jointtarget " + m.captured(2) + " :=");
                motion.q = radians(numbers(decl.section(":=", 1)), 0, 1);
            } else {
                const QString decl =
                    lineStarting(lines, "LOCAL CONST robtarget " + m.captured(2) + " :=");
                const std::vector<double> v = numbers(decl.section(":=", 1));
                QCOMPARE(v.size(), std::size_t(3 + 4 + 4 + 6));
                const std::array<int, 4> conf{static_cast<int>(v[7]), static_cast<int>(v[8]),
                                              static_cast<int>(v[9]), static_cast<int>(v[10])};
                motion.q = motion::decodeAbbConfdata(model, solver,
                                                     wobj * rapidPose(v, 0) * tool.inverse(), conf);
            }
            program.push_back(motion);
        }
        compareMoveByMove(program, sim);
    }
};

QTEST_GUILESS_MAIN(TestProgramMovesCli)
#include "test_program_moves_cli.moc"
