// The paper's semi-automatic workflow (§2) through the main window's own actions and the
// viewport's input events, offscreen: import, right-click start, right-button wheel rotation,
// preview, pf steps, save, a second start, undo/redo through the Edit menu, save, reopen.

#include "document/document.h"
#include "geometry/panel_mesh.h"
#include "gui/document_binder.h"
#include "gui/task_progress.h"
#include "gui_fixtures.h"
#include "viewport/scene.h"
#include "viewport/set_object.h"
#include "viewport/start_frame_object.h"
#include "viewport/viewport.h"
#include "widgets/message_log.h"
#include "widgets/viewpoints_model.h"
#include "widgets/viewpoints_view.h"

#include <QApplication>
#include <QDockWidget>
#include <QMenu>
#include <QSignalSpy>
#include <QUndoStack>
#include <QWheelEvent>

using namespace geocover;
using namespace geocover::gui;

namespace {

void sendWheel(QWidget* widget, QPoint at, int delta, Qt::MouseButtons buttons) {
    QWheelEvent event(QPointF(at), QPointF(widget->mapToGlobal(at)), QPoint(), QPoint(0, delta),
                      buttons, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &event);
}

void sendMouse(QWidget* widget, QEvent::Type type, QPoint at, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
    QMouseEvent event(type, QPointF(at), QPointF(widget->mapToGlobal(at)), button, buttons,
                      Qt::NoModifier);
    QApplication::sendEvent(widget, &event);
}

QPoint centreOf(const QWidget& w) {
    return QPoint(w.width() / 2, w.height() / 2);
}

/// The positions of every saved node, set by set (what a reopened project must reproduce).
std::vector<geometry::Vec3> savedPositions(const document::Document& d) {
    std::vector<geometry::Vec3> positions;
    for (const auto& set : d.sets())
        for (const auto& node : set.nodes->nodes)
            positions.push_back(node.position);
    return positions;
}

} // namespace

class TestGuiWorkflow : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    test::ScriptedPrompts m_prompts;

    /// A window with the scripted prompts, shown offscreen at a fixed size, top view.
    std::unique_ptr<MainWindow> makeWindow() {
        auto window = std::make_unique<MainWindow>();
        window->setPrompts(m_prompts.prompts());
        window->resize(1400, 900);
        window->show();
        return window;
    }

    void importThroughMenu(MainWindow& w, const QString& path) {
        m_prompts.files.enqueue(path);
        w.actions().importAny->trigger();
        QVERIFY(w.taskProgress().isRunning() || w.document().hasPanel());
        QVERIFY(w.waitForIdle());
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QVERIFY(w.document().hasPanel());
    }

