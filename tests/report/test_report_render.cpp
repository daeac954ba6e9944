// File → Export Report under Xvfb with OpenGL (issue 17): the oblique views are drawn with
// Qt 3D, and when Qt 3D gives no picture the report falls back to the software pictures. The
// report is written as XHTML, whose pictures are PNG data URIs with their captions as alt
// text: the test decodes them and compares the Qt 3D report's oblique views with the software
// report's, picture by picture — the panel on the same pixels (the silhouette's bounding box
// within a few pixels: not squashed, not shifted) and the heat-map colours in about the same
// shares (not black, not blank).
//
// The panel is the flat sample plate planned with one grid (gaps between the footprints give
// an uncovered region). The pictures are kept in the build folder for a look.

#include "gui/report_exporter.h"
#include "gui/task_progress.h"
#include "gui/window_actions.h"
#include "gui_fixtures.h"
#include "planning/coverage.h"
#include "render_test_main.h"
#include "support/cli_runner.h"
#include "support/heat_pixels.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <algorithm>
#include <array>
#include <cmath>

using namespace geocover;
using namespace geocover::gui;
using planning::HeatClass;

namespace {

constexpr std::array<HeatClass, 6> kClasses = {HeatClass::OutsideZone, HeatClass::Uncoverable,
                                               HeatClass::Uncovered,   HeatClass::Once,
                                               HeatClass::Twice,       HeatClass::ThreeOrMore};

struct Picture {
    QString caption;
    QImage image;
};

// The report's pictures of the panel (the four views: 1600 × 1100), in the report's order.
std::vector<Picture> panelPictures(const QString& html) {
    QFile file(html);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    const QString text = QString::fromUtf8(file.readAll());
    static const QRegularExpression img(
        QStringLiteral("<img src=\"data:image/png;base64,([^\"]+)\"[^>]*alt=\"([^\"]*)\""));
    std::vector<Picture> pictures;
    for (auto it = img.globalMatch(text); it.hasNext();) {
        const auto m = it.next();
        QImage image = QImage::fromData(QByteArray::fromBase64(m.captured(1).toLatin1()), "PNG");
        if (image.size() == QSize(1600, 1100))
            pictures.push_back({m.captured(2), image.convertToFormat(QImage::Format_RGB32)});
    }
    return pictures;
}

} // namespace

class TestReportRender : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    gui::test::ScriptedPrompts m_prompts;
    QString path(const QString& name) const { return m_dir.filePath(name); }

    // File → Export Report of the planned plate to `html`; `timeoutMs` for each Qt 3D picture.
    void exportReport(const QString& html, int timeoutMs, QString* renderError) {
        MainWindow window;
        window.setPrompts(m_prompts.prompts());
        window.resize(1200, 800);
        window.show();
        QVERIFY(window.openPath(path("plate.cppproj")) && window.waitForIdle());
        auto* exporter = window.findChild<ReportExporter*>();
        QVERIFY(exporter);
        exporter->pictures().setTimeoutMs(timeoutMs);
        m_prompts.files.enqueue(html);
        window.actions().exportReport->trigger();
        exporter->waitForFinished();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QVERIFY(QFile::exists(html));
        *renderError = exporter->pictures().lastError();
    }

private slots:
    void initTestCase() {
        gui::test::isolateSettings();
        QVERIFY(m_dir.isValid());
        const QString plate = gui::test::writeSampleStl(m_dir, "flat-plate");
        const QByteArray failed =
            geocover::testing::writePlannedProject({"--panel", plate}, path("plate.cppproj"));
        QVERIFY2(failed.isEmpty(), failed.constData());
    }

    void obliqueViewsAreQt3dAndMatchTheSoftwareOnes() {
        QString error;
        exportReport(path("qt3d.html"), 30000, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        exportReport(path("software.html"), 0, &error); // no time for any frame
        QVERIFY(!error.isEmpty());
        const std::vector<Picture> qt3d = panelPictures(path("qt3d.html"));
        const std::vector<Picture> software = panelPictures(path("software.html"));
        QCOMPARE(qt3d.size(), std::size_t(4));
        QCOMPARE(software.size(), std::size_t(4));
        // The plan view is always the software one (its colours are a measurement).
        QVERIFY(qt3d[0].caption.endsWith("(software renderer)"));
        QCOMPARE(qt3d[0].image, software[0].image);
        for (std::size_t v = 1; v < 4; ++v) {
            QVERIFY2(qt3d[v].caption.endsWith("(rendered with Qt 3D)"),
                     qPrintable(qt3d[v].caption));
            QVERIFY2(software[v].caption.endsWith("(software renderer)"),
                     qPrintable(software[v].caption));
            qt3d[v].image.save(QDir(GEOCOVER_RENDER_OUTPUT_DIR)
                                   .filePath(QString("report-render-qt3d-view%1.png").arg(v + 1)));
            software[v].image.save(
                QDir(GEOCOVER_RENDER_OUTPUT_DIR)
                    .filePath(QString("report-render-software-view%1.png").arg(v + 1)));
            const auto a = geocover::testing::heatCensus(qt3d[v].image, kClasses);
            const auto b = geocover::testing::heatCensus(software[v].image, kClasses);
            qInfo("view %d: Qt 3D silhouette %d,%d %dx%d, %d class pixels; software %d,%d %dx%d, "
                  "%d",
                  int(v + 1), a.silhouette.x(), a.silhouette.y(), a.silhouette.width(),
                  a.silhouette.height(), a.total, b.silhouette.x(), b.silhouette.y(),
                  b.silhouette.width(), b.silhouette.height(), b.total);
            const int slack = 4;
            QVERIFY(std::abs(a.silhouette.left() - b.silhouette.left()) <= slack);
            QVERIFY(std::abs(a.silhouette.right() - b.silhouette.right()) <= slack);
            QVERIFY(std::abs(a.silhouette.top() - b.silhouette.top()) <= slack);
            QVERIFY(std::abs(a.silhouette.bottom() - b.silhouette.bottom()) <= slack);
            QVERIFY2(b.total > 100000, "the software picture shows the heat map");
            QVERIFY2(a.total > 0.8 * b.total, "the Qt 3D picture shows the heat map");
            for (std::size_t k = 1; k < kClasses.size(); ++k) {
                const double shareA = double(a.pixels[k]) / a.total;
                const double shareB = double(b.pixels[k]) / b.total;
                qInfo("  class %d: Qt 3D %.3f, software %.3f", int(k), shareA, shareB);
                QVERIFY(std::abs(shareA - shareB) < 0.03 + 0.15 * shareB);
            }
        }
    }
};

int main(int argc, char** argv) {
    return geocover::viewport::test::renderTestMain<TestReportRender>(argc, argv);
}
#include "test_report_render.moc"
