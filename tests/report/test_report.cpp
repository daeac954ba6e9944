// The inspection plan report (issue 17) read back as a reader would: pdftotext finds the
// coverage figure, the viewpoint count and every region that `geocover-cli coverage` reports
// for the same plan; pdftoppm's page images show the heat-map colours in the proportions the
// coverage histogram gives; the HTML is well-formed XML; the same project gives the same text.

#include "document/document.h"
#include "document/plan_json.h"
#include "planning/coverage.h"

#include <QCryptographicHash>
#include <QDir>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>
#include <array>
#include <cmath>

namespace {

struct Run {
    int status = -1;
    QByteArray out, err;
};

Run run(const QString& program, const QStringList& args, int timeoutMs = 300000) {
    QProcess p;
    p.start(program, args);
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

Run cli(const QStringList& args) {
    return run(QStringLiteral(GEOCOVER_BIN_DIR "/geocover-cli"), args);
}

// The report's number formats (report_html.h), applied to the CLI's JSON.
QString percent(double fraction) {
    return QString::number(100.0 * fraction, 'f', 2) + " %";
}
QString mm(double v) {
    const QString text = QString::number(v, 'f', 1);
    return text == QLatin1String("-0.0") ? QStringLiteral("0.0") : text;
}

// Every text line but the one with the date and host.
QString withoutGeneratedLine(const QString& text) {
    QStringList lines = text.split('\n');
    lines.removeIf([](const QString& l) { return l.contains(QLatin1String("Generated ")); });
    return lines.join('\n');
}

QByteArray sha256(const QString& file) {
    QFile f(file);
    return f.open(QIODevice::ReadOnly)
               ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex()
               : QByteArray();
}

bool near(QRgb pixel, const std::array<std::uint8_t, 3>& rgb) {
    return std::abs(qRed(pixel) - rgb[0]) <= 6 && std::abs(qGreen(pixel) - rgb[1]) <= 6 &&
           std::abs(qBlue(pixel) - rgb[2]) <= 6;
}

} // namespace

class TestReport : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QJsonObject m_coverage; // `geocover-cli coverage` of the project's plan
    QString path(const QString& name) const { return m_dir.filePath(name); }

