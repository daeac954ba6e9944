// The Robot dock driven as an engineer would (offscreen): the robot library in the list, each
// edit one undo step, undo shown in the form, Check Reachability in the background with the
// answers in the table's Reach column (text, colour, tooltip) and as green and red dots in the
// viewport, the robot drawn at the selected viewpoint's solution, Place Robot Automatically
// moving the base and drawing the base map, and a bad request one message.

#include "document/cell_reachability.h"
#include "document/document.h"
#include "gui/robot_cell_ui.h"
#include "gui/robot_cell_view.h"
#include "gui_fixtures.h"
#include "host/robot_loading.h"
#include "io/stl_writer.h"
#include "robot_fixtures.h"
#include "viewport/cell_object.h"
#include "viewport/scene.h"
#include "viewport/viewport.h"
#include "widgets/message_log.h"
#include "widgets/robot_dock.h"
#include "widgets/viewpoints_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>

using namespace geocover;
using namespace geocover::gui;

class TestGuiRobot : public QObject {
    Q_OBJECT
private:
    test::ScriptedPrompts m_prompts;
    std::unique_ptr<MainWindow> m_window;
    document::SetId m_near{}, m_far{};

    document::Document& doc() { return m_window->document(); }
    RobotDock& dock() { return m_window->robotCell().dock(); }
    template <class T> T* child(const char* name) {
        T* w = dock().findChild<T*>(QLatin1String(name));
        if (!w)
            qWarning("no %s", name);
        return w;
    }
    const viewport::CellObject& cellObject() { return m_window->viewport().scene().cellObject(); }
    ViewpointsModel& table() { return *m_window->viewpointsView().viewpointsModel(); }

    void chooseRobot(const QString& id) {
        QComboBox* robots = child<QComboBox>("robotModel");
        const int index = robots->findText(id);
        QVERIFY2(index > 0, qPrintable(id + " is not in the list"));
        robots->setCurrentIndex(index);
        emit robots->activated(index);
    }

    void clickAndWait(const char* button) {
        QSignalSpy finished(&doc(), &document::Document::robotJobFinished);
        QPushButton* b = child<QPushButton>(button);
        QVERIFY(b && b->isEnabled());
        b->click();
        QVERIFY(finished.wait(120000));
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
    }

    int reachRow(document::SetId set, int index) { return table().rowOf(ViewpointKey{set, index}); }

private slots:
    void initTestCase() { test::isolateSettings(); }

    // A fresh window with two saved sets: 10 viewpoints the robot reaches from the origin and
    // 4 it cannot.
    void init() {
        m_window = std::make_unique<MainWindow>();
        m_window->setPrompts(m_prompts.prompts());
        m_window->resize(1400, 900);
        m_window->show();
        m_near = doc().addSet(test::setOfPoses(test::reachablePoses(10, {}), "near"));
        m_far = doc().addSet(test::setOfPoses(test::farPoses(4), "far"));
    }

    void cleanup() {
        doc().undoStack()->setClean(); // no prompt on close
        m_window.reset();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
    }

    void dockEditsTheCellOneUndoStepEach() {
        auto* robotDock = m_window->findChild<QDockWidget*>("robotDock");
        QVERIFY(robotDock);
        QComboBox* robots = child<QComboBox>("robotModel");
        for (const char* id : {"kuka-kr16-2", "kuka-kr210-r3100-2", "abb-irb4600-60-205", "ur10"})
            QVERIFY2(robots->findText(QLatin1String(id)) > 0, id);
        QVERIFY(!child<QPushButton>("checkReachability")->isEnabled()); // no robot yet
        const int steps = doc().undoStack()->count();
        chooseRobot(QStringLiteral("kuka-kr16-2"));
        QVERIFY(doc().cell().has_value());
        QCOMPARE(doc().cell()->robotId, QStringLiteral("kuka-kr16-2"));
        QCOMPARE(doc().undoStack()->count(), steps + 1);
        QVERIFY(child<QPushButton>("checkReachability")->isEnabled());
        // The robot stands at home at the origin before any check.
        QVERIFY(cellObject().hasRobot());
        QVERIFY(cellObject().robotVertexCount() > 100);

        child<QDoubleSpinBox>("baseX")->setValue(250.0);
        child<QDoubleSpinBox>("mountZ")->setValue(150.0);
        child<QCheckBox>("allowRoll180")->setChecked(false);
        child<QDoubleSpinBox>("limitMargin")->setValue(3.0);
        QCOMPARE(doc().undoStack()->count(), steps + 5);
        QCOMPARE(doc().cell()->base[0], 250.0);
        QCOMPARE(doc().cell()->mount[2], 150.0);
        QVERIFY(!doc().cell()->allowRoll180);
        QCOMPARE(doc().cell()->limitMarginDeg, 3.0);

        // Undo is shown in the form.
        doc().undoStack()->undo();
        doc().undoStack()->undo();
        QCOMPARE(child<QDoubleSpinBox>("limitMargin")->value(), 1.0);
        QVERIFY(child<QCheckBox>("allowRoll180")->isChecked());
        QCOMPARE(child<QDoubleSpinBox>("mountZ")->value(), 150.0);
        doc().undoStack()->undo();
        doc().undoStack()->undo();
        QCOMPARE(child<QDoubleSpinBox>("baseX")->value(), 0.0);
        doc().undoStack()->undo();
        QVERIFY(!doc().cell().has_value());
        QCOMPARE(robots->currentIndex(), 0);
        QVERIFY(!cellObject().hasRobot());
    }

