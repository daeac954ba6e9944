// What goes into a program must be what the engineer meant (issue 14): a panel imported over
// saved sets re-projects or discards them, one undo step; a saved preview cannot be saved
// again and no pose is saved twice; the current session is reopened where it was saved.
#include "document_test_support.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>

using namespace geocover;
using namespace geocover::document;

namespace {

const geometry::Vec3 kStart(-200.0, -100.0, 0.0);

/// The flat plate (1000 × 600 mm at z = 0) moved by `offset`.
std::shared_ptr<const geometry::PanelMesh> movedPlate(const geometry::Vec3& offset) {
    geometry::TriangleMesh mesh = test::samplePanel("flat-plate", 0.25)->mesh();
    for (geometry::Vec3& p : mesh.positions)
        p += offset;
    return std::make_shared<const geometry::PanelMesh>(std::move(mesh));
}

/// A plate document with one saved set made from a real preview; returns the session.
SessionId plateWithSavedSet(Document& d) {
    const auto mesh = test::samplePanel("flat-plate", 0.25);
    d.importPanel(mesh, "/p/plate.stl", "mm", {});
    const SessionId s = d.addSession(geometry::locateOnSurface(*mesh, kStart));
    d.setCriterion(s, "direct", {});
    d.requestPreview(s);
    d.waitForPreview();
    d.savePreview(s);
    return s;
}

std::vector<planning::ViewpointPose> savedPoses(const Document& d) {
    return d.plan(PlanFrame::Panel).viewpoints();
}

QByteArray readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

} // namespace

class TestDocumentIntegrity : public QObject {
    Q_OBJECT

private slots:
    void importMovesSavedSetsOntoTheNewPanel();
    void importDropsViewpointsOffTheNewPanel();
    void importCanStartOver();
    void savedPreviewIsNotSavedAgain();
    void noPoseIsSavedTwice();
    void currentSessionIsReopened();

private:
    test::TestCriteria m_criteria;
};

void TestDocumentIntegrity::importMovesSavedSetsOntoTheNewPanel() {
    Document d(&m_criteria);
    plateWithSavedSet(d);
    const std::size_t n = d.sets().front().nodeCount();
    QVERIFY(n > 4);
    TravelSettings travel = d.travelSettings();
    travel.result = QJsonObject{{"length_mm", 10.0}};
    d.setTravelSettings(travel, QStringLiteral("Plan path"));
    QCOMPARE(d.undoStack()->undoText(), QStringLiteral("Plan path"));
    const QByteArray before = test::canonical(d);
    const std::vector<planning::ViewpointPose> poses = savedPoses(d);

    // The revised panel lies 1.5 mm higher: every node moves up with it, frames unchanged.
    const ImportReport report =
        d.importPanel(movedPlate({0, 0, 1.5}), "/p/plate-rev-b.stl", "mm", {});
    QCOMPARE(report.keptNodes, n);
    QCOMPARE(report.droppedNodes, std::size_t(0));
    QCOMPARE(d.sets().size(), std::size_t(1));
    const auto& nodes = d.sets().front().nodes->nodes;
    for (std::size_t k = 0; k < n; ++k) {
        QVERIFY(std::abs(nodes[k].position.z() - 1.5) < 1e-9);
        QVERIFY((nodes[k].viewpoint.position - (poses[k].position + geometry::Vec3(0, 0, 1.5)))
                    .norm() < 1e-6);
        QVERIFY(nodes[k].viewpoint.axis.dot(poses[k].axis) > 1.0 - 1e-9);
    }
    QCOMPARE(d.nodesOffPanel(), std::size_t(0));
    QVERIFY(d.travelSettings().result.isEmpty()); // the old path visits the old poses
    QCOMPARE(d.undoStack()->undoText(), QStringLiteral("Replace panel"));

    d.undoStack()->undo(); // one step: panel, sets and travel plan back as they were
    QCOMPARE(test::canonical(d), before);
    d.undoStack()->redo();
    QCOMPARE(d.sets().front().nodeCount(), n);
}

