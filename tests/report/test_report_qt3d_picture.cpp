// The report's Qt 3D pictures (gui::ReportPictures behind ReportContext::panelRenderer) against
// the report's software renderer, under Xvfb with Qt 3D's OpenGL renderer: the same frame
// (ViewFrame) and the same heat-map colours, so the two pictures must show the panel at the
// same pixels and in the same colours, in about the same proportions; only the shading differs
// (the viewport's headlight and sky fill against the software's one light per face).
//
// The heat map is made up: bands across the picture, one heat class each, so every class has
// a share of it. Both pictures are kept in the build folder for a look.

#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "gui/report_pictures.h"
#include "planning/coverage.h"
#include "render_test_main.h"
#include "report/panel_render.h"
#include "samples/samples.h"
#include "support/heat_pixels.h"

#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QTest>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <numbers>
#include <thread>

using namespace geocover;
using geometry::Vec3;
using planning::HeatClass;

namespace {

// The classes drawn, in the bands' order along x.
constexpr std::array<HeatClass, 5> kBands = {HeatClass::Once, HeatClass::Twice,
                                             HeatClass::ThreeOrMore, HeatClass::Uncovered,
                                             HeatClass::Uncoverable};

std::shared_ptr<const geometry::PanelMesh> panel(const char* name) {
    geometry::TriangleMesh mesh = samples::makeSample(name);
    geometry::cleanupMesh(mesh);
    return std::make_shared<const geometry::PanelMesh>(std::move(mesh));
}

// Face f's class: the band its centroid falls in along `across` (equal widths over the
// panel's extent), so that each band takes a share of the picture's width.
std::vector<HeatClass> bands(const geometry::PanelMesh& mesh, const Vec3& across) {
    std::vector<double> along(mesh.faceCount());
    for (std::size_t f = 0; f < along.size(); ++f) {
        const geometry::Triangle& t = mesh.triangle(static_cast<std::int32_t>(f));
        along[f] = (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])).dot(across);
    }
    const auto [lo, hi] = std::minmax_element(along.begin(), along.end());
    std::vector<HeatClass> heat(mesh.faceCount());
    for (std::size_t f = 0; f < heat.size(); ++f) {
        const double u = (along[f] - *lo) / (*hi - *lo);
        heat[f] = kBands[std::min<std::size_t>(static_cast<std::size_t>(u * kBands.size()),
                                               kBands.size() - 1)];
    }
    return heat;
}

// The report's oblique view from +X (report_data.cpp): 55° off the panel's normal (+Z).
report::PanelView obliqueView() {
    const double tilt = 55.0 * std::numbers::pi / 180.0;
    report::PanelView view;
    view.towardsViewer = std::cos(tilt) * Vec3::UnitZ() + std::sin(tilt) * Vec3::UnitX();
    view.up = Vec3::UnitZ();
    return view;
}

QString outputPath(const QString& name) {
    return QDir(QStringLiteral(GEOCOVER_RENDER_OUTPUT_DIR)).filePath(name);
}

} // namespace

class TestReportQt3dPicture : public QObject {
    Q_OBJECT

