// `geocover-cli travel` and `export` end to end (README, "The command line"): JSON on stdout, files
// written beside the chosen output, exit status 1 for usage errors and 2 for bad input with one
// clear line.

#include "document/path_json.h"
#include "document/plan_json.h"
#include "travel_fixtures.h"

#include <QDir>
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
    QByteArray out;
    QString err;
};

Run cli(const QStringList& args, const QString& dir) {
    QProcess p;
    p.setWorkingDirectory(dir);
    p.start(QStringLiteral(GEOCOVER_BIN_DIR "/geocover-cli"), args);
    if (!p.waitForFinished(120000))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            QString::fromLocal8Bit(p.readAllStandardError())};
}

QJsonObject json(const Run& r) {
    return QJsonDocument::fromJson(r.out).object();
}

/// A plan of two sets written as `geocover-cli plan` writes it.
void writePlan(const QString& file) {
    document::Plan plan;
    plan.meshFile = QStringLiteral("panel.stl");
    for (int s = 0; s < 2; ++s) {
        document::ViewpointSet set;
        set.name = QStringLiteral("set %1").arg(s + 1);
        set.criterionId = QStringLiteral("indirect");
        for (const planning::TravelStop& t :
             testing::flatGrid(s, 0, 3, 0, 2, 150.0, planning::Vec3(s * 700.0, 0, 0))) {
            planning::Node n;
            n.index = t.index;
            n.position = t.pose.position - 300.0 * planning::Vec3::UnitZ();
            n.viewpoint = t.pose;
            set.nodes.push_back(n);
        }
        plan.sets.push_back(set);
    }
    document::writePlanFile(plan, file);
}

} // namespace

class TestTravelCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        writePlan(m_dir.filePath("plan.json"));
    }

    void travelPrintsThePath() {
        const Run r =
            cli({"travel", "plan.json", "--planner", "tsp", "--param", "seed=5"}, m_dir.path());
        QCOMPARE(r.status, 0);
        const QJsonObject o = json(r);
        QCOMPARE(o["planner"].toString(), QStringLiteral("tsp"));
        QCOMPARE(o["order"].toArray().size(), 12);
        for (const char* key : {"set", "i", "j", "viewpoint"})
            QVERIFY(o["order"].toArray()[0].toObject().contains(QLatin1String(key)));
        QVERIFY(o["length_mm"].toDouble() > 0.0);
        QVERIFY(o["cycle_time_s"].toDouble() > 12 * 2.0); // 2 s dwell per viewpoint at least
        QVERIFY(o["moves"].toInt() > 12);
    }

    void travelWritesAFileExportReads() {
        const Run t = cli({"travel", "plan.json", "-o", "path.json"}, m_dir.path());
        QCOMPARE(t.status, 0);
        QCOMPARE(json(t)["planner"].toString(), QStringLiteral("boustrophedon"));
        const document::TravelResult path = document::readTravelFile(m_dir.filePath("path.json"));
        QCOMPARE(path.path.order.size(), std::size_t{12});

        const Run e =
            cli({"export", "path.json", "--post", "kuka-krl", "-o", "cell1.src"}, m_dir.path());
        QCOMPARE(e.status, 0);
        QVERIFY(QFile::exists(m_dir.filePath("cell1.src")));
        QVERIFY(QFile::exists(m_dir.filePath("cell1.dat")));
        QCOMPARE(json(e)["files"].toArray().size(), 2);
    }

    void exportFromAPlanRunsTheDefaultPlanner() {
        for (const auto& [post, file] :
             {std::pair{"abb-rapid", "cell.mod"}, std::pair{"gcode", "cell.nc"}}) {
            const Run r =
                cli({"export", "plan.json", "--post", post, "--param", "max_points=5", "-o", file},
                    m_dir.path());
            QCOMPARE(r.status, 0);
            QCOMPARE(json(r)["planner"].toString(), QStringLiteral("boustrophedon"));
            QCOMPARE(json(r)["files"].toArray().size(), 4); // main + 12 viewpoints / 5
        }
        QVERIFY(QFile::exists(m_dir.filePath("cell_03.nc")));
    }

    void badInputSaysWhatIsWrong() {
        struct Case {
            QStringList args;
            int status;
            const char* says;
        } cases[] = {
            {{"travel"}, 1, "usage"},
            {{"export", "plan.json", "--post", "gcode"}, 1, "-o"},
            {{"travel", "missing.json"}, 2, "missing.json"},
            {{"travel", "plan.json", "--planner", "dijkstra"}, 2, "dijkstra"},
            {{"travel", "plan.json", "--param", "dwell_s=-1"}, 2, "dwell_s"},
            {{"travel", "plan.json", "--param", "link=checked"}, 2, "--mesh"},
            {{"export", "plan.json", "--post", "fanuc", "-o", "x.ls"}, 2, "fanuc"},
            {{"export", "plan.json", "--post", "kuka-krl", "-o", "a-b.src"}, 2, "KRL name"},
            {{"export", "plan.json", "--post", "gcode", "--param", "rotary=xyz", "-o", "a.nc"},
             2,
             "rotary"},
        };
        for (const Case& c : cases) {
            const Run r = cli(c.args, m_dir.path());
            QVERIFY2(r.status == c.status, qPrintable(c.args.join(' ') + " -> " + r.err));
            QVERIFY2(r.err.contains(QLatin1String(c.says)), qPrintable(r.err));
            QVERIFY2(r.status != 2 || r.err.trimmed().count('\n') == 0, qPrintable(r.err));
        }
    }
};

QTEST_GUILESS_MAIN(TestTravelCli)
#include "test_travel_cli.moc"