void TestDocumentIntegrity::importDropsViewpointsOffTheNewPanel() {
    Document d(&m_criteria);
    plateWithSavedSet(d);
    const std::vector<planning::ViewpointPose> poses = savedPoses(d);
    const auto& old = d.sets().front().nodes->nodes;
    std::size_t onRightHalf = 0;
    for (const planning::Node& node : old)
        onRightHalf += node.position.x() >= -kReprojectToleranceMm ? 1 : 0;
    QVERIFY(onRightHalf > 0 && onRightHalf < old.size());
    const QByteArray before = test::canonical(d);

    // The new panel covers only x ≥ 0 of the old one: nodes left of it are dropped.
    const ImportReport half = d.importPanel(movedPlate({500, 0, 0}), "/p/other.stl", "mm", {});
    QCOMPARE(half.keptNodes, onRightHalf);
    QCOMPARE(half.droppedNodes, poses.size() - onRightHalf);
    QCOMPARE(d.sets().front().nodeCount(), onRightHalf);
    QCOMPARE(d.sets().front().stats.nodes, onRightHalf);
    QCOMPARE(d.nodesOffPanel(), std::size_t(0));
    d.undoStack()->undo();
    QCOMPARE(test::canonical(d), before);

    // A panel elsewhere: no node lands on it, the set goes.
    const ImportReport far = d.importPanel(movedPlate({0, 0, 80}), "/p/far.stl", "mm", {});
    QCOMPARE(far.keptNodes, std::size_t(0));
    QCOMPARE(far.droppedSets, std::size_t(1));
    QVERIFY(d.sets().empty());
    d.undoStack()->undo();
    QCOMPARE(test::canonical(d), before);

    // A set that does not lie on the panel (an old project, a hand-made set) is counted.
    d.addSet(test::syntheticSet(3, 5000.0, QStringLiteral("floating")));
    QCOMPARE(d.nodesOffPanel(), std::size_t(3));
}

void TestDocumentIntegrity::importCanStartOver() {
    Document d(&m_criteria);
    plateWithSavedSet(d);
    const std::size_t n = d.sets().front().nodeCount();
    const QByteArray before = test::canonical(d);
    const ImportReport report = d.importPanel(movedPlate({0, 0, 1.0}), "/p/new.stl", "mm", {},
                                              SetsOnImport::Discard);
    QCOMPARE(report.droppedNodes, n);
    QCOMPARE(report.droppedSets, std::size_t(1));
    QVERIFY(d.sets().empty());
    QCOMPARE(d.sessions().size(), std::size_t(1)); // the sessions stay, moved onto the panel
    d.undoStack()->undo();
    QCOMPARE(test::canonical(d), before);
}

void TestDocumentIntegrity::savedPreviewIsNotSavedAgain() {
    Document d(&m_criteria);
    d.setAutoPreview(true);
    const SessionId s = plateWithSavedSet(d);
    d.waitForPreview();
    // Saved: the preview is empty and stays so, the second save is refused.
    QVERIFY(d.isPreviewSaved(s));
    QCOMPARE(d.preview(s).state, PreviewState::None);
    QVERIFY(!d.preview(s).result);
    const int steps = d.undoStack()->count();
    QVERIFY_THROWS_EXCEPTION(InputError, d.savePreview(s));
    QCOMPARE(d.sets().size(), std::size_t(1));
    QCOMPARE(d.undoStack()->count(), steps); // nothing was pushed

    // Undo the save: the preview comes back; redo: empty again.
    d.undoStack()->undo();
    QVERIFY(!d.isPreviewSaved(s));
    d.waitForPreview();
    QCOMPARE(d.preview(s).state, PreviewState::Ready);
    d.undoStack()->redo();
    QVERIFY(d.isPreviewSaved(s));
    QCOMPARE(d.preview(s).state, PreviewState::None);

    // Saved and reopened: still no leftover preview.
    QTemporaryDir dir;
    d.save(dir.filePath("saved.cppproj"));
    Document reopened(&m_criteria);
    reopened.setAutoPreview(true);
    reopened.load(dir.filePath("saved.cppproj"));
    reopened.waitForPreview();
    QVERIFY(reopened.isPreviewSaved(s));
    QCOMPARE(reopened.preview(s).state, PreviewState::None);

    // A change of the session makes a new preview (the near-saved rule sees the set).
    d.stepProjectionFactor(s, -2);
    QVERIFY(!d.isPreviewSaved(s));
    d.waitForPreview();
    QVERIFY(d.preview(s).state == PreviewState::Ready || d.preview(s).state == PreviewState::Failed);
}

