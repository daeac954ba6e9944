// Every undo command: redo then undo restores an equal document, redo again the one after;
// merging of rotations, pf steps and drags; the modified flag follows the clean state.
#include "document/placement.h"
#include "document_test_support.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <functional>

using namespace geocover;
using namespace geocover::document;

namespace {

struct Action {
    const char* name;
    std::function<void(Document&)> run;
    std::function<void(Document&)> setup = {}; ///< before the "before" snapshot
};

SessionId firstSession(const Document& d) {
    return d.sessions().front().id;
}
SessionId secondSession(const Document& d) {
    return d.sessions().back().id;
}
SetId firstSet(const Document& d) {
    return d.sets().front().id;
}

const std::vector<Action>& actions() {
    static const std::vector<Action> list{
        {"import panel into an empty document",
         [](Document& d) {
             d.importPanel(test::samplePanel("cylinder-cutouts", 0.1), "/x/c.stl", "cm",
                           QString(64, QLatin1Char('b')));
         },
         [](Document& d) { d.clear(); }},
        {"replace panel (start points relocated)",
         [](Document& d) {
             d.importPanel(test::samplePanel("flat-plate", 0.5), "/x/plate2.stl", "mm", {});
         }},
        {"re-import panel (placement kept)",
         [](Document& d) {
             d.reimportPanel(test::samplePanel("flat-plate", 0.5), "/x/plate2.stl", "in", {});
         },
         [](Document& d) {
             d.setPlacement(rotationAbout(2, 90.0, geometry::Vec3::Zero()));
             d.undoStack()->clear();
         }},
        {"set placement",
         [](Document& d) { d.setPlacement(rotationAbout(0, 180.0, geometry::Vec3(0, 0, 10))); }},
        {"flip outer side", [](Document& d) { d.setOuterSideFlipped(true); }},
        {"change camera",
         [](Document& d) {
             planning::CameraModel c = d.camera();
             c.standoffMm = 450.0;
             c.vfovDeg = 22.0;
             d.setCamera(c);
         }},
        {"change planning settings",
         [](Document& d) { d.setPlanningSettings(PlanningSettings{45.0}); }},
        {"add session", [](Document& d) { d.addSession(); }},
        {"add session with start",
         [](Document& d) {
             d.addSession(geometry::locateOnSurface(*d.panelMesh(), geometry::Vec3(0, 0, 0)));
         }},
        {"remove session", [](Document& d) { d.removeSession(firstSession(d)); }},
        {"move start point",
         [](Document& d) {
             d.setStartPoint(firstSession(d),
                             geometry::locateOnSurface(*d.panelMesh(), geometry::Vec3(100, 50, 0)));
         }},
        {"rotate start", [](Document& d) { d.rotateStart(firstSession(d), 15.0); }},
        {"set start angle", [](Document& d) { d.setStartAngle(secondSession(d), -90.0); }},
        {"step pf", [](Document& d) { d.stepProjectionFactor(firstSession(d), -2); }},
        {"set pf", [](Document& d) { d.setProjectionFactor(firstSession(d), 0.85); }},
        {"change criterion",
         [](Document& d) {
             d.setCriterion(firstSession(d), "direct", {{"rmin", 0.7}, {"rmax", 1.4}});
         }},
        {"save preview as set", [](Document& d) { d.savePreview(firstSession(d), "saved"); },
         [](Document& d) {
             // The rich document's preview repeats its saved start node, which is refused
             // (issue 14): a start on an empty corner of the plate makes a new one.
             d.setStartPoint(firstSession(d),
                             geometry::locateOnSurface(*d.panelMesh(), {450.0, -250.0, 0.0}));
             d.requestPreview(firstSession(d));
             d.waitForPreview();
         }},
        {"add set", [](Document& d) { d.addSet(test::syntheticSet(5, -3000.0, "added")); }},
        {"rename set", [](Document& d) { d.renameSet(firstSet(d), "renamed"); }},
        {"recolour set", [](Document& d) { d.recolourSet(firstSet(d), QColor(10, 20, 30)); }},
        {"hide set", [](Document& d) { d.setSetVisible(firstSet(d), false); }},
        {"delete set", [](Document& d) { d.deleteSet(firstSet(d)); }},
        {"clear sets", [](Document& d) { d.clearSets(); }},
        {"change travel settings",
         [](Document& d) {
             TravelSettings t = d.travelSettings();
             t.plannerId = "boustrophedon";
             t.result = {};
             d.setTravelSettings(t);
         }},
        {"change export settings",
         [](Document& d) {
             ExportSettings e = d.exportSettings();
             e.postId = "abb-rapid";
             e.parameters.insert("tool", "tool0");
             d.setExportSettings(e);
         }},
    };
    return list;
}

} // namespace

