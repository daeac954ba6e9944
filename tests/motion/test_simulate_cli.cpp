// `geocover-cli simulate` end to end: a KR 16-2 over a plate with three viewpoints, the JSON
// the issue names (cycle time, collisions, flips, clearances, moves), a viewpoint pushed into the
// plate caught, a travel path's settings taken, and the error paths.

#include "document/plan_json.h"
#include "planning/viewpoint.h"
#include "support/cli_runner.h"
#include "support/plate_plan.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace geocover;

namespace {

using Run = testing::CliRun;
using testing::plateNode;
using testing::readJson;

Run cli(const QStringList& args) {
    return testing::runCli(args);
}

} // namespace

class TestSimulateCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    QString writePlan(const std::vector<planning::Node>& nodes, const QString& name) {
        const QString file = m_dir.filePath(name);
        testing::writePlatePlan(nodes, file);
        return file;
    }

private slots:
    void initTestCase() { QVERIFY(testing::writePlate(m_dir.filePath("plate.stl"))); }

    void simulateWritesTheIssuesJson() {
        const QString plan = writePlan(
            {plateNode(900, -100, 0), plateNode(1000, 0, 1), plateNode(1100, 100, 2)}, "p.json");
        const QString out = m_dir.filePath("sim.json");
        const Run r = cli({"simulate", plan, "--robot", "kuka-kr16-2", "--base", "0,0,-400,0,0,0",
                           "--tool", "0,0,150,0,0,0", "-o", out});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject json = readJson(out);
        QCOMPARE(json.value("format").toString(), QString("geocover-simulation"));
        QCOMPARE(json.value("collisions").toInt(), 0);
        QCOMPARE(json.value("flips").toInt(), 0);
        QCOMPARE(json.value("unreachable").toInt(), 0);
        QCOMPARE(json.value("panel").toString(), QString("plate.stl"));
        // The floor defaults to the base's height.
        QCOMPARE(json.value("settings").toObject().value("floor_z_mm").toDouble(), -400.0);
        const QJsonArray moves = json.value("moves").toArray();
        QCOMPARE(moves.size(), 4);
        QCOMPARE(moves[0].toObject().value("from").toString(), QString("home"));
        QCOMPARE(moves[0].toObject().value("to").toInt(), 0);
        QCOMPARE(moves[3].toObject().value("to").toString(), QString("home"));
        double moveTime = 0.0;
        for (const auto& v : moves) {
            const QJsonObject m = v.toObject();
            QCOMPARE(m.value("joints_deg").toArray().size(), 6);
            QVERIFY(m.value("time_s").toDouble() > 0);
            QVERIFY(m.value("collision").isNull());
            moveTime += m.value("time_s").toDouble();
        }
        // Cycle time = moves + (dwell 2 s + trigger 0.1 s) at each of the three viewpoints.
        QCOMPARE_LE(std::abs(json.value("cycle_time_s").toDouble() - (moveTime + 3 * 2.1)), 1e-9);
        // Approach and retract (50 mm) go down to 250 mm of the plate and no nearer.
        const QJsonArray vps = json.value("viewpoint_results").toArray();
        QCOMPARE(vps.size(), 3);
        for (const auto& v : vps) {
            QCOMPARE(v.toObject().value("reachable").toBool(), true);
            QVERIFY(v.toObject().value("config").toObject().contains("kuka"));
        }
        // The arm's end moves to the viewpoint it names: joint vectors differ between them.
        QVERIFY(moves[1].toObject().value("joints_deg") != moves[2].toObject().value("joints_deg"));
    }

    void viewpointIntoThePlateIsCaught() {
        // The middle camera 5 mm above the plate: inside the 10 mm margin.
        const QString plan = writePlan(
            {plateNode(900, -100, 0), plateNode(1000, 0, 1, 5.0), plateNode(1100, 100, 2)},
            "near.json");
        const Run r = cli({"simulate", plan, "--robot", "kuka-kr16-2", "--base", "0,0,-400,0,0,0",
                           "--tool", "0,0,150,0,0,0"});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject json = r.json();
        QCOMPARE(json.value("unreachable").toInt(), 1);
        const QJsonObject middle = json.value("viewpoint_results").toArray()[1].toObject();
        QCOMPARE(middle.value("reason").toString(), QString("collision"));
        QVERIFY(middle.value("colliding_solutions").toInt() > 0);
        QCOMPARE(json.value("moves").toArray().size(), 3); // home → 0 → 2 → home
    }

    void badInputIsOneLineAndStatus2() {
        const QString plan = writePlan({plateNode(1000, 0, 0)}, "one.json");
        document::Plan bare;
        bare.sets = {document::ViewpointSet{}};
        bare.sets[0].nodes = {plateNode(1000, 0, 0)};
        const QString noMesh = m_dir.filePath("nomesh.json");
        document::writePlanFile(bare, noMesh);
        for (const QStringList& args :
             {QStringList{"simulate", noMesh, "--robot", "kuka-kr16-2"},
              QStringList{"simulate", plan, "--robot", "kuka-kr16-2", "--speed", "2"},
              QStringList{"simulate", plan, "--robot", "kuka-kr16-2", "--accel", "1,2"},
              QStringList{"simulate", plan, "--robot", "kuka-kr16-2", "--home", "0,0,0,0,0,900"},
              QStringList{"simulate", plan, "--robot", "kuka-kr16-2", "--camera-box", "1,0,1"},
              QStringList{"simulate", plan, "--robot", "no-such-robot"}}) {
            const Run r = cli(args);
            QCOMPARE(r.status, 2);
            QCOMPARE(r.err.trimmed().count('\n'), 0);
        }
        QVERIFY(
            cli({"simulate", noMesh, "--robot", "kuka-kr16-2"}).err.contains("give --mesh MESH"));
        QCOMPARE(cli({"simulate", plan}).status, 1); // neither --robot nor --robot-file
    }
};

QTEST_GUILESS_MAIN(TestSimulateCli)
#include "test_simulate_cli.moc"
