// The one way background work runs (document/background_task.h) and the Document's coverage
// evaluation job built on it: every way a task can end becomes exactly one outcome, delivery
// happens once and on the owner's thread, and the Document keeps an evaluation only while what
// it was computed on is unchanged.
#include "document/background_task.h"
#include "document_test_support.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "planning/cancel.h"
#include "planning/coverage_model_cache.h"

#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <QThreadPool>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>

using namespace geocover;
using namespace geocover::document;

namespace {

const QString kWhat = QStringLiteral("testing the helper");

struct CountingTask : BackgroundTask<int> {
    CountingTask()
        : BackgroundTask(kWhat) {}
    QThread* workerThread = nullptr;
};

/// A document with the flat plate and one synthetic set over it.
void plateWithOneSet(Document& d) {
    d.importPanel(test::samplePanel("flat-plate", 0.1), QStringLiteral("/x/plate.stl"),
                  QStringLiteral("mm"), {});
    d.addSet(test::syntheticSet(12, -300.0, QStringLiteral("grid")));
}

} // namespace

class TestDocumentBackground : public QObject {
    Q_OBJECT
private slots:
    void valueIsTheResult();
    void everyFailureIsOneMessage();
    void cancelledIsNotAnError();
    void deliveredOnceOnTheOwnersThread();
    void coverageEvaluationIsKeptInTheDocument();
    void coverageIsDroppedWhenWhatItCountsChanges();
    void coverageSamplesAreKeptUntilTheirInputsChange();
    void coverageEvaluationCanBeCancelledAndSuperseded();
    void coverageNeedsAPanelAndAVisibleViewpoint();
    void automaticCoverageLeavesItsEvaluation();
};

void TestDocumentBackground::valueIsTheResult() {
    const CancelToken token;
    const TaskOutcome<int> outcome = runGuarded<int>(kWhat, token, [] { return 42; });
    QVERIFY(outcome.succeeded());
    QCOMPARE(*outcome.result, 42);
    QVERIFY(!outcome.cancelled);
    QVERIFY(outcome.error.isEmpty());
}

void TestDocumentBackground::everyFailureIsOneMessage() {
    const CancelToken token;
    const auto failed = [&](auto thrower) {
        const TaskOutcome<int> outcome = runGuarded<int>(kWhat, token, [&]() -> int {
            thrower();
            return 0;
        });
        if (outcome.succeeded() || outcome.cancelled)
            return QStringLiteral("<not a failure>");
        return outcome.error;
    };
    QCOMPARE(failed([] { throw InputError("panel.zone: range 3 is outside the panel"); }),
             QStringLiteral("panel.zone: range 3 is outside the panel"));
    QCOMPARE(failed([] { throw std::bad_alloc(); }),
             QStringLiteral("out of memory while testing the helper"));
    QCOMPARE(failed([] { throw std::logic_error("broken invariant"); }),
             QStringLiteral("broken invariant"));
    QCOMPARE(failed([] { throw 7; }), QStringLiteral("unknown error while testing the helper"));
    QCOMPARE(failed([] { throw std::runtime_error(""); }),
             QStringLiteral("failed while testing the helper"));
}

void TestDocumentBackground::cancelledIsNotAnError() {
    const CancelToken token;
    TaskOutcome<int> outcome =
        runGuarded<int>(kWhat, token, []() -> int { throw planning::Cancelled(); });
    QVERIFY(outcome.cancelled);
    QVERIFY(outcome.error.isEmpty());
    // Work stopped by a cancel may fail on its way out in any way: still "cancelled".
    token.cancel();
    outcome = runGuarded<int>(kWhat, token, []() -> int { throw std::runtime_error("half"); });
    QVERIFY(outcome.cancelled);
    QVERIFY(outcome.error.isEmpty());
    QVERIFY(!token.keepGoing()());
}

