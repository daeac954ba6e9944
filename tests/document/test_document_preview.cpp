// Previews in the background: analytic grid on the flat plate, superseded requests dropped,
// cancellation stopping running work, failures reported, auto preview, near-saved rule,
// automatic coverage as one undo step, destruction while work runs.
#include "document/placement.h"
#include "document_test_support.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "planning/auto_coverage.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <thread>

using namespace geocover;
using namespace geocover::document;

namespace {

const geometry::Vec3 kStart(-200.0, -100.0, 0.0);

SessionId plateSession(Document& d, const char* criterion = "direct") {
    const auto mesh = test::samplePanel("flat-plate", 0.25);
    d.importPanel(mesh, "/p/plate.stl", "mm", {});
    const SessionId s = d.addSession(geometry::locateOnSurface(*mesh, kStart));
    d.setCriterion(s, criterion, {});
    return s;
}

// Nodes of a straight grid from kStart with steps ph, pv that stay on the 1000 × 600 plate.
int expectedPlateNodes(double ph, double pv) {
    auto count = [](double start, double step, double half) {
        int n = 0;
        for (int k = -20; k <= 20; ++k)
            n += std::abs(start + k * step) <= half ? 1 : 0;
        return n;
    };
    return count(kStart.x(), ph, 500.0) * count(kStart.y(), pv, 300.0);
}

void flushEvents() {
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
}

} // namespace

class TestDocumentPreview : public QObject {
    Q_OBJECT

private slots:
    void previewIsTheAnalyticGridOnAFlatPlate();
    void waitForPreviewDeliversWithoutEventLoop();
    void newerRequestSupersedesOlder();
    void cancelStopsRunningWork();
    void failureIsReported();
    void changeMakesPreviewStale();
    void autoPreviewRecomputes();
    void nearSavedRuleSeesSavedSets();
    void placementTurnsDefaultDirection();
    void autoCoverageIsOneUndoStep();
    void gapFillAndOptimiserAsDocumentJobs();
    void autoCoverageWaitsWithoutEventLoop();
    void autoCoverageCancelledByChange();
    void destroyWhileRunning();

private:
    test::TestCriteria m_criteria;
    test::TestPlanners m_planners;
};

void TestDocumentPreview::previewIsTheAnalyticGridOnAFlatPlate() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d);
    QSignalSpy ready(&d, &Document::previewReady);
    QVERIFY(d.requestPreview(s));
    QCOMPARE(d.preview(s).state, PreviewState::Pending);
    QVERIFY(ready.wait(60000));
    QCOMPARE(ready.count(), 1);
    QCOMPARE(ready.at(0).at(0).value<SessionId>(), s);
    const Preview& p = d.preview(s);
    QCOMPARE(p.state, PreviewState::Ready);
    const planning::CameraModel camera = d.sessionCamera(s);
    const double ph = camera.stepHorizontalMm(), pv = camera.stepVerticalMm();
    QCOMPARE(int(p.result->nodes.size()), expectedPlateNodes(ph, pv));
    for (const planning::Node& n : p.result->nodes) {
        const geometry::Vec3 expected = kStart + geometry::Vec3(n.index.i * ph, n.index.j * pv, 0);
        QVERIFY2((n.position - expected).norm() < 1e-6,
                 qPrintable(QString("node (%1, %2)").arg(n.index.i).arg(n.index.j)));
        QVERIFY((n.viewpoint.position - (n.position + 300.0 * geometry::Vec3::UnitZ())).norm() <
                1e-6);
    }
}

void TestDocumentPreview::waitForPreviewDeliversWithoutEventLoop() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d);
    QSignalSpy ready(&d, &Document::previewReady);
    QVERIFY(d.requestPreview(s));
    QVERIFY(d.waitForPreview());
    QCOMPARE(ready.count(), 1); // emitted inside waitForPreview
    QCOMPARE(d.preview(s).state, PreviewState::Ready);
    QVERIFY(!d.isPreviewRunning());
    flushEvents(); // the queued delivery finds nothing left to do
    QCOMPARE(ready.count(), 1);
}