void TestDocumentIntegrity::noPoseIsSavedTwice() {
    Document d(&m_criteria);
    const SessionId s = plateWithSavedSet(d);
    const std::size_t first = d.sets().front().nodeCount();
    // A second session on the same start, and the first asked again explicitly: whatever their
    // previews hold, no pose of the first set is saved again.
    const SessionId twin = d.addSession(d.session(s)->start);
    d.setCriterion(twin, "direct", {});
    for (SessionId id : {s, twin}) {
        QVERIFY(d.requestPreview(id));
        d.waitForPreview();
        if (d.preview(id).state != PreviewState::Ready)
            continue;
        try {
            d.savePreview(id);
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("saved set already") ||
                         QString(e.what()).contains("no up-to-date preview"),
                     e.what());
        }
    }
    const std::vector<planning::ViewpointPose> poses = savedPoses(d);
    QVERIFY(poses.size() >= first);
    for (std::size_t a = 0; a < poses.size(); ++a)
        for (std::size_t b = a + 1; b < poses.size(); ++b)
            QVERIFY2(!planning::samePose(poses[a], poses[b]),
                     qPrintable(QString("poses %1 and %2 are one").arg(a).arg(b)));
}

void TestDocumentIntegrity::currentSessionIsReopened() {
    QTemporaryDir dir;
    Document d(&m_criteria);
    const auto mesh = test::samplePanel("flat-plate", 0.25);
    d.importPanel(mesh, "/p/plate.stl", "mm", {});
    const SessionId first = d.addSession(geometry::locateOnSurface(*mesh, kStart));
    const SessionId second = d.addSession(geometry::locateOnSurface(*mesh, {200, 100, 0}));
    d.addSession(geometry::locateOnSurface(*mesh, {300, 100, 0}));
    d.setCurrentSession(second);
    const QByteArray canonical = test::canonical(d);
    QVERIFY(!canonical.contains("current_session")); // view state: not in the undoable data
    const QString path = dir.filePath("current.cppproj");
    d.save(path);
    QVERIFY(!d.isModified());

    Document reopened(&m_criteria);
    reopened.load(path);
    QCOMPARE(reopened.currentSession(), second);
    QCOMPARE(test::canonical(reopened), canonical);
    reopened.save(dir.filePath("again.cppproj")); // save → load → save: the same bytes
    QCOMPARE(readFile(dir.filePath("again.cppproj")), readFile(path));

    // An older file has no current session: the first one is current, as before.
    QJsonObject json = QJsonDocument::fromJson(readFile(path)).object();
    QCOMPARE(json.value("current_session").toInt(), idValue(second));
    QCOMPARE(json.value("version").toObject().value("major").toInt(), kProjectFormatMajor);
    json.remove("current_session");
    writeFile(dir.filePath("old.cppproj"), QJsonDocument(json).toJson());
    Document old(&m_criteria);
    old.load(dir.filePath("old.cppproj"));
    QCOMPARE(old.currentSession(), first);
    QVERIFY(!old.toJson().contains("current_session"));

    // One naming a session that is not there falls back to the first too.
    json.insert("current_session", 99);
    writeFile(dir.filePath("stale.cppproj"), QJsonDocument(json).toJson());
    Document stale(&m_criteria);
    stale.load(dir.filePath("stale.cppproj"));
    QCOMPARE(stale.currentSession(), first);

    // Not a number: refused with the field named, like every other damaged field.
    json.insert("current_session", "two");
    writeFile(dir.filePath("bad.cppproj"), QJsonDocument(json).toJson());
    Document bad(&m_criteria);
    try {
        bad.load(dir.filePath("bad.cppproj"));
        QFAIL("a text current_session was accepted");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("current_session"), e.what());
    }
}

QTEST_MAIN(TestDocumentIntegrity)
#include "test_document_integrity.moc"
