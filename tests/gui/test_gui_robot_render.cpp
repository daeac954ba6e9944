// The robot cell rendered for real (Qt 3D's OpenGL renderer under Xvfb): the KR 16 drawn from
// its link shapes in orange where the frame without it has none, posed at the selected
// viewpoint, and the reachable viewpoints' green dots. Writes gui-robot-render.png into the build
// folder to look at. Exits 77 (skipped) without an X server with OpenGL.

#include "document/document.h"
#include "gui/robot_cell_ui.h"
#include "gui_fixtures.h"
#include "pixel_colours.h"
#include "render_test_main.h"
#include "robot_fixtures.h"
#include "viewport/cell_object.h"
#include "viewport/scene.h"
#include "viewport/viewport.h"
#include "widgets/viewpoints_view.h"

#include <QApplication>
#include <QDir>
#include <QSignalSpy>
#include <QUndoStack>
#include <cstdio>

using namespace geocover;
using namespace geocover::gui;
using namespace geocover::viewport::test;

class TestGuiRobotRender : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::isolateSettings(); }

    void robotAndDotsAreDrawn() {
        MainWindow window;
        test::ScriptedPrompts prompts;
        window.setPrompts(prompts.prompts());
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        viewport::Viewport& view = window.viewport();
        QVERIFY(view.hasRendering());
        document::Document& d = window.document();
        const document::SetId near =
            d.addSet(test::setOfPoses(test::reachablePoses(10, {}), "near"));
        d.addSet(test::setOfPoses(test::farPoses(2), "far"));
        view.lookAt(geometry::Vec3(1200, -4200, 2200), geometry::Vec3(700, 0, 600),
                    geometry::Vec3::UnitZ());
        const QImage without = view.renderToImage();
        QVERIFY(!without.isNull());
        const std::size_t orangeBefore = count(without, isRobotOrange);

        document::RobotCell cell;
        cell.robotId = QStringLiteral("kuka-kr16-2");
        d.setCell(cell);
        QSignalSpy finished(&d, &document::Document::robotJobFinished);
        d.requestReachability();
        QVERIFY(finished.wait(60000));
        window.viewpointsView().selectRow(
            window.viewpointsView().viewpointsModel()->rowOf(ViewpointKey{near, 5}));
        QVERIFY(view.scene().cellObject().hasRobot());
        const QImage with = view.renderToImage();
        QVERIFY(!with.isNull());
        with.save(QDir(QStringLiteral(GEOCOVER_RENDER_OUTPUT_DIR))
                      .filePath(QStringLiteral("gui-robot-render.png")));
        const std::size_t orangeAfter = count(with, isRobotOrange);
        QVERIFY2(orangeAfter > orangeBefore + 3000,
                 qPrintable(QString("orange pixels %1 → %2").arg(orangeBefore).arg(orangeAfter)));
        // The green dots at the reachable cameras (the red ones, metres away, are a few pixels:
        // their colour is checked offscreen, test_gui_robot).
        QVERIFY(count(with, isGreen) > count(without, isGreen) + 50);
        d.undoStack()->setClean();
    }
};

int main(int argc, char** argv) {
    return geocover::viewport::test::renderTestMain<TestGuiRobotRender>(argc, argv);
}

#include "test_gui_robot_render.moc"
