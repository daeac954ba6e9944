// The report's heat-map page read back with pdftoppm (issue 17): on a constructed panel whose
// overlap is known exactly, the page shows the colours ×1, ×2, ×3+ and uncovered in the shares
// of the zone area that `geocover-cli coverage` gives, and those are the analytic ones.
//
// The panel is a flat plate in z = 0, cut into a grid whose lines in x fall on the footprints'
// edges, seen by four cameras looking straight down, so every triangle lies wholly inside or
// outside each footprint: its heat class (the most views any of its samples gets) is the class
// of its whole area, and the strips of the plate seen 0, 1, 2 and 3 times have lengths known in
// advance. The report's plan view is an orthographic projection along the mean zone normal, here
// the plate's normal: face-on, every area is scaled by the same factor, so a class's share of the
// heat-map pixels is its share of the zone area. The oblique view on the same page is shaded
// (darker than the legend's colours), so it does not count; on a flat plate its foreshortening
// would keep the shares anyway.

#include "document/document.h"
#include "document/plan_json.h"
#include "planning/coverage.h"
#include "support/cli_runner.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <array>
#include <cmath>

using namespace geocover;
using planning::HeatClass;

namespace {

using Run = geocover::testing::CliRun;

Run run(const QString& program, const QStringList& args) {
    return geocover::testing::runProgram(program, args, 300000);
}

Run cli(const QStringList& args) {
    return geocover::testing::runCli(args, 300000);
}

// Along x the plate is kLength cells of a tenth of the footprint's extent across x; the four
// footprints span cells [0,10], [3,13], [6,16] and [15,25], which leaves the plate seen
// once on 3 + 2 + 9 = 14 cells, twice on 3 + 3 + 1 = 7, three times on 4 ([6,10]) and not at
// all on the 9 cells past 25: 41.2 %, 20.6 %, 11.8 % and 26.5 %, at least 5.9 % apart, so any
// two classes' colours interchanged move a share by more than three times the tolerance.
constexpr int kLength = 34;
constexpr std::array<int, 4> kFootprintStarts{0, 3, 6, 15};
constexpr std::array<double, 4> kExpectedShare{9.0 / kLength, 14.0 / kLength, 7.0 / kLength,
                                               4.0 / kLength}; // seen 0, 1, 2, 3+ times
// What blurs the picture's shares: pdftoppm's resampling mixes colours along the boundaries
// between strips (about one page pixel each, < 0.2 % of the plan view's width), and the
// uncovered strip loses its outline (about 1.3 image pixels on its side of every boundary)
// and its label U1. Measured: 0.3 % off at most.
constexpr double kTolerance = 0.01;

// The plate: x in [0, kLength·cell], y within 0.45 of the footprint's extent across y either
// side of 0 (inside every footprint), two triangles a grid cell, normals +z, as ASCII STL.
void writePlate(const QString& path, double cellX, double halfY) {
    constexpr int ny = 10;
    const double cellY = 2.0 * halfY / ny;
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
    QByteArray stl = "solid plate\n";
    const auto facet = [&](double x0, double y0, double x1, double y1, double x2, double y2) {
        stl += "facet normal 0 0 1\nouter loop\n";
        for (const auto& [x, y] : {std::pair{x0, y0}, std::pair{x1, y1}, std::pair{x2, y2}})
            stl += QString("vertex %1 %2 0\n").arg(x, 0, 'g', 12).arg(y, 0, 'g', 12).toLatin1();
        stl += "endloop\nendfacet\n";
    };
    for (int i = 0; i < kLength; ++i)
        for (int j = 0; j < ny; ++j) {
            const double x0 = i * cellX, x1 = (i + 1) * cellX;
            const double y0 = -halfY + j * cellY, y1 = y0 + cellY;
            facet(x0, y0, x1, y0, x1, y1);
            facet(x0, y0, x1, y1, x0, y1);
        }
    stl += "endsolid plate\n";
    QVERIFY(file.write(stl) == stl.size());
}

// A camera d0 above (x, 0, 0) looking down, its image's right along +y and up along −x (the
// footprint's height lies along x).
planning::Node nodeAt(double x, int i, double d0) {
    planning::Node n;
    n.index = {i, 0};
    n.position = geometry::Vec3(x, 0, 0);
    n.tangent = geometry::Vec3::UnitY();
    n.binormal = -geometry::Vec3::UnitX();
    n.viewpoint = planning::viewpointAt(n.position, n.normal, n.tangent, n.binormal, d0);
    return n;
}

bool near(QRgb pixel, HeatClass c) {
    const auto rgb = planning::heatmapColour(c);
    return std::abs(qRed(pixel) - rgb[0]) <= 6 && std::abs(qGreen(pixel) - rgb[1]) <= 6 &&
           std::abs(qBlue(pixel) - rgb[2]) <= 6;
}

// Pixels of each class seen 0, 1, 2, 3+ times, and of the uncoverable class.
struct HeatPixels {
    std::array<double, 4> seen{};
    double uncoverable = 0;
    double total() const { return seen[0] + seen[1] + seen[2] + seen[3] + uncoverable; }
};

HeatPixels heatPixels(const QImage& image) {
    constexpr std::array<HeatClass, 4> classes{HeatClass::Uncovered, HeatClass::Once,
                                               HeatClass::Twice, HeatClass::ThreeOrMore};
    HeatPixels n;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            for (std::size_t k = 0; k < classes.size(); ++k)
                n.seen[k] += near(p, classes[k]);
            n.uncoverable += near(p, HeatClass::Uncoverable);
        }
    return n;
}

} // namespace

