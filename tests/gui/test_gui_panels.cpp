// The docks and menus beyond the basic workflow: the criterion form built from each plugin's
// schema, invalid input refused, selection sync between the Viewpoints table and the viewport,
// outer side, travel path, export, coverage and automatic coverage through their actions.

#include "document/document.h"
#include "gui/document_binder.h"
#include "gui/parameters_dock.h"
#include "gui/task_progress.h"
#include "gui_fixtures.h"
#include "host/plugin_manager.h"
#include "pluginapi/criterion_plugin.h"
#include "viewport/scene.h"
#include "viewport/set_object.h"
#include "viewport/travel_object.h"
#include "viewport/viewport.h"
#include "widgets/coverage_regions_view.h"
#include "widgets/heatmap_legend.h"
#include "widgets/parameter_form.h"
#include "widgets/project_tree.h"
#include "widgets/viewpoints_model.h"
#include "widgets/viewpoints_view.h"

#include <QAbstractSpinBox>
#include <QActionGroup>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLineEdit>
#include <QScrollBar>
#include <QUndoStack>

using namespace geocover;
using namespace geocover::gui;

class TestGuiPanels : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    test::ScriptedPrompts m_prompts;
    std::unique_ptr<MainWindow> m_window;

    document::Document& doc() { return m_window->document(); }
    const document::StartSession& session() { return *doc().session(doc().currentSession()); }

    /// Types into a spin box editor as a user would and finishes with Return.
    static void typeInto(QWidget* editor, const QString& text) {
        auto* line = editor->findChild<QLineEdit*>();
        QVERIFY(line);
        line->selectAll();
        QTest::keyClicks(line, text);
        QTest::keyClick(line, Qt::Key_Return);
    }

