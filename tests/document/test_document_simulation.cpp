// The Document's simulation of the travel path (issue 16): the same figures as core/motion's
// simulate() run directly on the same cell, panel and order; the cycle time is the moves plus
// dwell and trigger at each viewpoint; a panel placed through the viewpoints is a collision at
// each; the result is dropped when the cell, the placement, the travel path or a set's nodes
// change (and kept when a set is only renamed); a travel path out of date (the panel moved
// since it was planned) is refused, also after saving and reopening; Cancel; every failure one
// message. The cell's simulation settings are the ones it runs with.
#include "../support/library_robots.h"
#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/path_json.h"
#include "document/travel_staleness.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "robot/opw_solver.h"
#include "robot/robot_library.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>

using namespace geocover;
using namespace geocover::document;

namespace {

constexpr double kDeg = M_PI / 180.0;

using TestRobots = testing::LibraryRobots;

/// The KR 16 with the camera 150 mm ahead of the flange (a zero mount would put the camera
/// body, which reaches back from the lens, inside the wrist).
RobotCell kr16Cell() {
    RobotCell cell;
    cell.robotId = QStringLiteral("kuka-kr16-2");
    cell.mount[2] = 150.0;
    return cell;
}

/// Camera frames the KR 16 reaches at mid-range joints with kr16Cell()'s mount.
std::vector<planning::RigidTransform> reachablePoses(int count) {
    const robot::RobotModel model = robot::loadRobotModel(
        robot::findRobot("kuka-kr16-2", std::vector<std::string>{GEOCOVER_ROBOTS_DIR}));
    std::vector<planning::RigidTransform> poses;
    for (int k = 0; k < count; ++k) {
        const double t = k / std::max(1.0, count - 1.0);
        const robot::JointVector q{(-30.0 + 60.0 * t) * kDeg, -80.0 * kDeg, 80.0 * kDeg,
                                   (10.0 - 20.0 * t) * kDeg,  45.0 * kDeg,  (30.0 * t) * kDeg};
        poses.push_back(robot::forwardKinematics(model, q) * kr16Cell().mountFrame());
    }
    return poses;
}

SavedSet setOf(const std::vector<planning::RigidTransform>& poses, const QString& name) {
    auto nodes = std::make_shared<SetNodes>();
    for (std::size_t k = 0; k < poses.size(); ++k) {
        planning::Node n;
        n.index = {static_cast<int>(k), 0};
        n.position = poses[k].translation + 300.0 * poses[k].rotation.col(2);
        n.viewpoint.position = poses[k].translation;
        n.viewpoint.axis = poses[k].rotation.col(2);
        n.viewpoint.right = poses[k].rotation.col(0);
        n.viewpoint.up = -poses[k].rotation.col(1);
        n.leaf = true;
        nodes->nodes.push_back(n);
    }
    SavedSet set;
    set.name = name;
    set.origin.criterionId = QStringLiteral("direct");
    set.nodes = std::move(nodes);
    set.stats.nodes = poses.size();
    return set;
}

/// A 4 m square plate in the plane z = `z` (panel frame), centred under the robot's reach.
std::shared_ptr<const geometry::PanelMesh> plate(double z) {
    geometry::TriangleMesh m;
    m.positions = {geometry::Vec3(-1000, -2000, z), geometry::Vec3(3000, -2000, z),
                   geometry::Vec3(3000, 2000, z), geometry::Vec3(-1000, 2000, z)};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return std::make_shared<const geometry::PanelMesh>(std::move(m));
}

/// The travel path through every saved viewpoint in plan order, stored in the document.
void planTravel(Document& d) {
    TravelResult travel;
    travel.planner = QStringLiteral("test");
    travel.setNames = setNames(d.plan());
    travel.path = planning::buildTravelPath(travelStops(d.plan()), planning::MoveSettings{});
    TravelSettings settings = d.travelSettings();
    settings.result = travelToJson(travel);
    d.setTravelSettings(settings);
}

/// A document with the KR 16, a plate far below its viewpoints, `count` viewpoints and a path.
void makeCell(Document& d, const TestRobots& robots, int count = 4) {
    d.setRobotProvider(&robots);
    d.importPanel(plate(-2000.0), QStringLiteral("/x/plate.stl"), QStringLiteral("mm"), {});
    d.addSet(setOf(reachablePoses(count), QStringLiteral("near")));
    d.setCell(kr16Cell());
    planTravel(d);
}

bool simulate(Document& d) {
    d.requestSimulation();
    return d.waitForSimulation(120000) && d.simulation() != nullptr;
}

} // namespace

