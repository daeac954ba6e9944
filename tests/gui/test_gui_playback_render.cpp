// Playback rendered for real (Qt 3D's OpenGL renderer under Xvfb): the KR 16 of a simulated
// program drawn mid-move in orange, somewhere else than at the move's end (the timeline moves
// it), and after a contact with the plate in its way the link at fault drawn red. Writes
// gui-playback-render.png (mid-move) and gui-playback-collision.png into the build folder to
// look at. Exits 77 (skipped) without an X server with OpenGL.

#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/placement.h"
#include "geometry/panel_mesh.h"
#include "gui/robot_cell_ui.h"
#include "gui/robot_cell_view.h"
#include "gui_fixtures.h"
#include "pixel_colours.h"
#include "render_test_main.h"
#include "robot_fixtures.h"
#include "viewport/viewport.h"
#include "widgets/timeline_widget.h"
#include "widgets/travel_dock.h"

#include <QApplication>
#include <QDir>
#include <QSignalSpy>
#include <QUndoStack>
#include <cstdio>

using namespace geocover;
using namespace geocover::gui;
using namespace geocover::viewport::test;

namespace {

bool isLinkRed(const Colour& c) {
    return c.r > 0.35 && c.g < 0.45 * c.r && c.b < 0.45 * c.r;
}

Eigen::Matrix4d translation(const geometry::Vec3& t) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topRightCorner<3, 1>() = t;
    return m;
}

std::size_t differing(const QImage& a, const QImage& b) {
    std::size_t n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            n += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
    return n;
}

} // namespace

class TestGuiPlaybackRender : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::isolateSettings(); }

    void robotIsDrawnMidMoveAndItsLinkRedInContact() {
        MainWindow window;
        test::ScriptedPrompts prompts;
        window.setPrompts(prompts.prompts());
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        viewport::Viewport& view = window.viewport();
        QVERIFY(view.hasRendering());
        document::Document& d = window.document();
        window.openSample(QStringLiteral("flat-plate"));
        QVERIFY(window.waitForIdle());
        document::RobotCell cell;
        cell.robotId = QStringLiteral("kuka-kr16-2");
        cell.mount[2] = 150.0;
        const Eigen::Matrix4d away = translation(geometry::Vec3(0, 0, -3000));
        d.setPlacement(away);
        std::vector<planning::RigidTransform> poses = test::reachablePoses(5, {});
        planning::RigidTransform toPanel;
        toPanel.translation = geometry::Vec3(0, 0, 3000);
        for (planning::RigidTransform& p : poses)
            p = toPanel * p * cell.mountFrame();
        d.addSet(test::setOfPoses(poses, QStringLiteral("near")));
        d.setCell(cell);
        window.actions().planPath->trigger();
        QSignalSpy finished(&d, &document::Document::simulationFinished);
        window.actions().simulate->trigger();
        QVERIFY(finished.wait(120000));
        QVERIFY(d.simulation());
        // The robot from the front, given in the world; the view is the panel's frame (the
        // robot 3 m above the plate, then beside it), so the eye follows the placement.
        const auto lookAtRobot = [&] {
            const Eigen::Matrix4d toScene = d.placement().inverse();
            const auto scene = [&](const geometry::Vec3& world) {
                return document::placePoint(toScene, world);
            };
            view.lookAt(scene(geometry::Vec3(1200, -4200, 2200)),
                        scene(geometry::Vec3(700, 0, 600)), geometry::Vec3::UnitZ());
        };
        lookAtRobot();

        TravelDock& dock = window.travelDock();
        const motion::PlaybackTimeline& playback = dock.playback();
        dock.timeline().setTime(playback.moveEnd(2));
        const QImage atEnd = view.renderToImage();
        dock.timeline().setTime(0.5 * (playback.moveStart(2) + playback.moveEnd(2)));
        const QImage mid = view.renderToImage();
        QVERIFY(!mid.isNull() && !atEnd.isNull());
        mid.save(QDir(QStringLiteral(GEOCOVER_RENDER_OUTPUT_DIR))
                     .filePath(QStringLiteral("gui-playback-render.png")));
        const std::size_t orange = count(mid, isRobotOrange);
        QVERIFY2(orange > 3000, qPrintable(QString("orange pixels %1").arg(orange)));
        // The robot mid-move is elsewhere than at the move's end.
        QVERIFY2(differing(mid, atEnd) > 2000,
                 qPrintable(QString("%1 pixels differ").arg(differing(mid, atEnd))));

        // The plate lifted into the robot's way, the viewpoints saved again where they were in
        // the world and the path planned again (the one planned before is out of date): red
        // link.
        const geometry::Aabb box = d.panelMesh()->bounds();
        const geometry::Vec3 over(300.0, 0.0, test::reachablePoses(1, {})[0].translation.z());
        d.setPlacement(translation(over - box.center()));
        lookAtRobot();
        d.deleteSet(d.sets().front().id);
        toPanel.translation = box.center() - over;
        poses = test::reachablePoses(5, {});
        for (planning::RigidTransform& p : poses)
            p = toPanel * p * cell.mountFrame();
        d.addSet(test::setOfPoses(poses, QStringLiteral("near")));
        window.actions().planPath->trigger();
        finished.clear();
        window.actions().simulate->trigger();
        QVERIFY(finished.wait(120000));
        QVERIFY(d.simulation() && d.simulation()->result.collisions > 0);
        std::size_t hit = 0;
        while (!dock.playback().contactTime(hit))
            ++hit;
        dock.timeline().setTime(*dock.playback().contactTime(hit) + 1e-3);
        QVERIFY(!window.robotCell().view().drawnCollidingLink().empty());
        const QImage contact = view.renderToImage();
        contact.save(QDir(QStringLiteral(GEOCOVER_RENDER_OUTPUT_DIR))
                         .filePath(QStringLiteral("gui-playback-collision.png")));
        // Against the same view without a contact (at home the robot may already touch it).
        QVERIFY2(count(contact, isLinkRed) > count(mid, isLinkRed) + 200,
                 qPrintable(QString("red pixels %1 → %2")
                                .arg(count(mid, isLinkRed))
                                .arg(count(contact, isLinkRed))));
        d.undoStack()->setClean();
    }
};

int main(int argc, char** argv) {
    return geocover::viewport::test::renderTestMain<TestGuiPlaybackRender>(argc, argv);
}

#include "test_gui_playback_render.moc"
