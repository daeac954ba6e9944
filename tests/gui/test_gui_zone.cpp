// Plan → Edit Inspection Zone, driven with the mouse as an engineer would (offscreen: picking is
// the viewport's own ray cast): box, patch and brush, Ctrl removes, each stroke one undo step,
// the panel shows the zone while editing, a refused edit leaves the zone as it was, and
// Evaluate Coverage then counts the edited zone only.

#include "document/document.h"
#include "geometry/panel_mesh.h"
#include "gui/zone_editor.h"
#include "gui_fixtures.h"
#include "viewport/panel_object.h"
#include "viewport/scene.h"
#include "viewport/viewport.h"
#include "widgets/message_log.h"
#include "widgets/zone_tools.h"

#include <QDockWidget>
#include <QUndoStack>
#include <algorithm>

using namespace geocover;
using namespace geocover::gui;

namespace {

enum class Skin { Top, Bottom, Rim };

Skin skinOf(const geometry::PanelMesh& mesh, std::size_t face) {
    const double nz = mesh.faceNormal(static_cast<std::int32_t>(face)).z();
    return nz > 0.9 ? Skin::Top : nz < -0.9 ? Skin::Bottom : Skin::Rim;
}

std::size_t count(const planning::FaceMask& zone, const geometry::PanelMesh& mesh, Skin skin) {
    std::size_t n = 0;
    for (std::size_t f = 0; f < zone.size(); ++f)
        n += zone[f] && skinOf(mesh, f) == skin;
    return n;
}

std::size_t facesOf(const geometry::PanelMesh& mesh, Skin skin) {
    return count(planning::FaceMask(mesh.faceCount(), 1), mesh, skin);
}

} // namespace

class TestGuiZone : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    test::ScriptedPrompts m_prompts;
    std::unique_ptr<MainWindow> m_window;

    document::Document& doc() { return m_window->document(); }
    viewport::Viewport& view() { return m_window->viewport(); }
    const geometry::PanelMesh& mesh() { return *doc().panelMesh(); }
    const planning::FaceMask& zone() { return doc().inspectionZone(); }

    QPoint centre() { return QPoint(view().width() / 2, view().height() / 2); }

    void drag(QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {}) {
        QTest::mousePress(&view(), Qt::LeftButton, modifiers, from);
        constexpr int kSteps = 12;
        for (int k = 1; k <= kSteps; ++k) {
            const QPoint at = from + (to - from) * k / kSteps;
            QMouseEvent move(QEvent::MouseMove, QPointF(at), view().mapToGlobal(QPointF(at)),
                             Qt::NoButton, Qt::LeftButton, modifiers);
            QCoreApplication::sendEvent(&view(), &move);
        }
        QTest::mouseRelease(&view(), Qt::LeftButton, modifiers, to);
    }