void TestDocumentPreview::newerRequestSupersedesOlder() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d, "gate");
    QSignalSpy ready(&d, &Document::previewReady);
    test::Gate& gate = test::TestCriteria::gate();
    gate.reset();
    QVERIFY(d.requestPreview(s));
    QVERIFY(gate.waitEntered(60000)); // the first job is running, blocked in the criterion
    d.setProjectionFactor(s, 0.8);
    QVERIFY(d.requestPreview(s)); // supersedes
    gate.release();
    QVERIFY(d.waitForPreview());
    flushEvents();
    QCOMPARE(ready.count(), 1);
    const planning::CameraModel camera = d.sessionCamera(s);
    QCOMPARE(camera.projectionFactor, 0.8);
    const auto& nodes = d.preview(s).result->nodes;
    QCOMPARE(int(nodes.size()),
             expectedPlateNodes(camera.stepHorizontalMm(), camera.stepVerticalMm()));
}

void TestDocumentPreview::cancelStopsRunningWork() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d, "gate");
    QSignalSpy ready(&d, &Document::previewReady);
    test::Gate& gate = test::TestCriteria::gate();
    gate.reset();
    QVERIFY(d.requestPreview(s));
    QVERIFY(gate.waitEntered(60000));
    d.cancelPreview(s);
    QCOMPARE(d.preview(s).state, PreviewState::None);
    gate.release();
    QVERIFY(d.waitForPreview());
    flushEvents();
    QCOMPARE(ready.count(), 0);
    QCOMPARE(d.preview(s).state, PreviewState::None);
    // Node insertion stopped at its next check: at most the rest of one node's four directions.
    QVERIFY2(gate.calls <= 4, qPrintable(QString::number(gate.calls)));
    // A full run evaluates every candidate.
    gate.reset();
    gate.release();
    QVERIFY(d.requestPreview(s));
    QVERIFY(d.waitForPreview());
    QVERIFY(gate.calls > 10);
}

void TestDocumentPreview::failureIsReported() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d);
    d.setCriterion(s, "direct", {{"rmin", 1.5}, {"rmax", 1.0}}); // in range, but inconsistent
    QSignalSpy failed(&d, &Document::previewFailed);
    QVERIFY(!d.requestPreview(s));
    QCOMPARE(d.preview(s).state, PreviewState::Failed);
    QVERIFY2(d.preview(s).error.contains("rmin"), qPrintable(d.preview(s).error));
    QCOMPARE(failed.count(), 1);
    // A session without a start point cannot be planned.
    const SessionId empty = d.addSession();
    QVERIFY(!d.requestPreview(empty));
    QCOMPARE(d.preview(empty).state, PreviewState::None);
}

void TestDocumentPreview::changeMakesPreviewStale() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d);
    d.requestPreview(s);
    d.waitForPreview();
    const auto result = d.preview(s).result;
    planning::CameraModel c = d.camera();
    c.standoffMm = 400;
    d.setCamera(c);
    QCOMPARE(d.preview(s).state, PreviewState::Stale);
    QCOMPARE(d.preview(s).result, result); // still shown until recomputed
    QVERIFY_THROWS_EXCEPTION(InputError, d.savePreview(s));
    d.undoStack()->undo();
    QCOMPARE(d.preview(s).state, PreviewState::Stale);
}

void TestDocumentPreview::autoPreviewRecomputes() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d);
    QSignalSpy ready(&d, &Document::previewReady);
    d.setAutoPreview(true);
    QVERIFY(ready.wait(60000));
    for (int k = 0; k < 6; ++k)
        d.rotateStart(s, 15.0); // a wheel scroll: coalesced into one computation
    QCOMPARE(d.preview(s).state, PreviewState::Pending);
    QVERIFY(d.waitForPreview());
    QCOMPARE(d.preview(s).state, PreviewState::Ready);
    QCOMPARE(ready.count(), 2);
    const planning::Node& start = d.preview(s).result->nodes.front();
    QVERIFY((start.tangent - geometry::Vec3::UnitY()).norm() < 1e-9); // turned by 90°
}