class TestReportHeatmap : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void pageShowsTheOverlapHistogramsShares() {
        QVERIFY(m_dir.isValid());
        for (std::size_t a = 0; a < kExpectedShare.size(); ++a) // the test can tell them apart
            for (std::size_t b = a + 1; b < kExpectedShare.size(); ++b)
                QVERIFY(std::abs(kExpectedShare[a] - kExpectedShare[b]) > 3 * kTolerance);

        const planning::CameraModel camera; // the project's camera: the default
        const double cellX = camera.footprintHeightMm() / 10.0;
        writePlate(path("plate.stl"), cellX, 0.45 * camera.footprintWidthMm());
        const Run made =
            cli({"project", "new", "--panel", path("plate.stl"), "-o", path("plate.cppproj")});
        QVERIFY2(made.status == 0, made.err.constData());
        {
            document::Document project;
            project.load(path("plate.cppproj"));
            auto nodes = std::make_shared<document::SetNodes>();
            for (std::size_t k = 0; k < kFootprintStarts.size(); ++k)
                nodes->nodes.push_back(nodeAt((kFootprintStarts[k] + 5) * cellX,
                                              static_cast<int>(k), camera.standoffMm));
            document::SavedSet set;
            set.name = QStringLiteral("four footprints");
            set.nodes = nodes;
            project.addSet(set);
            project.save(path("plate.cppproj"));
            document::writePlanFile(project.plan(document::PlanFrame::Panel), path("plan.json"));
        }

        // The CLI's histogram: the analytic shares (exactly, up to the STL's float precision).
        const Run coverage = cli({"coverage", path("plate.stl"), path("plan.json")});
        QVERIFY2(coverage.status == 0, coverage.err.constData());
        const QJsonObject json = QJsonDocument::fromJson(coverage.out).object();
        const QJsonArray histogram = json.value("overlap_histogram_mm2").toArray();
        const double zone = json.value("area_mm2").toDouble();
        QCOMPARE(histogram.size(), 4);
        std::array<double, 4> share{};
        for (std::size_t k = 0; k < share.size(); ++k) {
            share[k] = histogram.at(static_cast<qsizetype>(k)).toDouble() / zone;
            QVERIFY2(std::abs(share[k] - kExpectedShare[k]) < 1e-4,
                     qPrintable(QString("seen %1 times: %2 of the zone, expected %3")
                                    .arg(k)
                                    .arg(share[k])
                                    .arg(kExpectedShare[k])));
        }

        const Run report = cli({"report", path("plate.cppproj"), "-o", path("report.pdf")});
        QVERIFY2(report.status == 0, report.err.constData());
        const Run pages = run(QStringLiteral(GEOCOVER_PDFTOPPM),
                              {"-r", "100", "-png", path("report.pdf"), path("page")});
        QVERIFY2(pages.status == 0, pages.err.constData());
        const QStringList files = QDir(m_dir.path()).entryList({"page*.png"}, QDir::Files);
        QVERIFY(files.size() >= 4);
        HeatPixels best;
        QString heatPage;
        for (const QString& file : files) {
            const HeatPixels n = heatPixels(QImage(path(file)));
            if (n.total() > best.total())
                best = n, heatPage = file;
        }
        QVERIFY2(best.total() > 50000, "no page shows the heat map");
        // The page's legend shows every colour in a cell of one size. The plate is coverable
        // everywhere (no uncoverable region in the JSON), so the violet pixels are the legend's
        // cell only: that many pixels of each class are the legend's, not the picture's.
        QVERIFY(json.value("uncoverable_regions").toArray().isEmpty());
        const double legendCell = best.uncoverable;
        QVERIFY2(legendCell > 50 && legendCell < 0.02 * best.total(), "no legend on the page");
        double picture = 0;
        for (double& n : best.seen)
            picture += (n -= legendCell);
        for (std::size_t k = 0; k < share.size(); ++k) {
            const double seen = best.seen[k] / picture;
            qInfo("%s: seen %zu times: %.4f of the heat-map pixels, %.4f of the zone area",
                  qPrintable(heatPage), k, seen, share[k]);
            QVERIFY2(std::abs(seen - share[k]) < kTolerance,
                     qPrintable(QString("seen %1 times: %2 of the pixels, %3 of the zone area")
                                    .arg(k)
                                    .arg(seen)
                                    .arg(share[k])));
        }
    }
};

QTEST_GUILESS_MAIN(TestReportHeatmap)
#include "test_report_heatmap.moc"
