// `geocover-cli simulate` end to end: a KR 16-2 over a plate with three viewpoints, the JSON
// the issue names (cycle time, collisions, flips, clearances, moves), a viewpoint pushed into the
// plate caught, a travel path's settings taken, and the error paths.

#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/path_json.h"
#include "document/plan_json.h"
#include "geometry/panel_mesh.h"
#include "planning/viewpoint.h"
#include "support/cli_runner.h"
#include "support/library_robots.h"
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

    /// The plate, three viewpoints the KR 16-2 at 0, 0, −400 reaches, that cell and a travel
    /// path through them planned under the identity placement (recorded, as Plan Path does).
    void makeProject(document::Document& d, testing::LibraryRobots& robots,
                     const planning::MoveSettings& moves) {
        d.setRobotProvider(&robots);
        const QString plate = m_dir.filePath("plate.stl");
        d.importPanel(std::make_shared<const geometry::PanelMesh>(testing::plateMesh()), plate,
                      "mm", {});
        document::SavedSet set;
        set.name = "s";
        auto nodes = std::make_shared<document::SetNodes>();
        for (int k = 0; k < 3; ++k)
            nodes->nodes.push_back(plateNode(900 + 100 * k, 50 * k, k));
        set.nodes = std::move(nodes);
        d.addSet(set);
        document::RobotCell cell;
        cell.robotId = "kuka-kr16-2";
        cell.base = {0.0, 0.0, -400.0, 0.0, 0.0, 0.0};
        cell.mount = {0.0, 0.0, 150.0, 0.0, 0.0, 0.0};
        d.setCell(cell);
        document::TravelResult travel;
        travel.planner = "boustrophedon";
        travel.setNames = document::setNames(d.plan());
        travel.path = planning::buildTravelPath(document::travelStops(d.plan()), moves);
        travel.placement = d.placement();
        document::TravelSettings settings = d.travelSettings();
        settings.result = document::travelToJson(travel);
        d.setTravelSettings(settings);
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

    void projectSimulatesAsTheWorkstationDoes() {
        // One dwell: the travel path's (3.5 s here, not the default 2 s) in the Document's
        // simulation, in `simulate P.cppproj` and in the exported program's header.
        testing::LibraryRobots robots;
        document::Document d;
        planning::MoveSettings moves;
        moves.dwellS = 3.5;
        moves.clearanceMm = 40.0;
        moves.approachSpeedMmS = 20.0; // and its LIN speed, not the default 50 mm/s
        makeProject(d, robots, moves);
        d.requestSimulation();
        QVERIFY(d.waitForSimulation(120000) && d.simulation());
        const double documentCycle = d.simulation()->result.cycleTimeS;
        QCOMPARE(d.simulation()->settings.dwellS, 3.5);
        QCOMPARE(d.simulation()->settings.approachSpeedMmS, 20.0);
        const QString project = m_dir.filePath("dwell.cppproj");
        d.save(project);

        const QString out = m_dir.filePath("dwell.sim.json");
        const Run r = cli({"simulate", project, "--robot", "kuka-kr16-2", "--base",
                           "0,0,-400,0,0,0", "--tool", "0,0,150,0,0,0", "-o", out});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject json = readJson(out);
        QCOMPARE(json.value("settings").toObject().value("dwell_s").toDouble(), 3.5);
        QCOMPARE(json.value("settings").toObject().value("approach_mm").toDouble(), 40.0);
        QCOMPARE(json.value("settings").toObject().value("approach_speed_mm_s").toDouble(), 20.0);
        QCOMPARE_LE(std::abs(json.value("cycle_time_s").toDouble() - documentCycle), 1e-9);
        // Each LIN (retract, approach: 40 mm at 20 mm/s, 500 mm/s²) is the trapezoid
        // d/v + v/a = 2.04 s, unless the joints need longer.
        int lins = 0;
        for (const QJsonValue& move : json.value("moves").toArray())
            for (const QJsonValue& segment : move.toObject().value("segments").toArray())
                if (segment.toObject().value("kind").toString() == QLatin1String("approach")) {
                    QCOMPARE_GE(segment.toObject().value("time_s").toDouble(), 2.04 - 1e-9);
                    ++lins;
                }
        QCOMPARE(lins, 3);

        // export --robot holds the same dwell: the header's cycle, WAIT SEC 3.5; a post dwell_s
        // that would differ from the simulated one is refused.
        const QString src = m_dir.filePath("dwell.src");
        const Run e = cli({"export", project, "--post", "kuka-krl", "-o", src});
        QVERIFY2(e.status == 0, e.err.constData());
        const double exported = e.json().value("robot").toObject().value("cycle_time_s").toDouble();
        QVERIFY2(std::abs(exported - documentCycle) <= 1e-9,
                 qPrintable(QString("%1 vs %2: %3")
                                .arg(exported)
                                .arg(documentCycle)
                                .arg(QString::fromUtf8(e.out))));
        QCOMPARE(testing::readFile(src).count("WAIT SEC 3.500"), 3);
        const Run clash = cli({"export", project, "--post", "kuka-krl", "--param", "dwell_s=1",
                               "-o", m_dir.filePath("clash.src")});
        QCOMPARE(clash.status, 2);
        QVERIFY2(clash.err.contains("dwell_s"), clash.err.constData());
        // The program's LIN moves go at the path's 20 mm/s ($VEL.CP in m/s); another LIN speed
        // from the post would not be what was timed.
        QVERIFY(testing::readFile(src).contains("$VEL.CP=0.0200"));
        const Run linClash = cli({"export", project, "--post", "kuka-krl", "--param",
                                  "approach_speed_mm_s=30", "-o", m_dir.filePath("clash2.src")});
        QCOMPARE(linClash.status, 2);
        QVERIFY2(linClash.err.contains("approach_speed_mm_s"), linClash.err.constData());
    }

    // The cell's simulation settings (the workstation's Simulation Settings) are what simulate
    // and export --robot take on the project: the same cycle as the workstation, the settings in
    // the JSON; each option given overrides its part; a saved home outside the limits is one
    // message naming the project's cell.
    void projectsSimulationSettingsAreTheDefaults() {
        testing::LibraryRobots robots;
        document::Document d;
        makeProject(d, robots, planning::MoveSettings{});
        document::RobotCell cell = *d.cell();
        document::CellSimulationSettings& s = cell.simulation;
        s.speedFactor = 0.5;
        s.triggerS = 0.4;
        s.marginMm = 5.0;
        s.watchMm = 50.0;
        s.cameraBoxMm = {60.0, 70.0, 80.0};
        s.homeDeg = std::array<double, 6>{0.0, -80.0, 80.0, 0.0, 40.0, 0.0};
        s.flipPenaltyS = 100.0;
        d.setCell(cell);
        d.requestSimulation();
        QVERIFY(d.waitForSimulation(120000) && d.simulation());
        const double documentCycle = d.simulation()->result.cycleTimeS;
        const QString project = m_dir.filePath("settings.cppproj");
        d.save(project);

        const QString out = m_dir.filePath("settings.sim.json");
        const Run r = cli({"simulate", project, "-o", out});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject json = readJson(out);
        const QJsonObject settings = json.value("settings").toObject();
        QCOMPARE(settings.value("margin_mm").toDouble(), 5.0);
        QCOMPARE(settings.value("watch_mm").toDouble(), 50.0);
        QCOMPARE(settings.value("trigger_s").toDouble(), 0.4);
        QCOMPARE(settings.value("flip_penalty_s").toDouble(), 100.0);
        QCOMPARE(settings.value("camera_box_mm").toArray().at(2).toDouble(), 80.0);
        QCOMPARE_LE(std::abs(settings.value("home_deg").toArray().at(1).toDouble() + 80.0), 1e-9);
        QCOMPARE_LE(std::abs(json.value("cycle_time_s").toDouble() - documentCycle), 1e-9);
        const Run e = cli({"export", project, "--post", "kuka-krl", "-o",
                           m_dir.filePath("settings.src")});
        QVERIFY2(e.status == 0, e.err.constData());
        QCOMPARE_LE(
            std::abs(e.json().value("robot").toObject().value("cycle_time_s").toDouble() -
                     documentCycle),
            1e-9);

        // Options given override their part: full speed and the CLI's trigger are faster.
        const Run fast = cli({"simulate", project, "--speed", "1", "--trigger", "0.1"});
        QVERIFY2(fast.status == 0, fast.err.constData());
        QCOMPARE(fast.json().value("settings").toObject().value("trigger_s").toDouble(), 0.1);
        QCOMPARE(fast.json().value("settings").toObject().value("margin_mm").toDouble(), 5.0);
        QVERIFY(fast.json().value("cycle_time_s").toDouble() < documentCycle - 3 * 0.3);

        // A saved home outside A5's ±130° (a file edited by hand): one line naming it.
        QJsonObject file = readJson(project);
        QJsonObject savedCell = file["cell"].toObject();
        QJsonObject simulation = savedCell["simulation"].toObject();
        simulation["home_deg"] = QJsonArray{0, -80, 80, 0, 170, 0};
        savedCell["simulation"] = simulation;
        file["cell"] = savedCell;
        const QString bent = m_dir.filePath("bent-home.cppproj");
        QFile f(bent);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(file).toJson());
        f.close();
        const Run refused = cli({"simulate", bent});
        QCOMPARE(refused.status, 2);
        QVERIFY2(refused.err.contains("project's robot cell: the home pose"),
                 refused.err.constData());
        QCOMPARE(refused.err.trimmed().count('\n'), 0);
    }

    void staleProjectPathIsRefusedUntilReplanned() {
        // The panel moved 60 mm after the path was planned: the saved viewpoints moved with it
        // in the world, the stored path did not. simulate and export refuse it in one message
        // naming what changed and what to do; --replan plans it afresh for the run.
        testing::LibraryRobots robots;
        document::Document d;
        makeProject(d, robots, planning::MoveSettings{});
        Eigen::Matrix4d moved = Eigen::Matrix4d::Identity();
        moved(0, 3) = 60.0;
        d.setPlacement(moved);
        const QString project = m_dir.filePath("stale.cppproj");
        d.save(project);

        const Run sim = cli({"simulate", project});
        QCOMPARE(sim.status, 2);
        const QString message = QString::fromUtf8(sim.err).trimmed();
        QVERIFY2(!message.contains('\n'), qPrintable(message));
        for (const char* part : {"out of date", "panel placement changed", "Plan Path", "--replan"})
            QVERIFY2(message.contains(QLatin1String(part)), qPrintable(message));
        const Run exp =
            cli({"export", project, "--post", "kuka-krl", "-o", m_dir.filePath("STALE.src")});
        QCOMPARE(exp.status, 2);
        QVERIFY2(exp.err.contains("panel placement changed"), exp.err.constData());
        QVERIFY(!QFile::exists(m_dir.filePath("STALE.src")));

        // Re-planned for the run: the viewpoints where the panel now puts them (60 mm on).
        const Run again = cli({"simulate", project, "--replan"});
        QVERIFY2(again.status == 0, again.err.constData());
        const QJsonObject json = again.json();
        QCOMPARE(json.value("viewpoints").toInt(), 3);
        QCOMPARE(json.value("unreachable").toInt(), 0);
        const Run out = cli({"export", project, "--post", "kuka-krl", "--replan", "-o",
                             m_dir.filePath("REPLANNED.src")});
        QVERIFY2(out.status == 0, out.err.constData());
        QVERIFY(QFile::exists(m_dir.filePath("REPLANNED.src")));
        // The project itself still holds the stale path.
        const Run still = cli({"simulate", project});
        QCOMPARE(still.status, 2);
        // --replan is for projects.
        const QString plan = writePlan({plateNode(1000, 0, 0)}, "replan.json");
        const Run bad = cli({"simulate", plan, "--robot", "kuka-kr16-2", "--replan"});
        QCOMPARE(bad.status, 1);
        QVERIFY2(bad.err.contains("--replan needs a project"), bad.err.constData());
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