void TestDocumentPreview::nearSavedRuleSeesSavedSets() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d);
    d.requestPreview(s);
    d.waitForPreview();
    const std::size_t nodes = d.preview(s).result->nodes.size();
    const SetId set = d.savePreview(s);
    QCOMPARE(d.set(set)->nodeCount(), nodes);
    QCOMPARE(d.set(set)->session, s);
    QVERIFY(d.set(set)->nodes->nodes.front().geodesic.empty());
    d.requestPreview(s);
    d.waitForPreview();
    const auto& again = *d.preview(s).result;
    QCOMPARE(again.nodes.size(), std::size_t(1)); // every neighbour sits on a saved node
    QCOMPARE(again.stats.rejectedNearSaved, std::size_t(4));
    d.undoStack()->undo(); // the set is gone: the full grid again
    d.requestPreview(s);
    d.waitForPreview();
    QCOMPARE(d.preview(s).result->nodes.size(), nodes);
}

void TestDocumentPreview::placementTurnsDefaultDirection() {
    Document d(&m_criteria);
    const SessionId s = plateSession(d);
    d.setPlacement(rotationAbout(2, 90.0, geometry::Vec3::Zero()));
    d.requestPreview(s);
    d.waitForPreview();
    const planning::Node& start = d.preview(s).result->nodes.front();
    // World X seen from the panel turned by 90° about Z is the panel's -Y.
    QVERIFY((start.tangent - geometry::Vec3(0, -1, 0)).norm() < 1e-9);
    d.savePreview(s);
    const Plan world = d.plan(PlanFrame::World);
    const planning::Node& placed = world.sets.front().nodes.front();
    QVERIFY((placed.tangent - geometry::Vec3::UnitX()).norm() < 1e-9); // world X again
    QVERIFY((placed.position - geometry::Vec3(100.0, -200.0, 0.0)).norm() < 1e-9);
    QVERIFY((d.plan(PlanFrame::Panel).sets.front().nodes.front().position - kStart).norm() < 1e-9);
}

void TestDocumentPreview::autoCoverageIsOneUndoStep() {
    Document d(&m_criteria);
    d.setCoveragePlannerProvider(m_planners.provider());
    plateSession(d);
    d.undoStack()->clear();
    QSignalSpy finished(&d, &Document::autoCoverageFinished);
    AutoCoverageRequest request;
    request.criterionId = "direct";
    request.projectionFactor = 0.9;
    request.targetCoverage = 0.9;
    request.plannerParameters = {{"max_sets", 8}};
    d.requestAutoCoverage(request);
    QVERIFY(d.isAutoCoverageRunning());
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    const AutoCoverageOutcome& outcome = d.lastAutoCoverage();
    QVERIFY(outcome.setsAdded > 0);
    QCOMPARE(int(d.sets().size()), outcome.setsAdded);
    QCOMPARE(d.undoStack()->count(), 1);
    // The mode chose its own grid spacing (the best of kCompleteCoverageGridPfs), not the
    // request's.
    const double gridPf = d.sets().front().origin.projectionFactor;
    QVERIFY(std::count(planning::kCompleteCoverageGridPfs.begin(),
                       planning::kCompleteCoverageGridPfs.end(), gridPf) == 1);
    QCOMPARE(d.sets().front().session, SessionId::None);
    const QByteArray after = test::canonical(d);
    d.undoStack()->undo();
    QVERIFY(d.sets().empty());
    d.undoStack()->redo();
    QCOMPARE(test::canonical(d), after);
    QVERIFY_THROWS_EXCEPTION(InputError, [&] {
        AutoCoverageRequest bad = request;
        bad.targetCoverage = 1.5;
        d.requestAutoCoverage(bad);
    }());
    // The planner is a plugin: an unknown id, a bad value or no planners at all is refused.
    QVERIFY_THROWS_EXCEPTION(InputError, [&] {
        AutoCoverageRequest bad = request;
        bad.plannerId = "no-such-planner";
        d.requestAutoCoverage(bad);
    }());
    QVERIFY_THROWS_EXCEPTION(InputError, [&] {
        AutoCoverageRequest bad = request;
        bad.plannerParameters = {{"max_sets", 0}};
        d.requestAutoCoverage(bad);
    }());
    d.setCoveragePlannerProvider(nullptr);
    QVERIFY_THROWS_EXCEPTION(InputError, d.requestAutoCoverage(request));
    QVERIFY(!d.isAutoCoverageRunning());
}

