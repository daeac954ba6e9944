// The Document's automatic coverage kept to the robot cell's reach (AutoCoverageRequest::
// reachableOnly), through the real coverage planner plugins: a KUKA KR 16-2 standing 900 mm
// beyond one short side of the 1000 × 600 mm plate reaches only part of it. Every viewpoint the
// run adds is reachable at the cell (the same evaluator `reach` uses), the run reports the
// unreachable area, and without the option the outcome carries no reachability figures.

#include "../support/library_robots.h"
#include "document/document.h"
#include "document/placement.h"
#include "document_test_support.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "robot/reachability.h"

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace geocover;
using namespace geocover::document;

namespace {

using Robots = testing::LibraryRobots;

RobotCell farCell() {
    RobotCell cell;
    cell.robotId = QStringLiteral("kuka-kr16-2");
    cell.base = {-1400.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    return cell;
}

// Viewpoints of the saved sets (world frame) the cell's robot does not reach.
int unreachable(const Document& d, const Robots& robots) {
    const CellRobot robot = robots.load(*d.cell());
    const robot::ReachEvaluator evaluator(*robot.model, *robot.solver,
                                          d.cell()->reachOptions(&d.camera()));
    int n = 0;
    for (const ViewpointSet& set : d.plan(PlanFrame::World).sets)
        for (const planning::Node& node : set.nodes)
            n += evaluator.evaluate(node.viewpoint).reachable() ? 0 : 1;
    return n;
}

AutoCoverageRequest request(bool reachable, bool grids = true) {
    AutoCoverageRequest r;
    r.criterionId = QStringLiteral("direct");
    r.projectionFactor = 1.0;
    r.targetCoverage = 0.995;
    r.reachableOnly = reachable;
    if (!grids)
        r.plannerParameters = {{QLatin1String(kGeodesicGridsParameter), false}};
    return r;
}

} // namespace

class TestDocumentReachable : public QObject {
    Q_OBJECT
private slots:
    void reachableOnlyNeedsACell() {
        Document d(&m_criteria);
        d.setCoveragePlannerProvider(m_planners.provider());
        d.importPanel(test::samplePanel("flat-plate", 0.25), "/p/plate.stl", "mm", {});
        QVERIFY_THROWS_EXCEPTION(InputError, d.requestAutoCoverage(request(true)));
        QVERIFY(!d.isAutoCoverageRunning());
    }

    void geodesicAndGapFillKeepToTheReach() {
        for (const bool grids : {true, false}) {
            Document d(&m_criteria);
            d.setCoveragePlannerProvider(m_planners.provider());
            d.setRobotProvider(&m_robots);
            d.importPanel(test::samplePanel("flat-plate", 0.25), "/p/plate.stl", "mm", {});
            d.setCell(farCell());
            d.requestAutoCoverage(request(true, grids));
            QVERIFY(d.waitForAutoCoverage(300000));
            const AutoCoverageOutcome& outcome = d.lastAutoCoverage();
            QVERIFY2(outcome.finished, qPrintable(outcome.message));
            QVERIFY(outcome.reachableOnly);
            QVERIFY(outcome.reachable.has_value());
            QVERIFY(outcome.viewpointsAdded > 0);
            QCOMPARE(unreachable(d, m_robots), 0);
            const planning::AdmissibleCoverage& r = *outcome.reachable;
            qInfo("grids %d: %d viewpoints, unreachable %.0f of %.0f mm2, reachable part %.4f "
                  "covered",
                  int(grids), outcome.viewpointsAdded, r.unreachableAreaMm2(), r.coverableAreaMm2,
                  r.admissibleCoverage());
            QVERIFY(r.unreachableAreaMm2() > 0.05 * r.coverableAreaMm2);
            QVERIFY(r.unreachableAreaMm2() < 0.9 * r.coverableAreaMm2);
            QVERIFY2(r.admissibleCoverage() >= 0.995,
                     qPrintable(QString::number(r.admissibleCoverage())));
            QVERIFY(std::abs(r.coveredAreaMm2 - outcome.coverage.coveredAreaMm2) <
                    1e-6 * r.coverableAreaMm2);
            QCOMPARE(d.undoStack()->count() > 0, true);
        }
    }

    void withoutTheOptionNothingChanges() {
        Document d(&m_criteria);
        d.setCoveragePlannerProvider(m_planners.provider());
        d.setRobotProvider(&m_robots);
        d.importPanel(test::samplePanel("flat-plate", 0.25), "/p/plate.stl", "mm", {});
        d.setCell(farCell());
        d.requestAutoCoverage(request(false));
        QVERIFY(d.waitForAutoCoverage(300000));
        const AutoCoverageOutcome& outcome = d.lastAutoCoverage();
        QVERIFY(outcome.finished);
        QVERIFY(!outcome.reachableOnly);
        QVERIFY(!outcome.reachable);
        QVERIFY(outcome.coverage.coverableCoverage >= 0.995);
        QVERIFY(unreachable(d, m_robots) > 0); // the whole plate: the far end is out of reach
    }

    // A cell change while a reachable-only run goes on stops it (its filter is of the old cell):
    // the run says why, adds nothing, and what it would have delivered is dropped; a run
    // without the option goes on.
    void cellChangeStopsAReachableRun() {
        Document d(&m_criteria);
        d.setCoveragePlannerProvider(m_planners.provider());
        d.setRobotProvider(&m_robots);
        d.importPanel(test::samplePanel("flat-plate", 0.25), "/p/plate.stl", "mm", {});
        d.setCell(farCell());
        QSignalSpy finished(&d, &Document::autoCoverageFinished);
        const int steps = d.undoStack()->count();
        d.requestAutoCoverage(request(true));
        QVERIFY(d.isAutoCoverageRunning());
        RobotCell moved = farCell();
        moved.base[1] = 500.0;
        d.setCell(moved);
        QVERIFY(!d.isAutoCoverageRunning());
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("the robot cell changed"));
        QVERIFY(d.waitForAutoCoverage(300000));
        QCoreApplication::processEvents(); // a late delivery of the old run, if any, arrives
        QVERIFY(d.sets().empty());
        QCOMPARE(d.undoStack()->count(), steps + 1); // the cell change only
        QVERIFY(!d.lastAutoCoverage().finished);

        d.requestAutoCoverage(request(false));
        d.setCell(farCell());
        QVERIFY(d.isAutoCoverageRunning());
        QVERIFY(d.waitForAutoCoverage(300000));
        QVERIFY(d.lastAutoCoverage().finished);
        QVERIFY(!d.sets().empty());
    }

private:
    test::TestCriteria m_criteria;
    test::TestPlanners m_planners;
    Robots m_robots;
};

QTEST_GUILESS_MAIN(TestDocumentReachable)
#include "test_document_reachable.moc"