private slots:
    void initTestCase() {
        test::isolateSettings();
        QVERIFY(m_dir.isValid());
    }

    // A fresh window with a 5 mm thin solid plate seen from the top, zone editing on.
    void init() {
        samples::SampleOptions options;
        options.thickness = 5.0;
        options.density = 0.5;
        const QString path = m_dir.filePath("solid-plate.stl");
        io::writeStlBinary(samples::makeSample("flat-plate", options), path.toStdString());
        m_window = std::make_unique<MainWindow>();
        m_window->setPrompts(m_prompts.prompts());
        m_window->resize(1400, 900);
        m_window->show();
        m_prompts.files.enqueue(path);
        m_window->actions().importAny->trigger();
        QVERIFY(m_window->waitForIdle());
        m_window->actions().viewTop->trigger();
        m_window->actions().editZone->setChecked(true);
        QVERIFY(view().strokeMode());
    }

    void cleanup() {
        doc().undoStack()->setClean(); // no prompt on close
        m_window.reset();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
    }

    void editModeShowsTheZoneAndGivesTheButtonBack() {
        auto* dock = m_window->findChild<QDockWidget*>("zoneDock");
        QVERIFY(dock && dock->isVisible());
        // The default zone of a thin solid is its top skin: that is what the panel shows.
        QCOMPARE(count(zone(), mesh(), Skin::Top), facesOf(mesh(), Skin::Top));
        QCOMPARE(count(zone(), mesh(), Skin::Bottom), std::size_t{0});
        const auto& colours = view().scene().panelObject().faceColours();
        QCOMPARE(colours.size(), mesh().faceCount());
        for (std::size_t f = 0; f < colours.size(); ++f)
            QCOMPARE(colours[f] == ZoneEditor::inZoneColour(), zone()[f] != 0);
        QVERIFY(m_window->zoneTools().summary().contains("default"));

        m_window->actions().editZone->setChecked(false);
        QVERIFY(!dock->isVisible());
        QVERIFY(!view().strokeMode());
        QVERIFY(view().scene().panelObject().faceColours().empty()); // no heat map to restore
    }

    void ctrlBoxRemovesWhatItSeesOnly() {
        m_window->zoneTools().setTool(ZoneTools::Tool::Box);
        const int steps = doc().undoStack()->count();
        // Ctrl + box over the left half of the view: the top skin's left half leaves the zone.
        drag(QPoint(1, 1), QPoint(view().width() / 2, view().height() - 2), Qt::ControlModifier);
        QCOMPARE(doc().undoStack()->count(), steps + 1);
        QCOMPARE(doc().undoStack()->undoText(), QStringLiteral("Remove box from zone"));
        const std::size_t top = facesOf(mesh(), Skin::Top);
        const std::size_t left = count(zone(), mesh(), Skin::Top);
        QVERIFY2(left > top * 4 / 10 && left < top * 6 / 10,
                 qPrintable(QString("%1 of %2 top faces left").arg(left).arg(top)));
        QVERIFY(doc().hasCustomZone());
        QVERIFY(m_window->zoneTools().summary().contains("edited"));

        // A box over the whole view adds the top skin back, never the hidden bottom skin.
        drag(QPoint(1, 1), QPoint(view().width() - 2, view().height() - 2));
        QCOMPARE(count(zone(), mesh(), Skin::Top), top);
        QCOMPARE(count(zone(), mesh(), Skin::Bottom), std::size_t{0});

        doc().undoStack()->undo();
        QCOMPARE(count(zone(), mesh(), Skin::Top), left);
        doc().undoStack()->undo();
        QVERIFY(!doc().hasCustomZone());
    }

    void patchClickTakesTheWholeSkinAndAnEmptyZoneIsRefused() {
        m_window->zoneTools().setTool(ZoneTools::Tool::Patch);
        const int steps = doc().undoStack()->count();
        // Removing the top skin would leave nothing to inspect: refused, said, nothing changed.
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::ControlModifier, centre());
        QCOMPARE(doc().undoStack()->count(), steps);
        QVERIFY(!doc().hasCustomZone());
        QVERIFY(m_window->messages().lines().join('\n').contains("Inspection zone"));
        const auto& colours = view().scene().panelObject().faceColours();
        QCOMPARE(colours[0] == ZoneEditor::inZoneColour(), zone()[0] != 0);

        // Whole panel, then Ctrl + click on the top: bottom skin and rims remain.
        emit m_window->zoneTools().wholePanelRequested();
        QCOMPARE(std::count(zone().begin(), zone().end(), 1),
                 static_cast<std::ptrdiff_t>(mesh().faceCount()));
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::ControlModifier, centre());
        QCOMPARE(count(zone(), mesh(), Skin::Top), std::size_t{0});
        QCOMPARE(count(zone(), mesh(), Skin::Bottom), facesOf(mesh(), Skin::Bottom));
        QCOMPARE(doc().undoStack()->undoText(), QStringLiteral("Remove patch from zone"));
        // A click adds it back: one patch, the whole skin bounded by the sharp rim edges.
        QTest::mouseClick(&view(), Qt::LeftButton, {}, centre());
        QCOMPARE(count(zone(), mesh(), Skin::Top), facesOf(mesh(), Skin::Top));
    }

    void brushStrokeErasesABandAroundItsPath() {
        m_window->zoneTools().setTool(ZoneTools::Tool::Brush);
        m_window->zoneTools().setBrushRadiusMm(40.0);
        const int steps = doc().undoStack()->count();
        drag(centre() - QPoint(150, 0), centre() + QPoint(150, 0), Qt::ControlModifier);
        QCOMPARE(doc().undoStack()->count(), steps + 1); // the whole stroke: one step
        QCOMPARE(doc().undoStack()->undoText(), QStringLiteral("Erase from zone"));
        const std::size_t top = facesOf(mesh(), Skin::Top);
        const std::size_t left = count(zone(), mesh(), Skin::Top);
        QVERIFY2(left < top && left > top / 2,
                 qPrintable(QString("%1 of %2 top faces left").arg(left).arg(top)));
        // What left the zone lies near the stroke: within the radius (and a face) of the
        // plate's middle line y = 0 seen from the top.
        const geometry::TriangleMesh& m = mesh().mesh();
        for (std::size_t f = 0; f < zone().size(); ++f) {
            if (zone()[f] || skinOf(mesh(), f) != Skin::Top)
                continue;
            const auto& t = m.triangles[f];
            const double y =
                (m.positions[t[0]].y() + m.positions[t[1]].y() + m.positions[t[2]].y()) / 3.0;
            QVERIFY2(std::abs(y) < 40.0 + 40.0,
                     qPrintable(QString("face %1 at y %2").arg(f).arg(y)));
        }
    }

    void coverageCountsTheEditedZone() {
        m_window->zoneTools().setTool(ZoneTools::Tool::Box);
        drag(QPoint(1, 1), QPoint(view().width() / 2, view().height() - 2), Qt::ControlModifier);
        const double zoneArea = planning::zoneArea(mesh(), zone());
        m_window->actions().autoCoverage->trigger();
        QVERIFY(m_window->waitForIdle(300000));
        QVERIFY(!doc().sets().empty());
        m_window->actions().evaluateCoverage->trigger();
        QVERIFY(m_window->waitForIdle(300000));
        QVERIFY(m_window->coverage().has_value());
        QVERIFY2(std::abs(m_window->coverage()->areaMm2 - zoneArea) < 0.01 * zoneArea,
                 qPrintable(QString("coverage counts %1 mm², the zone is %2 mm²")
                                .arg(m_window->coverage()->areaMm2)
                                .arg(zoneArea)));
        // An edit makes that evaluation stale: it is dropped, not shown for another zone.
        drag(QPoint(1, 1), QPoint(view().width() - 2, view().height() - 2));
        QVERIFY(!m_window->coverage().has_value());
    }
};

QTEST_MAIN(TestGuiZone)
#include "test_gui_zone.moc"
