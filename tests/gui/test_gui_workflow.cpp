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
#include "widgets/project_tree.h"
#include "widgets/viewpoints_model.h"
#include "widgets/viewpoints_view.h"

#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QMenu>
#include <QSignalSpy>
#include <QStatusBar>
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
        const document::SessionId sessionId = d.sessions().front().id;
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
        const document::SessionId second = d.currentSession();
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
        // Where it was left: the second session is current again, not the first.
        QCOMPARE(again.currentSession(), second);
        QVERIFY(reopened->projectTree().sessionItem(second)->font(0).bold());
    }

    void saveSetTwiceSavesOnce() {
        auto window = makeWindow();
        MainWindow& w = *window;
        document::Document& d = w.document();
        importThroughMenu(w, test::writeSampleStl(m_dir, "flat-plate"));
        w.actions().viewTop->trigger();
        QTest::mouseClick(&w.viewport(), Qt::RightButton, {}, centreOf(w.viewport()));
        QVERIFY(w.waitForIdle());
        const document::SessionId session = d.currentSession();
        QCOMPARE(d.preview(session).state, document::PreviewState::Ready);
        w.actions().saveSet->trigger();
        QCOMPARE(d.sets().size(), std::size_t(1));
        const std::size_t saved = d.sets().front().nodeCount();

        // Issue 14: the leftover preview is gone (nothing green, no preview rows), and a second
        // Ctrl+Return saves nothing — it says why instead.
        QVERIFY(w.waitForIdle());
        QVERIFY(!w.viewport().scene().previewObject());
        QCOMPARE(w.viewpointsView().model()->rowCount(), int(saved));
        QVERIFY(w.statusSummary().contains("Preview 0"));
        w.actions().saveSet->trigger();
        QVERIFY(w.waitForIdle());
        QCOMPARE(d.sets().size(), std::size_t(1));
        QVERIFY2(w.messages().lines().join('\n').contains("saved already"),
                 qPrintable(w.messages().lines().join('\n')));
        QVERIFY(w.actions().undo->text().contains("Save")); // still the one save

        // A change brings a preview back; its poses are never the saved ones.
        w.actions().pfDown->trigger();
        QVERIFY(w.waitForIdle());
        QVERIFY(!d.isPreviewSaved(session));
        if (d.preview(session).state == document::PreviewState::Ready &&
            !d.preview(session).result->nodes.empty()) {
            w.actions().saveSet->trigger();
            const auto poses = d.plan(document::PlanFrame::Panel).viewpoints();
            for (std::size_t a = 0; a < poses.size(); ++a)
                for (std::size_t b = a + 1; b < poses.size(); ++b)
                    QVERIFY(!planning::samePose(poses[a], poses[b]));
        }
        d.undoStack()->setClean();
    }

    void importOverSavedSetsAsks() {
        auto window = makeWindow();
        MainWindow& w = *window;
        document::Document& d = w.document();
        const QString plate = test::writeSampleStl(m_dir, "flat-plate");
        importThroughMenu(w, plate);
        w.actions().viewTop->trigger();
        QTest::mouseClick(&w.viewport(), Qt::RightButton, {}, centreOf(w.viewport()));
        QVERIFY(w.waitForIdle());
        w.actions().saveSet->trigger();
        QCOMPARE(d.sets().size(), std::size_t(1));
        const std::size_t n = d.sets().front().nodeCount();
        const auto mesh = d.panelMesh();

        // Cancel: nothing changes, nothing is undoable.
        m_prompts.questions.clear();
        m_prompts.choices.enqueue(-1);
        m_prompts.files.enqueue(test::writeSampleStl(m_dir, "hemisphere"));
        w.actions().importAny->trigger();
        QVERIFY(w.waitForIdle());
        QCOMPARE(m_prompts.questions.size(), 1);
        QVERIFY2(m_prompts.questions.front().contains("saved set"),
                 qPrintable(m_prompts.questions.front()));
        QCOMPARE(d.panelMesh().get(), mesh.get());
        QCOMPARE(d.sets().size(), std::size_t(1));
        QVERIFY(w.actions().undo->text().contains("Save"));

        // Start over: the sets go with the old panel, in one undo step with the import.
        m_prompts.choices.enqueue(1);
        m_prompts.files.enqueue(test::writeSampleStl(m_dir, "hemisphere"));
        w.actions().importAny->trigger();
        QVERIFY(w.waitForIdle());
        QVERIFY(d.panelMesh().get() != mesh.get());
        QVERIFY(d.sets().empty());
        QCOMPARE(w.viewport().scene().savedSetCount(), std::size_t(0));
        w.actions().undo->trigger();
        QCOMPARE(d.panelMesh().get(), mesh.get());
        QCOMPARE(d.sets().size(), std::size_t(1));
        QCOMPARE(w.viewport().scene().savedSetCount(), std::size_t(1));

        // Keep: the same plate again keeps every viewpoint on it; a panel elsewhere none.
        m_prompts.choices.enqueue(0);
        m_prompts.files.enqueue(plate);
        w.actions().importAny->trigger();
        QVERIFY(w.waitForIdle());
        QCOMPARE(d.sets().size(), std::size_t(1));
        QCOMPARE(d.sets().front().nodeCount(), n);
        QCOMPARE(d.nodesOffPanel(), std::size_t(0));
        QVERIFY(w.messages().lines().join('\n').contains(QString("%1 viewpoints kept").arg(n)));
        m_prompts.choices.enqueue(0);
        m_prompts.files.enqueue(test::writeSampleStl(m_dir, "hemisphere"));
        w.actions().importAny->trigger();
        QVERIFY(w.waitForIdle());
        QCOMPARE(d.nodesOffPanel(), std::size_t(0)); // kept ones lie on it, the rest dropped
        QVERIFY(m_prompts.errors.isEmpty());
        d.undoStack()->setClean();
    }

    void exportRefusesViewpointsOffThePanel() {
        auto window = makeWindow();
        MainWindow& w = *window;
        document::Document& d = w.document();
        importThroughMenu(w, test::writeSampleStl(m_dir, "flat-plate"));
        // A set floating 400 mm above the plate (as an old project could hold one).
        document::SavedSet floating;
        floating.name = "floating";
        auto nodes = std::make_shared<document::SetNodes>();
        for (int k = 0; k < 3; ++k) {
            planning::Node node;
            node.index = {k, 0};
            node.position = geometry::Vec3(100.0 * k, 0.0, 400.0);
            node.viewpoint = planning::viewpointAt(node.position, node.normal, node.tangent,
                                                   node.binormal, 300.0);
            nodes->nodes.push_back(node);
        }
        floating.nodes = nodes;
        d.addSet(floating);
        QCOMPARE(d.nodesOffPanel(), std::size_t(3));
        const QString program = m_dir.filePath("floating.src");
        m_prompts.errors.clear();
        m_prompts.files.enqueue(program);
        w.actions().exportProgram->trigger();
        QCOMPARE(m_prompts.errors.size(), 1);
        QVERIFY2(m_prompts.errors.front().contains("no longer lie on the panel"),
                 qPrintable(m_prompts.errors.front()));
        QVERIFY(!QFileInfo::exists(program));
        m_prompts.errors.clear();
        m_prompts.files.clear();
        d.undoStack()->setClean();
    }

    void redoKeysAndViewportKeys() {
        auto window = makeWindow();
        MainWindow& w = *window;
        document::Document& d = w.document();
        QApplication::setActiveWindow(&w);
        QVERIFY(QTest::qWaitForWindowActive(&w));
        importThroughMenu(w, test::writeSampleStl(m_dir, "flat-plate"));
        w.actions().viewTop->trigger();
        QTest::mouseClick(&w.viewport(), Qt::RightButton, {}, centreOf(w.viewport()));
        QVERIFY(w.waitForIdle());
        QVERIFY(d.sessions().front().start.has_value());

        // Ctrl+Z undoes the start point, Ctrl+Y redoes it (as Ctrl+Shift+Z does).
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(!d.sessions().front().start.has_value());
        QTest::keyClick(&w, Qt::Key_Y, Qt::ControlModifier);
        QVERIFY(d.sessions().front().start.has_value());
        QVERIFY(w.actions().redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));

        // G toggles the grid only while the 3-D view has the focus.
        const bool grid = w.actions().showGrid->isChecked();
        w.viewpointsView().setFocus();
        QTest::keyClick(&w.viewpointsView(), Qt::Key_G);
        QCOMPARE(w.actions().showGrid->isChecked(), grid);
        QVERIFY2(w.statusBar()->currentMessage().contains("3-D view"),
                 qPrintable(w.statusBar()->currentMessage()));
        const double pf = d.sessions().front().projectionFactor;
        QTest::keyClick(&w.viewpointsView(), Qt::Key_Minus);
        QCOMPARE(d.sessions().front().projectionFactor, pf);
        QTest::mouseClick(&w.viewport(), Qt::LeftButton, {}, QPoint(5, 5)); // click the view
        QVERIFY(w.viewport().hasViewFocus());
        QTest::keyClick(&w.viewport(), Qt::Key_G);
        QCOMPARE(w.actions().showGrid->isChecked(), !grid);
        // The menus still work wherever the focus is.
        w.viewpointsView().setFocus();
        w.actions().showGrid->trigger();
        QCOMPARE(w.actions().showGrid->isChecked(), grid);
        d.undoStack()->setClean();
    }

    void setsAreDrawnInTheirOwnColours() {
        auto window = makeWindow();
        MainWindow& w = *window;
        document::Document& d = w.document();
        viewport::Viewport& view = w.viewport();
        importThroughMenu(w, test::writeSampleStl(m_dir, "flat-plate"));
        w.actions().viewTop->trigger();
        QTest::mouseClick(&view, Qt::RightButton, {}, centreOf(view) - QPoint(view.width() / 4, 0));
        QVERIFY(w.waitForIdle());
        w.actions().saveSet->trigger();
        w.actions().newSession->trigger();
        QTest::mouseClick(&view, Qt::RightButton, {}, centreOf(view) + QPoint(view.width() / 3, 0));
        QVERIFY(w.waitForIdle());
        w.actions().saveSet->trigger();
        QCOMPARE(d.sets().size(), std::size_t(2));
        const auto frustumOf = [&](document::SetId id) {
            const auto ref = w.binder().refFor({id, 0});
            const viewport::SetObject* object = ref ? view.scene().set(*ref) : nullptr;
            return object ? object->style().frustum : viewport::Rgb{-1, -1, -1};
        };
        const auto same = [](const viewport::Rgb& a, const QColor& c) {
            const viewport::Rgb b = viewport::Rgb::fromQColor(c);
            return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) < 1e-4;
        };
        const document::SetId first = d.sets()[0].id, second = d.sets()[1].id;
        const QColor firstColour = d.sets()[0].colour, secondColour = d.sets()[1].colour;
        QVERIFY(firstColour != secondColour);
        QVERIFY(same(frustumOf(first), firstColour));
        QVERIFY(same(frustumOf(second), secondColour));

        // Undo and redo the second save: both keep their colours.
        w.actions().undo->trigger();
        w.actions().redo->trigger();
        QCOMPARE(d.set(second)->colour, secondColour);
        QVERIFY(same(frustumOf(second), secondColour));
        QVERIFY(same(frustumOf(first), firstColour));

        // Project tree → Colour…: undoable, drawn at once, footprints kept.
        ProjectTree& tree = w.projectTree();
        tree.setColourChooser([](QWidget*, const QColor&) { return QColor("#ff00ff"); });
        std::unique_ptr<QMenu> menu(tree.contextMenuFor(tree.setItem(first), &w));
        QAction* recolour = menu->findChild<QAction*>("recolourSet");
        QVERIFY(recolour);
        const std::size_t footprintVertices =
            view.scene().set(*w.binder().refFor({first, 0}))->footprintVertexCount();
        recolour->trigger();
        QCOMPARE(d.set(first)->colour, QColor("#ff00ff"));
        QVERIFY(same(frustumOf(first), QColor("#ff00ff")));
        QCOMPARE(view.scene().set(*w.binder().refFor({first, 0}))->footprintVertexCount(),
                 footprintVertices);
        QVERIFY(w.actions().undo->text().contains("Recolour"));
        w.actions().undo->trigger();
        QVERIFY(same(frustumOf(first), firstColour));
        w.actions().redo->trigger();
        QVERIFY(same(frustumOf(first), QColor("#ff00ff")));

        // The paper's yellow as a preference: every set yellow, its own colour kept in the data.
        w.binder().setPaperYellowSets(true);
        const viewport::Rgb yellow = viewport::savedStyle(std::nullopt).frustum;
        for (document::SetId id : {first, second}) {
            const viewport::Rgb f = frustumOf(id);
            QVERIFY(std::abs(f.r - yellow.r) + std::abs(f.g - yellow.g) + std::abs(f.b - yellow.b) <
                    1e-4);
        }
        QCOMPARE(d.set(first)->colour, QColor("#ff00ff"));
        w.binder().setPaperYellowSets(false);
        QVERIFY(same(frustumOf(second), secondColour));
        d.undoStack()->setClean();
    }

    void planPathIsNamedInTheHistory() {
        auto window = makeWindow();
        MainWindow& w = *window;
        importThroughMenu(w, test::writeSampleStl(m_dir, "flat-plate"));
        w.actions().viewTop->trigger();
        QTest::mouseClick(&w.viewport(), Qt::RightButton, {}, centreOf(w.viewport()));
        QVERIFY(w.waitForIdle());
        w.actions().saveSet->trigger();
        w.actions().planPath->trigger();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QVERIFY2(w.actions().undo->text().contains("Plan path"),
                 qPrintable(w.actions().undo->text()));
        w.document().undoStack()->setClean();
    }

    void targetCoverageStandsBesideTheAction() {
        auto window = makeWindow();
        auto* box = window->findChild<QDoubleSpinBox*>("targetCoverage");
        QVERIFY(box);
        QVERIFY(box->isVisible());
        QCOMPARE(box->parentWidget()->objectName(), QString("planToolBar"));
        box->setValue(80.0);
        QCOMPARE(QSettings().value("preferences/targetCoverage").toDouble(), 0.8);
        box->setValue(95.0);
    }

    void importMenuListsTheUsualFormatsFirst() {
        auto window = makeWindow();
        QStringList top;
        QMenu* others = nullptr;
        for (QAction* action : window->actions().importMenu->actions()) {
            if (action->menu())
                others = action->menu();
            else if (!action->isSeparator() && action != window->actions().importAny)
                top << action->text().remove(QChar(0x2026));
        }
        QCOMPARE(top, QStringList({"STL", "STEP/IGES", "OBJ", "PLY", "3MF", "glTF"}));
        QVERIFY(others);
        QCOMPARE(others->title(), QString("Other Formats"));
        QVERIFY(others->actions().size() > 10);
        for (QAction* action : others->actions())
            QVERIFY2(!top.contains(action->text().remove(QChar(0x2026))), qPrintable(action->text()));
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
