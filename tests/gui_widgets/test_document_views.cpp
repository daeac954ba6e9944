// ViewpointsModel, ViewpointsView and ProjectTree against a real Document (flat plate from the
// geometry test kit, real criterion plugins): rows follow previews, saved sets, undo and redo;
// world coordinates follow the placement; tree items follow and drive the document.

#include "document/document.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "host/plugin_criterion_provider.h"
#include "host/plugin_manager.h"
#include "test_meshes.h"
#include "widgets/project_tree.h"
#include "widgets/viewpoints_model.h"
#include "widgets/viewpoints_view.h"

#include <QAction>
#include <QFileInfo>
#include <QJsonArray>
#include <QLocale>
#include <QMenu>
#include <QSignalSpy>
#include <QTest>
#include <QHeaderView>
#include <QTreeWidgetItemIterator>
#include <QScrollBar>
#include <QUndoStack>
#include <cmath>
#include <numbers>

using namespace geocover;
using gui::ProjectTree;
using gui::ViewpointKey;
using gui::ViewpointsModel;

namespace {

/// Rotation by 90° about X (y → z, z → −y), then a translation: normals change too.
Eigen::Matrix4d turnedAndMoved() {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    m.topRightCorner<3, 1>() << 100.0, -50.0, 1000.0;
    return m;
}

double cell(const ViewpointsModel& model, int row, int column) {
    return model.data(model.index(row, column), Qt::EditRole).toDouble();
}

} // namespace

class TestDocumentViews : public QObject {
    Q_OBJECT

    std::unique_ptr<host::PluginManager> m_plugins;
    std::unique_ptr<host::PluginCriterionProvider> m_criteria;
    std::shared_ptr<const geometry::PanelMesh> m_plate;

    /// A document with the plate, one session at the plate's centre and its ready preview.
    std::unique_ptr<document::Document> makeDocument(document::SessionId* session) {
        auto doc = std::make_unique<document::Document>(m_criteria.get());
        doc->importPanel(m_plate, QStringLiteral("/panels/plate.stl"), QStringLiteral("mm"), {});
        *session = doc->addSession(geometry::locateOnSurface(*m_plate, {0.0, 0.0, 0.0}));
        doc->requestPreview(*session);
        doc->waitForPreview();
        return doc;
    }

    static int previewSize(const document::Document& doc) {
        const auto& result = doc.preview(doc.currentSession()).result;
        return result ? static_cast<int>(result->nodes.size()) : 0;
    }