    // Holding an arrow or typing digits into one box is one undo step (QUndoCommand::mergeWith,
    // one merge key per box until its editing finishes); another box, or the same box after its
    // editing finished, is a step of its own. The tolerances and the placement search's fields
    // go to the cell.
    void spinBoxEditsMergeIntoOneUndoStep() {
        chooseRobot(QStringLiteral("kuka-kr16-2"));
        const int steps = doc().undoStack()->count();
        QDoubleSpinBox* x = child<QDoubleSpinBox>("baseX");
        for (const double v : {10.0, 20.0, 30.0, 40.0, 1234.0}) // an arrow held, then typed
            x->setValue(v);
        QCOMPARE(doc().undoStack()->count(), steps + 1);
        QCOMPARE(doc().cell()->base[0], 1234.0);
        QDoubleSpinBox* standoff = child<QDoubleSpinBox>("standoffTolerance");
        standoff->setValue(20.0);
        standoff->setValue(40.0);
        QCOMPARE(doc().undoStack()->count(), steps + 2);
        QCOMPARE(doc().cell()->standoffToleranceMm, 40.0);
        emit standoff->editingFinished();
        standoff->setValue(50.0);
        QCOMPARE(doc().undoStack()->count(), steps + 3);
        for (const auto& [name, value] : {std::pair{"rollTolerance", 3.0},
                                          {"tiltTolerance", 7.0},
                                          {"placementStep", 350.0},
                                          {"placementYawMax", 90.0},
                                          {"placementYawMin", -90.0},
                                          {"placementYawStep", 10.0},
                                          {"placementZMax", 1200.0},
                                          {"placementZStep", 300.0}})
            child<QDoubleSpinBox>(name)->setValue(value);
        QCOMPARE(doc().undoStack()->count(), steps + 11);
        const document::RobotCell cell = *doc().cell();
        QCOMPARE(cell.rollToleranceDeg, 3.0);
        QCOMPARE(cell.tiltToleranceDeg, 7.0);
        QCOMPARE(cell.placementStepMm, 350.0);
        QCOMPARE(cell.placementYawMinDeg, -90.0);
        QCOMPARE(cell.placementYawMaxDeg, 90.0);
        QCOMPARE(cell.placementYawStepDeg, 10.0);
        QCOMPARE(cell.placementZMinMm, 0.0);
        QCOMPARE(cell.placementZMaxMm, 1200.0);
        QCOMPARE(cell.placementZStepMm, 300.0);
        QVERIFY(cell.searchesHeight());
        for (int k = 0; k < 9; ++k)
            doc().undoStack()->undo();
        QCOMPARE(standoff->value(), 40.0);
        doc().undoStack()->undo();
        QCOMPARE(standoff->value(), 0.0);
        QCOMPARE(x->value(), 1234.0);
        doc().undoStack()->undo(); // the five changes of base X at once
        QCOMPARE(x->value(), 0.0);
        QCOMPARE(doc().cell()->base[0], 0.0);
        QCOMPARE(doc().undoStack()->count() - doc().undoStack()->index(), 11);
    }

