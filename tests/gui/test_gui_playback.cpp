// The Travel dock driven as an engineer would (offscreen): a sample panel, viewpoints the KR 16
// reaches, Plan Path, then Travel → Simulate Robot; the dock's cycle time, collisions, flips,
// clearance and move table are the Document's simulation; the timeline steps the robot drawn
// in the viewport to each move's end joints (and between them mid-move); Play advances it; a
// panel placed through a viewpoint marks the slider red and draws the link at fault red; the
// camera's frustum and footprint follow the robot through the moves, drawn beside the placed
// panel; Travel → Simulation Settings sets what the next simulation runs with.

#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/placement.h"
#include "geometry/panel_mesh.h"
#include "gui/playback_view.h"
#include "gui/robot_cell_ui.h"
#include "gui/robot_cell_view.h"
#include "gui_fixtures.h"
#include "robot_fixtures.h"
#include "viewport/cell_object.h"
#include "viewport/live_camera_object.h"
#include "viewport/scene.h"
#include "viewport/viewport.h"
#include "widgets/simulation_settings_dialog.h"
#include "widgets/timeline_widget.h"
#include "widgets/travel_dock.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QUndoStack>

using namespace geocover;
using namespace geocover::gui;

namespace {

/// The camera 150 mm ahead of the flange (a zero mount puts the camera body in the wrist).
document::RobotCell kr16Cell() {
    document::RobotCell cell;
    cell.robotId = QStringLiteral("kuka-kr16-2");
    cell.mount[2] = 150.0;
    return cell;
}

std::vector<planning::RigidTransform> cameraPoses(int count) {
    std::vector<planning::RigidTransform> poses = test::reachablePoses(count, {});
    for (planning::RigidTransform& p : poses)
        p = p * kr16Cell().mountFrame();
    return poses;
}

Eigen::Matrix4d translation(const geometry::Vec3& t) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topRightCorner<3, 1>() = t;
    return m;
}

double maxDifference(const std::array<double, 6>& a, const std::array<double, 6>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

} // namespace

class TestGuiPlayback : public QObject {
    Q_OBJECT
private:
    test::ScriptedPrompts m_prompts;
    std::unique_ptr<MainWindow> m_window;

    document::Document& doc() { return m_window->document(); }
    TravelDock& dock() { return m_window->travelDock(); }
    TimelineWidget& timeline() { return dock().timeline(); }
    RobotCellView& robotView() { return m_window->robotCell().view(); }
    QString label(const char* name) {
        const auto* l = dock().findChild<QLabel*>(QLatin1String(name));
        return l ? l->text() : QStringLiteral("<no %1>").arg(QLatin1String(name));
    }

    void simulate() {
        QSignalSpy finished(&doc(), &document::Document::simulationFinished);
        m_window->actions().simulate->trigger();
        QVERIFY2(doc().isSimulationRunning(), qPrintable(label("simulationStatus")));
        QVERIFY(finished.wait(120000));
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        QVERIFY(doc().simulation());
    }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void init() {
        m_window = std::make_unique<MainWindow>();
        m_window->setPrompts(m_prompts.prompts());
        m_window->resize(1400, 900);
        m_window->show();
        m_window->openSample(QStringLiteral("flat-plate"));
        QVERIFY(m_window->waitForIdle());
        QVERIFY(doc().hasPanel());
    }

    /// The panel placed by `placement`, five viewpoints the robot reaches (saved in the panel
    /// frame, so they are where cameraPoses() says in the world), the cell and a travel path.
    void setUpCell(const Eigen::Matrix4d& placement) {
        doc().setPlacement(placement);
        planning::RigidTransform toPanel;
        toPanel.translation = -placement.topRightCorner<3, 1>();
        std::vector<planning::RigidTransform> poses = cameraPoses(5);
        for (planning::RigidTransform& p : poses)
            p = toPanel * p;
        doc().addSet(test::setOfPoses(poses, QStringLiteral("near")));
        doc().setCell(kr16Cell());
        m_window->actions().planPath->trigger();
        QVERIFY(!doc().travelSettings().result.isEmpty());
    }

    void cleanup() {
        doc().undoStack()->setClean();
        m_window.reset();
    }

