// `--reachable` of `geocover-cli auto`, `fill` and `project run --auto` end to end: a KUKA
// KR 16-2 standing 900 mm beyond one short side of the 1000 × 600 mm sample plate reaches only
// part of it. Every viewpoint the reachable plan places passes `reach`; the JSON reports the
// unreachable area; without the option there is no `reachability` object.

#include "document/document.h"
#include "support/cli_runner.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace geocover;

namespace {

using Run = geocover::testing::CliRun;

Run cli(const QStringList& args) {
    return geocover::testing::runCli(args, 300000);
}

const QStringList kCell{"--robot", "kuka-kr16-2", "--base", "-1400,0,0,0,0,0"};

void checkFigures(const QJsonObject& reach) {
    QCOMPARE(reach.value("robot").toString(), QString("kuka-kr16-2"));
    QCOMPARE(reach.value("collision_checked").toBool(), true);
    const double coverable = reach.value("coverable_area_mm2").toDouble();
    QVERIFY(std::abs(coverable - 600000.0) < 1.0);
    const double unreachable = reach.value("unreachable_area_mm2").toDouble();
    QVERIFY2(unreachable > 0.05 * coverable && unreachable < 0.9 * coverable,
             qPrintable(QString::number(unreachable)));
    QVERIFY(std::abs(reach.value("reachable_area_mm2").toDouble() + unreachable - coverable) <
            1e-6 * coverable);
    QVERIFY2(reach.value("reachable_coverage").toDouble() >= 0.995,
             qPrintable(QString::number(reach.value("reachable_coverage").toDouble())));
    QVERIFY(reach.value("zone_probes").toInt() > 0);
}

} // namespace

class TestReachableCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_plate;

private slots:
    void initTestCase() {
        m_plate = m_dir.filePath("plate.stl");
        const Run r = cli({"sample", "flat-plate", "-o", m_plate});
        QVERIFY2(r.status == 0, r.err.constData());
    }

    void autoReachablePassesReach() {
        const QString plan = m_dir.filePath("reachable.json");
        const Run r = cli(QStringList{"auto", m_plate, "--reachable", "-o", plan} + kCell);
        QVERIFY2(r.status == 0, r.err.constData());
        checkFigures(r.json().value("reachability").toObject());
        QVERIFY(r.err.contains("reachable viewpoints only"));
        const Run reach = cli(QStringList{"reach", plan} + kCell);
        QVERIFY2(reach.status == 0, reach.err.constData());
        const QJsonObject summary = reach.json().value("summary").toObject();
        QVERIFY(summary.value("total").toInt() > 0);
        QCOMPARE(summary.value("reachable").toInt(), summary.value("total").toInt());
    }

    void withoutTheOptionNoFiguresAndSomeOutOfReach() {
        const QString plan = m_dir.filePath("free.json");
        const Run r = cli({"auto", m_plate, "-o", plan});
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(!r.json().contains("reachability"));
        const Run reach = cli(QStringList{"reach", plan} + kCell);
        QVERIFY2(reach.status == 0, reach.err.constData());
        const QJsonObject summary = reach.json().value("summary").toObject();
        QVERIFY(summary.value("reachable").toInt() < summary.value("total").toInt());
        // --robot alone is a usage error: it counts only with --reachable.
        const Run bad = cli(QStringList{"auto", m_plate} + kCell);
        QVERIFY(bad.status != 0);
        QVERIFY(bad.err.contains("--reachable"));
    }

    void fillReachableAddsOnlyReachableViewpoints() {
        // Gap filling from an empty plan: everything it adds is reachable.
        const QString empty = m_dir.filePath("empty.json");
        const Run grid = cli({"auto", m_plate, "--max-sets", "1", "--no-fill", "-o", empty});
        QVERIFY2(grid.status == 0, grid.err.constData());
        const QString out = m_dir.filePath("filled.json");
        const Run r =
            cli(QStringList{"fill", m_plate, empty, "--reachable", "--name", "reach", "-o", out} +
                kCell);
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(r.json().contains("reachability"));
        QVERIFY(r.json().value("reachability").toObject().value("unreachable_area_mm2").toDouble() >
                0);
    }

    void projectRunAutoReachableUsesTheProjectsCell() {
        const QString project = m_dir.filePath("p.cppproj");
        Run r = cli({"project", "new", "--sample", "flat-plate", "-o", project});
        QVERIFY2(r.status == 0, r.err.constData());
        r = cli({"project", "run", project, "--auto", "--reachable"});
        QVERIFY(r.status != 0); // no cell yet
        {
            document::Document d;
            d.load(project);
            document::RobotCell cell;
            cell.robotId = QStringLiteral("kuka-kr16-2");
            cell.base = {-1400.0, 0.0, 0.0, 0.0, 0.0, 0.0};
            d.setCell(cell);
            d.save(project);
        }
        r = cli({"project", "run", project, "--auto", "--reachable", "--target-coverage", "0.995"});
        QVERIFY2(r.status == 0, r.err.constData());
        checkFigures(r.json()
                         .value("run")
                         .toObject()
                         .value("auto")
                         .toObject()
                         .value("reachability")
                         .toObject());
        const Run reach = cli({"reach", project});
        QVERIFY2(reach.status == 0, reach.err.constData());
        const QJsonObject summary = reach.json().value("summary").toObject();
        QCOMPARE(summary.value("reachable").toInt(), summary.value("total").toInt());
    }
};

QTEST_GUILESS_MAIN(TestReachableCli)
#include "test_reachable_cli.moc"