    QString pdfText(const QString& pdf) {
        const Run r = run(QStringLiteral(GEOCOVER_PDFTOTEXT), {"-layout", pdf, "-"});
        return r.status == 0 ? QString::fromUtf8(r.out) : QString();
    }

private slots:
    // A flat plate with one grid at pf 1.1 (gaps between the footprints: uncovered regions),
    // its plan written from the project and evaluated by `coverage` independently.
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        QCOMPARE(cli({"sample", "flat-plate", "--density", "4", "-o", path("plate.stl")}).status,
                 0);
        const Run made = cli({"project", "new", "--panel", path("plate.stl"), "--start", "0,0,0",
                              "--criterion", "indirect", "-o", path("plate.cppproj")});
        QVERIFY2(made.status == 0, made.err.constData());
        const Run planned = cli({"project", "run", path("plate.cppproj")});
        QVERIFY2(planned.status == 0, planned.err.constData());
        geocover::document::Document project;
        project.load(path("plate.cppproj"));
        QVERIFY(project.plan().nodeCount() > 10);
        geocover::document::writePlanFile(project.plan(geocover::document::PlanFrame::Panel),
                                          path("plan.json"));
        const Run coverage = cli({"coverage", path("plate.stl"), path("plan.json")});
        QVERIFY2(coverage.status == 0, coverage.err.constData());
        m_coverage = QJsonDocument::fromJson(coverage.out).object();
        QVERIFY(!m_coverage.value("uncovered_regions").toArray().isEmpty());
        const Run pdf = cli({"report", path("plate.cppproj"), "-o", path("report.pdf")});
        QVERIFY2(pdf.status == 0, pdf.err.constData());
    }

    void textHasTheCoverageFiguresAndEveryRegion() {
        const QString text = pdfText(path("report.pdf"));
        QVERIFY(!text.isEmpty());
        QVERIFY2(text.contains(percent(m_coverage.value("coverage").toDouble())),
                 qPrintable(percent(m_coverage.value("coverage").toDouble())));
        QVERIFY(text.contains(percent(m_coverage.value("coverable_coverage").toDouble())));
        const QString viewpoints = QString::number(m_coverage.value("viewpoints").toInt());
        QVERIFY2(text.contains(QRegularExpression("Viewpoints\\s+" + viewpoints + "\\b")),
                 qPrintable(viewpoints));
        int regions = 0;
        for (const bool uncovered : {true, false}) {
            const QJsonArray list =
                m_coverage.value(uncovered ? "uncovered_regions" : "uncoverable_regions").toArray();
            for (qsizetype k = 0; k < list.size(); ++k) {
                const QJsonObject region = list.at(k).toObject();
                const QJsonArray c = region.value("centroid").toArray();
                // One table row: label, kind, area, centroid, faces.
                const QString row =
                    QString("%1%2\\s+\\S+\\s+%3\\s+%4\\s+%5\\s+%6\\s+%7")
                        .arg(uncovered ? 'U' : 'X')
                        .arg(k + 1)
                        .arg(QRegularExpression::escape(mm(region.value("area_mm2").toDouble())))
                        .arg(QRegularExpression::escape(mm(c.at(0).toDouble())))
                        .arg(QRegularExpression::escape(mm(c.at(1).toDouble())))
                        .arg(QRegularExpression::escape(mm(c.at(2).toDouble())))
                        .arg(region.value("faces").toInt());
                QVERIFY2(text.contains(QRegularExpression(row)), qPrintable(row));
                ++regions;
            }
        }
        QVERIFY(regions > 0);
        QVERIFY(text.contains(QString::fromLatin1(sha256(path("plate.stl")))));
        QVERIFY(text.contains(QLatin1String("indirect")));
    }

    // The plan view is drawn to scale with the exact heat-map colours: its page holds them in
    // about the proportions of the coverage histogram. Not exactly: a triangle takes the class
    // of its best-seen sample, so partly covered triangles count as covered in the picture.
    void pageImageShowsTheHeatMapProportions() {
        const Run pages = run(QStringLiteral(GEOCOVER_PDFTOPPM),
                              {"-r", "60", "-png", path("report.pdf"), path("page")});
        QCOMPARE(pages.status, 0);
        using geocover::planning::HeatClass;
        const auto red = geocover::planning::heatmapColour(HeatClass::Uncovered);
        const auto once = geocover::planning::heatmapColour(HeatClass::Once);
        const auto twice = geocover::planning::heatmapColour(HeatClass::Twice);
        const auto more = geocover::planning::heatmapColour(HeatClass::ThreeOrMore);
        double best = 0, uncovered = 0, covered = 0;
        const QStringList files = QDir(m_dir.path()).entryList({"page*.png"}, QDir::Files);
        QVERIFY(files.size() >= 4);
        for (const QString& file : files) {
            const QImage image(path(file));
            double r = 0, c = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QRgb p = image.pixel(x, y);
                    r += near(p, red);
                    c += near(p, once) || near(p, twice) || near(p, more);
                }
            if (r + c > best)
                best = r + c, uncovered = r, covered = c;
        }
        QVERIFY2(best > 10000, "no page shows the heat map");
        const QJsonArray h = m_coverage.value("overlap_histogram_mm2").toArray();
        const double zone = m_coverage.value("area_mm2").toDouble();
        const double expected = h.at(0).toDouble() / zone;
        const double seen = uncovered / best;
        qInfo("uncovered: %.3f of the heat-map pixels, %.3f of the zone area", seen, expected);
        QVERIFY2(
            seen > 0.3 * expected && seen < expected + 0.02,
            qPrintable(QString("uncovered share %1, expected about %2").arg(seen).arg(expected)));
        QVERIFY(covered / best > 1.0 - expected - 0.05);
    }

    void htmlIsWellFormedXml() {
        const Run html =
            cli({"report", path("plate.cppproj"), "--html", "-o", path("report.html")});
        QVERIFY2(html.status == 0, html.err.constData());
        QFile file(path("report.html"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        QXmlStreamReader xml(bytes);
        int images = 0;
        while (!xml.atEnd())
            if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == u"img")
                ++images;
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(images >= 7); // four views, three plots
        QVERIFY(bytes.contains(percent(m_coverage.value("coverage").toDouble()).toUtf8()));
    }

    void sameProjectGivesTheSameText() {
        const Run again = cli({"report", path("plate.cppproj"), "-o", path("again.pdf")});
        QVERIFY2(again.status == 0, again.err.constData()); // -2: it crashed (say how)
        QCOMPARE(withoutGeneratedLine(pdfText(path("again.pdf"))),
                 withoutGeneratedLine(pdfText(path("report.pdf"))));
    }

    // A project with a robot cell: the viewpoint table gains Reach and Joints columns, and the
    // count of reachable viewpoints is the one `geocover-cli reach` finds for the same cell.
    void cellAddsReachabilityToTheViewpointTable() {
        geocover::document::Document project;
        project.load(path("plate.cppproj"));
        geocover::document::RobotCell cell;
        cell.robotId = QStringLiteral("kuka-kr16-2");
        cell.base = {-1100.0, 0.0, -300.0, 0.0, 0.0, 0.0};
        project.setCell(cell);
        project.save(path("cell.cppproj"));
        const Run html = cli({"report", path("cell.cppproj"), "--html", "-o", path("cell.html")});
        QVERIFY2(html.status == 0, html.err.constData());
        QFile file(path("cell.html"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(file.readAll());
        QVERIFY(text.contains("<th>Reach</th>"));
        QVERIFY(text.contains("<th>Joints (°)</th>"));

        const Run reach = cli({"reach", path("cell.cppproj"), "--robot", "kuka-kr16-2", "--base",
                               "-1100,0,-300,0,0,0", "-o", path("reach.json")});
        QVERIFY2(reach.status == 0, reach.err.constData());
        const QJsonObject summary = QJsonDocument::fromJson(reach.out).object();
        const int reachable = summary.value("reachable").toInt();
        const int total = summary.value("total").toInt();
        QVERIFY(total > 10);
        QVERIFY2(reachable > 0, "choose a base that reaches some of the plate");
        const QString expected = QString("Reachability by kuka-kr16-2 (solver opw): %1 of %2 "
                                         "reachable")
                                     .arg(reachable)
                                     .arg(total);
        QVERIFY2(text.contains(expected), qPrintable(expected));
        QCOMPARE(text.count("<td>reachable</td>"), reachable);

        // Without a cell the report says so; the plain project keeps its table.
        QCOMPARE(cli({"report", path("plate.cppproj"), "--html", "-o", path("plain.html")}).status,
                 0);
        const QString plain = QString::fromUtf8([&] {
            QFile f(path("plain.html"));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }());
        QVERIFY(plain.contains("The project has no robot cell."));
        QVERIFY(!plain.contains("<th>Reach</th>"));
    }

    // The travel rows: the project's travel plan (the one `geocover-cli travel` makes of its
    // viewpoints) appears with the path length, cycle time and moves of that path's JSON, and
    // the length is the waypoints' polyline, summed here independently.
    void travelRowsAreThePathsFigures() {
        const Run travel =
            cli({"travel", path("plan.json"), "--planner", "tsp", "-o", path("path.json")});
        QVERIFY2(travel.status == 0, travel.err.constData());
        QFile file(path("path.json"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        const double length = json.value("length_mm").toDouble();
        const double cycle = json.value("cycle_time_s").toDouble();
        const int moves = json.value("moves").toInt();
        double polyline = 0.0;
        const QJsonArray waypoints = json.value("waypoints").toArray();
        for (qsizetype k = 1; k < waypoints.size(); ++k) {
            const auto at = [&](qsizetype i) {
                const QJsonArray p = waypoints.at(i).toObject().value("position").toArray();
                return std::array<double, 3>{p.at(0).toDouble(), p.at(1).toDouble(),
                                             p.at(2).toDouble()};
            };
            const auto a = at(k - 1), b = at(k);
            polyline += std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
        }
        QVERIFY2(std::abs(polyline - length) < 1e-6 * length,
                 qPrintable(QString("length %1, polyline %2").arg(length).arg(polyline)));
        QVERIFY(length > 0 && cycle > 0 && moves > 0);

        geocover::document::Document project;
        project.load(path("plate.cppproj"));
        geocover::document::TravelSettings settings = project.travelSettings();
        settings.result = json;
        project.setTravelSettings(settings);
        project.save(path("travel.cppproj"));
        const Run pdf = cli({"report", path("travel.cppproj"), "-o", path("travel.pdf")});
        QVERIFY2(pdf.status == 0, pdf.err.constData());
        const QString text = pdfText(path("travel.pdf"));
        for (const QString& row :
             QStringList{"Path length \\(mm\\)\\s+" + QRegularExpression::escape(mm(length)),
                         "Cycle time \\(s\\)\\s+" +
                             QRegularExpression::escape(QString::number(cycle, 'f', 1)),
                         "Moves\\s+" + QString::number(moves) + "\\b", "Travel planner\\s+tsp\\b"})
            QVERIFY2(text.contains(QRegularExpression(row)), qPrintable(row));
        QVERIFY(!text.contains("No travel path planned"));
        // Without a travel plan the report says so.
        QVERIFY(pdfText(path("report.pdf")).contains("No travel path planned in the project."));
    }

    // A project with a robot cell and a travel path: the report's robot program part has the
    // figures `geocover-cli simulate` gives for the same project (cycle time, moves, contacts,
    // flips, viewpoints passed over) and the settings it ran with; without a path it says the
    // program was not simulated.
    void cellAndPathAddTheSimulatedProgram() {
        geocover::document::Document project;
        project.load(path("travel.cppproj")); // travelRowsAreThePathsFigures made it
        geocover::document::RobotCell cell;
        cell.robotId = QStringLiteral("kuka-kr16-2");
        cell.base = {-1100.0, 0.0, -300.0, 0.0, 0.0, 0.0};
        cell.mount = {0.0, 0.0, 150.0, 0.0, 0.0, 0.0};
        cell.simulation.triggerS = 0.3;
        project.setCell(cell);
        project.save(path("robot.cppproj"));
        const Run sim = cli({"simulate", path("robot.cppproj")});
        QVERIFY2(sim.status == 0, sim.err.constData());
        const QJsonObject simulated = QJsonDocument::fromJson(sim.out).object();
        const Run pdf = cli({"report", path("robot.cppproj"), "-o", path("robot.pdf")});
        QVERIFY2(pdf.status == 0, pdf.err.constData());
        const QString text = pdfText(path("robot.pdf"));
        const auto integer = [&](const char* key) {
            return QString::number(simulated.value(QLatin1String(key)).toInt());
        };
        for (const QString& row :
             QStringList{"Simulated cycle time \\(s\\)\\s+" +
                             QRegularExpression::escape(QString::number(
                                 simulated.value("cycle_time_s").toDouble(), 'f', 1)),
                         "Robot moves\\s+" +
                             QString::number(simulated.value("moves").toArray().size()) + "\\b",
                         "Moves with a contact\\s+" + integer("collisions") + "\\b",
                         "Configuration flips\\s+" + integer("flips") + "\\b",
                         "Viewpoints passed over\\s+" + integer("unreachable") + "\\b"})
            QVERIFY2(text.contains(QRegularExpression(row)), qPrintable(row + "\n" + text));
        QVERIFY(text.contains("trigger 0.30 s"));
        QVERIFY(simulated.value("cycle_time_s").toDouble() > 0.0);

        // The same cell without a travel path: not simulated, and the report says so.
        geocover::document::TravelSettings none = project.travelSettings();
        none.result = {};
        project.setTravelSettings(none);
        project.save(path("robot-nopath.cppproj"));
        const Run html =
            cli({"report", path("robot-nopath.cppproj"), "--html", "-o", path("nopath.html")});
        QVERIFY2(html.status == 0, html.err.constData());
        QFile file(path("nopath.html"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(QString::fromUtf8(file.readAll())
                    .contains("The robot cell's program (kuka-kr16-2) was not simulated for "
                              "this report: no travel path."));
    }

    void projectWithoutViewpointsIsOneMessage() {
        QCOMPARE(cli({"project", "new", "--panel", path("plate.stl"), "-o", path("empty.cppproj")})
                     .status,
                 0);
        const Run r = cli({"report", path("empty.cppproj"), "-o", path("empty.pdf")});
        QCOMPARE(r.status, 2);
        QCOMPARE(r.err.trimmed().split('\n').size(), 1);
        QVERIFY(r.err.contains("no saved viewpoints"));
        QVERIFY(!QFile::exists(path("empty.pdf")));
        QCOMPARE(cli({"report", path("plate.cppproj")}).status, 1); // no -o
    }
};

QTEST_GUILESS_MAIN(TestReport)
#include "test_report.moc"
