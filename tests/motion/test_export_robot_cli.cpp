// `geocover-cli export --robot` end to end (issue 16): the program a post-processor writes for a
// robot cell carries the solution `simulate` sequenced for the same path and settings. Each
// viewpoint's KRL S/T and RAPID confdata, decoded with the controller's convention from the pose
// as written (work object · target · tool⁻¹), must give back simulate's joints; the header's
// cycle time is simulate's; an unreachable viewpoint refuses the export unless --force; a
// --param that sets what the cell sets is refused.

#include "document/document.h"
#include "document/plan_json.h"
#include "motion/controller_config.h"
#include "planning/robot_frames.h"
#include "planning/viewpoint.h"
#include "program_text.h"
#include "robot/opw_solver.h"
#include "support/cli_runner.h"
#include "support/plate_plan.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace geocover;
using testing::CliRun;
using testing::readFile;
using testing::readJson;
using testing::runCli;
using namespace testing::program;

namespace {

robot::RobotModel load(const char* id) {
    return robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/" + id + ".urdf");
}

} // namespace

class TestExportRobotCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    /// A plan of `nodes` beside the plate, and its travel path (plan order kept by the
    /// boustrophedon planner or not: the tests read the path's own order).
    QString writePath(const std::vector<planning::Node>& nodes, const QString& name) {
        const QString planFile = m_dir.filePath(name + ".plan.json");
        testing::writePlatePlan(nodes, planFile);
        const QString pathFile = m_dir.filePath(name + ".path.json");
        const CliRun r = runCli({"travel", planFile, "-o", pathFile});
        return r.status == 0 ? pathFile : QString();
    }

    /// simulate's answer for the path and cell.
    QJsonObject simulate(const QString& path, const QStringList& cell) {
        const QString out = m_dir.filePath("sim.json");
        const CliRun r = runCli(QStringList{"simulate", path} + cell + QStringList{"-o", out});
        if (r.status != 0)
            qWarning("%s", r.err.constData());
        return r.status == 0 ? readJson(out) : QJsonObject();
    }

    QString m_path;

