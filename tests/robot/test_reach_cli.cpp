// `geocover-cli robots` and `geocover-cli reach` end to end: a plan with viewpoints inside and
// outside a KR 16-2's reach, the JSON the issue names, and the error paths.

#include "document/document.h"
#include "document/plan_json.h"
#include "planning/robot_frames.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace geocover;

namespace {

struct Run {
    int status = -1;
    QByteArray out, err;
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

Run cli(const QStringList& args) {
    QProcess p;
    p.setProgram(QStringLiteral(GEOCOVER_BIN_DIR "/geocover-cli"));
    p.setArguments(args);
    p.start();
    Run r;
    if (!p.waitForFinished(120000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.status = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// One node looking down at (x, y, z) from 300 mm above: camera at z + 300, axis −Z.
planning::Node nodeAt(double x, double y, double z, int i) {
    planning::Node n;
    n.index = {i, 0};
    n.position = geometry::Vec3(x, y, z);
    n.viewpoint = planning::viewpointAt(n.position, geometry::Vec3::UnitZ(),
                                        geometry::Vec3::UnitX(), geometry::Vec3::UnitY(), 300.0);
    return n;
}

/// Three viewpoints 1.0–1.2 m ahead of a KR 16-2 at the origin, looking down.
document::SavedSet nearSet() {
    document::SavedSet set;
    set.name = QStringLiteral("near");
    auto nodes = std::make_shared<document::SetNodes>();
    for (int k = 0; k < 3; ++k)
        nodes->nodes.push_back(nodeAt(1000 + 100 * k, 0, 0, k));
    set.nodes = std::move(nodes);
    return set;
}

} // namespace

class TestReachCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void robotsListsModelsAndSolvers() {
        const Run r = cli({"robots"});
        QCOMPARE(r.status, 0);
        const QJsonArray robots = r.json().value("robots").toArray();
        QCOMPARE(robots.size(), 4);
        for (const auto& v : robots) {
            const QJsonObject robot = v.toObject();
            QCOMPARE(robot.value("joints").toArray().size(), 6);
            QCOMPARE(robot.value("solvers").toObject().value("kdl").toString(), QString("ok"));
            const bool ur = robot.value("id").toString() == QLatin1String("ur10");
            QCOMPARE(robot.value("solvers").toObject().value("opw").toString() == "ok", !ur);
        }
        QCOMPARE(r.json().value("solvers").toArray().size(), 2);
    }

    // Set 0: three points 1 m in front of the robot (reachable); set 1: one 5 m away (not).
    void reachWritesTheIssuesJson() {
        document::Plan plan;
        document::ViewpointSet near, far;
        near.name = "near";
        for (int k = 0; k < 3; ++k)
            near.nodes.push_back(nodeAt(1000 + 100 * k, 0, 0, k));
        far.name = "far";
        far.nodes.push_back(nodeAt(5000, 0, 0, 7));
        plan.sets = {near, far};
        const QString planFile = m_dir.filePath("plan.json");
        document::writePlanFile(plan, planFile);
        const QString out = m_dir.filePath("reach.json");
        const Run r = cli(
            {"reach", planFile, "--robot", "kuka-kr16-2", "--tool", "0,0,100,0,0,0", "-o", out});
        QVERIFY2(r.status == 0, r.err.constData());
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(json.value("solver").toString(), QString("opw"));
        const QJsonArray vps = json.value("viewpoints").toArray();
        QCOMPARE(vps.size(), 4);
        for (int k = 0; k < 3; ++k) {
            const QJsonObject v = vps[k].toObject();
            QCOMPARE(v.value("set").toInt(), 0);
            QCOMPARE(v.value("i").toInt(), k);
            QCOMPARE(v.value("reachable").toBool(), true);
            QCOMPARE(v.value("reason").toString(), QString("reachable"));
            QCOMPARE(v.value("joints_deg").toArray().size(), 6);
            QVERIFY(v.value("config").toObject().contains("kuka"));
            // The camera reached is where the plan put it, looking down.
            const QJsonObject pose = v.value("tool_pose").toObject();
            const QJsonArray p = pose.value("position_mm").toArray();
            QVERIFY(std::abs(p[0].toDouble() - (1000 + 100 * k)) < 1e-6);
            QVERIFY(std::abs(p[2].toDouble() - 300) < 1e-6);
            QVERIFY(std::abs(pose.value("rotation").toArray()[2].toArray()[2].toDouble() + 1) <
                    1e-9);
        }
        const QJsonObject farResult = vps[3].toObject();
        QCOMPARE(farResult.value("set").toInt(), 1);
        QCOMPARE(farResult.value("i").toInt(), 7);
        QCOMPARE(farResult.value("reachable").toBool(), false);
        QCOMPARE(farResult.value("reason").toString(), QString("out_of_reach"));
        QVERIFY(farResult.value("joints_deg").isNull());
        const QJsonObject summary = json.value("summary").toObject();
        QCOMPARE(summary.value("reachable").toInt(), 3);
        QCOMPARE(summary.value("total").toInt(), 4);
        QCOMPARE(summary.value("out_of_reach").toInt(), 1);

        // The UR10 goes to KDL by itself; --place finds a base that reaches at least the three
        // near points (no base reaches all four: they span 4 m, the arm 1.77 m).
        const Run ur = cli({"reach", planFile, "--robot", "ur10"});
        QVERIFY2(ur.status == 0, ur.err.constData());
        QCOMPARE(ur.json().value("solver").toString(), QString("kdl"));
        const Run placed = cli({"reach", planFile, "--robot", "kuka-kr16-2", "--place"});
        QVERIFY2(placed.status == 0, placed.err.constData());
        QVERIFY(placed.json().value("placement").toObject().value("reachable").toInt() >= 3);
        QCOMPARE(placed.json().value("placement").toObject().value("z").toDouble(), 0.0);
        // With --place-z the base's height is searched too and reported, within the range.
        const Run raised = cli(
            {"reach", planFile, "--robot", "kuka-kr16-2", "--place", "--place-z", "-200:400:200"});
        QVERIFY2(raised.status == 0, raised.err.constData());
        const QJsonObject at = raised.json().value("placement").toObject();
        QVERIFY(at.value("reachable").toInt() >= 3);
        QVERIFY(at.value("z").toDouble() >= -200.0 && at.value("z").toDouble() <= 400.0);
        QCOMPARE(raised.json().value("base").toObject().value("z").toDouble(),
                 at.value("z").toDouble());
    }

    // Viewpoints looking down along a line out of the KR 16-2's reach: with a tilt and a
    // stand-off tolerance some that are not reachable as planned become reachable, and the JSON
    // says how (the camera still looks at its node, tilted and moved back by what it reports);
    // those reachable as planned answer exactly as without the freedom.
    void toleranceReachesMoreAndReportsTheOffset() {
        document::Plan plan;
        document::ViewpointSet line;
        line.name = "line";
        for (int k = 0; k < 120; ++k)
            line.nodes.push_back(nodeAt(1400 + 5 * k, 0, 0, k));
        plan.sets = {line};
        const QString planFile = m_dir.filePath("line.json");
        document::writePlanFile(plan, planFile);
        const Run plain = cli({"reach", planFile, "--robot", "kuka-kr16-2"});
        QVERIFY2(plain.status == 0, plain.err.constData());
        const Run free = cli({"reach", planFile, "--robot", "kuka-kr16-2", "--tilt-tol", "10",
                              "--standoff-tol", "60"});
        QVERIFY2(free.status == 0, free.err.constData());
        const QJsonObject tolerance = free.json().value("tolerance").toObject();
        QCOMPARE(tolerance.value("tilt_deg").toDouble(), 10.0);
        QCOMPARE(tolerance.value("standoff_mm").toDouble(), 60.0);
        QCOMPARE(tolerance.value("depth_band_mm").toDouble(), 75.0); // 300 mm · 0.25
        const QJsonArray a = plain.json().value("viewpoints").toArray();
        const QJsonArray b = free.json().value("viewpoints").toArray();
        QCOMPARE(b.size(), a.size());
        int gained = 0;
        for (int k = 0; k < a.size(); ++k) {
            const QJsonObject va = a[k].toObject(), vb = b[k].toObject();
            if (va.value("reachable").toBool()) {
                QCOMPARE(vb.value("joints_deg"), va.value("joints_deg"));
                QCOMPARE(vb.value("offset"), va.value("offset"));
                continue;
            }
            if (!vb.value("reachable").toBool())
                continue;
            ++gained;
            const QJsonObject offset = vb.value("offset").toObject();
            const double tilt = offset.value("tilt_deg").toDouble();
            const double back = offset.value("standoff_mm").toDouble();
            QVERIFY(tilt != 0.0 || back != 0.0);
            QVERIFY(tilt <= 10.0 && std::abs(back) <= 60.0);
            const QJsonObject pose = vb.value("tool_pose").toObject();
            const QJsonArray p = pose.value("position_mm").toArray();
            const geometry::Vec3 camera(p[0].toDouble(), p[1].toDouble(), p[2].toDouble());
            const QJsonArray rows = pose.value("rotation").toArray();
            const geometry::Vec3 axis(rows[0].toArray()[2].toDouble(),
                                      rows[1].toArray()[2].toDouble(),
                                      rows[2].toArray()[2].toDouble());
            const geometry::Vec3 node(1400 + 5 * k, 0, 0);
            // 300 + stand-off from its node, looking at it, the axis tilted from straight down.
            QVERIFY((camera + (300 + back) * axis - node).norm() < 1e-6);
            QVERIFY(std::abs(planning::angleBetweenDeg(axis, -geometry::Vec3::UnitZ()) - tilt) <
                    1e-6);
        }
        QVERIFY(gained > 0);
        const int before = plain.json().value("summary").toObject().value("reachable").toInt();
        const QJsonObject summary = free.json().value("summary").toObject();
        QCOMPARE(summary.value("reachable").toInt(), before + gained);
        QCOMPARE(tolerance.value("offset_viewpoints").toInt(), gained);

        const Run bad = cli({"reach", planFile, "--robot", "kuka-kr16-2", "--tilt-tol", "80"});
        QCOMPARE(bad.status, 2);
        QVERIFY(bad.err.contains("--tilt-tol"));
    }

    void badInputIsOneLineAndStatus2() {
        const QString planFile = m_dir.filePath("plan.json");
        const QString broken = m_dir.filePath("broken.urdf");
        QFile f(broken);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("<robot name='x'><link name='base_link'/>");
        f.close();
        for (const QStringList& args :
             {QStringList{"reach", planFile, "--robot-file", broken},
              QStringList{"reach", planFile, "--robot", "no-such-robot"},
              QStringList{"reach", planFile, "--robot", "ur10", "--solver", "opw"},
              QStringList{"reach", planFile, "--robot", "ur10", "--base", "1,2,3"},
              QStringList{"reach", planFile, "--robot", "ur10", "--place", "--place-z", "0:100"},
              QStringList{"reach", planFile, "--robot", "ur10", "--place", "--place-z",
                          "400:0:100"}}) {
            const Run r = cli(args);
            QCOMPARE(r.status, 2);
            QCOMPARE(r.err.trimmed().count('\n'), 0);
        }
        QCOMPARE(cli({"reach", planFile}).status, 1); // neither --robot nor --robot-file
    }

    // A project saved with a robot cell (the Robot dock's): `reach` takes the cell when no robot
    // is named, gives what the same cell spelled out as options gives, and an option given still
    // overrides its part of the cell.
    void reachTakesTheProjectsOwnCell() {
        document::Document d;
        d.addSet(nearSet());
        document::RobotCell cell;
        cell.robotId = QStringLiteral("kuka-kr16-2");
        cell.base = {-200.0, 50.0, 0.0, 10.0, 0.0, 0.0};
        cell.mount = {0.0, 0.0, 100.0, 0.0, 0.0, 0.0};
        cell.limitMarginDeg = 2.0;
        d.setCell(cell);
        const QString project = m_dir.filePath("cell.cppproj");
        d.save(project);

        const Run own = cli({"reach", project});
        QVERIFY2(own.status == 0, own.err.constData());
        const Run spelled =
            cli({"reach", project, "--robot", "kuka-kr16-2", "--base", "-200,50,0,10,0,0", "--tool",
                 "0,0,100,0,0,0", "--limit-margin", "2"});
        QVERIFY2(spelled.status == 0, spelled.err.constData());
        QCOMPARE(own.json().value("summary").toObject().value("reachable").toInt(), 3);
        QCOMPARE(own.json().value("viewpoints"), spelled.json().value("viewpoints"));
        QCOMPARE(own.json().value("base"), spelled.json().value("base"));

        // --base moves the cell's robot 10 m away: nothing is reachable any more.
        const Run moved = cli({"reach", project, "--base", "10000,0,0,0,0,0"});
        QVERIFY2(moved.status == 0, moved.err.constData());
        QCOMPARE(moved.json().value("summary").toObject().value("reachable").toInt(), 0);
        QCOMPARE(moved.json().value("robot"), own.json().value("robot"));
    }

    // reach --place on a project searches as the cell says (grid step, yaw range, heights), as
    // Place Robot Automatically does; an option given overrides its part.
    void reachPlaceSearchesAsTheProjectsCellSays() {
        document::Document d;
        d.addSet(nearSet());
        document::RobotCell cell;
        cell.robotId = QStringLiteral("kuka-kr16-2");
        cell.placementStepMm = 400.0;
        cell.placementYawMinDeg = 170.0;
        cell.placementYawMaxDeg = 190.0;
        cell.placementYawStepDeg = 10.0;
        cell.placementZMinMm = 0.0;
        cell.placementZMaxMm = 400.0;
        cell.placementZStepMm = 400.0;
        d.setCell(cell);
        const QString project = m_dir.filePath("placed-cell.cppproj");
        d.save(project);

        const Run own = cli({"reach", project, "--place"});
        QVERIFY2(own.status == 0, own.err.constData());
        const QJsonObject placed = own.json().value("placement").toObject();
        QCOMPARE(placed.value("reachable").toInt(), 3);
        const double yaw = placed.value("yaw_deg").toDouble();
        QVERIFY2(yaw >= 170.0 - 1e-9 && yaw <= 190.0 + 1e-9, qPrintable(QString::number(yaw)));
        const double z = placed.value("z").toDouble();
        QVERIFY2(z >= 0.0 && z <= 400.0, qPrintable(QString::number(z)));
        // The cell's own yaw step spelled out searches the same; a coarser grid searches less.
        const Run spelled = cli({"reach", project, "--place", "--place-yaw-step", "10"});
        QVERIFY2(spelled.status == 0, spelled.err.constData());
        const int ownCandidates = placed.value("candidates").toInt();
        const int finerCandidates =
            spelled.json().value("placement").toObject().value("candidates").toInt();
        QVERIFY2(ownCandidates > 0 && finerCandidates == ownCandidates,
                 qPrintable(QStringLiteral("%1 %2").arg(ownCandidates).arg(finerCandidates)));
        const Run coarse = cli({"reach", project, "--place", "--place-step", "800"});
        QVERIFY2(coarse.status == 0, coarse.err.constData());
        QVERIFY(coarse.json().value("placement").toObject().value("candidates").toInt() <
                ownCandidates);
    }
};

QTEST_GUILESS_MAIN(TestReachCli)
#include "test_reach_cli.moc"