    void figuresAreTheDocumentsAndSteppingPosesTheRobot() {
        setUpCell(translation(geometry::Vec3(0, 0, -3000))); // the plate out of the robot's way
        QCOMPARE(label("simCycleTime"), TravelDock::tr("—"));
        QCOMPARE(timeline().duration(), 0.0);
        simulate();
        const auto sim = doc().simulation();
        const motion::SimulationResult& r = sim->result;
        QCOMPARE(r.moves.size(), std::size_t(6));
        const QLocale locale;
        QCOMPARE(label("simCycleTime"), locale.toString(r.cycleTimeS, 'f', 1));
        QCOMPARE(label("simCollisions"), locale.toString(r.collisions));
        QCOMPARE(label("simFlips"), locale.toString(sim->flips()));
        QCOMPARE(label("simClearance"), locale.toString(r.minClearanceMm, 'f', 1));
        QCOMPARE(label("simPassedOver"), QStringLiteral("0"));
        QCOMPARE(r.collisions, 0);
        QTableWidget& table = dock().movesTable();
        QCOMPARE(table.rowCount(), static_cast<int>(r.moves.size()));
        for (int row = 0; row < table.rowCount(); ++row)
            QCOMPARE(table.item(row, 2)->text(),
                     locale.toString(r.moves[std::size_t(row)].timeS, 'f', 2));
        QCOMPARE(table.item(0, 0)->text(), TravelDock::tr("home"));
        QVERIFY(timeline().slider()->marks().empty());
        QCOMPARE_LE(std::abs(timeline().duration() - r.cycleTimeS), 1e-9);

        // At t = 0 the robot stands at home; each step forward ends a move at its joints.
        QVERIFY(robotView().playbackPose().has_value());
        QCOMPARE_LE(maxDifference(*robotView().drawnJoints(), sim->settings.home), 1e-12);
        std::vector<std::optional<ViewpointKey>> reached;
        connect(&m_window->playbackView(), &PlaybackView::viewpointReached, this,
                [&reached](std::optional<ViewpointKey> key) { reached.push_back(key); });
        for (std::size_t k = 0; k < 3; ++k) {
            timeline().stepForward();
            QCOMPARE_LE(std::abs(timeline().time() - dock().playback().moveEnd(k)), 1e-9);
            QCOMPARE_LE(maxDifference(*robotView().drawnJoints(), r.moves[k].joints), 1e-9);
        }
        // Heading for viewpoint 1 from t = 0 already (said before the spy); then 2 and 3.
        QCOMPARE(reached.size(), std::size_t(2));
        for (std::size_t k = 0; k < 2; ++k)
            QVERIFY(reached[k] &&
                    *reached[k] == *m_window->playbackView().stopKey(r.moves[k + 1].to));
        const auto key = m_window->playbackView().stopKey(r.moves[2].to);
        QVERIFY(key && key->set == doc().sets().front().id);
        // Mid-move the robot is between the two ends.
        const double mid = 0.5 * (dock().playback().moveStart(3) + dock().playback().moveEnd(3));
        timeline().setTime(mid);
        const auto between = *robotView().drawnJoints();
        QVERIFY(maxDifference(between, r.moves[2].joints) > 1e-3);
        QVERIFY(maxDifference(between, r.moves[3].joints) > 1e-3);
        timeline().stepBack();
        QCOMPARE_LE(maxDifference(*robotView().drawnJoints(), r.moves[2].joints), 1e-9);
        QVERIFY(robotView().drawnCollidingLink().empty());

        // Play at ×10: the clock runs on the GUI thread.
        timeline().setSpeedIndex(3);
        const double before = timeline().time();
        timeline().play();
        QVERIFY(timeline().isPlaying());
        QTest::qWait(400);
        QVERIFY2(timeline().time() > before + 1.0, qPrintable(QString::number(timeline().time())));
        timeline().pause();

        // Moving the panel drops the simulation: figures gone, the robot back to the table's pose.
        doc().setPlacement(translation(geometry::Vec3(0, 0, -2500)));
        QVERIFY(!doc().simulation());
        QCOMPARE(label("simCycleTime"), TravelDock::tr("—"));
        QCOMPARE(dock().movesTable().rowCount(), 0);
        QVERIFY(!robotView().playbackPose());
    }

