// PanelLoader delivers a panel before its walk layout is built: the layout follows as a
// background job (issue #18), told by walkLayoutReady() after finished(); the next load drops
// the job of a panel it replaces, so only the newest panel's layout is ever told.

#include "geometry/panel_mesh.h"
#include "gui/panel_loader.h"
#include "host/plugin_manager.h"

#include <QSignalSpy>
#include <QTest>
#include <memory>
#include <vector>

using namespace geocover;

class TestGuiPanelLoader : public QObject {
    Q_OBJECT
private slots:
    void init() { geometry::setWalkLayoutMinFaces(1); } // the samples are below 64k faces
    void cleanup() { geometry::setWalkLayoutMinFaces(geometry::kWalkLayoutMinFaces); }
    void walkLayoutFollowsThePanel();
    void nextLoadDropsTheLayoutJob();
};

void TestGuiPanelLoader::walkLayoutFollowsThePanel() {
    const host::PluginManager plugins(QStringList{});
    gui::PanelLoader loader(plugins, nullptr);
    std::vector<QString> events;
    std::shared_ptr<const geometry::PanelMesh> mesh;
    connect(&loader, &gui::PanelLoader::finished, this, [&](const gui::LoadOutcome& outcome) {
        events.push_back(QStringLiteral("finished"));
        mesh = outcome.mesh;
    });
    connect(&loader, &gui::PanelLoader::walkLayoutReady, this,
            [&] { events.push_back(QStringLiteral("layout")); });
    loader.loadSample(QStringLiteral("cylinder-cutouts"));
    QVERIFY(loader.waitForFinished(60000));
    QVERIFY(loader.waitForWalkLayout(60000));
    QCOMPARE(events, (std::vector<QString>{"finished", "layout"}));
    QVERIFY(mesh);
    QVERIFY(mesh->walkLayout() != nullptr);
}

void TestGuiPanelLoader::nextLoadDropsTheLayoutJob() {
    const host::PluginManager plugins(QStringList{});
    gui::PanelLoader loader(plugins, nullptr);
    QSignalSpy ready(&loader, &gui::PanelLoader::walkLayoutReady);
    int panels = 0;
    // Held as the Document holds its panel: the job only lays out a panel somebody still holds.
    std::vector<std::shared_ptr<const geometry::PanelMesh>> held;
    connect(&loader, &gui::PanelLoader::finished, this, [&](const gui::LoadOutcome& outcome) {
        if (outcome.kind != gui::LoadOutcome::Kind::Panel)
            return;
        held.push_back(outcome.mesh);
        if (++panels == 1) // the first panel replaced at once: its layout is not wanted
            loader.loadSample(QStringLiteral("hemisphere"));
    });
    loader.loadSample(QStringLiteral("cylinder-cutouts"));
    QTRY_COMPARE_WITH_TIMEOUT(panels, 2, 60000);
    QVERIFY(loader.waitForWalkLayout(60000));
    QCOMPARE(ready.count(), 1); // the second panel's only
    QVERIFY(held.back()->walkLayout() != nullptr);
}

QTEST_MAIN(TestGuiPanelLoader)
#include "test_gui_panel_loader.moc"