class TestDocumentCommands : public QObject {
    Q_OBJECT

private slots:
    void eachCommandUndoesAndRedoes_data();
    void eachCommandUndoesAndRedoes();
    void rotationsMergeIntoOneStep();
    void pfStepsMergeIntoOneStep();
    void mergeBackToStartVanishes();
    void dragsMergeButSeparateMovesDoNot();
    void differentSessionsDoNotMerge();
    void invalidInputPushesNothing();
    void modifiedFollowsCleanState();
    void signalsNameTheEntity();
    void relocatedStartLiesOnNewPanel();

private:
    test::TestCriteria m_criteria;
};

void TestDocumentCommands::eachCommandUndoesAndRedoes_data() {
    QTest::addColumn<int>("index");
    for (std::size_t k = 0; k < actions().size(); ++k)
        QTest::newRow(actions()[k].name) << static_cast<int>(k);
}

void TestDocumentCommands::eachCommandUndoesAndRedoes() {
    QFETCH(int, index);
    Document d(&m_criteria);
    test::makeRichDocument(d);
    const Action& action = actions()[static_cast<std::size_t>(index)];
    if (action.setup)
        action.setup(d);
    const QByteArray before = test::canonical(d);
    const int steps = d.undoStack()->count();
    action.run(d);
    const QByteArray after = test::canonical(d);
    QVERIFY2(after != before, "the command changed nothing");
    QCOMPARE(d.undoStack()->count(), steps + 1);
    d.undoStack()->undo();
    QCOMPARE(test::canonical(d), before);
    d.undoStack()->redo();
    QCOMPARE(test::canonical(d), after);
    d.undoStack()->undo();
    QCOMPARE(test::canonical(d), before);
}

void TestDocumentCommands::rotationsMergeIntoOneStep() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    const SessionId s = firstSession(d);
    const double start = d.session(s)->angleDeg;
    const QByteArray before = test::canonical(d);
    for (int k = 0; k < 12; ++k)
        d.rotateStart(s, 5.0);
    QCOMPARE(d.undoStack()->count(), 1);
    QCOMPARE(d.session(s)->angleDeg, start + 60.0);
    d.undoStack()->undo();
    QCOMPARE(test::canonical(d), before);
    d.undoStack()->redo();
    QCOMPARE(d.session(s)->angleDeg, start + 60.0);
}

void TestDocumentCommands::pfStepsMergeIntoOneStep() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    const SessionId s = firstSession(d);
    QCOMPARE(d.session(s)->projectionFactor, 1.1);
    for (int k = 0; k < 4; ++k)
        d.stepProjectionFactor(s, -1);
    d.setProjectionFactor(s, 0.85); // a typed value merges with the wheel steps too
    d.stepProjectionFactor(s, +1);
    QCOMPARE(d.undoStack()->count(), 1);
    QCOMPARE(d.session(s)->projectionFactor, 0.9); // on the 0.05 grid, no drift
    d.undoStack()->undo();
    QCOMPARE(d.session(s)->projectionFactor, 1.1);
    // A rotation in between ends the pf run.
    d.stepProjectionFactor(s, 1);
    d.rotateStart(s, 10.0);
    d.stepProjectionFactor(s, 1);
    QCOMPARE(d.undoStack()->count(), 3);
    QCOMPARE(d.session(s)->projectionFactor, 1.2);
}

void TestDocumentCommands::mergeBackToStartVanishes() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    const SessionId s = firstSession(d);
    d.rotateStart(s, 10.0);
    d.rotateStart(s, -10.0);
    QCOMPARE(d.undoStack()->count(), 0); // obsolete: nothing to undo
    QVERIFY(!d.isModified());
}

void TestDocumentCommands::dragsMergeButSeparateMovesDoNot() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    const SessionId s = firstSession(d);
    const auto& mesh = *d.panelMesh();
    for (int k = 0; k < 5; ++k)
        d.setStartPoint(s, geometry::locateOnSurface(mesh, geometry::Vec3(10.0 * k, 5, 0)), true);
    QCOMPARE(d.undoStack()->count(), 1);
    d.setStartPoint(s, geometry::locateOnSurface(mesh, geometry::Vec3(-100, 5, 0)));
    d.setStartPoint(s, geometry::locateOnSurface(mesh, geometry::Vec3(-120, 5, 0)));
    QCOMPARE(d.undoStack()->count(), 3);
}

void TestDocumentCommands::differentSessionsDoNotMerge() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    d.rotateStart(firstSession(d), 5.0);
    d.rotateStart(secondSession(d), 5.0);
    d.rotateStart(firstSession(d), 5.0);
    QCOMPARE(d.undoStack()->count(), 3);
}