class TestDocumentSimulation : public QObject {
    Q_OBJECT

private slots:
    void sameFiguresAsTheMotionCore() {
        TestRobots robots;
        Document d;
        makeCell(d, robots);
        QSignalSpy finished(&d, &Document::simulationFinished);
        QSignalSpy changed(&d, &Document::simulationChanged);
        d.requestSimulation();
        QVERIFY(d.isSimulationRunning());
        QVERIFY(d.waitForSimulation(120000));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        QCOMPARE(changed.count(), 1);
        const auto sim = d.simulation();
        QVERIFY(sim);
        const motion::SimulationResult& r = sim->result;
        QCOMPARE(sim->stops.size(), std::size_t(4));
        QCOMPARE(r.moves.size(), std::size_t(5)); // home, four viewpoints, home
        QCOMPARE(r.collisions, 0);
        QCOMPARE(sim->unreachable(), 0);
        double moves = 0.0;
        for (const motion::MoveReport& m : r.moves)
            moves += m.timeS;
        QCOMPARE_LE(std::abs(r.cycleTimeS - (moves + 4 * sim->holdS())), 1e-9);
        QCOMPARE(sim->holdS(), 2.0 + 0.1); // the path's dwell and the CLI's trigger

        // The motion core on the same inputs gives the same program.
        const CellRobot robot = robots.load(kr16Cell());
        const motion::CollisionScene scene(*robot.model, d.panelMesh()->mesh(),
                                           simulationCollisionOptions(kr16Cell()));
        const robot::ReachEvaluator evaluator(*robot.model, *robot.solver,
                                              kr16Cell().reachOptions());
        std::vector<planning::ViewpointPose> poses;
        for (const planning::TravelStop& s : sim->stops)
            poses.push_back(s.pose);
        const motion::SimulationResult direct =
            motion::simulate(evaluator, *robot.solver, scene, poses, sim->settings);
        QCOMPARE(direct.cycleTimeS, r.cycleTimeS);
        QCOMPARE(direct.moves.size(), r.moves.size());
        for (std::size_t k = 0; k < r.moves.size(); ++k)
            QCOMPARE(direct.moves[k].joints, r.moves[k].joints);
        // The KUKA home of geocover-cli simulate.
        QCOMPARE(sim->settings.home[1], -90.0 * kDeg);
        QCOMPARE(sim->settings.home[4], 45.0 * kDeg);
    }

    void panelThroughTheViewpointsCollides() {
        TestRobots robots;
        Document d;
        makeCell(d, robots, 2);
        QVERIFY(simulate(d));
        QCOMPARE(d.simulation()->result.collisions, 0);
        // Lift the plate to the first viewpoint's height, the viewpoints saved again where they
        // were in the world (panel frame = placement⁻¹ · world) and the path planned again: the
        // camera body crosses the plate.
        const double z = reachablePoses(2)[0].translation.z();
        Eigen::Matrix4d up = Eigen::Matrix4d::Identity();
        up(2, 3) = 2000.0 + z;
        d.setPlacement(up);
        QVERIFY(!d.simulation());
        d.deleteSet(d.sets().front().id);
        std::vector<planning::RigidTransform> poses = reachablePoses(2);
        for (planning::RigidTransform& p : poses)
            p.translation.z() -= up(2, 3);
        d.addSet(setOf(poses, QStringLiteral("near")));
        planTravel(d);
        QVERIFY(simulate(d));
        QVERIFY(d.simulation()->result.collisions >= 1);
        QVERIFY(d.simulation()->result.moves[0].collision.has_value());
    }