    // Renders `name`'s banded heat map both ways and compares the pictures.
    void compare(const char* name) {
        const auto mesh = panel(name);
        const report::PanelView view = obliqueView();
        const std::vector<HeatClass> heat =
            bands(*mesh, report::frameView(*mesh, view).right); // across the picture
        const report::PanelPicture picture = report::panelPicture(mesh, heat, view);
        QVERIFY(!picture.outline.empty()); // the uncovered bands' borders

        gui::ReportPictures pictures;
        QElapsedTimer clock;
        clock.start();
        const QImage qt3d = pictures.render(picture);
        qInfo("%s: the Qt 3D picture in %lld ms", name, clock.elapsed()); // a figure, no limit
        QVERIFY2(!qt3d.isNull(), qPrintable(pictures.lastError()));
        QCOMPARE(qt3d.size(), view.size);
        const QImage software = report::renderPanel(*mesh, heat, {}, view, 1.0);
        qt3d.save(outputPath(QString("report-qt3d-%1.png").arg(name)));
        software.save(outputPath(QString("report-software-%1.png").arg(name)));

        const auto a = testing::heatCensus(qt3d, kBands);
        const auto b = testing::heatCensus(software, kBands);
        qInfo("%s: Qt 3D silhouette %d,%d %dx%d, %d class pixels, %d black; software %d,%d "
              "%dx%d, %d class pixels, %d black",
              name, a.silhouette.x(), a.silhouette.y(), a.silhouette.width(), a.silhouette.height(),
              a.total, a.black, b.silhouette.x(), b.silhouette.y(), b.silhouette.width(),
              b.silhouette.height(), b.total, b.black);
        // Same frame: the panel's outline on the same pixels, not squashed nor shifted.
        const int slack = 4;
        QVERIFY(std::abs(a.silhouette.left() - b.silhouette.left()) <= slack);
        QVERIFY(std::abs(a.silhouette.right() - b.silhouette.right()) <= slack);
        QVERIFY(std::abs(a.silhouette.top() - b.silhouette.top()) <= slack);
        QVERIFY(std::abs(a.silhouette.bottom() - b.silhouette.bottom()) <= slack);
        // Not black, not blank: the panel in heat-map colours, dark only where lines are.
        QVERIFY(a.total > 0.8 * b.total);
        QVERIFY(a.black < 3 * b.black + 2000);
        for (std::size_t k = 0; k < kBands.size(); ++k) {
            const double shareA = double(a.pixels[k]) / a.total;
            const double shareB = double(b.pixels[k]) / b.total;
            qInfo("  class %d: Qt 3D %.3f, software %.3f", static_cast<int>(kBands[k]), shareA,
                  shareB);
            QVERIFY2(shareB > 0.05, "every band is seen in the software picture");
            QVERIFY2(std::abs(shareA - shareB) < 0.03 + 0.15 * shareB,
                     qPrintable(QString("class %1: %2 against %3")
                                    .arg(static_cast<int>(kBands[k]))
                                    .arg(shareA)
                                    .arg(shareB)));
        }
    }

private slots:

    void flatPlateAsTheSoftwarePicture() { compare("flat-plate"); }
    // Curved, with holes and parts hidden behind others: the depth test decides what is seen.
    void curvedPanelAsTheSoftwarePicture() { compare("cylinder-cutouts"); }

    void rendererAnswersForTheGuiThreadAndFailsOnce() {
        const auto mesh = panel("flat-plate");
        const report::PanelPicture picture =
            report::panelPicture(mesh, bands(*mesh, Vec3::UnitX()), obliqueView());
        gui::ReportPictures pictures;
        document::CancelToken token;
        // Called on a worker as the report does; the picture is drawn on this thread.
        const auto onWorker = [](const std::function<void()>& work) {
            std::atomic_bool done{false};
            std::thread worker([&] {
                work();
                done = true;
            });
            while (!done)
                QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
            worker.join();
        };
        const report::PanelRenderer renderer = pictures.renderer(token);
        QVERIFY(renderer);
        QImage image;
        onWorker([&] { image = renderer(picture); });
        QCOMPARE(image.size(), picture.frame.size);

        // No time for any frame: null; and after that failure this report's renderer asks no
        // more, even once Qt 3D could draw again (no second wait in one report).
        pictures.setTimeoutMs(0);
        const report::PanelRenderer failing = pictures.renderer(token);
        QImage first, second;
        onWorker([&] { first = failing(picture); });
        QVERIFY(first.isNull());
        QVERIFY(!pictures.lastError().isEmpty());
        pictures.setTimeoutMs(30000);
        onWorker([&] { second = failing(picture); });
        QVERIFY(second.isNull());
        // A cancelled report asks for none.
        document::CancelToken cancelled;
        cancelled.cancel();
        const report::PanelRenderer stopped = pictures.renderer(cancelled);
        QImage none;
        onWorker([&] { none = stopped(picture); });
        QVERIFY(none.isNull());
    }
};

int main(int argc, char** argv) {
    return geocover::viewport::test::renderTestMain<TestReportQt3dPicture>(argc, argv);
}
#include "test_report_qt3d_picture.moc"
