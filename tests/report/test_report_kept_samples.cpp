// The report and the Document's kept coverage samples (README, "The inspection plan report"): a
// report made after Evaluate Coverage samples nothing again and gives the Document's figures;
// a report made first leaves its samples for the next evaluation; a snapshot without the cache
// builds its own samples and gives the same figures.

#include "document/document.h"
#include "planning/coverage_model_cache.h"
#include "report/report_data.h"
#include "support/cli_runner.h"

#include <QGuiApplication>
#include <QTemporaryDir>
#include <QTest>

using namespace geocover;

namespace {

report::ReportData reportOf(const report::ReportSource& source) {
    report::ReportContext context;
    context.programVersion = QStringLiteral("test");
    context.generated = QStringLiteral("Generated now.");
    return report::buildReport(source, context);
}

void compareFigures(const planning::CoverageResult& a, const planning::CoverageResult& b) {
    QCOMPARE(a.coverage, b.coverage);
    QCOMPARE(a.coverableCoverage, b.coverableCoverage);
    QCOMPARE(a.faceViewCount, b.faceViewCount);
    QCOMPARE(a.uncovered.size(), b.uncovered.size());
}

} // namespace

class TestReportKeptSamples : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_project;

    bool evaluate(document::Document& d) {
        d.requestCoverageEvaluation();
        return d.waitForCoverageEvaluation(120000) && d.coverage();
    }

private slots:
    // The flat plate with one grid at pf 1.1: gaps between the footprints, uncovered regions.
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_project = m_dir.filePath("plate.cppproj");
        const QByteArray failed =
            testing::writePlannedProject({"--sample", "flat-plate"}, m_project);
        QVERIFY2(failed.isEmpty(), failed.constData());
    }

    void reportAfterAnEvaluationUsesItsSamples() {
        document::Document d;
        d.load(m_project);
        QVERIFY(evaluate(d));
        QCOMPARE(d.coverageModels().builds(), std::size_t{1});
        const report::ReportData r = reportOf(report::snapshotOf(d));
        QCOMPARE(d.coverageModels().builds(), std::size_t{1}); // nothing sampled again
        QVERIFY(!r.coverage.uncovered.empty());
        compareFigures(r.coverage, *d.coverage());
    }

    void reportFirstLeavesItsSamplesForTheEvaluation() {
        document::Document d;
        d.load(m_project);
        const report::ReportData r = reportOf(report::snapshotOf(d));
        QCOMPARE(d.coverageModels().builds(), std::size_t{1});
        QVERIFY(evaluate(d));
        QCOMPARE(d.coverageModels().builds(), std::size_t{1});
        compareFigures(r.coverage, *d.coverage());
    }

    void snapshotWithoutTheCacheGivesTheSameFigures() {
        document::Document d;
        d.load(m_project);
        QVERIFY(evaluate(d));
        report::ReportSource source = report::snapshotOf(d);
        source.coverageModels.reset();
        const report::ReportData r = reportOf(source);
        QCOMPARE(d.coverageModels().builds(), std::size_t{1});
        compareFigures(r.coverage, *d.coverage());
        // And a changed side is sampled anew, not answered from the kept samples.
        d.setOuterSideFlipped(true);
        const report::ReportData flipped = reportOf(report::snapshotOf(d));
        QCOMPARE(d.coverageModels().builds(), std::size_t{2});
        QVERIFY(flipped.coverage.coverage != r.coverage.coverage);
    }
};

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen"); // fonts for the report's labels, no display needed
    QGuiApplication app(argc, argv);
    TestReportKeptSamples test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_report_kept_samples.moc"