private slots:
    void initTestCase() {
        test::isolateSettings();
        QVERIFY(m_dir.isValid());
    }

    // A fresh window with the plate, a start in the middle and its preview.
    void init() {
        m_window = std::make_unique<MainWindow>();
        m_window->setPrompts(m_prompts.prompts());
        m_window->resize(1400, 900);
        m_window->show();
        m_prompts.files.enqueue(test::writeSampleStl(m_dir, "flat-plate"));
        m_window->actions().importAny->trigger();
        QVERIFY(m_window->waitForIdle());
        m_window->actions().viewTop->trigger();
        viewport::Viewport& view = m_window->viewport();
        QTest::mouseClick(&view, Qt::RightButton, {}, QPoint(view.width() / 2, view.height() / 2));
        QVERIFY(m_window->waitForIdle());
        QCOMPARE(doc().preview(doc().currentSession()).state, document::PreviewState::Ready);
    }

    void cleanup() {
        doc().undoStack()->setClean(); // no prompt on close
        m_window.reset();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
    }

    void projectDockFitsItsValues() {
        // Issue 14 item 8: the session's start coordinates are read whole in the default
        // layout: the Project dock grows to its tree's values (the tree then needs no scrolling).
        auto* tree = m_window->findChild<ProjectTree*>();
        QVERIFY(tree);
        QCoreApplication::processEvents();
        QVERIFY2(tree->horizontalScrollBar()->maximum() == 0,
                 qPrintable(QString("the tree scrolls %1 px (header %2, viewport %3, dock %4)")
                                .arg(tree->horizontalScrollBar()->maximum())
                                .arg(tree->header()->length())
                                .arg(tree->viewport()->width())
                                .arg(m_window->findChild<QDockWidget*>("projectDock")->width())));
    }

    void criterionFormFollowsThePluginSchema() {
        const auto criteria = m_window->plugins().instancesOf<pluginapi::CriterionPlugin>();
        QVERIFY(criteria.size() >= 2);
        ParameterForm* form = m_window->parametersPanel().criterionForm();
        for (const auto& [record, plugin] : criteria) {
            QAction* choice = nullptr;
            for (QAction* a : m_window->actions().criterionGroup->actions())
                if (a->data().toString() == record->meta.id)
                    choice = a;
            QVERIFY(choice);
            choice->trigger(); // Plan → Stoppage Criterion
            QCOMPARE(session().criterionId, record->meta.id);
            QVERIFY(choice->isChecked());
            const pluginapi::ParameterSchema schema = plugin->parameters();
            QCOMPARE(form->schema().size(), schema.size());
            for (const pluginapi::ParameterSpec& spec : schema) {
                QWidget* editor = form->findChild<QWidget*>(spec.key);
                QVERIFY2(editor, qPrintable(spec.key));
                QCOMPARE(session().criterionParameters.value(spec.key), spec.defaultValue);
            }
        }
    }

    void formEditsAreUndoableAndInvalidInputIsRefused() {
        for (QAction* a : m_window->actions().criterionGroup->actions())
            if (a->data().toString() == "direct")
                a->trigger();
        ParameterForm* form = m_window->parametersPanel().criterionForm();
        QWidget* rmax = form->editor("rmax");
        QVERIFY(rmax);
        typeInto(rmax, "1.5");
        QCOMPARE(session().criterionParameters.value("rmax").toDouble(), 1.5);
        m_window->actions().undo->trigger();
        QCOMPARE(session().criterionParameters.value("rmax").toDouble(), 1.2);
        QCOMPARE(qobject_cast<QAbstractSpinBox*>(rmax)->text().toDouble(), 1.2);

        const int undoCount = doc().undoStack()->count();
        typeInto(rmax, "abc");
        QCOMPARE(session().criterionParameters.value("rmax").toDouble(), 1.2);
        typeInto(rmax, "99");
        QCOMPARE(session().criterionParameters.value("rmax").toDouble(), 1.2);
        QVERIFY(!form->isValid());
        QVERIFY2(form->errorText().contains("rmax"), qPrintable(form->errorText()));
        QCOMPARE(doc().undoStack()->count(), undoCount); // nothing reached the document
    }

    void tableAndViewportSelectEachOther() {
        m_window->actions().saveSet->trigger();
        QCOMPARE(doc().sets().size(), std::size_t(1));
        // The saved preview is not drawn over its set, also before it is recomputed.
        QVERIFY(!m_window->viewport().scene().previewObject() ||
                m_window->viewport().scene().previewObject()->size() == 0);
        QVERIFY(m_window->waitForIdle());
        const document::SavedSet& set = doc().sets().front();
        QVERIFY(set.nodeCount() > 3);
        ViewpointsView& table = m_window->viewpointsView();
        auto* model = qobject_cast<ViewpointsModel*>(table.model());
        QVERIFY(model);

        // Table → viewport.
        const int row = model->rowOf(ViewpointKey{set.id, 3});
        QVERIFY(row >= 0);
        table.selectRow(row);
        const auto ref = m_window->binder().refFor(ViewpointKey{set.id, 3});
        QVERIFY(ref);
        QCOMPARE(m_window->viewport().highlightedViewpoint(), ref);

        // Viewport → table: a left click on the camera glyph of node 2.
        viewport::Viewport& view = m_window->viewport();
        const auto at = view.projectToWidget(set.nodes->nodes[2].viewpoint.position);
        QVERIFY(at);
        QTest::mouseClick(&view, Qt::LeftButton, {}, at->toPoint());
        const auto selected = table.selectionModel()->selectedRows();
        QCOMPARE(selected.size(), 1);
        QCOMPARE(model->keyAt(selected.front().row()), std::optional(ViewpointKey{set.id, 2}));
        QCOMPARE(view.highlightedViewpoint(), m_window->binder().refFor(ViewpointKey{set.id, 2}));
    }

    void flipOuterSideIsAnUndoableDocumentChange() {
        QVERIFY(!doc().outerSideFlipped());
        m_window->actions().flipOuterSide->trigger();
        QVERIFY(doc().outerSideFlipped());
        m_window->actions().undo->trigger();
        QVERIFY(!doc().outerSideFlipped());
        QVERIFY(!m_window->actions().flipOuterSide->isChecked());
    }

    void travelPathAndProgramExport() {
        m_window->actions().saveSet->trigger();
        m_window->actions().planPath->trigger();
        QVERIFY(!doc().travelSettings().result.isEmpty());
        QVERIFY(m_window->viewport().scene().travelObject().path().size() >=
                doc().sets().front().nodeCount());
        for (QAction* a : m_window->actions().postGroup->actions())
            if (a->data().toString() == "kuka-krl")
                a->trigger();
        QCOMPARE(doc().exportSettings().postId, QString("kuka-krl"));
        const QString program = m_dir.filePath("inspect.src");
        m_prompts.files.enqueue(program);
        m_window->actions().exportProgram->trigger();
        QVERIFY(QFileInfo(program).size() > 100);
        QFile file(program);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readAll().contains("DEF inspect"));
    }

    void coverageEvaluationAndAutomaticCoverage() {
        m_window->actions().saveSet->trigger();
        m_window->actions().evaluateCoverage->trigger();
        QVERIFY(m_window->waitForIdle());
        QVERIFY(m_window->coverage().has_value());
        const double oneSet = m_window->coverage()->coverage;
        QVERIFY(oneSet > 0.2 && oneSet <= 1.0);
        // The Coverage Regions dock lists every uncovered and uncoverable region; a click on
        // one flies the view there.
        auto* regions = m_window->findChild<gui::CoverageRegionsView*>("coverageRegions");
        QVERIFY(regions);
        const auto& found = *m_window->coverage();
        QVERIFY(!found.uncovered.empty());
        QCOMPARE(regions->regionCount(),
                 static_cast<int>(found.uncovered.size() + found.uncoverable.size()));
        int chosen = 0;
        geometry::Vec3 centroid = geometry::Vec3::Zero();
        connect(regions, &gui::CoverageRegionsView::regionChosen, this,
                [&](const geometry::Vec3& c, int) {
                    centroid = c;
                    ++chosen;
                });
        QTreeWidgetItem* first = regions->topLevelItem(0)->child(0);
        emit regions->itemClicked(first, 0);
        QCOMPARE(chosen, 1);
        QVERIFY((centroid - found.uncovered.front().centroid).norm() < 1e-6);
        QVERIFY(m_window->statusSummary().contains("Coverage"));

        m_window->actions().autoCoverage->trigger();
        QVERIFY(m_window->taskProgress().isRunning());
        QVERIFY(m_window->waitForIdle(300000));
        QVERIFY(!m_window->taskProgress().isRunning());
        QVERIFY(doc().sets().size() > 1);
        QVERIFY(m_window->coverage().has_value());
        QVERIFY(m_window->coverage()->coverage > oneSet);
        // Complete whatever the session's pf: the target is of the coverable zone.
        const double target = m_window->findChild<QDoubleSpinBox*>("targetCoverage")->value();
        QVERIFY(m_window->coverage()->coverableCoverage >= target / 100.0 - 1e-9);
        // The legend names the figures of the heat map it explains.
        auto* legend = m_window->findChild<gui::HeatmapLegend*>("heatmapLegend");
        QVERIFY(legend && legend->isVisibleTo(m_window.get()));
        QVERIFY(legend->summary().contains("coverable"));

        // Fill Gaps after deleting a set leaves a hole: one undo step adds a "gap fill" set.
        const std::size_t before = doc().sets().size();
        doc().deleteSet(doc().sets().front().id);
        m_window->actions().fillGaps->trigger();
        QVERIFY(m_window->waitForIdle(300000));
        QCOMPARE(doc().sets().size(), before);
        QCOMPARE(doc().sets().back().name, QString("gap fill"));
        QVERIFY(m_window->coverage()->coverableCoverage >= target / 100.0 - 1e-9);
    }
};

QTEST_MAIN(TestGuiPanels)
#include "test_gui_panels.moc"