void TestDocumentBackground::deliveredOnceOnTheOwnersThread() {
    QObject owner;
    QThreadPool pool;
    auto task = std::make_shared<CountingTask>();
    int deliveries = 0;
    QThread* deliveredOn = nullptr;
    runInBackground(
        pool, &owner, task,
        [](CountingTask& t) {
            t.workerThread = QThread::currentThread();
            return 5;
        },
        [&](const std::shared_ptr<CountingTask>& t) {
            ++deliveries;
            deliveredOn = QThread::currentThread();
            QCOMPARE(*t->outcome().result, 5);
        });
    QVERIFY(pool.waitForDone(10000));
    QVERIFY(task->isDone());
    QCOMPARE(deliveries, 0); // queued: not before the owner's event loop runs
    QVERIFY(task->workerThread != QThread::currentThread());
    // A synchronous wait claims it first; the queued delivery then finds it claimed.
    QVERIFY(task->claim());
    QVERIFY(!task->claim());
    QCoreApplication::processEvents();
    QCOMPARE(deliveries, 0);

    auto second = std::make_shared<CountingTask>();
    runInBackground(
        pool, &owner, second, [](CountingTask&) { return 6; },
        [&](const std::shared_ptr<CountingTask>&) {
            ++deliveries;
            deliveredOn = QThread::currentThread();
        });
    QTRY_COMPARE(deliveries, 1);
    QCOMPARE(deliveredOn, QThread::currentThread());
    QVERIFY(!second->claim());
}

void TestDocumentBackground::coverageEvaluationIsKeptInTheDocument() {
    Document d;
    plateWithOneSet(d);
    QSignalSpy finished(&d, &Document::coverageEvaluationFinished);
    QSignalSpy changed(&d, &Document::coverageChanged);
    QVERIFY(!d.coverage());
    d.requestCoverageEvaluation();
    QVERIFY(d.isCoverageEvaluationRunning());
    QVERIFY(d.waitForCoverageEvaluation(60000));
    QVERIFY(!d.isCoverageEvaluationRunning());
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    QCOMPARE(changed.count(), 1);
    QVERIFY(d.coverage());

    // The same figure as the planning call with the document's inputs.
    planning::CoverageOptions options;
    options.bothSides = false;
    options.faceMask = d.inspectionZone();
    const planning::CoverageResult direct = planning::evaluateCoverage(
        *d.panelMesh(), d.plan(PlanFrame::Panel, true).viewpoints(), d.camera(), options);
    QVERIFY(direct.coverage > 0.0 && direct.coverage < 1.0);
    QCOMPARE(d.coverage()->coverage, direct.coverage);
    QCOMPARE(d.coverage()->uncovered.size(), direct.uncovered.size());
    // The queued delivery that follows finds it delivered already.
    QCoreApplication::processEvents();
    QCOMPARE(finished.count(), 1);
}

void TestDocumentBackground::coverageIsDroppedWhenWhatItCountsChanges() {
    Document d;
    plateWithOneSet(d);
    const SetId second = d.addSet(test::syntheticSet(6, 200.0, QStringLiteral("more")));
    const auto evaluate = [&d] {
        d.requestCoverageEvaluation();
        return d.waitForCoverageEvaluation(60000) && d.coverage().has_value();
    };
    QVERIFY(evaluate());
    const double both = d.coverage()->coverage;
    d.setSetVisible(second, false); // which sets are shown
    QVERIFY(!d.coverage());
    QVERIFY(evaluate());
    QVERIFY(d.coverage()->coverage < both);
    d.undoStack()->undo(); // shown again
    QVERIFY(!d.coverage());

    QVERIFY(evaluate());
    planning::CameraModel camera = d.camera();
    camera.standoffMm += 50.0;
    d.setCamera(camera);
    QVERIFY(!d.coverage());

    QVERIFY(evaluate());
    d.setOuterSideFlipped(true);
    QVERIFY(!d.coverage());

    QVERIFY(evaluate());
    d.resetInspectionZone(); // the default already: nothing changes, the evaluation stays
    QVERIFY(d.coverage());
    d.deleteSet(second);
    QVERIFY(!d.coverage());

    QVERIFY(evaluate());
    d.clear();
    QVERIFY(!d.coverage());
}