    // A URDF whose only visual is an STL mesh (a disc of 48 triangles, in metres, referenced
    // the ROS way as package://.../meshes/disc.stl from urdf/ beside meshes/): the robot is drawn
    // with exactly the mesh's triangles and the base plate; a missing mesh is one message.
    void stlLinkMeshIsDrawn() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("urdf") && QDir(dir.path()).mkpath("meshes"));
        geometry::TriangleMesh disc;
        disc.positions.push_back(geometry::Vec3::Zero());
        constexpr int kTriangles = 48;
        for (int k = 0; k < kTriangles; ++k) {
            const double a = 2 * M_PI * k / kTriangles;
            disc.positions.push_back(geometry::Vec3(0.1 * std::cos(a), 0.1 * std::sin(a), 0.0));
            disc.triangles.push_back({0, 1 + k, 1 + (k + 1) % kTriangles});
        }
        io::writeStlBinary(disc, dir.filePath("meshes/disc.stl").toStdString());
        QFile in;
        for (const std::string& d : host::robotDirs(QCoreApplication::applicationDirPath()))
            if (QFile::exists(QString::fromStdString(d + "/kuka-kr16-2.urdf")))
                in.setFileName(QString::fromStdString(d + "/kuka-kr16-2.urdf"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QString urdf = QString::fromUtf8(in.readAll());
        urdf.remove(QRegularExpression(QStringLiteral("<visual>.*?</visual>"),
                                       QRegularExpression::DotMatchesEverythingOption));
        const auto writeWithMesh = [&](const QString& file, const QString& mesh) {
            QString text = urdf;
            const QString link = QStringLiteral("<link name=\"link_2\">");
            QVERIFY(text.contains(link));
            text.replace(link, link + QStringLiteral("<visual><geometry><mesh filename=\"%1\" "
                                                     "scale=\"2 2 2\"/></geometry></visual>")
                                          .arg(mesh));
            QFile out(file);
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(text.toUtf8());
        };
        const QString withMesh = dir.filePath("urdf/disc-arm.urdf");
        writeWithMesh(withMesh, QStringLiteral("package://disc_arm/meshes/disc.stl"));
        const QString missing = dir.filePath("urdf/missing-arm.urdf");
        writeWithMesh(missing, QStringLiteral("meshes/nowhere.stl"));

        QSignalSpy problems(&dock(), &RobotDock::problem);
        document::RobotCell cell;
        cell.robotFile = withMesh;
        doc().setCell(cell);
        QCOMPARE(problems.count(), 0);
        QVERIFY(cellObject().hasRobot());
        constexpr std::size_t kPlateVertices = 6 * 2 * 3;
        QCOMPARE(cellObject().robotVertexCount(), 3 * std::size_t(kTriangles) + kPlateVertices);
        // The disc is 0.1 m · scale 2 = 200 mm in radius: the robot's bounds are at least that.
        const geometry::Aabb box = cellObject().bounds();
        QVERIFY(box.max.x() - box.min.x() >= 400.0 - 1e-6 ||
                box.max.y() - box.min.y() >= 400.0 - 1e-6);

        cell.robotFile = missing;
        doc().setCell(cell);
        QCOMPARE(problems.count(), 1);
        const QString message = problems.at(0).at(0).toString();
        QVERIFY2(message.contains("link_2") && message.contains("meshes/nowhere.stl") &&
                     message.contains("not found") &&
                     message.contains(QDir(dir.filePath("urdf")).filePath("meshes/nowhere.stl")),
                 qPrintable(message));
        QCOMPARE(cellObject().robotVertexCount(), kPlateVertices); // drawn without it
    }

    void checkReachabilityFillsTheTableAndTheView() {
        chooseRobot(QStringLiteral("kuka-kr16-2"));
        clickAndWait("checkReachability");
        QVERIFY2(dock().summary().startsWith("10 of 14 viewpoints reachable"),
                 qPrintable(dock().summary()));
        QVERIFY(dock().summary().contains("out of reach 4"));

        // The table's Reach column: text, colour and tooltip.
        const int column = ViewpointsModel::ReachColumn;
        for (int k = 0; k < 10; ++k) {
            const QModelIndex i = table().index(reachRow(m_near, k), column);
            QCOMPARE(i.data().toString(), QStringLiteral("reachable"));
            QCOMPARE(i.data(Qt::ForegroundRole).value<QColor>(), viewport::reachableColour());
            const QString tip = i.data(Qt::ToolTipRole).toString();
            QVERIFY2(tip.contains("Joints (°)") && tip.contains("Configuration: shoulder") &&
                         tip.contains("KUKA S") && tip.contains("Score:"),
                     qPrintable(tip));
        }
        for (int k = 0; k < 4; ++k) {
            const QModelIndex i = table().index(reachRow(m_far, k), column);
            QCOMPARE(i.data().toString(), QStringLiteral("out of reach"));
            QCOMPARE(i.data(Qt::ForegroundRole).value<QColor>(), viewport::unreachableColour());
            QVERIFY(i.data(Qt::ToolTipRole).toString().startsWith("Out of reach"));
        }
        QCOMPARE(table().headerData(column, Qt::Horizontal).toString(), QStringLiteral("Reach"));

        // The viewport's dots: one a viewpoint at its camera, green or red as the table says.
        const auto& markers = cellObject().markers();
        QCOMPARE(markers.size(), std::size_t(14));
        QCOMPARE(std::count_if(markers.begin(), markers.end(),
                               [](const viewport::ReachMarker& m) { return m.reachable; }),
                 10);
        QVERIFY(cellObject().markerVertexCount() > 0);

        // Selecting a reachable viewpoint poses the robot at its solution; the far one: home.
        const auto reach = doc().reachability();
        m_window->viewpointsView().selectRow(reachRow(m_near, 3));
        QVERIFY(m_window->robotCell().view().drawnJoints().has_value());
        QVERIFY(*m_window->robotCell().view().drawnJoints() == reach->find(m_near, 3)->joints);
        m_window->viewpointsView().selectRow(reachRow(m_far, 0));
        const auto home = *m_window->robotCell().view().drawnJoints();
        QVERIFY(std::all_of(home.begin(), home.end(), [](double q) { return q == 0.0; }));

        // Moving the base drops the answers: the column empties, the dots go.
        child<QDoubleSpinBox>("baseY")->setValue(100.0);
        QVERIFY(!doc().reachability());
        QVERIFY(table().index(reachRow(m_near, 0), column).data().toString().isEmpty());
        QVERIFY(cellObject().markers().empty());
        QVERIFY(dock().summary().contains("Not checked"));
    }

    void placeRobotMovesTheBaseAndDrawsTheMap() {
        doc().deleteSet(m_near);
        doc().deleteSet(m_far);
        const planning::RigidTransform trueBase =
            document::frameFromXyzAbc(document::XyzAbc{3000.0, 0.0, 0.0, 90.0, 0.0, 0.0});
        doc().addSet(test::setOfPoses(test::reachablePoses(12, trueBase), "far away"));
        chooseRobot(QStringLiteral("kuka-kr16-2"));
        const int steps = doc().undoStack()->count();
        clickAndWait("placeRobot");
        QCOMPARE(doc().undoStack()->count(), steps + 1);
        QCOMPARE(doc().undoStack()->undoText(), QStringLiteral("Place robot automatically"));
        QVERIFY(doc().cell()->base[0] > 1300.0);
        QCOMPARE(child<QDoubleSpinBox>("baseX")->value(),
                 std::round(doc().cell()->base[0] * 10) / 10);
        QCOMPARE(doc().reachability()->reachable(), 12);
        QVERIFY(dock().summary().startsWith("12 of 12 viewpoints reachable"));
        QVERIFY(dock().summary().contains("Base map"));
        QVERIFY(cellObject().baseMapVertexCount() > 6 * 100);
    }

    void badRequestIsOneMessage() {
        document::RobotCell broken;
        broken.robotFile = QStringLiteral("/nonexistent/arm.urdf");
        doc().setCell(broken);
        QComboBox* robots = child<QComboBox>("robotModel");
        QCOMPARE(robots->currentText(), QStringLiteral("arm.urdf"));
        const int before = m_window->messages().count(MessageLog::Level::Warning);
        child<QPushButton>("checkReachability")->click();
        QVERIFY(!doc().isRobotJobRunning());
        QCOMPARE(m_window->messages().count(MessageLog::Level::Warning), before + 1);
        QVERIFY2(m_window->messages().lines().last().contains("/nonexistent/arm.urdf"),
                 qPrintable(m_window->messages().lines().last()));
        QVERIFY(!cellObject().hasRobot()); // nothing to draw, no crash
    }
};

QTEST_MAIN(TestGuiRobot)
#include "test_gui_robot.moc"
