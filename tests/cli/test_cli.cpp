// geocover-cli end to end: JSON keys, exit statuses and one-line messages (README, "The command
// line"), run as a separate process exactly as a user or script would.

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

struct Run {
    int status = -1;
    QByteArray out, err;
    QJsonDocument json() const { return QJsonDocument::fromJson(out); }
};

Run cli(const QStringList& args, int timeoutMs = 120000) {
    QProcess p;
    p.setProgram(QStringLiteral(GEOCOVER_BIN_DIR "/geocover-cli"));
    p.setArguments(args);
    p.start();
    Run r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.status = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

// A point read back from the JSON (the test links no GeoCover library).
struct Point {
    double x = 0, y = 0, z = 0;
    double distance(const Point& o) const { return std::hypot(x - o.x, y - o.y, z - o.z); }
};

QJsonObject readJson(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

Point vec3(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return {a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble()};
}

// The node positions of one set of a plan file.
std::vector<Point> setPositions(const QJsonObject& plan, qsizetype set) {
    std::vector<Point> positions;
    for (const QJsonValue& node :
         plan.value("sets").toArray().at(set).toObject().value("nodes").toArray())
        positions.push_back(vec3(node.toObject().value("position")));
    return positions;
}

double nearest(const Point& p, const std::vector<Point>& others) {
    double best = std::numeric_limits<double>::infinity();
    for (const Point& q : others)
        best = std::min(best, p.distance(q));
    return best;
}

// Whether `usage` names the option `-x` / `--name` as a whole word.
bool mentions(const QString& usage, const QString& dashedName) {
    return QRegularExpression("(?<![\\w-])" + QRegularExpression::escape(dashedName) +
                              "(?![\\w-])")
        .match(usage)
        .hasMatch();
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void version() {
        const Run r = cli({"--version"});
        QCOMPARE(r.status, 0);
        QVERIFY(r.out.startsWith("geocover-cli "));
    }

    void usageErrorsExitOne() {
        QCOMPARE(cli({}).status, 1);
        QCOMPARE(cli({"no-such-command"}).status, 1);
        QCOMPARE(cli({"info"}).status, 1);                       // missing MESH
        QCOMPARE(cli({"info", "a.stl", "--bogus"}).status, 1);   // unknown option
        QCOMPARE(cli({"sample", "flat-plate"}).status, 1);       // missing -o
    }

    // Every command the overview lists (so a new one is covered without touching this test)
    // answers --help with exit 0 and a usage line that names every option of its option list,
    // the same line the overview shows.
    void everyCommandHasCompleteHelp() {
        const Run overview = cli({"--help"});
        QCOMPARE(overview.status, 0);
        QMap<QString, QString> overviewUsage;
        for (const QByteArray& line : overview.out.split('\n')) {
            const QString text = QString::fromUtf8(line).trimmed();
            if (text.startsWith(QLatin1String("geocover-cli ")))
                overviewUsage.insert(text.section(' ', 1, 1), text.section(' ', 1));
        }
        for (const char* name : {"plugins", "sample", "info", "trace", "plan", "auto", "coverage",
                                 "results", "travel", "export", "project", "demo"})
            QVERIFY2(overviewUsage.contains(name), name);
        QStringList invocations;
        for (const QString& name : overviewUsage.keys())
            if (name == QLatin1String("project"))
                invocations << "project new" << "project info" << "project run"
                            << "project export";
            else
                invocations << name;
        for (const QString& invocation : invocations) {
            const Run r = cli(invocation.split(' ') + QStringList{"--help"});
            QVERIFY2(r.status == 0, qPrintable(invocation + ": " + r.err));
            const QStringList lines = QString::fromUtf8(r.out).split('\n');
            const QString prefix = "usage: geocover-cli " + invocation;
            QVERIFY2(lines.first().startsWith(prefix), qPrintable(lines.first()));
            const QString usage = lines.first().mid(prefix.size() - invocation.size());
            int options = 0;
            for (const QString& line : lines) {
                if (!line.startsWith(QLatin1String("  -")))
                    continue;
                QStringList names;
                for (const QString& token : line.split(' ', Qt::SkipEmptyParts)) {
                    if (!token.startsWith('-'))
                        break;
                    names << (token.endsWith(',') ? token.chopped(1) : token);
                }
                ++options;
                if (names.contains(QLatin1String("--help")))
                    continue;
                QVERIFY2(std::any_of(names.begin(), names.end(),
                                     [&](const QString& n) { return mentions(usage, n); }),
                         qPrintable(invocation + ": the usage line lacks " + names.join(", ") +
                                    "\n" + usage));
            }
            QVERIFY2(options > 0, qPrintable(invocation + ": no option list"));
            if (overviewUsage.contains(invocation))
                QCOMPARE(overviewUsage.value(invocation), usage);
        }
        // The options the issue found missing, by name, in case both lists lost them.
        const QString plan = QString::fromUtf8(cli({"plan", "-h"}).out);
        for (const char* option : {"--flip-side", "--units", "--search-angle", "--name"})
            QVERIFY2(mentions(plan.section('\n', 0, 0), option), option);
        const Run project = cli({"project", "--help"});
        QCOMPARE(project.status, 0);
        for (const char* sub : {"project new", "project info", "project run", "project export"})
            QVERIFY2(project.out.contains(sub), sub);
    }

    void pluginsListsEveryPluginLoaded() {
        const Run r = cli({"plugins"});
        QCOMPARE(r.status, 0);
        const QJsonArray list = r.json().array();
        QStringList ids;
        for (const QJsonValue& v : list) {
            const QJsonObject o = v.toObject();
            for (const char* key : {"id", "kind", "version", "file", "state", "error"})
                QVERIFY2(o.contains(key), key);
            QCOMPARE(o.value("state").toString(), QStringLiteral("loaded"));
            ids << o.value("id").toString();
        }
        for (const char* id : {"step", "indirect", "direct"})
            QVERIFY2(ids.contains(id), id);
    }

    void sampleThenInfoReportsArea_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<double>("areaCm2");
        QTest::newRow("octant") << "octant" << 13644.0;
        QTest::newRow("cylinder-cutouts") << "cylinder-cutouts" << 22529.0;
    }
    void sampleThenInfoReportsArea() {
        QFETCH(QString, name);
        QFETCH(double, areaCm2);
        const QString stl = path(name + ".stl");
        QCOMPARE(cli({"sample", name, "-o", stl}).status, 0);
        const Run r = cli({"info", stl});
        QCOMPARE(r.status, 0);
        const QJsonObject o = r.json().object();
        for (const char* key : {"triangles", "vertices", "area_mm2", "bbox_min", "bbox_max",
                                "boundary_edges", "boundary_loops", "nonmanifold_edges",
                                "sharp_edges", "components", "degenerate_removed", "units"})
            QVERIFY2(o.contains(key), key);
        const double area = o.value("area_mm2").toDouble() / 100.0;
        QVERIFY2(std::abs(area - areaCm2) / areaCm2 < 0.02, qPrintable(QString::number(area)));
        QCOMPARE(o.value("components").toInt(), 1);
        QCOMPARE(o.value("nonmanifold_edges").toInt(), 0);
    }

    void infoInMetres() {
        const QString stl = path("plate.stl");
        QCOMPARE(cli({"sample", "flat-plate", "-o", stl}).status, 0);
        const Run r = cli({"info", stl, "--units", "cm"});
        QCOMPARE(r.status, 0);
        QVERIFY(std::abs(r.json().object().value("area_mm2").toDouble() - 600000.0 * 100) < 1.0);
        QCOMPARE(cli({"info", stl, "--units", "furlong"}).status, 2);
    }

    void badFilesExitTwoWithOneLine_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("word");
        QTest::newRow("empty") << "empty.stl" << QByteArray() << "empty";
        QTest::newRow("garbage") << "garbage.stl" << QByteArray(300, '\x07') << "garbage.stl";
        QTest::newRow("nan") << "nan.stl"
                             << QByteArray("solid x\nfacet normal 0 0 1\nouter loop\n"
                                           "vertex 0 0 0\nvertex 1 0 nan\nvertex 0 1 0\n"
                                           "endloop\nendfacet\nendsolid x\n")
                             << "non-finite";
        QByteArray truncated(84, '\0');
        truncated[80] = char(100); // declares 100 triangles, holds none
        QTest::newRow("wrong count") << "count.stl" << truncated << "100";
        QTest::newRow("obj index") << "bad.obj"
                                   << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n")
                                   << "bad.obj";
        QTest::newRow("junk step") << "junk.step" << QByteArray("ISO-10303-21;\nnonsense\n")
                                   << "junk.step";
        QTest::newRow("junk iges") << "junk.igs" << QByteArray("this is not IGES\n") << "junk.igs";
        QTest::newRow("missing") << "" << QByteArray() << "cannot open";
    }
    void badFilesExitTwoWithOneLine() {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        QFETCH(QString, word);
        QString file = path(name.isEmpty() ? QStringLiteral("does-not-exist.stl") : name);
        if (!name.isEmpty())
            writeFile(file, bytes);
        const Run r = cli({"info", file});
        QCOMPARE(r.status, 2);
        const QList<QByteArray> lines = r.err.trimmed().split('\n');
        QCOMPARE(lines.size(), 1);
        QVERIFY2(lines.first().contains(QFileInfo(file).fileName().toUtf8()), lines.first());
        QVERIFY2(lines.first().contains(word.toUtf8()), lines.first());
    }

    void nonManifoldAndFlippedAreWarningsUnlessStrict_data() {
        QTest::addColumn<QByteArray>("obj");
        QTest::addColumn<QString>("word");
        // Three triangles on one edge.
        QTest::newRow("non-manifold")
            << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                          "f 1 2 3\nf 2 1 4\nf 1 2 5\n")
            << "non-manifold";
        // Two triangles of a square wound against each other.
        QTest::newRow("orientation")
            << QByteArray("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 4 3\n")
            << "orientation";
    }
    void nonManifoldAndFlippedAreWarningsUnlessStrict() {
        QFETCH(QByteArray, obj);
        QFETCH(QString, word);
        const QString file = path("structural.obj");
        writeFile(file, obj);
        const Run lenient = cli({"info", file});
        QCOMPARE(lenient.status, 0);
        QVERIFY(lenient.err.contains(word.toUtf8()));
        const Run strict = cli({"info", file, "--strict"});
        QCOMPARE(strict.status, 2);
        QCOMPARE(strict.err.trimmed().split('\n').size(), 1);
        QVERIFY(strict.err.contains(word.toUtf8()));
    }

    void traceOnPlate() {
        const QString stl = path("plate.stl");
        QCOMPARE(cli({"sample", "flat-plate", "-o", stl}).status, 0);
        const Run r = cli({"trace", stl, "--from", "0,0,5", "--dir", "1,0,0", "--length", "300"});
        QCOMPARE(r.status, 0);
        const QJsonObject o = r.json().object();
        for (const char* key : {"status", "on_surface", "end", "end_direction",
                                "surface_length_mm", "faces_crossed", "polyline"})
            QVERIFY2(o.contains(key), key);
        QCOMPARE(o.value("status").toString(), QStringLiteral("completed"));
        QVERIFY(o.value("on_surface").toBool());
        QVERIFY(std::abs(o.value("surface_length_mm").toDouble() - 300.0) < 1e-6);
        const QJsonArray off = cli({"trace", stl, "--from", "0,0,0", "--dir", "1,0,0",
                                    "--length", "2000"}).json().object().value("end").toArray();
        QVERIFY(off.size() == 3);
        QCOMPARE(cli({"trace", stl, "--from", "0,0", "--dir", "1,0,0", "--length", "1"}).status, 2);
        QCOMPARE(cli({"trace", stl, "--from", "0,0,0", "--dir", "0,0,0", "--length", "1"}).status, 2);
        QCOMPARE(cli({"trace", stl, "--from", "0,0,0", "--dir", "1,0,0", "--length", "-1"}).status, 2);
    }

    void planWritesEveryKey() {
        const QString stl = path("cyl.stl");
        QCOMPARE(cli({"sample", "cylinder-cutouts", "-o", stl}).status, 0);
        const Run r = cli({"plan", stl, "--start", "0,680,500", "--criterion", "direct"});
        QCOMPARE(r.status, 0);
        const QJsonObject o = r.json().object();
        QVERIFY(o.value("camera").toObject().contains("ph_mm"));
        QVERIFY(o.value("camera").toObject().contains("pv_mm"));
        QVERIFY(o.value("stats").toObject().contains("nodes"));
        QVERIFY(o.value("stats").toObject().contains("elapsed_ms"));
        const QJsonObject set = o.value("sets").toArray().first().toObject();
        for (const char* key : {"name", "start", "criterion", "nodes"})
            QVERIFY2(set.contains(key), key);
        const QJsonArray nodes = set.value("nodes").toArray();
        QVERIFY(nodes.size() > 50);
        for (const char* key : {"i", "j", "position", "normal", "tangent", "binormal", "viewpoint"})
            QVERIFY2(nodes.first().toObject().contains(key), key);
    }

    void planParametersAreValidated() {
        const QString stl = path("plate.stl");
        QCOMPARE(cli({"sample", "flat-plate", "-o", stl}).status, 0);
        const Run unknown = cli({"plan", stl, "--start", "500,300,0", "--criterion", "direct",
                                 "--param", "bogus=1"});
        QCOMPARE(unknown.status, 2);
        QVERIFY(unknown.err.contains("bogus"));
        const Run range = cli({"plan", stl, "--start", "500,300,0", "--criterion", "indirect",
                               "--param", "theta_n=500"});
        QCOMPARE(range.status, 2);
        QVERIFY(range.err.contains("theta_n"));
        QCOMPARE(cli({"plan", stl, "--start", "500,300,0", "--criterion", "nope"}).status, 2);
        QCOMPARE(cli({"plan", stl, "--start", "500,300,0", "--pf", "0"}).status, 2);
    }

    void savedPlansAreAvoidedAndCoverageReported() {
        // The first set covers a band of the cylinder (normals within 20° of its start's), the
        // second starts on the other side and would grow over the whole panel.
        const QString stl = path("cyl-saved.stl");
        QCOMPARE(cli({"sample", "cylinder-cutouts", "-o", stl}).status, 0);
        const QString first = path("first.json"), second = path("second.json");
        QCOMPARE(cli({"plan", stl, "--start", "-500,0,400", "--pf", "0.9", "--criterion",
                      "indirect", "--param", "theta_n=20", "-o", first}).status, 0);
        QCOMPARE(cli({"plan", stl, "--start", "500,0,400", "--pf", "0.9", "--saved", first, "-o",
                      second}).status, 0);
        // The saved set is kept as it was, and no new node but the start comes within pv of it.
        const QJsonObject firstPlan = readJson(first), secondPlan = readJson(second);
        const double pv = secondPlan.value("camera").toObject().value("pv_mm").toDouble();
        QVERIFY(pv > 50.0);
        QCOMPARE(secondPlan.value("sets").toArray().size(), 2);
        const auto saved = setPositions(firstPlan, 0);
        QCOMPARE(setPositions(secondPlan, 0).size(), saved.size());
        const auto added = setPositions(secondPlan, 1);
        QVERIFY(added.size() > 20);
        for (std::size_t k = 1; k < added.size(); ++k)
            QVERIFY2(nearest(added[k], saved) >= pv, qPrintable(QString::number(k)));
        // Without --saved the same start does come that close: the check above can fail.
        const QString alone = path("alone.json");
        QCOMPARE(cli({"plan", stl, "--start", "500,0,400", "--pf", "0.9", "-o", alone}).status, 0);
        const auto unaware = setPositions(readJson(alone), 0);
        QVERIFY(std::any_of(unaware.begin() + 1, unaware.end(),
                            [&](const auto& p) { return nearest(p, saved) < pv; }));
        const Run c = cli({"coverage", stl, second, "--heatmap", path("heat.ply")});
        QCOMPARE(c.status, 0);
        const QJsonObject o = c.json().object();
        for (const char* key : {"coverage", "covered_area_mm2", "area_mm2", "viewpoints",
                                "mean_overlap"})
            QVERIFY2(o.contains(key), key);
        QVERIFY(o.value("coverage").toDouble() > 0.5);
        QVERIFY(QFile::exists(path("heat.ply")));
        QFile broken(path("broken.json"));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("{\"format\": \"geocover-plan\", \"version\": 1, \"camera\": 3}");
        broken.close();
        const Run bad = cli({"coverage", stl, path("broken.json")});
        QCOMPARE(bad.status, 2);
        QVERIFY(bad.err.contains("camera"));
    }

    void autoReachesCoverage() {
        const QString stl = path("plate.stl");
        QCOMPARE(cli({"sample", "flat-plate", "-o", stl}).status, 0);
        const Run r = cli({"auto", stl, "--pf", "0.9", "--target-coverage", "0.9"});
        QCOMPARE(r.status, 0);
        const QJsonObject o = r.json().object();
        QVERIFY(o.value("coverage").toObject().value("coverage").toDouble() >= 0.9);
        QVERIFY(!o.value("sets").toArray().isEmpty());
    }

    void autoIsCompleteFromTheDefaultPf() {
        // From pf 1.1 (the GUI's default, which leaves gaps by design) the automatic mode still
        // reaches 99.5 % of the coverable zone: it chooses its own grid spacing and fills gaps.
        const QString stl = path("cyl-auto.stl");
        QCOMPARE(cli({"sample", "cylinder-cutouts", "-o", stl}).status, 0);
        const QString planFile = path("cyl-auto.json");
        const Run r = cli({"auto", stl, "--pf", "1.1", "-o", planFile});
        QCOMPARE(r.status, 0);
        const QJsonObject o = r.json().object();
        const QJsonObject c = o.value("coverage").toObject();
        for (const char* key : {"zone_area_mm2", "coverable_area_mm2", "coverable_coverage",
                                "uncoverable_regions", "uncovered_regions"})
            QVERIFY2(c.contains(key), key);
        QVERIFY(c.value("coverable_coverage").toDouble() >= 0.995);
        const double ideal = o.value("ideal").toDouble();
        QVERIFY(ideal > 130 && ideal < 160); // 22,495 cm² over 156.6 cm²
        QVERIFY(o.value("viewpoints").toInt() <= 1.3 * ideal);
        QCOMPARE(o.value("stop_reason").toString(), QStringLiteral("target coverage reached"));
        // An independent evaluation of the written plan agrees.
        const Run check = cli({"coverage", stl, planFile});
        QCOMPARE(check.status, 0);
        QVERIFY(check.json().object().value("coverable_coverage").toDouble() >= 0.995);
        // Pruning keeps the target and never adds.
        const Run pruned = cli({"prune", stl, planFile, "-o", path("cyl-pruned.json")});
        QCOMPARE(pruned.status, 0);
        const QJsonObject p = pruned.json().object();
        QVERIFY(p.value("viewpoints").toInt() <= o.value("viewpoints").toInt());
        QVERIFY(p.value("coverage").toObject().value("coverable_coverage").toDouble() >= 0.995);
        QVERIFY(cli({"auto", stl, "--planner", "nonsense"}).err.contains("geodesic, optimise"));
    }

    void fillClosesAHoleAndFlippedPlansCount() {
        const QString stl = path("plate-fill.stl");
        QCOMPARE(cli({"sample", "flat-plate", "-o", stl}).status, 0);
        // One grid, from below (the flipped side): coverage counts the flipped side.
        const QString grid = path("flipped.json");
        // pf 1.2 leaves gaps between the footprints, for gap filling to close.
        QCOMPARE(cli({"plan", stl, "--start", "0,0,0", "--pf", "1.2", "--flip-side", "-o", grid})
                     .status, 0);
        const Run flipped = cli({"coverage", stl, grid});
        QCOMPARE(flipped.status, 0);
        const double seen = flipped.json().object().value("coverage").toDouble();
        QVERIFY2(seen > 0.5 && seen < 0.99, qPrintable(QString::number(seen)));
        const QString up = path("up.json");
        QCOMPARE(cli({"plan", stl, "--start", "0,0,0", "--pf", "1.2", "-o", up}).status, 0);
        QVERIFY(std::abs(cli({"coverage", stl, up}).json().object().value("coverage").toDouble() -
                         seen) < 1e-9);
        // Gap filling brings the plan to the target.
        const QString filled = path("filled.json");
        const Run f = cli({"fill", stl, grid, "--target-coverage", "1", "-o", filled});
        QCOMPARE(f.status, 0);
        QVERIFY(f.json().object().value("added").toInt() > 0);
        const QJsonObject after = cli({"coverage", stl, filled}).json().object();
        QVERIFY(after.value("coverable_coverage").toDouble() >= 0.999);
        QCOMPARE(readJson(filled).value("outer_side").toString(), QStringLiteral("opposite"));
        // Zones: all faces is the whole plate; a broken zone file is one clear message.
        const Run all = cli({"coverage", stl, up, "--zone", "all"});
        QVERIFY(std::abs(all.json().object().value("zone_area_mm2").toDouble() - 600000) < 1);
        writeFile(path("zone.json"), "{\"zone\": [[5, 2]]}");
        const Run badZone = cli({"coverage", stl, up, "--zone", path("zone.json")});
        QCOMPARE(badZone.status, 2);
        QVERIFY(badZone.err.contains("--zone"));
        // A project gives its panel's zone: the default while unedited, then the edited one.
        const QString project = path("zone.cppproj");
        QCOMPARE(cli({"project", "new", "--panel", stl, "-o", project}).status, 0);
        const Run unedited = cli({"coverage", stl, up, "--zone", project});
        QVERIFY2(unedited.status == 0, qPrintable(unedited.err));
        QVERIFY(std::abs(unedited.json().object().value("zone_area_mm2").toDouble() - 600000) < 1);
        QJsonObject json = readJson(project);
        QJsonObject panel = json.value("panel").toObject();
        const int faces = panel.value("mesh").toObject().value("triangles").toInt();
        QVERIFY(faces > 2);
        QJsonArray zone; // not QJsonArray{QJsonArray{...}}: compilers differ on a lone element
        zone.append(QJsonArray{0, faces / 2});
        panel.insert("zone", zone);
        json.insert("panel", panel);
        writeFile(project, QJsonDocument(json).toJson());
        const Run edited = cli({"coverage", stl, up, "--zone", project});
        QVERIFY2(edited.status == 0, qPrintable(edited.err));
        const double area = edited.json().object().value("zone_area_mm2").toDouble();
        QVERIFY2(area > 0.45 * 600000 && area < 0.55 * 600000, qPrintable(QString::number(area)));
    }

    void optimiserReportsItsLowerBound() {
        const QString stl = path("plate-opt.stl");
        QCOMPARE(cli({"sample", "flat-plate", "-o", stl}).status, 0);
        const Run r = cli({"auto", stl, "--planner", "optimise"}, 300000);
        QCOMPARE(r.status, 0);
        const QJsonObject o = r.json().object();
        QVERIFY(o.value("coverage").toObject().value("coverable_coverage").toDouble() >= 0.995);
        const double bound = o.value("lower_bound").toDouble();
        QVERIFY(bound > 0);
        QVERIFY(o.value("viewpoints").toInt() >= std::ceil(bound - 1e-6));
    }

    void demoRuns() {
        // Four commands in a row: minutes under the sanitizers, seconds otherwise.
        const Run r = cli({"demo", "--dir", path("demo")}, 400000);
        QCOMPARE(r.status, 0);
        const QJsonObject o = r.json().object();
        // The cylinder-cutouts panel (R 1000, two cut-outs), started on its crown.
        QCOMPARE(o.value("sample").toString(), QStringLiteral("cylinder-cutouts"));
        QVERIFY(std::abs(o.value("triangles").toDouble() - 10194.0) / 10194.0 < 0.02);
        QVERIFY(std::abs(o.value("area_mm2").toDouble() / 100.0 - 22529.0) / 22529.0 < 0.02);
        QCOMPARE(o.value("boundary_loops").toInt(), 3);
        const Point start = vec3(o.value("start"));
        QVERIFY(vec3(o.value("start_normal")).distance({0, 0, 1}) < 1e-6);
        const QJsonArray traces = o.value("traces").toArray();
        QCOMPARE(traces.size(), 4);
        int completed = 0;
        for (const QJsonValue& value : traces) {
            const QJsonObject t = value.toObject();
            const double walked = t.value("surface_length_mm").toDouble();
            QVERIFY(t.value("faces_crossed").toInt() > 0);
            QVERIFY(vec3(t.value("end")).distance(start) <= 500.0 + 1e-6);
            if (t.value("status").toString() == QLatin1String("completed")) {
                ++completed;
                QVERIFY(std::abs(walked - 500.0) < 1e-6);
            } else {
                QCOMPARE(t.value("status").toString(), QStringLiteral("boundary"));
                QVERIFY(walked < 500.0);
            }
            // Across the axis the geodesic is the circle: 500 mm of arc on R 1000.
            if (std::abs(vec3(t.value("direction")).y) < 1e-12) {
                const Point end = vec3(t.value("end"));
                QVERIFY(std::abs(std::abs(end.x) - 1000.0 * std::sin(0.5)) < 1.0);
                QVERIFY(std::abs(start.z - end.z - 1000.0 * (1.0 - std::cos(0.5))) < 1.0);
            }
        }
        QVERIFY(completed >= 3);
        QVERIFY(r.err.contains("cylinder-cutouts"));

        // Then the whole job, each step the real command: a project covered to the target, the
        // KRL program recorded in it, the report.
        const QJsonArray steps = o.value("steps").toArray();
        QCOMPARE(steps.size(), 4);
        for (const QJsonValue& step : steps)
            QVERIFY(r.err.contains(step.toObject().value("command").toString().toUtf8()));
        const QJsonObject coverage = o.value("coverage").toObject();
        QVERIFY(coverage.value("coverable_coverage").toDouble() >= 0.995);
        const int viewpoints = coverage.value("viewpoints_added").toInt();
        QVERIFY2(viewpoints >= 144 && viewpoints <= 190, qPrintable(QString::number(viewpoints)));
        const QJsonObject program = o.value("program").toObject();
        QCOMPARE(program.value("viewpoints").toInt(), viewpoints);
        QCOMPARE(program.value("files").toArray().size(), 2);
        for (const QJsonValue& file : program.value("files").toArray())
            QVERIFY2(QFileInfo(file.toString()).size() > 1000, qPrintable(file.toString()));
        QFile report(o.value("report").toString());
        QVERIFY(report.open(QIODevice::ReadOnly));
        QVERIFY(report.read(5) == "%PDF-");
        QFile project(o.value("project").toString());
        QVERIFY(project.open(QIODevice::ReadOnly));
        const QJsonObject saved = QJsonDocument::fromJson(project.readAll()).object();
        QCOMPARE(saved.value("export").toObject().value("programs").toArray().size(), 2);
    }

    void demoRefusesBadInput() {
        const Run unknown = cli({"demo", "--sample", "no-such-panel", "--dir", path("demo-bad")});
        QCOMPARE(unknown.status, 2);
        QVERIFY(unknown.err.contains("no-such-panel") && unknown.err.contains("flat-plate"));
        QVERIFY(!QFileInfo::exists(path("demo-bad")));
        writeFile(path("demo-file"), "not a folder");
        const Run onFile = cli({"demo", "--dir", path("demo-file")});
        QCOMPARE(onFile.status, 2);
        QVERIFY(onFile.err.contains("not a folder"));
    }

    void initTestCase() { QVERIFY(m_dir.isValid()); }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