    void collisionIsMarkedAndItsLinkDrawnRed() {
        // The plate (1 m × 0.6 m) at the first viewpoint's height in front of the robot, the
        // viewpoints where they are without it (saved in the panel frame): the robot meets it
        // on its way.
        const geometry::Aabb box = doc().panelMesh()->bounds(); // panel frame
        const geometry::Vec3 over(300.0, 0.0, cameraPoses(5)[0].translation.z());
        setUpCell(translation(over - box.center()));
        simulate();
        const motion::SimulationResult& r = doc().simulation()->result;
        QVERIFY(r.collisions >= 1);
        QCOMPARE(label("simCollisions"), QLocale().toString(r.collisions));
        QVERIFY(!timeline().slider()->marks().empty());
        std::size_t hit = 0;
        while (!dock().playback().contactTime(hit))
            ++hit;
        timeline().setTime(*dock().playback().contactTime(hit) + 1e-3);
        QCOMPARE(robotView().drawnCollidingLink(), r.moves[hit].collision->link);
        QVERIFY(!dock().movesTable().item(static_cast<int>(hit), 4)->text().isEmpty());
        // The camera carried into the plate is drawn in the contact colour.
        const viewport::LiveCameraObject& camera = m_window->viewport().scene().liveCameraObject();
        QVERIFY(camera.isShown() && camera.isColliding());
    }

    void cameraFrustumAndFootprintFollowTheRobot() {
        // The plate's centre on the first camera's optical axis at the stand-off: there the
        // footprint's centre is the plate's centre.
        const planning::RigidTransform first = cameraPoses(5)[0];
        const double d0 = doc().camera().standoffMm;
        const geometry::Vec3 target = first.translation + d0 * first.rotation.col(2);
        setUpCell(translation(target - doc().panelMesh()->bounds().center()));
        simulate();
        const viewport::Scene& scene = m_window->viewport().scene();
        const motion::SimulationResult& r = doc().simulation()->result;

        // The end of the move to the first camera (the travel order may visit it later).
        std::size_t k = 0;
        while (k < r.moves.size() && m_window->playbackView().stopKey(r.moves[k].to) !=
                                         ViewpointKey{doc().sets().front().id, 0})
            ++k;
        QVERIFY(k + 1 < r.moves.size());
        timeline().setTime(dock().playback().moveEnd(k));
        const auto& live = robotView().drawnLiveCamera();
        QVERIFY(live && scene.liveCameraObject().isShown());
        QVERIFY(r.collisions > 0 || !scene.liveCameraObject().isColliding());
        QCOMPARE_LE((live->pose.position - first.translation).norm(), 1e-3);
        QCOMPARE_LE((live->pose.axis - first.rotation.col(2)).norm(), 1e-6);
        QCOMPARE_LE((live->pose.right - first.rotation.col(0)).norm(), 1e-6);
        QCOMPARE_LE((live->node - target).norm(), 1e-3);
        // Drawn through the placement's inverse, the camera's node is the drawn plate's centre.
        const geometry::Vec3 nodeInScene = document::placePoint(scene.worldToScene(), live->node);
        QCOMPARE_LE((nodeInScene - doc().panelMesh()->bounds().center()).norm(), 1e-3);
        QCOMPARE(live->footprint.size(), live->footprintOnSurface.size());
        QVERIFY(!live->footprint.empty());
        // The footprint lies on the plate's plane (placed with the panel), around the centre.
        const double plateZ = target.z();
        for (std::size_t p = 0; p < live->footprint.size(); ++p)
            if (live->footprintOnSurface[p])
                QCOMPARE_LE(std::abs(live->footprint[p].z() - plateZ), 1e-3);

        // Mid-move it is neither at the move's start nor at its end, and still drawn.
        const geometry::Vec3 atFirst = live->pose.position;
        timeline().setTime(dock().playback().moveEnd(k + 1));
        const geometry::Vec3 atSecond = robotView().drawnLiveCamera()->pose.position;
        const double mid =
            0.5 * (dock().playback().moveStart(k + 1) + dock().playback().moveEnd(k + 1));
        timeline().setTime(mid);
        const geometry::Vec3 between = robotView().drawnLiveCamera()->pose.position;
        QVERIFY((between - atFirst).norm() > 1.0 && (between - atSecond).norm() > 1.0);
        QVERIFY(scene.liveCameraObject().isShown());

        // No playback (the simulation dropped when the panel moves): nothing drawn.
        doc().setPlacement(translation(geometry::Vec3(0, 0, -2500)));
        QVERIFY(!robotView().drawnLiveCamera());
        QVERIFY(!scene.liveCameraObject().isShown());
    }