private slots:
    void initTestCase() {
        QVERIFY(testing::writePlate(m_dir.filePath("plate.stl")));
        m_path = writePath({testing::plateNode(900, -100, 0), testing::plateNode(1000, 50, 1),
                            testing::plateNode(1100, 150, 2), testing::plateNode(950, 200, 3)},
                           "four");
        QVERIFY(!m_path.isEmpty());
    }

    void krlStatusAndTurnAreSimulatesJoints() {
        const QStringList cell{"--robot", "kuka-kr16-2",  "--base", "100,-50,-400,20,0,0",
                               "--tool",  "0,0,150,0,0,0"};
        const QJsonObject sim = simulate(m_path, cell);
        QCOMPARE(sim.value("unreachable").toInt(), 0);
        QCOMPARE(sim.value("collisions").toInt(), 0);
        const QString src = m_dir.filePath("insp.src");
        const CliRun r =
            runCli(QStringList{"export", m_path, "--post", "kuka-krl", "-o", src} + cell);
        QVERIFY2(r.status == 0, r.err.constData());
        QCOMPARE(r.json().value("robot").toObject().value("unreachable").toInt(), 0);

        const QStringList srcLines = QString::fromLatin1(readFile(src)).split("\r\n");
        const QStringList dat =
            QString::fromLatin1(readFile(m_dir.filePath("insp.dat"))).split("\r\n");
        // The cell's frames: the base turned 20° about z, so the work object is not identity.
        const planning::RigidTransform wobj =
            krlFrame(numbers(lineStarting(dat, "DECL FRAME WOBJ=")));
        const planning::RigidTransform tcp =
            krlFrame(numbers(lineStarting(dat, "DECL FRAME TCP=")));
        QCOMPARE_LE(std::abs(tcp.translation.z() - 150.0), 1e-9);
        QCOMPARE_LE(std::abs(wobj.translation.z() - 400.0), 1e-9);

        const robot::RobotModel model = load("kuka-kr16-2");
        const robot::OpwSolver solver(model);
        const QJsonArray results = sim.value("viewpoint_results").toArray();
        const QMap<int, QString> targets =
            viewpointTargets(srcLines, QRegularExpression("^(?:PTP|LIN) (XP\\d+)$"));
        QCOMPARE(targets.size(), 4);
        for (auto it = targets.begin(); it != targets.end(); ++it) {
            const QString decl = lineStarting(dat, "DECL E6POS " + it.value() + "={");
            const QRegularExpression st(QStringLiteral(",S (\\d+),T (\\d+)\\}$"));
            const auto m = st.match(decl);
            QVERIFY2(m.hasMatch(), qPrintable(decl));
            const std::vector<double> v = numbers(decl.section('=', 1));
            const planning::RigidTransform tool0 = wobj * krlFrame(v) * tcp.inverse();
            const auto q = motion::decodeKukaStatusTurn(model, solver, tool0, m.captured(1).toInt(),
                                                        m.captured(2).toInt());
            QVERIFY(q.has_value());
            const QJsonObject expected = results[it.key() - 1].toObject();
            // The frame is written to 1e-3 mm and 1e-4°: the joints agree far below a degree,
            // while another configuration or turn would differ by tens of degrees or 360°.
            QCOMPARE_LE(largestJointDifferenceDeg(*q, expected.value("joints_deg").toArray()),
                        0.01);
        }
        // The header: simulate's cycle time and move count.
        const auto [cycle, moves] = headerCycle(readFile(src));
        QCOMPARE_LE(std::abs(cycle - sim.value("cycle_time_s").toDouble()), 0.005);
        QCOMPARE(moves, sim.value("moves").toArray().size());

        // E6AXIS joint targets (the post's own parameter) are the same joints, written out.
        const QString axis = m_dir.filePath("joints.src");
        QVERIFY(runCli(QStringList{"export", m_path, "--post", "kuka-krl", "--param",
                                   "axis_targets=true", "-o", axis} +
                       cell)
                    .status == 0);
        const QStringList axisDat =
            QString::fromLatin1(readFile(m_dir.filePath("joints.dat"))).split("\r\n");
        const QString first = lineStarting(axisDat, "DECL E6AXIS " + targets.value(1) + "={");
        const std::vector<double> a = numbers(first.section('=', 1));
        QCOMPARE(a.size(), std::size_t(12)); // A1 … A6 and their values
        const QJsonArray j0 = results[0].toObject().value("joints_deg").toArray();
        for (int i = 0; i < 6; ++i)
            QCOMPARE_LE(std::abs(a[static_cast<std::size_t>(2 * i + 1)] - j0[i].toDouble()), 1e-3);
    }

    void rapidConfdataIsSimulatesJoints() {
        const QStringList cell{"--robot", "abb-irb4600-60-205", "--base", "0,0,-300,0,0,0",
                               "--tool",  "0,0,150,0,0,0"};
        const QJsonObject sim = simulate(m_path, cell);
        QCOMPARE(sim.value("unreachable").toInt(), 0);
        const QString mod = m_dir.filePath("insp.mod");
        const CliRun r =
            runCli(QStringList{"export", m_path, "--post", "abb-rapid", "-o", mod} + cell);
        QVERIFY2(r.status == 0, r.err.constData());
        const QByteArray text = readFile(mod);
        const QStringList lines = QString::fromLatin1(text).split('\n');
        const planning::RigidTransform tool =
            rapidPose(numbers(lineStarting(lines, "LOCAL PERS tooldata tCamera")), 0);
        const planning::RigidTransform wobj = rapidPose(
            numbers(lineStarting(lines, "LOCAL PERS wobjdata wPanel").section("\"\"", 1)), 0);
        QCOMPARE_LE(std::abs(tool.translation.z() - 150.0), 1e-9);
        QCOMPARE_LE(std::abs(wobj.translation.z() - 300.0), 1e-9);

        const robot::RobotModel model = load("abb-irb4600-60-205");
        const robot::OpwSolver solver(model);
        const QJsonArray results = sim.value("viewpoint_results").toArray();
        const QMap<int, QString> targets =
            viewpointTargets(lines, QRegularExpression("^\\s*Move[JL] (p\\d+),"));
        QCOMPARE(targets.size(), 4);
        for (auto it = targets.begin(); it != targets.end(); ++it) {
            const QString decl = lineStarting(lines, "LOCAL CONST robtarget " + it.value() + " :=");
            const std::vector<double> v = numbers(decl.section(":=", 1));
            QCOMPARE(v.size(), std::size_t(3 + 4 + 4 + 6));
            const std::array<int, 4> conf{static_cast<int>(v[7]), static_cast<int>(v[8]),
                                          static_cast<int>(v[9]), static_cast<int>(v[10])};
            const planning::RigidTransform tool0 = wobj * rapidPose(v, 0) * tool.inverse();
            const auto q = motion::decodeAbbConfdata(model, solver, tool0, conf);
            QVERIFY(q.has_value());
            QCOMPARE_LE(largestJointDifferenceDeg(
                            *q, results[it.key() - 1].toObject().value("joints_deg").toArray()),
                        0.01);
        }
        const auto [cycle, moves] = headerCycle(text);
        QCOMPARE_LE(std::abs(cycle - sim.value("cycle_time_s").toDouble()), 0.005);
        QCOMPARE(moves, sim.value("moves").toArray().size());
    }

    void unreachableViewpointRefusesUnlessForced() {
        // The fourth viewpoint 3 m out: beyond the KR 16's 1.6 m reach.
        const QString path =
            writePath({testing::plateNode(900, -100, 0), testing::plateNode(1000, 0, 1),
                       testing::plateNode(1100, 100, 2), testing::plateNode(3200, 0, 3)},
                      "far");
        QVERIFY(!path.isEmpty());
        const QStringList cell{"--robot",        "kuka-kr16-2", "--base",
                               "0,0,-400,0,0,0", "--tool",      "0,0,150,0,0,0"};
        const QString src = m_dir.filePath("far.src");
        const CliRun refused =
            runCli(QStringList{"export", path, "--post", "kuka-krl", "-o", src} + cell);
        QCOMPARE(refused.status, 2);
        QCOMPARE(refused.err.trimmed().count('\n'), 0);
        QVERIFY2(refused.err.contains("1 of 4 viewpoints is not reachable"),
                 refused.err.constData());
        QVERIFY2(refused.err.contains("set 0 (i 3, j 0) out_of_reach"), refused.err.constData());
        QVERIFY(refused.err.contains("--force"));
        QVERIFY(!QFile::exists(src));

        const CliRun forced =
            runCli(QStringList{"export", path, "--post", "kuka-krl", "--force", "-o", src} + cell);
        QVERIFY2(forced.status == 0, forced.err.constData());
        QVERIFY(forced.err.contains("--force"));
        QVERIFY(forced.err.contains("out_of_reach"));
        QVERIFY(QFile::exists(src));
        QCOMPARE(forced.json().value("robot").toObject().value("forced").toBool(), true);
        // The program is the simulated one: the unreachable viewpoint is passed over (named in
        // the header), every target carries its configuration: S and T, or its joints for home
        // and a PTP target at a sign boundary (docs/motion.md; the approach starts straight in
        // front of the robot, looking down: A1 = A4 = 0).
        const QStringList dat =
            QString::fromLatin1(readFile(m_dir.filePath("far.dat"))).split("\r\n");
        int withSt = 0, without = 0, axes = 0;
        for (const QString& l : dat) {
            if (l.startsWith("DECL E6POS"))
                (l.contains(",S ") ? withSt : without) += 1;
            axes += l.startsWith("DECL E6AXIS") ? 1 : 0;
        }
        // Approach start, viewpoint and retract of the three, and home twice.
        QCOMPARE(withSt + axes, 3 * 3 + 2);
        QVERIFY(withSt >= 2 * 3); // viewpoints and retracts are LIN: Cartesian
        QCOMPARE(without, 0);
        const QByteArray srcText = readFile(src);
        QVERIFY2(QString::fromLatin1(srcText).contains(
                     QRegularExpression("passed over: no usable solution \\(s \\(i 3, j 0\\)")),
                 srcText.constData());
        QCOMPARE(srcText.count("; viewpoint "), 3 + 1);
    }

    void aProjectsOwnCellIsUsed() {
        document::Document d;
        document::SavedSet set;
        set.name = QStringLiteral("near");
        auto nodes = std::make_shared<document::SetNodes>();
        for (int k = 0; k < 3; ++k)
            nodes->nodes.push_back(testing::plateNode(900 + 100 * k, 0, k));
        set.nodes = std::move(nodes);
        d.addSet(set);
        document::RobotCell cell;
        cell.robotId = QStringLiteral("kuka-kr16-2");
        cell.base = {0.0, 0.0, -400.0, 0.0, 0.0, 0.0};
        cell.mount = {0.0, 0.0, 150.0, 0.0, 0.0, 0.0};
        d.setCell(cell);
        const QString project = m_dir.filePath("cell.cppproj");
        d.save(project);

        // No --robot: the project's cell (its panel given by --mesh: the project has none).
        const QString src = m_dir.filePath("proj.src");
        const CliRun r = runCli({"export", project, "--post", "kuka-krl", "--mesh",
                                 m_dir.filePath("plate.stl"), "-o", src});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject robot = r.json().value("robot").toObject();
        QCOMPARE(robot.value("unreachable").toInt(), 0);
        QCOMPARE(robot.value("tool").toObject().value("z").toDouble(), 150.0);
        const auto [cycle, moves] = headerCycle(readFile(src));
        QCOMPARE_LE(std::abs(cycle - robot.value("cycle_time_s").toDouble()), 0.005);
        QCOMPARE(moves, 4);
        const QByteArray dat = readFile(m_dir.filePath("proj.dat"));
        // Approach, viewpoint and retract of each viewpoint (a PTP target at a sign boundary as
        // joints), and home twice.
        QCOMPARE(dat.count(",S ") + dat.count("DECL E6AXIS"), 9 + 2);
        // --base still overrides the cell's: 10 m away nothing is reachable, so it is refused.
        const CliRun moved =
            runCli({"export", project, "--post", "kuka-krl", "--mesh", m_dir.filePath("plate.stl"),
                    "--base", "10000,0,0,0,0,0", "-o", m_dir.filePath("moved.src")});
        QCOMPARE(moved.status, 2);
        QVERIFY2(moved.err.contains("3 of 3 viewpoints are not reachable"), moved.err.constData());
    }

    void aParamTheCellSetsIsOneMessage() {
        const CliRun r = runCli({"export", m_path, "--post", "kuka-krl", "--robot", "kuka-kr16-2",
                                 "--param", "tool_z=150", "-o", m_dir.filePath("clash.src")});
        QCOMPARE(r.status, 2);
        QCOMPARE(r.err.trimmed().count('\n'), 0);
        QVERIFY2(r.err.contains("tool_z"), r.err.constData());
        QVERIFY(!QFile::exists(m_dir.filePath("clash.src")));
        // Robot options without a robot are a usage error.
        const CliRun noRobot = runCli({"export", m_path, "--post", "kuka-krl", "--base",
                                       "0,0,0,0,0,0", "-o", m_dir.filePath("nr.src")});
        QCOMPARE(noRobot.status, 1);
        QVERIFY(noRobot.err.contains("--base"));
        // Without a robot the program is as before: no configuration, no robot cycle.
        const QString plain = m_dir.filePath("plain.src");
        QVERIFY(runCli({"export", m_path, "--post", "kuka-krl", "-o", plain}).status == 0);
        QCOMPARE(headerCycle(readFile(plain)).second, -1);
        QVERIFY(!readFile(m_dir.filePath("plain.dat")).contains(",S "));
    }
};

QTEST_GUILESS_MAIN(TestExportRobotCli)
#include "test_export_robot_cli.moc"