void TestDocumentBackground::coverageSamplesAreKeptUntilTheirInputsChange() {
    Document d;
    plateWithOneSet(d);
    const auto evaluate = [&d] {
        d.requestCoverageEvaluation();
        return d.waitForCoverageEvaluation(60000) && d.coverage();
    };
    const auto fresh = [&d] {
        planning::CoverageOptions options;
        options.flipOuterSide = d.outerSideFlipped();
        options.faceMask = d.inspectionZone();
        return planning::evaluateCoverage(
            *d.panelMesh(), d.plan(PlanFrame::Panel, true).viewpoints(), d.camera(), options);
    };
    QCOMPARE(d.coverageModels().builds(), std::size_t{0});
    QVERIFY(evaluate());
    QCOMPARE(d.coverageModels().builds(), std::size_t{1});
    // A set added: the viewpoints changed, the samples did not.
    d.addSet(test::syntheticSet(6, 200.0, QStringLiteral("more")));
    QVERIFY(evaluate());
    QCOMPARE(d.coverageModels().builds(), std::size_t{1});
    QCOMPARE(d.coverage()->faceViewCount, fresh().faceViewCount);
    QCOMPARE(d.coverage()->coverage, fresh().coverage);

    // Half the zone: new samples, and the figures of the new zone.
    planning::FaceMask half = d.inspectionZone();
    std::fill(half.begin(), half.begin() + static_cast<std::ptrdiff_t>(half.size() / 2), 0);
    d.setInspectionZone(half);
    QVERIFY(evaluate());
    QCOMPARE(d.coverageModels().builds(), std::size_t{2});
    const planning::CoverageResult zoned = fresh();
    QCOMPARE(d.coverage()->areaMm2, zoned.areaMm2);
    QCOMPARE(d.coverage()->faceViewCount, zoned.faceViewCount);
    QCOMPARE(d.coverage()->faceInZone, half);

    d.setOuterSideFlipped(true);
    QVERIFY(evaluate());
    QCOMPARE(d.coverageModels().builds(), std::size_t{3});
    QCOMPARE(d.coverage()->faceViewCount, fresh().faceViewCount);
    planning::CameraModel camera = d.camera();
    camera.standoffMm += 50.0;
    d.setCamera(camera);
    QVERIFY(evaluate());
    QCOMPARE(d.coverageModels().builds(), std::size_t{4});
    QCOMPARE(d.coverage()->coverage, fresh().coverage);
}

void TestDocumentBackground::coverageEvaluationCanBeCancelledAndSuperseded() {
    Document d;
    plateWithOneSet(d);
    QSignalSpy finished(&d, &Document::coverageEvaluationFinished);
    d.requestCoverageEvaluation();
    d.cancelCoverageEvaluation();
    QVERIFY(!d.isCoverageEvaluationRunning());
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("cancelled"));
    QVERIFY(d.waitForCoverageEvaluation(60000));
    QTest::qWait(50); // a late delivery of the cancelled run is dropped
    QVERIFY(!d.coverage());

    d.requestCoverageEvaluation();
    d.addSet(test::syntheticSet(3, 100.0, QStringLiteral("late"))); // the sets change meanwhile
    QVERIFY(!d.isCoverageEvaluationRunning());
    QCOMPARE(finished.count(), 2);
    QCOMPARE(finished.at(1).at(0).toBool(), false);
    QTest::qWait(50);
    QVERIFY(!d.coverage());
}

void TestDocumentBackground::coverageNeedsAPanelAndAVisibleViewpoint() {
    Document d;
    QVERIFY_THROWS_EXCEPTION(InputError, d.requestCoverageEvaluation());
    d.importPanel(test::samplePanel("flat-plate", 0.1), QStringLiteral("/x/plate.stl"),
                  QStringLiteral("mm"), {});
    QVERIFY_THROWS_EXCEPTION(InputError, d.requestCoverageEvaluation());
    const SetId id = d.addSet(test::syntheticSet(4, 0.0, QStringLiteral("one")));
    d.setSetVisible(id, false);
    try {
        d.requestCoverageEvaluation();
        QFAIL("a hidden set was evaluated");
    } catch (const InputError& e) {
        QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("visible")));
    }
    QVERIFY(!d.isCoverageEvaluationRunning());
}

void TestDocumentBackground::automaticCoverageLeavesItsEvaluation() {
    test::TestCriteria criteria;
    const test::TestPlanners planners;
    Document d(&criteria);
    d.setCoveragePlannerProvider(planners.provider());
    d.importPanel(test::samplePanel("flat-plate", 0.1), QStringLiteral("/x/plate.stl"),
                  QStringLiteral("mm"), {});
    AutoCoverageRequest request;
    request.criterionId = QStringLiteral("direct");
    request.criterionParameters = {{"rmin", 0.8}, {"rmax", 1.2}};
    request.plannerParameters = {{"max_sets", 4}};
    d.requestAutoCoverage(request);
    QVERIFY(d.waitForAutoCoverage(300000));
    QVERIFY(d.lastAutoCoverage().finished);
    QVERIFY(!d.sets().empty());
    QVERIFY(d.coverage());
    QCOMPARE(d.coverage()->coverableCoverage, d.lastAutoCoverage().coverage.coverableCoverage);
    d.undoStack()->undo(); // its sets go: so does the evaluation of them
    QVERIFY(d.sets().empty());
    QVERIFY(!d.coverage());
}

QTEST_GUILESS_MAIN(TestDocumentBackground)
#include "test_document_background.moc"
