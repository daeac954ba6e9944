// `geocover-cli project new|info|run|export` end to end: JSON on stdout, exit statuses, and the
// project file written back atomically and loadable.
#include "document/project_json.h"
#include "geometry/error.h"
#include "samples/samples.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace geocover;

namespace {

struct Run {
    int status = -1;
    QJsonObject json;
    QString err;
};

Run cli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(GEOCOVER_BIN_DIR "/geocover-cli"), args);
    Run r;
    if (!p.waitForFinished(120000))
        return r;
    r.status = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.json = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
    r.err = QString::fromLocal8Bit(p.readAllStandardError());
    return r;
}

} // namespace

class TestProjectCli : public QObject {
    Q_OBJECT

private slots:
    void newInfoRunExport();
    void autoRunDefaultsToTheCompleteTarget();
    void badInputIsOneClearLine();
};

void TestProjectCli::newInfoRunExport() {
    QTemporaryDir dir;
    const QString p = dir.filePath("p.cppproj");
    Run made = cli({"project", "new", "--sample", "flat-plate", "--start", "-200,-100,0", "--start",
                    "300,150,0", "--angle", "10", "--pf", "1.0", "-o", p});
    QVERIFY2(made.status == 0, qPrintable(made.err));
    QCOMPARE(made.json["sessions"].toArray().size(), 2);
    QCOMPARE(made.json["camera"].toObject()["pf"].toDouble(), 1.0);
    QCOMPARE(made.json["panel"].toObject()["triangles"].toInt(),
             int(samples::makeSample("flat-plate").triangles.size()));
    QCOMPARE(made.json["total_nodes"].toInt(), 0);

    Run info = cli({"project", "info", p});
    QVERIFY2(info.status == 0, qPrintable(info.err));
    QCOMPARE(info.json["sessions"], made.json["sessions"]);
    QCOMPARE(info.json["sessions"].toArray()[0].toObject()["angle_deg"].toDouble(), 10.0);

    const QString out = dir.filePath("out.cppproj");
    Run ran = cli({"project", "run", p, "--auto", "--target-coverage", "0.8", "-o", out});
    QVERIFY2(ran.status == 0, qPrintable(ran.err));
    const QJsonArray sessions = ran.json["run"].toObject()["sessions"].toArray();
    QCOMPARE(sessions.size(), 2);
    QVERIFY(sessions[0].toObject()["nodes"].toInt() > 10);
    QVERIFY(ran.json["sets"].toArray().size() >= 2);
    QVERIFY(ran.json["total_nodes"].toInt() >= sessions[0].toObject()["nodes"].toInt());
    const QJsonObject autoRun = ran.json["run"].toObject()["auto"].toObject();
    QCOMPARE(autoRun["planner"].toString(), QString("geodesic")); // the coverage planner plugin
    QVERIFY(autoRun.contains("viewpoints_added")); // 0 when the sessions met the target
    QVERIFY(autoRun["coverable_coverage"].toDouble() >= 0.8);
    const document::ProjectData written = document::readProjectFile(out, nullptr);
    QCOMPARE(int(written.sets.size()), ran.json["sets"].toArray().size());
    QCOMPARE(cli({"project", "info", p}).json["total_nodes"].toInt(), 0); // input untouched

    if (QFile::exists(GEOCOVER_BIN_DIR "/../lib/geocover/plugins/libgeocover_post_kuka_krl.so")) {
        const QString program = dir.filePath("inspect.src");
        Run exported = cli({"project", "export", out, "--post", "kuka-krl", "-o", program});
        QVERIFY2(exported.status == 0, qPrintable(exported.err));
        QVERIFY(QFile::exists(program));
        QVERIFY(QFile::exists(dir.filePath("inspect.dat")));
        QCOMPARE(exported.json["viewpoints"].toInt(), ran.json["total_nodes"].toInt());
    }
}

void TestProjectCli::autoRunDefaultsToTheCompleteTarget() {
    // `project run --auto` without --target-coverage means what `auto`, `fill` and the GUI mean:
    // 99.5 % of the coverable zone (it stopped at 95 % once).
    QTemporaryDir dir;
    const QString p = dir.filePath("p.cppproj");
    Run made = cli({"project", "new", "--sample", "flat-plate", "-o", p});
    QVERIFY2(made.status == 0, qPrintable(made.err));
    Run ran = cli({"project", "run", p, "--auto", "-o", dir.filePath("out.cppproj")});
    QVERIFY2(ran.status == 0, qPrintable(ran.err));
    const QJsonObject autoRun = ran.json["run"].toObject()["auto"].toObject();
    QVERIFY2(autoRun["coverable_coverage"].toDouble() >= 0.995,
             qPrintable(QString::number(autoRun["coverable_coverage"].toDouble())));
}

void TestProjectCli::badInputIsOneClearLine() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.cppproj");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"geocover-project\", \"version\": {\"major\": 9, \"minor\": 0}}");
    f.close();
    for (const char* sub : {"info", "run"}) {
        const Run r = cli({"project", sub, bad});
        QCOMPARE(r.status, 2);
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY2(r.err.contains(bad) && r.err.contains("newer"), qPrintable(r.err));
    }
    QCOMPARE(cli({"project"}).status, 1);
    QCOMPARE(cli({"project", "new", "--sample", "flat-plate"}).status, 1); // no -o
    QCOMPARE(cli({"project", "new", "--sample", "nope", "-o", dir.filePath("x.cppproj")}).status,
             2);
}

QTEST_GUILESS_MAIN(TestProjectCli)
#include "test_project_cli.moc"