void TestDocumentPreview::gapFillAndOptimiserAsDocumentJobs() {
    Document d(&m_criteria);
    d.setCoveragePlannerProvider(m_planners.provider());
    const SessionId s = plateSession(d);
    d.setProjectionFactor(s, 1.2); // gaps between the footprints
    d.requestPreview(s);
    QVERIFY(d.waitForPreview());
    d.savePreview(s);
    d.undoStack()->clear();
    AutoCoverageRequest request;
    request.plannerParameters = {{"grids", false}}; // the geodesic planner's gap filling
    request.criterionId = "direct";
    request.targetCoverage = 0.999;
    d.requestAutoCoverage(request);
    QVERIFY(d.waitForAutoCoverage());
    const AutoCoverageOutcome& filled = d.lastAutoCoverage();
    QVERIFY(filled.finished);
    QCOMPARE(filled.setsAdded, 1);
    QCOMPARE(d.sets().back().name, QString("gap fill"));
    QVERIFY(filled.coverage.coverableCoverage >= 0.999);
    QCOMPARE(d.undoStack()->count(), 1);
    d.undoStack()->undo();
    QCOMPARE(int(d.sets().size()), 1);
    request.plannerId = "optimise";
    request.plannerParameters = {};
    request.targetCoverage = 0.995;
    d.requestAutoCoverage(request);
    QVERIFY(d.waitForAutoCoverage());
    const AutoCoverageOutcome& optimised = d.lastAutoCoverage();
    QVERIFY(optimised.finished);
    QVERIFY(optimised.lowerBound > 0);
    QVERIFY(optimised.coverage.coverableCoverage >= 0.995);
    QVERIFY(d.sets().back().name.startsWith("optimised"));
}

void TestDocumentPreview::autoCoverageWaitsWithoutEventLoop() {
    Document d(&m_criteria);
    d.setCoveragePlannerProvider(m_planners.provider());
    plateSession(d);
    QSignalSpy finished(&d, &Document::autoCoverageFinished);
    AutoCoverageRequest request;
    request.criterionId = "indirect";
    request.targetCoverage = 0.8;
    d.requestAutoCoverage(request);
    QVERIFY(d.waitForAutoCoverage());
    QCOMPARE(finished.count(), 1); // delivered inside the wait, as the CLI needs it
    QVERIFY(d.lastAutoCoverage().finished);
    QVERIFY(d.lastAutoCoverage().coverage.coverage >= 0.8 ||
            d.lastAutoCoverage().message.contains("no "));
    QVERIFY(!d.sets().empty());
    QCOMPARE(d.sets().front().origin.criterionId, QString("indirect"));
    flushEvents();
    QCOMPARE(finished.count(), 1);
}

void TestDocumentPreview::autoCoverageCancelledByChange() {
    Document d(&m_criteria);
    d.setCoveragePlannerProvider(m_planners.provider());
    plateSession(d);
    QSignalSpy finished(&d, &Document::autoCoverageFinished);
    AutoCoverageRequest request;
    request.criterionId = "direct";
    d.requestAutoCoverage(request);
    planning::CameraModel c = d.camera();
    c.standoffMm = 350;
    d.setCamera(c);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY(!d.isAutoCoverageRunning());
    QVERIFY(d.waitForAutoCoverage());
    QTest::qWait(50);
    flushEvents();
    QVERIFY(d.sets().empty());
    QCOMPARE(finished.count(), 1);
}

void TestDocumentPreview::destroyWhileRunning() {
    auto d = std::make_unique<Document>(&m_criteria);
    const SessionId s = plateSession(*d, "gate");
    test::Gate& gate = test::TestCriteria::gate();
    gate.reset();
    int delivered = 0;
    connect(d.get(), &Document::previewReady, this, [&] { ++delivered; });
    QVERIFY(d->requestPreview(s));
    QVERIFY(gate.waitEntered(60000));
    std::thread releaser([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        gate.release();
    });
    d.reset(); // waits for the worker, which stops at its next check
    releaser.join();
    flushEvents();
    QCOMPARE(delivered, 0);
}

QTEST_GUILESS_MAIN(TestDocumentPreview)
#include "test_document_preview.moc"