private slots:
    void initTestCase() {
        test::isolateSettings();
        QVERIFY(m_dir.isValid());
    }

    void wholePaperWorkflow() {
        auto window = makeWindow();
        MainWindow& w = *window;
        document::Document& d = w.document();
        viewport::Viewport& view = w.viewport();

        // §2.1 import: the plate through File → Import Panel, loaded in the background.
        importThroughMenu(w, test::writeSampleStl(m_dir, "flat-plate"));
        QCOMPARE(view.scene().panel().get(), d.panelMesh().get());
        QVERIFY(w.messages().lines().join('\n').contains("flat-plate.stl"));
        QVERIFY(w.windowTitle().contains("Untitled"));

        // §2.2 start point: a right click in the middle of the top view.
        w.actions().viewTop->trigger();
        const QPoint centre = centreOf(view);
        QTest::mouseClick(&view, Qt::RightButton, {}, centre);
        QCOMPARE(d.sessions().size(), std::size_t(1));
        const document::StartSession& session = d.sessions().front();
        QVERIFY(session.start.has_value());
        QCOMPARE_LE(geometry::surfacePosition(*d.panelMesh(), *session.start).norm(), 5.0);
        QVERIFY(view.scene().startFrameObject().frame().has_value());

        // §2.3 two wheel notches with the right button held: +10°, one undo step, no pick.
        sendMouse(&view, QEvent::MouseButtonPress, centre, Qt::RightButton, Qt::RightButton);
        sendWheel(&view, centre, 2 * 120, Qt::RightButton);
        sendMouse(&view, QEvent::MouseButtonRelease, centre, Qt::RightButton, Qt::NoButton);
        QCOMPARE(d.sessions().front().angleDeg, 10.0);
        QVERIFY(w.actions().undo->text().contains("Rotate"));

        // §2.4 preview (auto preview is on; the action asks for it too).
        w.actions().generatePreview->trigger();
        QVERIFY(w.waitForIdle());
        const int sessionId = d.sessions().front().id;
        QCOMPARE(d.preview(sessionId).state, document::PreviewState::Ready);
        const std::size_t atPf110 = d.preview(sessionId).result->nodes.size();
        QVERIFY(atPf110 > 4);
        QVERIFY(view.scene().previewObject());
        QCOMPARE(view.scene().previewObject()->size(), atPf110);
        QCOMPARE(w.viewpointsView().model()->rowCount(), int(atPf110));
        QVERIFY(w.statusSummary().contains(QString("Preview %1").arg(atPf110)));

        // §2.6 pf −0.05 twice: denser grid at once.
        w.actions().pfDown->trigger();
        w.actions().pfDown->trigger();
        QVERIFY(w.waitForIdle());
        QCOMPARE(d.sessions().front().projectionFactor, 1.0);
        const std::size_t atPf100 = d.preview(sessionId).result->nodes.size();
        QVERIFY2(atPf100 > atPf110, qPrintable(QString("%1 vs %2").arg(atPf100).arg(atPf110)));

        // §2.5 save: a yellow set in the viewport, rows in the table.
        w.actions().saveSet->trigger();
        QCOMPARE(d.sets().size(), std::size_t(1));
        QCOMPARE(d.sets().front().nodeCount(), atPf100);
        QCOMPARE(view.scene().savedSetCount(), std::size_t(1));

        // A second start: new session, right click off the first set's middle, preview, save.
        w.actions().newSession->trigger();
        QCOMPARE(d.sessions().size(), std::size_t(2));
        QTest::mouseClick(&view, Qt::RightButton, {}, centre + QPoint(view.width() / 3, 0));
        QVERIFY(w.waitForIdle());
        const int second = d.currentSession();
        QCOMPARE(d.preview(second).state, document::PreviewState::Ready);
        w.actions().saveSet->trigger();
        QCOMPARE(d.sets().size(), std::size_t(2));
        const std::vector<geometry::Vec3> saved = savedPositions(d);

        // Undo / redo through the Edit menu's actions: their text names the command.
        QVERIFY(w.actions().undo->text().contains("Save"));
        w.actions().undo->trigger();
        QCOMPARE(d.sets().size(), std::size_t(1));
        QCOMPARE(view.scene().savedSetCount(), std::size_t(1));
        w.actions().redo->trigger();
        QCOMPARE(d.sets().size(), std::size_t(2));
        QCOMPARE(view.scene().savedSetCount(), std::size_t(2));

        // Save As: the file is written, the title loses its modified mark.
        const QString project = m_dir.filePath("workflow.cppproj");
        m_prompts.files.enqueue(project);
        w.actions().saveAs->trigger();
        QVERIFY(QFileInfo::exists(project));
        QVERIFY(!d.isModified());
        QVERIFY(w.windowTitle().contains("workflow.cppproj"));

        // Reopen in a fresh window through File → Open: the same sets, node for node.
        window.reset();
        auto reopened = makeWindow();
        m_prompts.files.enqueue(project);
        reopened->actions().open->trigger();
        QVERIFY(reopened->waitForIdle());
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        const document::Document& again = reopened->document();
        QCOMPARE(again.sets().size(), std::size_t(2));
        const std::vector<geometry::Vec3> positions = savedPositions(again);
        QCOMPARE(positions.size(), saved.size());
        for (std::size_t k = 0; k < saved.size(); ++k)
            QVERIFY((positions[k] - saved[k]).norm() < 1e-9);
        QCOMPARE(reopened->viewport().scene().savedSetCount(), std::size_t(2));
        QVERIFY(!again.isModified());
    }

    void recentFilesAndDockLayoutSurviveARestart() {
        const QString project = m_dir.filePath("recent.cppproj");
        {
            auto window = makeWindow();
            importThroughMenu(*window, test::writeSampleStl(m_dir, "flat-plate"));
            m_prompts.files.enqueue(project);
            window->actions().saveAs->trigger();
            QVERIFY(QFileInfo::exists(project));
            window->findChild<QDockWidget*>("historyDock")->hide();
            QVERIFY(window->close());
        }
        auto window = makeWindow();
        QVERIFY(window->findChild<QDockWidget*>("historyDock")->isHidden());
        QMenu* recent = window->actions().recentMenu;
        emit recent->aboutToShow();
        QAction* first = recent->actions().value(0);
        QVERIFY(first);
        QVERIFY2(first->text().contains("recent.cppproj"), qPrintable(first->text()));
        first->trigger(); // File → Open Recent → 1 recent.cppproj
        QVERIFY(window->waitForIdle());
        QCOMPARE(window->document().filePath(), QFileInfo(project).absoluteFilePath());
        QVERIFY(window->document().hasPanel());
        window->findChild<QDockWidget*>("historyDock")->show();
    }

    void modifiedDocumentPromptsOnClose() {
        auto window = makeWindow();
        importThroughMenu(*window, test::writeSampleStl(m_dir, "flat-plate"));
        QVERIFY(window->document().isModified());
        m_prompts.questions.clear();
        m_prompts.answers.enqueue(QMessageBox::Cancel);
        QVERIFY(!window->close()); // cancelled: still open, nothing lost
        QCOMPARE(m_prompts.questions.size(), 1);
        QVERIFY(window->document().hasPanel());
        m_prompts.answers.enqueue(QMessageBox::Discard);
        QVERIFY(window->close());
    }

    void badFileGivesOneMessageAndKeepsTheProject() {
        auto window = makeWindow();
        importThroughMenu(*window, test::writeSampleStl(m_dir, "flat-plate"));
        const auto mesh = window->document().panelMesh();
        const QString broken = m_dir.filePath("broken.stl");
        QFile file(broken);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("solid broken\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 nan\n");
        file.close();
        m_prompts.errors.clear();
        m_prompts.files.enqueue(broken);
        window->actions().importAny->trigger();
        QVERIFY(window->waitForIdle());
        QCOMPARE(m_prompts.errors.size(), 1);
        QVERIFY2(m_prompts.errors.front().contains("broken.stl"),
                 qPrintable(m_prompts.errors.front()));
        QCOMPARE(window->document().panelMesh().get(), mesh.get()); // the panel is untouched
        m_prompts.errors.clear();
        window->document().undoStack()->setClean();
    }

    void cancelledImportLeavesTheDocumentAlone() {
        auto window = makeWindow();
        m_prompts.files.enqueue(test::writeSampleStl(m_dir, "hemisphere"));
        window->actions().importAny->trigger();
        // The load runs off the GUI thread: the action returned at once, nothing imported yet.
        QVERIFY(window->taskProgress().isRunning());
        QVERIFY(!window->document().hasPanel());
        window->taskProgress().cancel();
        QVERIFY(!window->taskProgress().isRunning());
        QVERIFY(window->waitForIdle());
        QVERIFY(!window->document().hasPanel());
        QVERIFY(m_prompts.errors.isEmpty());
    }
};

QTEST_MAIN(TestGuiWorkflow)
#include "test_gui_workflow.moc"