    static int setRows(const document::Document& doc) {
        int rows = 0;
        for (const document::SavedSet& s : doc.sets())
            rows += static_cast<int>(s.nodeCount());
        return rows;
    }

private slots:
    void initTestCase() {
        m_plugins = std::make_unique<host::PluginManager>(
            QStringList{QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins")});
        m_plugins->discover();
        m_criteria = std::make_unique<host::PluginCriterionProvider>(*m_plugins);
        QVERIFY(m_criteria->ids().contains(QStringLiteral("direct")));
        m_plate = testing::makePanel(testing::plate(-500.0, 500.0, -300.0, 300.0, 20, 12));
    }

    void previewThenSavedSets() {
        document::SessionId session = document::SessionId::None;
        auto doc = makeDocument(&session);
        ViewpointsModel model(doc.get());
        const int preview = previewSize(*doc);
        QVERIFY(preview > 4); // a grid of viewpoints over 1000 × 600 mm
        QCOMPARE(model.rowCount(), preview);
        QCOMPARE(model.columnCount(), int(ViewpointsModel::ColumnCount));
        QCOMPARE(model.data(model.index(0, ViewpointsModel::SetColumn)).toString(),
                 QStringLiteral("Preview"));
        QCOMPARE(model.keyAt(0), std::optional<ViewpointKey>(ViewpointKey{document::SetId::None, 0}));
        QCOMPARE(model.data(model.index(0, ViewpointsModel::IColumn), Qt::EditRole).toInt(), 0);
        QCOMPARE(model.data(model.index(0, ViewpointsModel::JColumn), Qt::EditRole).toInt(), 0);

        QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
        const document::SetId first = doc->savePreview(session, QStringLiteral("first"));
        QCOMPARE(inserted.count(), 1);
        QCOMPARE(model.rowCount(), previewSize(*doc) + setRows(*doc));
        const int firstRow = model.rowOf({first, 0});
        QCOMPARE(firstRow, previewSize(*doc)); // sets follow the preview
        QCOMPARE(model.data(model.index(firstRow, ViewpointsModel::SetColumn)).toString(),
                 QStringLiteral("first"));
        QCOMPARE(model.data(model.index(firstRow, ViewpointsModel::SetColumn), Qt::DecorationRole)
                     .value<QColor>(),
                 doc->set(first)->colour);

        // A second session elsewhere, saved too: its rows come after the first set's.
        const document::SessionId second =
            doc->addSession(geometry::locateOnSurface(*m_plate, {-400.0, -250.0, 0.0}));
        QCOMPARE(doc->currentSession(), second);
        QCOMPARE(model.rowCount(), setRows(*doc)); // the new session has no preview yet
        doc->requestPreview(second);
        doc->waitForPreview();
        QCOMPARE(model.rowCount(), previewSize(*doc) + setRows(*doc));
        const document::SetId other = doc->savePreview(second, QStringLiteral("second"));
        QCOMPARE(model.rowCount(), previewSize(*doc) + setRows(*doc));
        QCOMPARE(model.rowOf({other, 0}),
                 previewSize(*doc) + static_cast<int>(doc->set(first)->nodeCount()));

        // Every row round-trips through its key; nothing outside the table has one.
        for (int row = 0; row < model.rowCount(); ++row) {
            const std::optional<ViewpointKey> key = model.keyAt(row);
            QVERIFY(key);
            QCOMPARE(model.rowOf(*key), row);
        }
        QVERIFY(!model.keyAt(model.rowCount()));
        QVERIFY(!model.keyAt(-1));
        QCOMPARE(model.rowOf({document::SetId{idValue(other) + 100}, 0}), -1);
        QCOMPARE(model.rowOf({first, int(doc->set(first)->nodeCount())}), -1);

        // Back to the first session: its preview was saved, so it shows none (issue 14: no
        // leftover preview to save twice) until the session changes.
        doc->setCurrentSession(session);
        QCOMPARE(previewSize(*doc), 0);
        QCOMPARE(model.rowCount(), setRows(*doc));
        doc->stepProjectionFactor(session, -1);
        doc->requestPreview(session);
        doc->waitForPreview();
        QVERIFY(previewSize(*doc) > 0);
        QCOMPARE(model.rowCount(), previewSize(*doc) + setRows(*doc));
    }

    void undoAndRedoMoveRows() {
        document::SessionId session = document::SessionId::None;
        auto doc = makeDocument(&session);
        ViewpointsModel model(doc.get());
        const int preview = previewSize(*doc);
        const document::SetId set = doc->savePreview(session, QStringLiteral("kept"));
        const int count = static_cast<int>(doc->set(set)->nodeCount());
        QCOMPARE(count, preview);
        QCOMPARE(model.rowCount(), previewSize(*doc) + count);

        QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
        doc->deleteSet(set);
        QCOMPARE(removed.count(), 1);
        QCOMPARE(removed.front().at(1).toInt(), previewSize(*doc));
        QCOMPARE(removed.front().at(2).toInt(), previewSize(*doc) + count - 1);
        QCOMPARE(model.rowCount(), previewSize(*doc));
        doc->undoStack()->undo();
        QCOMPARE(model.rowCount(), previewSize(*doc) + count);
        QCOMPARE(model.rowOf({set, count - 1}), previewSize(*doc) + count - 1);
        doc->undoStack()->redo();
        QCOMPARE(model.rowCount(), previewSize(*doc));
        doc->undoStack()->undo(); // the delete
        doc->undoStack()->undo(); // the save
        QCOMPARE(model.rowCount(), previewSize(*doc));
        QCOMPARE(model.rowOf({set, 0}), -1);

        QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
        doc->clear();
        QCOMPARE(reset.count(), 1);
        QCOMPARE(model.rowCount(), 0);
    }

    void worldCoordinatesFollowThePlacement() {
        document::SessionId session = document::SessionId::None;
        auto doc = makeDocument(&session);
        ViewpointsModel model(doc.get());
        const document::SetId set = doc->savePreview(session, QStringLiteral("placed"));
        const int row = model.rowOf({set, 1});
        QVERIFY(row >= 0);
        const planning::Node& node = doc->set(set)->nodes->nodes[1];
        QCOMPARE(cell(model, row, ViewpointsModel::XColumn), node.position.x());
        QVERIFY(std::abs(cell(model, row, ViewpointsModel::ZColumn)) < 1e-9); // on the plate
        QVERIFY(std::abs(cell(model, row, ViewpointsModel::NzColumn) - 1.0) < 1e-12);
        // Issue 14: the point and where the camera stands, each named in its header.
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY(std::abs(cell(model, row, ViewpointsModel::CameraXColumn + axis) -
                             node.viewpoint.position[axis]) < 1e-9);
        QVERIFY(cell(model, row, ViewpointsModel::CameraZColumn) > 100.0); // stand-off above
        QCOMPARE(model.headerData(ViewpointsModel::XColumn, Qt::Horizontal).toString(),
                 QStringLiteral("Point X (mm)"));
        QCOMPARE(model.headerData(ViewpointsModel::CameraZColumn, Qt::Horizontal).toString(),
                 QStringLiteral("Camera Z (mm)"));
        QVERIFY(model.headerData(ViewpointsModel::CameraXColumn, Qt::Horizontal, Qt::ToolTipRole)
                    .toString()
                    .contains("robot"));

        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        doc->setPlacement(turnedAndMoved());
        QVERIFY(changed.count() >= 1);
        // (x, y, 0) → (x + 100, −0 − 50, y + 1000); the normal +z → −y.
        QVERIFY(std::abs(cell(model, row, ViewpointsModel::XColumn) - (node.position.x() + 100.0)) <
                1e-9);
        QVERIFY(std::abs(cell(model, row, ViewpointsModel::YColumn) - (-50.0)) < 1e-9);
        QVERIFY(std::abs(cell(model, row, ViewpointsModel::ZColumn) -
                         (node.position.y() + 1000.0)) < 1e-9);
        QVERIFY(std::abs(cell(model, row, ViewpointsModel::NxColumn)) < 1e-12);
        QVERIFY(std::abs(cell(model, row, ViewpointsModel::NyColumn) + 1.0) < 1e-12);
        QVERIFY(std::abs(cell(model, row, ViewpointsModel::NzColumn)) < 1e-12);
        QCOMPARE(model.data(model.index(row, ViewpointsModel::XColumn)).toString(),
                 QLocale().toString(node.position.x() + 100.0, 'f', 1));
        doc->undoStack()->undo();
        QCOMPARE(cell(model, row, ViewpointsModel::XColumn), node.position.x());
    }

    void viewReportsUserSelectionOnly() {
        document::SessionId session = document::SessionId::None;
        auto doc = makeDocument(&session);
        const document::SetId set = doc->savePreview(session, QStringLiteral("picked"));
        gui::ViewpointsView view(doc.get());
        view.resize(800, 400);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QVERIFY(!view.isSortingEnabled());
        QCOMPARE(view.selectionBehavior(), QAbstractItemView::SelectRows);
        QCOMPARE(view.selectionMode(), QAbstractItemView::SingleSelection);
        QSignalSpy selected(&view, &gui::ViewpointsView::viewpointSelected);

        const ViewpointKey key{set, 2};
        view.selectViewpoint(key);
        QCOMPARE(selected.count(), 0); // programmatic: not echoed
        QCOMPARE(view.selectedViewpoint(), std::optional<ViewpointKey>(key));
        QCOMPARE(view.currentIndex().row(), view.viewpointsModel()->rowOf(key));

        const QModelIndex first = view.model()->index(0, ViewpointsModel::XColumn);
        QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, view.visualRect(first).center());
        QCOMPARE(selected.count(), 1);
        // The saved preview is empty: the first row is the set's first viewpoint.
        QCOMPARE(selected.takeFirst().front().value<std::optional<ViewpointKey>>(),
                 std::optional<ViewpointKey>(ViewpointKey{set, 0}));

        view.selectViewpoint(key);
        doc->deleteSet(set); // the selected row goes away
        QCOMPARE(selected.count(), 1);
        QCOMPARE(selected.takeFirst().front().value<std::optional<ViewpointKey>>(),
                 std::optional<ViewpointKey>());
        QVERIFY(!view.selectedViewpoint());         // not moved to a neighbour
        view.selectViewpoint(ViewpointKey{set, 0}); // gone: clears, silently
        QVERIFY(!view.selectedViewpoint());
        QCOMPARE(selected.count(), 0);
    }

    void treeShowsTheProject() {
        document::SessionId session = document::SessionId::None;
        auto doc = makeDocument(&session);
        ProjectTree tree(doc.get());
        QCOMPARE(tree.panelItem()->text(1), QStringLiteral("plate.stl"));
        QStringList panelInfo;
        for (int i = 0; i < tree.panelItem()->childCount(); ++i)
            panelInfo << tree.panelItem()->child(i)->text(1);
        QVERIFY(panelInfo.contains(QLocale().toString(qlonglong(20 * 12 * 2)))); // triangles
        QVERIFY(panelInfo.contains(QStringLiteral("mm")));

        QCOMPARE(tree.sessionsItem()->childCount(), 1);
        QTreeWidgetItem* first = tree.sessionItem(session);
        QVERIFY(first);
        QCOMPARE(first->text(0), QStringLiteral("Session %1 — pf 1.10, direct").arg(idValue(session)));
        QVERIFY(first->text(1).contains(QLocale().toString(0.0, 'f', 1)));
        QVERIFY(first->font(0).bold());

        const document::SessionId second =
            doc->addSession(geometry::locateOnSurface(*m_plate, {200.0, 100.0, 0.0}));
        QCOMPARE(tree.sessionsItem()->childCount(), 2);
        QVERIFY(!tree.sessionItem(session)->font(0).bold());
        QVERIFY(tree.sessionItem(second)->font(0).bold());
        doc->setProjectionFactor(second, 0.9);
        QVERIFY(tree.sessionItem(second)->text(0).contains(QLocale().toString(0.9, 'f', 2)));
        doc->setPlacement(turnedAndMoved()); // (200, 100, 0) → (300, −50, 1100)
        QVERIFY2(tree.sessionItem(second)->text(1).contains(QLocale().toString(1100.0, 'f', 1)),
                 qPrintable(tree.sessionItem(second)->text(1)));

        // Activating a session (Enter on it) makes it the document's current one.
        QSignalSpy activated(&tree, &ProjectTree::sessionActivated);
        tree.setCurrentItem(tree.sessionItem(session));
        QTest::keyClick(&tree, Qt::Key_Return);
        QCOMPARE(activated.count(), 1);
        QCOMPARE(activated.front().front().value<document::SessionId>(), session);
        QCOMPARE(doc->currentSession(), session);
        QVERIFY(tree.sessionItem(session)->font(0).bold());

        doc->removeSession(second);
        QVERIFY(!tree.sessionItem(second));
        doc->undoStack()->undo();
        QVERIFY(tree.sessionItem(second));

        QCOMPARE(tree.travelItem()->text(1), doc->travelSettings().plannerId);
        document::TravelSettings travel = doc->travelSettings();
        travel.plannerId = QStringLiteral("tsp");
        travel.result = QJsonObject{{"order", QJsonArray{1, 2, 3, 4, 5}}, {"length_mm", 1234.0}};
        doc->setTravelSettings(travel);
        QCOMPARE(tree.travelItem()->text(1), QStringLiteral("tsp"));
        QStringList travelInfo;
        for (int i = 0; i < tree.travelItem()->childCount(); ++i)
            travelInfo << tree.travelItem()->child(i)->text(1);
        QVERIFY2(travelInfo.contains(QLocale().toString(5)), qPrintable(travelInfo.join(',')));
    }

    void treeNeverCutsAValue() {
        // Issue 14 item 8: a start far from the origin ("11,818 mm") shown whole whatever the
        // dock's width: the value column is as wide as its widest text and a narrow tree
        // scrolls sideways; shrinking and growing again changes nothing.
        document::SessionId session = document::SessionId::None;
        auto doc = makeDocument(&session);
        Eigen::Matrix4d far = Eigen::Matrix4d::Identity();
        far(0, 3) = 11818.0;
        far(1, 3) = -20475.5;
        doc->setPlacement(far);
        ProjectTree tree(doc.get());
        tree.expandAll();
        tree.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tree));
        const auto widestValue = [&] {
            int widest = 0;
            QTreeWidgetItemIterator it(&tree);
            for (; *it; ++it)
                widest = std::max(widest, tree.fontMetrics().horizontalAdvance((*it)->text(1)));
            return widest;
        };
        QVERIFY(tree.sessionItem(session)->text(1).contains(QLocale().toString(11818.0, 'f', 1)));
        for (const int width : {240, 900, 240}) {
            tree.resize(width, 400);
            QCoreApplication::processEvents();
            QVERIFY2(tree.header()->sectionSize(1) >= widestValue(),
                     qPrintable(QString("value column %1 px for %2 px of text at width %3")
                                    .arg(tree.header()->sectionSize(1))
                                    .arg(widestValue())
                                    .arg(width)));
            QCOMPARE(tree.textElideMode(), Qt::ElideNone);
        }
        QVERIFY(tree.horizontalScrollBar()->maximum() > 0); // narrow: it scrolls, it does not cut
        QCOMPARE(tree.sessionItem(session)->toolTip(1), tree.sessionItem(session)->text(1));
    }

    void treeEditsSetsThroughTheDocument() {
        document::SessionId session = document::SessionId::None;
        auto doc = makeDocument(&session);
        ProjectTree tree(doc.get());
        QSignalSpy selected(&tree, &ProjectTree::setSelected);
        const document::SetId set = doc->savePreview(session, QStringLiteral("alpha"));
        QTreeWidgetItem* item = tree.setItem(set);
        QVERIFY(item);
        QCOMPARE(item->text(0), QStringLiteral("alpha"));
        QCOMPARE(item->checkState(0), Qt::Checked);
        const QImage swatch = item->icon(0).pixmap(12, 12).toImage();
        QCOMPARE(swatch.pixelColor(6, 6).rgb(), doc->set(set)->colour.rgb());

        // The check box is the set's visibility, undoable.
        item->setCheckState(0, Qt::Unchecked);
        QVERIFY(!doc->set(set)->visible);
        doc->undoStack()->undo();
        QVERIFY(doc->set(set)->visible);
        QCOMPARE(tree.setItem(set)->checkState(0), Qt::Checked);
        doc->undoStack()->redo();
        QCOMPARE(tree.setItem(set)->checkState(0), Qt::Unchecked);

        // Renames: through the API, shown; through the item (inline edit), undoable.
        doc->renameSet(set, QStringLiteral("beta"));
        QCOMPARE(tree.setItem(set)->text(0), QStringLiteral("beta"));
        tree.setItem(set)->setText(0, QStringLiteral("  gamma "));
        QCOMPARE(doc->set(set)->name, QStringLiteral("gamma"));
        QCOMPARE(tree.setItem(set)->text(0), QStringLiteral("gamma"));
        tree.setItem(set)->setText(0, QString()); // an empty name is refused
        QCOMPARE(doc->set(set)->name, QStringLiteral("gamma"));
        QCOMPARE(tree.setItem(set)->text(0), QStringLiteral("gamma"));
        doc->undoStack()->undo();
        QCOMPARE(tree.setItem(set)->text(0), QStringLiteral("beta"));
        QVERIFY(tree.setItem(set)->flags().testFlag(Qt::ItemIsEditable));

        // Selecting reports the set; selectSet() does not echo.
        selected.clear();
        tree.setCurrentItem(tree.setItem(set));
        QCOMPARE(selected.count(), 1);
        QCOMPARE(selected.takeFirst().front().value<document::SetId>(), set);
        tree.setCurrentItem(tree.sessionsItem());
        QCOMPARE(selected.takeFirst().front().toInt(), 0);
        tree.selectSet(set);
        QCOMPARE(selected.count(), 0);
        QCOMPARE(tree.currentItem(), tree.setItem(set));

        // Context menu: Rename… and Delete, the latter undoable.
        std::unique_ptr<QMenu> menu(tree.contextMenuFor(tree.setItem(set), nullptr));
        QVERIFY(menu);
        QVERIFY(!tree.contextMenuFor(tree.panelItem(), nullptr));
        QAction* remove = menu->findChild<QAction*>(QStringLiteral("deleteSet"));
        QVERIFY(remove && menu->findChild<QAction*>(QStringLiteral("renameSet")));
        remove->trigger();
        QVERIFY(!doc->set(set));
        QVERIFY(!tree.setItem(set));
        QCOMPARE(selected.takeFirst().front().toInt(), 0); // the selected set went away
        doc->undoStack()->undo();
        QVERIFY(tree.setItem(set));
        QCOMPARE(tree.setItem(set)->text(0), QStringLiteral("beta"));

        doc->clear();
        QCOMPARE(tree.setsItem()->childCount(), 0);
        QCOMPARE(tree.sessionsItem()->childCount(), 0);
        QCOMPARE(tree.panelItem()->childCount(), 0);
    }
};

QTEST_MAIN(TestDocumentViews)
#include "test_document_views.moc"