void TestDocumentCommands::invalidInputPushesNothing() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    const QByteArray before = test::canonical(d);
    const SessionId s = firstSession(d);
    planning::CameraModel badCamera = d.camera();
    badCamera.standoffMm = -1.0;
    QVERIFY_THROWS_EXCEPTION(InputError, d.setCamera(badCamera));
    QVERIFY_THROWS_EXCEPTION(InputError, d.setProjectionFactor(s, 0.0));
    QVERIFY_THROWS_EXCEPTION(InputError, d.setCriterion(s, "nope", {}));
    QVERIFY_THROWS_EXCEPTION(InputError, d.setCriterion(s, "direct", {{"rmin", "abc"}}));
    QVERIFY_THROWS_EXCEPTION(InputError, d.setCriterion(s, "direct", {{"bogus", 1}}));
    Eigen::Matrix4d scaled = Eigen::Matrix4d::Identity();
    scaled(0, 0) = 2.0;
    QVERIFY_THROWS_EXCEPTION(InputError, d.setPlacement(scaled));
    Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
    mirror(2, 2) = -1.0;
    QVERIFY_THROWS_EXCEPTION(InputError, d.setPlacement(mirror));
    QVERIFY_THROWS_EXCEPTION(InputError, d.removeSession(SessionId{9999}));
    QVERIFY_THROWS_EXCEPTION(InputError, d.renameSet(SetId{9999}, "x"));
    QVERIFY_THROWS_EXCEPTION(InputError, d.savePreview(secondSession(d))); // never computed
    geometry::SurfacePoint off;
    off.face = 1 << 30;
    QVERIFY_THROWS_EXCEPTION(InputError, d.setStartPoint(s, off));
    QCOMPARE(d.undoStack()->count(), 0);
    QCOMPARE(test::canonical(d), before);
}

void TestDocumentCommands::modifiedFollowsCleanState() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    QTemporaryDir dir;
    d.save(dir.filePath("p.cppproj"));
    QVERIFY(!d.isModified());
    QSignalSpy spy(&d, &Document::modifiedChanged);
    d.renameSet(firstSet(d), "changed");
    QVERIFY(d.isModified());
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.last().at(0).toBool(), true);
    d.undoStack()->undo();
    QVERIFY(!d.isModified());
    QCOMPARE(spy.last().at(0).toBool(), false);
    d.undoStack()->redo();
    d.save();
    QVERIFY(!d.isModified());
    d.undoStack()->undo(); // back before the save: modified again
    QVERIFY(d.isModified());
    d.load(dir.filePath("p.cppproj"));
    QVERIFY(!d.isModified());
    QCOMPARE(d.undoStack()->count(), 0);
    QCOMPARE(d.set(firstSet(d))->name, QString("changed"));
}

void TestDocumentCommands::signalsNameTheEntity() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    QSignalSpy added(&d, &Document::setAdded);
    QSignalSpy removed(&d, &Document::setRemoved);
    QSignalSpy changed(&d, &Document::setChanged);
    QSignalSpy session(&d, &Document::sessionChanged);
    QSignalSpy camera(&d, &Document::cameraChanged);
    const SetId id = d.addSet(test::syntheticSet(3, -5000, "s"));
    QCOMPARE(added.count(), 1);
    QCOMPARE(added.at(0).at(0).value<SetId>(), id);
    d.renameSet(id, "t");
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.at(0).at(0).value<SetId>(), id);
    d.undoStack()->undo();
    d.undoStack()->undo();
    QCOMPARE(removed.count(), 1);
    QCOMPARE(removed.at(0).at(0).value<SetId>(), id);
    d.rotateStart(secondSession(d), 1.0);
    QCOMPARE(session.count(), 1);
    QCOMPARE(session.at(0).at(0).value<SessionId>(), secondSession(d));
    QCOMPARE(camera.count(), 0);
    // Ids are never reused, even after undo.
    const SetId next = d.addSet(test::syntheticSet(3, -5000, "u"));
    QVERIFY(next > id);
}

void TestDocumentCommands::relocatedStartLiesOnNewPanel() {
    Document d(&m_criteria);
    test::makeRichDocument(d);
    const SessionId s = firstSession(d);
    const geometry::Vec3 before = geometry::surfacePosition(*d.panelMesh(), *d.session(s)->start);
    d.importPanel(test::samplePanel("flat-plate", 1.0), "/x/fine.stl", "mm", {});
    const auto& mesh = *d.panelMesh();
    QCOMPARE(mesh.faceCount(), test::samplePanel("flat-plate", 1.0)->faceCount());
    const geometry::Vec3 after = geometry::surfacePosition(mesh, *d.session(s)->start);
    QVERIFY((after - before).norm() < 1e-6); // same plane: the same point
}

QTEST_GUILESS_MAIN(TestDocumentCommands)
#include "test_document_commands.moc"