    void staleTravelPathIsRefused() {
        // The path is planned under the identity placement; the panel then moves 100 mm: its
        // viewpoints move with it in the world, the stored path does not.
        TestRobots robots;
        Document d;
        makeCell(d, robots, 2);
        QCOMPARE(travelStaleness(d), TravelStaleness::Current);
        Eigen::Matrix4d moved = Eigen::Matrix4d::Identity();
        moved(0, 3) = 100.0;
        d.setPlacement(moved);
        // Without a recorded placement the path is judged by its poses.
        QCOMPARE(travelStaleness(d), TravelStaleness::ViewpointsChanged);
        try {
            d.requestSimulation();
            QFAIL("a stale path was simulated");
        } catch (const InputError& e) {
            const QString m = QString::fromUtf8(e.what());
            QVERIFY2(m.contains(QStringLiteral("out of date")) &&
                         m.contains(QStringLiteral("Plan Path")),
                     qPrintable(m));
        }
        QVERIFY(!d.isSimulationRunning());
        // Planned again (with the placement recorded, as Plan Path does): current.
        TravelResult travel = travelFromJson(d.travelSettings().result, QStringLiteral("path"));
        travel.path = planning::buildTravelPath(travelStops(d.plan()), planning::MoveSettings{});
        travel.placement = d.placement();
        TravelSettings settings = d.travelSettings();
        settings.result = travelToJson(travel);
        d.setTravelSettings(settings);
        QCOMPARE(travelStaleness(d), TravelStaleness::Current);
        QVERIFY(simulate(d));
        // Moved back, the placement recorded with the path names the cause.
        d.setPlacement(Eigen::Matrix4d::Identity());
        QCOMPARE(travelStaleness(d), TravelStaleness::PlacementChanged);
        QVERIFY(!d.simulation());
        d.undoStack()->undo(); // the placement back to `moved`: current again
        QCOMPARE(travelStaleness(d), TravelStaleness::Current);
        // The base and the camera mount do not make the path stale (it is the camera's, in
        // the world): the simulation runs for the moved cell.
        RobotCell cell = *d.cell();
        cell.base[1] = 40.0;
        cell.mount[2] = 160.0;
        d.setCell(cell);
        QCOMPARE(travelStaleness(d), TravelStaleness::Current);
        QVERIFY(simulate(d));
    }

    void staleTravelPathStaysStaleThroughSaveAndOpen() {
        // Staleness is not a stored flag: the saved path's poses and placement against the
        // saved sets and placement give the same answer after reopening.
        TestRobots robots;
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("stale.cppproj"));
        {
            Document d;
            makeCell(d, robots, 2);
            TravelResult travel = travelFromJson(d.travelSettings().result, QStringLiteral("path"));
            travel.placement = d.placement();
            TravelSettings settings = d.travelSettings();
            settings.result = travelToJson(travel);
            d.setTravelSettings(settings);
            Eigen::Matrix4d moved = Eigen::Matrix4d::Identity();
            moved(1, 3) = -250.0;
            d.setPlacement(moved);
            QCOMPARE(travelStaleness(d), TravelStaleness::PlacementChanged);
            d.save(file);
        }
        Document reopened;
        reopened.setRobotProvider(&robots);
        reopened.load(file);
        QCOMPARE(travelStaleness(reopened), TravelStaleness::PlacementChanged);
        const TravelResult stored =
            travelFromJson(reopened.travelSettings().result, QStringLiteral("path"));
        QVERIFY(stored.placement && stored.placement->isIdentity(0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, reopened.requestSimulation());
    }

    void droppedWhenItsInputsChange() {
        TestRobots robots;
        Document d;
        makeCell(d, robots, 2);
        QVERIFY(simulate(d));
        const SetId id = d.sets().front().id;
        d.renameSet(id, QStringLiteral("renamed")); // same nodes: kept
        QVERIFY(d.simulation());
        QSignalSpy changed(&d, &Document::simulationChanged);
        RobotCell moved = kr16Cell();
        moved.base[0] = 50.0;
        d.setCell(moved);
        QVERIFY(!d.simulation());
        QCOMPARE(changed.count(), 1);
        QVERIFY(simulate(d));
        TravelSettings settings = d.travelSettings();
        settings.parameters.insert(QStringLiteral("x"), 1);
        d.setTravelSettings(settings);
        QVERIFY(!d.simulation());
        QVERIFY(simulate(d));
        d.addSet(setOf(reachablePoses(1), QStringLiteral("new")));
        QVERIFY(!d.simulation());
        QVERIFY(simulate(d));
        d.undoStack()->undo();
        QVERIFY(!d.simulation());
    }

