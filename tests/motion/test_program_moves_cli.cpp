// The programs `export --robot` writes are the programs `simulate` timed and checked (issue 16):
// read back move by move, the KRL and RAPID files have simulate's moves (PTP home, then each
// leg's retract, PTP or via and PTP, approach), in the same order, of the same kind (LIN along
// the optical axis, PTP otherwise), each target decoding (S/T, E6AXIS, confdata, jointtarget)
// to the joints simulate's segment ends at; a move over a fin goes through a via point, and the
// programs have it where simulate does, with its joints.

#include "motion/controller_config.h"
#include "program_text.h"
#include "robot/opw_solver.h"
#include "support/cli_runner.h"
#include "support/plate_plan.h"

#include <QFile>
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

    /// `export` of the travel path `path` with kuka-krl to STEM.src, axis_targets `axis`.
    static CliRun exportKrl(const QString& path, const char* axis, const QString& stem,
                            const QStringList& cell) {
        return runCli(QStringList{"export", path, "--post", "kuka-krl", "--param",
                                  QString("axis_targets=") + axis, "-o", stem + ".src"} +
                      cell);
    }

    /// The RAPID module's motions: MoveJ/MoveL/MoveAbsJ lines, their targets decoded.
    static std::vector<Motion> rapidMotions(const QString& mod, const robot::RobotModel& model,
                                            const robot::KinematicsSolver& solver) {
        const QStringList lines = QString::fromLatin1(readFile(mod)).split('\n');
        const planning::RigidTransform tool =
            rapidPose(numbers(lineStarting(lines, "LOCAL PERS tooldata tCamera")), 0);
        const planning::RigidTransform wobj = rapidPose(
            numbers(lineStarting(lines, "LOCAL PERS wobjdata wPanel").section("\"\"", 1)), 0);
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
                if (v.size() != std::size_t(3 + 4 + 4 + 6))
                    throw std::runtime_error("a robtarget of 17 numbers expected");
                const std::array<int, 4> conf{static_cast<int>(v[7]), static_cast<int>(v[8]),
                                              static_cast<int>(v[9]), static_cast<int>(v[10])};
                motion.q = motion::decodeAbbConfdata(model, solver,
                                                     wobj * rapidPose(v, 0) * tool.inverse(), conf);
            }
            program.push_back(motion);
        }
        return program;
    }

    /// The via move's place among simulate's motions (home first, then the segments), or 0
    /// when there is none (or more than one); its lift in `liftMm`.
    static std::size_t viaMotion(const QJsonObject& sim, double& liftMm) {
        std::size_t via = 0, at = 1, count = 0;
        for (const auto& move : sim.value("moves").toArray()) {
            const QJsonObject m = move.toObject();
            for (const auto& segment : m.value("segments").toArray()) {
                if (segment.toObject().value("kind").toString() == "via") {
                    via = at;
                    liftMm = m.value("via_lift_mm").toDouble();
                    ++count;
                }
                ++at;
            }
        }
        return count == 1 ? via : 0;
    }

    /// `lines` has "via point L mm over the panel" as a comment (after `commentMark`) just
    /// before a motion starting with one of `motions`.
    static bool viaCommentBefore(const QStringList& lines, double liftMm,
                                 const QString& commentMark, const QStringList& motions) {
        const QString comment =
            commentMark + QStringLiteral("via point %1 mm over the panel").arg(liftMm, 0, 'f', 0);
        for (qsizetype c = 0; c + 1 < lines.size(); ++c)
            if (lines[c].trimmed() == comment)
                for (const QString& motion : motions)
                    if (lines[c + 1].trimmed().startsWith(motion))
                        return true;
        return false;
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
            const CliRun r = exportKrl(m_path, axis, stem, cell);
            QVERIFY2(r.status == 0, r.err.constData());
            const std::vector<Motion> program = krlMotions(stem, model, solver);
            // home, 3 × (PTP to the approach start, LIN approach), 3 retracts, home.
            QCOMPARE(program.size(), std::size_t(1 + 3 * 2 + 3 + 1));
            compareMoveByMove(program, sim);
            if (QTest::currentTestFailed())
                return;
        }
    }

    void viaPointIsInTheProgram() {
        // Two viewpoints 600 mm up either side of a fin 800 mm high (tests/motion's fin()): the
        // direct PTP between them hits it, so the simulation goes through a via point. Each
        // program has the via move where simulate's segments have it, with its joints, after a
        // comment naming its lift.
        const QString fin = m_dir.filePath("fin.stl");
        QFile f(fin);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("solid fin\nfacet normal 0 1 0\nouter loop\nvertex 700 0 0\nvertex 1300 0 0\n"
                "vertex 1300 0 800\nendloop\nendfacet\nfacet normal 0 1 0\nouter loop\n"
                "vertex 700 0 0\nvertex 1300 0 800\nvertex 700 0 800\nendloop\nendfacet\n"
                "endsolid fin\n");
        f.close();
        std::vector<planning::Node> nodes;
        for (const double y : {-300.0, 300.0}) {
            planning::Node n;
            n.index = {static_cast<int>(nodes.size()), 0};
            n.position = geometry::Vec3(1000, y, 300);
            n.viewpoint =
                planning::viewpointAt(n.position, geometry::Vec3::UnitZ(), geometry::Vec3::UnitY(),
                                      -geometry::Vec3::UnitX(), 300.0);
            nodes.push_back(n);
        }
        document::Plan plan;
        plan.sets = {document::ViewpointSet{}};
        plan.sets[0].name = "s";
        plan.sets[0].nodes = nodes;
        plan.meshFile = "fin.stl";
        const QString planFile = m_dir.filePath("fin.plan.json");
        document::writePlanFile(plan, planFile);
        const QString path = m_dir.filePath("fin.path.json");
        QCOMPARE(runCli({"travel", planFile, "-o", path}).status, 0);
        const QStringList cell{"--robot", "kuka-kr16-2",   "--base",  "0,0,0,0,0,0",
                               "--tool",  "0,0,150,0,0,0", "--floor", "-50"};
        const QString simFile = m_dir.filePath("fin.sim.json");
        const CliRun s = runCli(QStringList{"simulate", path} + cell + QStringList{"-o", simFile});
        QVERIFY2(s.status == 0, s.err.constData());
        const QJsonObject sim = readJson(simFile);
        QCOMPARE(sim.value("collisions").toInt(), 0);
        double lift = 0.0;
        const std::size_t via = viaMotion(sim, lift);
        QVERIFY2(via > 0, "the direct move over the fin must need one via point");
        QVERIFY(lift >= 100.0);
        const QJsonArray viaJoints = simulatedMotions(sim)[via].second;

        const robot::RobotModel model =
            robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/kuka-kr16-2.urdf");
        const robot::OpwSolver solver(model);
        for (const char* axis : {"false", "true"}) {
            const QString stem = m_dir.filePath(QString("FIN_") + axis);
            const CliRun r = exportKrl(path, axis, stem, cell);
            QVERIFY2(r.status == 0, r.err.constData());
            const std::vector<Motion> program = krlMotions(stem, model, solver);
            compareMoveByMove(program, sim);
            if (QTest::currentTestFailed())
                return;
            QCOMPARE(program[via].kind, QString("PTP"));
            QVERIFY(largestJointDifferenceDeg(*program[via].q, viaJoints) < 0.01);
            const QStringList src = QString::fromLatin1(readFile(stem + ".src")).split("\r\n");
            QVERIFY(viaCommentBefore(src, lift, "; ", {"PTP XP"}));
        }

        // The IRB 4600 in the same place needs its via point too; the RAPID program has it.
        const QStringList abb{"--robot", "abb-irb4600-60-205", "--base",  "0,0,0,0,0,0",
                              "--tool",  "0,0,150,0,0,0",      "--floor", "-50"};
        const CliRun a = runCli(QStringList{"simulate", path} + abb + QStringList{"-o", simFile});
        QVERIFY2(a.status == 0, a.err.constData());
        const QJsonObject abbSim = readJson(simFile);
        QCOMPARE(abbSim.value("collisions").toInt(), 0);
        const std::size_t abbVia = viaMotion(abbSim, lift);
        QVERIFY2(abbVia > 0, "the IRB 4600's direct move over the fin must need one via point");
        const QString mod = m_dir.filePath("fin.mod");
        const CliRun r =
            runCli(QStringList{"export", path, "--post", "abb-rapid", "-o", mod} + abb);
        QVERIFY2(r.status == 0, r.err.constData());
        const robot::RobotModel irb =
            robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/abb-irb4600-60-205.urdf");
        const robot::OpwSolver irbSolver(irb);
        const std::vector<Motion> program = rapidMotions(mod, irb, irbSolver);
        compareMoveByMove(program, abbSim);
        if (QTest::currentTestFailed())
            return;
        QVERIFY(largestJointDifferenceDeg(*program[abbVia].q,
                                          simulatedMotions(abbSim)[abbVia].second) < 0.01);
        // A PTP (a joint target when it lies at a quadrant boundary: looking straight down).
        QVERIFY(viaCommentBefore(QString::fromLatin1(readFile(mod)).split('\n'), lift, "! ",
                                 {"MoveJ p", "MoveAbsJ j"}));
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
        // The controller keeps to the configuration given.
        QVERIFY(lines.contains("        ConfJ \\On;"));
        QVERIFY(lines.contains("        ConfL \\On;"));
        const robot::RobotModel model =
            robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/abb-irb4600-60-205.urdf");
        const robot::OpwSolver solver(model);
        compareMoveByMove(rapidMotions(mod, model, solver), sim);
    }
};

QTEST_GUILESS_MAIN(TestProgramMovesCli)
#include "test_program_moves_cli.moc"