    // Travel → Simulation Settings: without a robot one message; with one, the dialog shows the
    // cell's settings, OK makes the form's the cell's (one undo step) and the next simulation
    // runs with them (the trigger in the hold, the own home pose, half the speed); Restore
    // Defaults gives the CLI's defaults.
    void simulationSettingsDialogSetsTheCells() {
        QSignalSpy problems(&dock(), &TravelDock::problem);
        m_window->actions().simulationSettings->trigger();
        QCOMPARE(problems.count(), 1);
        QVERIFY(!dock().findChild<SimulationSettingsDialog*>());
        auto* button = dock().findChild<QPushButton*>(QStringLiteral("simulationSettings"));
        QVERIFY(button && !button->isEnabled());

        setUpCell(translation(geometry::Vec3(0, 0, -3000)));
        QVERIFY(button->isEnabled());
        simulate();
        const double before = doc().simulation()->result.cycleTimeS;
        m_window->actions().simulationSettings->trigger();
        auto* dialog = dock().findChild<SimulationSettingsDialog*>();
        QVERIFY(dialog && dialog->isVisible());
        QCOMPARE(dialog->settings(), document::CellSimulationSettings{});
        for (const char* name : {"simSpeed", "simTrigger", "simMargin", "simHomeJ1", "simHomeJ2",
                                 "simHomeJ3", "simHomeJ4", "simHomeJ5", "simHomeJ6"})
            QVERIFY2(dialog->findChild<QDoubleSpinBox*>(QLatin1String(name)), name);
        const auto spin = [&](const char* name) {
            return dialog->findChild<QDoubleSpinBox*>(QLatin1String(name));
        };
        spin("simSpeed")->setValue(50.0);
        spin("simTrigger")->setValue(0.5);
        spin("simMargin")->setValue(4.0);
        dialog->findChild<QComboBox*>(QStringLiteral("simHome"))->setCurrentIndex(1);
        QVERIFY(spin("simHomeJ2")->isEnabled());
        const std::array<double, 6> home{0.0, -80.0, 80.0, 0.0, 40.0, 0.0};
        for (int k = 0; k < 6; ++k)
            spin(qPrintable(QStringLiteral("simHomeJ%1").arg(k + 1)))
                ->setValue(home[static_cast<std::size_t>(k)]);
        dialog->findChild<QComboBox*>(QStringLiteral("simFloor"))->setCurrentIndex(2);
        QVERIFY(!dialog->findChild<QDoubleSpinBox*>(QStringLiteral("simFloorZ"))->isEnabled());
        dialog->grab().save(QStringLiteral("gui-simulation-settings.png")); // to look at
        const int steps = doc().undoStack()->count();
        dialog->accept();
        const document::CellSimulationSettings& s = doc().cell()->simulation;
        QCOMPARE(s.speedFactor, 0.5);
        QCOMPARE(s.triggerS, 0.5);
        QCOMPARE(s.marginMm, 4.0);
        QCOMPARE(s.homeDeg, std::optional(home));
        QCOMPARE(s.withFloor, false);
        QCOMPARE(doc().undoStack()->count(), steps + 1);
        QCOMPARE(doc().undoStack()->undoText(), TravelDock::tr("Change simulation settings"));
        QVERIFY(!doc().simulation());
        simulate();
        const auto sim = doc().simulation();
        QCOMPARE(sim->holdS(), 2.0 + 0.5);
        QCOMPARE_LE(std::abs(sim->settings.home[1] + 80.0 * M_PI / 180.0), 1e-12);
        QCOMPARE(sim->collision.withFloor, false);
        QVERIFY(sim->result.cycleTimeS > before);

        // Opened again it shows them; Restore Defaults, OK: the defaults, and Undo the above.
        QTRY_VERIFY(!dock().findChild<SimulationSettingsDialog*>()); // closed ones are deleted
        m_window->actions().simulationSettings->trigger();
        dialog = dock().findChild<SimulationSettingsDialog*>();
        QVERIFY(dialog);
        QCOMPARE(dialog->settings(), s);
        auto* buttons = dialog->findChild<QDialogButtonBox*>();
        buttons->button(QDialogButtonBox::RestoreDefaults)->click();
        QCOMPARE(dialog->settings(), document::CellSimulationSettings{});
        dialog->reject();
        QCOMPARE(doc().cell()->simulation.speedFactor, 0.5); // Cancel changes nothing
        doc().undoStack()->undo();
        QCOMPARE(doc().cell()->simulation, document::CellSimulationSettings{});
    }
};

QTEST_MAIN(TestGuiPlayback)
#include "test_gui_playback.moc"