    // The cell's simulation settings (the Travel dock's Settings) are what the simulation runs
    // with: half the joint speed makes every PTP at least as long and the cycle longer; the
    // trigger adds to the hold; the home pose, margin, floor and camera body reach the motion
    // core; a change drops the result and Undo brings the old settings back. A home pose outside
    // the joint limits is one message.
    void theCellsSimulationSettingsAreUsed() {
        TestRobots robots;
        Document d;
        makeCell(d, robots, 3);
        QVERIFY(simulate(d));
        const auto before = d.simulation();
        RobotCell slow = kr16Cell();
        CellSimulationSettings& s = slow.simulation;
        s.speedFactor = 0.5;
        s.triggerS = 0.4;
        s.homeDeg = std::array<double, 6>{0.0, -80.0, 80.0, 0.0, 40.0, 0.0};
        s.marginMm = 5.0;
        s.withFloor = false;
        s.cameraBoxMm = {60.0, 70.0, 80.0};
        d.setCell(slow);
        QVERIFY(!d.simulation());
        QVERIFY(simulate(d));
        const auto after = d.simulation();
        QCOMPARE(after->holdS(), 2.0 + 0.4);
        QCOMPARE_LE(std::abs(after->settings.home[1] - (-80.0 * kDeg)), 1e-12);
        QCOMPARE_LE(std::abs(after->settings.home[4] - 40.0 * kDeg), 1e-12);
        for (std::size_t j = 0; j < robot::kJointCount; ++j)
            QCOMPARE_LE(std::abs(after->settings.limits.velocity[j] -
                                 0.5 * before->settings.limits.velocity[j]),
                        1e-9);
        QCOMPARE(after->collision.marginMm, 5.0);
        QCOMPARE(after->collision.withFloor, false);
        QCOMPARE(after->collision.camera.size, geometry::Vec3(60.0, 70.0, 80.0));
        QCOMPARE(after->collision.camera.center, geometry::Vec3(0.0, 0.0, -40.0));
        // The middle moves (viewpoint to viewpoint) have the same joints at half the speed.
        const auto& a = before->result.moves;
        const auto& b = after->result.moves;
        QCOMPARE(a.size(), b.size());
        for (std::size_t k = 1; k + 1 < a.size(); ++k) {
            QCOMPARE(a[k].joints, b[k].joints);
            QVERIFY2(b[k].timeS > a[k].timeS,
                     qPrintable(QStringLiteral("%1 %2").arg(a[k].timeS).arg(b[k].timeS)));
        }
        QVERIFY(after->result.cycleTimeS > before->result.cycleTimeS + 3 * 0.3);

        d.undoStack()->undo();
        QCOMPARE(d.cell()->simulation, CellSimulationSettings{});
        RobotCell bent = kr16Cell();
        bent.simulation.homeDeg = std::array<double, 6>{0.0, -80.0, 80.0, 0.0, 179.0, 0.0};
        d.setCell(bent);
        try {
            d.requestSimulation();
            QFAIL("a home pose outside the limits was simulated");
        } catch (const InputError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QLatin1String("home pose")), e.what());
        }
        QVERIFY(!d.isSimulationRunning());
        // A setting out of range is refused before it becomes the cell.
        RobotCell fast = kr16Cell();
        fast.simulation.speedFactor = 1.5;
        QVERIFY_THROWS_EXCEPTION(InputError, d.setCell(fast));
        QCOMPARE(d.cell()->simulation.homeDeg, bent.simulation.homeDeg);
    }

    void cancels() {
        TestRobots robots;
        Document d;
        makeCell(d, robots, 6);
        QSignalSpy finished(&d, &Document::simulationFinished);
        d.requestSimulation();
        d.cancelSimulation();
        QVERIFY(!d.isSimulationRunning());
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QCOMPARE(finished.at(0).at(1).toString(), Document::tr("cancelled"));
        QVERIFY(d.waitForSimulation(1000));
        QTest::qWait(50); // a late delivery of the cancelled job is dropped
        QVERIFY(!d.simulation());
        QCOMPARE(finished.count(), 1);
    }

    void failuresAreMessages() {
        TestRobots robots;
        const auto refused = [](Document& d, const char* words) {
            try {
                d.requestSimulation();
            } catch (const InputError& e) {
                const QString message = QString::fromUtf8(e.what());
                QVERIFY2(message.contains(QLatin1String(words)), e.what());
                QVERIFY(!message.contains('\n'));
                QVERIFY(!d.isSimulationRunning());
                return;
            }
            QFAIL("no message");
        };
        Document empty;
        refused(empty, "choose a robot");
        Document d;
        d.setCell(kr16Cell());
        refused(d, "no robots");
        d.setRobotProvider(&robots);
        refused(d, "no panel");
        d.importPanel(plate(-2000.0), QStringLiteral("/x/plate.stl"), QStringLiteral("mm"), {});
        refused(d, "no travel path");
        d.addSet(setOf(reachablePoses(2), QStringLiteral("near")));
        planTravel(d);
        RobotCell broken = kr16Cell();
        broken.robotId.clear();
        broken.robotFile = QStringLiteral("/nowhere/arm.urdf");
        d.setCell(broken);
        refused(d, "arm.urdf");
    }
};

QTEST_GUILESS_MAIN(TestDocumentSimulation)
#include "test_document_simulation.moc"
