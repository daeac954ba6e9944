// File → Export Report under Xvfb with OpenGL (issue 17): the oblique views are the Qt 3D frame
// of the workstation's own panel view, read back from the PDF with pdftoppm and pdftotext, and
// when Qt 3D cannot deliver a picture the report falls back to the software pictures.
//
// The panel is the flat sample plate planned with one grid (gaps between the footprints: an
// uncovered region). On a flat plate the software renderer shades each heat class with one
// colour (one normal, one light), while the viewport's headlight shines from the eye onto every
// pixel at its own angle: within one class the Qt 3D picture spans a range of brightness. That
// range, on the pages that hold one oblique view alone, tells the two renderers apart; the
// captions say which one drew each picture.

#include "gui/report_exporter.h"
#include "gui/task_progress.h"
#include "gui/window_actions.h"
#include "gui_fixtures.h"
#include "planning/coverage.h"
#include "render_test_main.h"
#include "support/cli_runner.h"

#include <QDir>
#include <QImage>
#include <algorithm>
#include <array>
#include <cmath>

using namespace geocover;
using namespace geocover::gui;

namespace {

using Run = geocover::testing::CliRun;

Run run(const QString& program, const QStringList& args) {
    return geocover::testing::runProgram(program, args, 300000);
}

// The share of each heat-map colour in a pixel, by chromaticity: lighting scales a colour,
// so a lit pixel keeps its class's proportions of red, green and blue.
bool ofClass(QRgb p, planning::HeatClass c) {
    const auto rgb = planning::heatmapColour(c);
    const double sum = qRed(p) + qGreen(p) + qBlue(p);
    const double ref = rgb[0] + rgb[1] + rgb[2];
    if (sum < 90)
        return false; // too dark to tell
    return std::abs(qRed(p) / sum - rgb[0] / ref) < 0.03 &&
           std::abs(qGreen(p) / sum - rgb[1] / ref) < 0.03 &&
           std::abs(qBlue(p) / sum - rgb[2] / ref) < 0.03;
}

struct ClassPixels {
    int count = 0;
    int spread = 0; ///< brightness (r + g + b) from the 5th to the 95th percentile
};

ClassPixels classPixels(const QImage& page, planning::HeatClass c) {
    std::vector<int> brightness;
    for (int y = 0; y < page.height(); ++y)
        for (int x = 0; x < page.width(); ++x) {
            const QRgb p = page.pixel(x, y);
            if (ofClass(p, c))
                brightness.push_back(qRed(p) + qGreen(p) + qBlue(p));
        }
    ClassPixels r;
    r.count = static_cast<int>(brightness.size());
    if (r.count < 20)
        return r;
    std::sort(brightness.begin(), brightness.end());
    r.spread = brightness[brightness.size() * 95 / 100] - brightness[brightness.size() * 5 / 100];
    return r;
}

} // namespace

class TestReportRender : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    gui::test::ScriptedPrompts m_prompts;
    QString path(const QString& name) const { return m_dir.filePath(name); }

    // File → Export Report of the planned plate to `pdf`; `timeoutMs` for each Qt 3D picture.
    void exportReport(const QString& pdf, int timeoutMs, QString* renderError) {
        MainWindow window;
        window.setPrompts(m_prompts.prompts());
        window.resize(1200, 800);
        window.show();
        QVERIFY(window.openPath(path("plate.cppproj")) && window.waitForIdle());
        auto* exporter = window.findChild<ReportExporter*>();
        QVERIFY(exporter);
        exporter->pictures().setTimeoutMs(timeoutMs);
        m_prompts.files.enqueue(pdf);
        window.actions().exportReport->trigger();
        exporter->waitForFinished();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QVERIFY(QFile::exists(pdf));
        *renderError = exporter->pictures().lastError();
    }

    QString text(const QString& pdf, int page = 0) {
        QStringList args{"-layout"};
        if (page > 0)
            args << "-f" << QString::number(page) << "-l" << QString::number(page);
        const Run r = run(QStringLiteral(GEOCOVER_PDFTOTEXT), args << pdf << "-");
        return r.status == 0 ? QString::fromUtf8(r.out) : QString();
    }

    // The page images of the two oblique views that have a page each (from -X and from -Y),
    // rendered at 100 dpi; `stem` names the PNG files (kept in the temporary folder).
    std::vector<QImage> obliquePages(const QString& pdf, const QString& stem) {
        std::vector<QImage> pages;
        const Run r =
            run(QStringLiteral(GEOCOVER_PDFTOPPM), {"-r", "100", "-png", pdf, path(stem)});
        if (r.status != 0)
            return pages;
        QStringList files = QDir(m_dir.path()).entryList({stem + "*.png"}, QDir::Files);
        files.sort();
        for (qsizetype k = 0; k < files.size(); ++k) {
            const QString onPage = text(pdf, static_cast<int>(k + 1));
            if (onPage.contains("Oblique view from -") && !onPage.contains("Plan view")) {
                pages.push_back(QImage(path(files[k])));
                // Kept in the build folder for a look (as the other rendering tests do).
                pages.back().save(
                    QDir(GEOCOVER_RENDER_OUTPUT_DIR)
                        .filePath(QString("report-render-%1-%2.png").arg(stem).arg(pages.size())));
            }
        }
        return pages;
    }

private slots:
    void initTestCase() {
        gui::test::isolateSettings();
        QVERIFY(m_dir.isValid());
        const QString plate = gui::test::writeSampleStl(m_dir, "flat-plate");
        const Run made =
            geocover::testing::runCli({"project", "new", "--panel", plate, "--start", "0,0,0",
                                       "--criterion", "indirect", "-o", path("plate.cppproj")},
                                      300000);
        QVERIFY2(made.status == 0, made.err.constData());
        const Run planned =
            geocover::testing::runCli({"project", "run", path("plate.cppproj")}, 300000);
        QVERIFY2(planned.status == 0, planned.err.constData());
    }

    void obliqueViewsAreTheQt3dFrame() {
        QString error;
        exportReport(path("qt3d.pdf"), 30000, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const QString all = text(path("qt3d.pdf"));
        QCOMPARE(all.count("(rendered with Qt 3D)"), 3);
        QCOMPARE(all.count("(software renderer)"), 1); // the plan view, a measurement
        const std::vector<QImage> pages = obliquePages(path("qt3d.pdf"), "qt3d-page");
        QCOMPARE(pages.size(), std::size_t(2));
        for (const QImage& page : pages) {
            const ClassPixels once = classPixels(page, planning::HeatClass::Once);
            const ClassPixels uncovered = classPixels(page, planning::HeatClass::Uncovered);
            qInfo("Qt 3D page: x1 %d px (brightness spread %d), uncovered %d px", once.count,
                  once.spread, uncovered.count);
            QVERIFY2(once.count > 20000, "no covered plate on the page");
            QVERIFY2(uncovered.count > 500, "no uncovered region on the page");
            QVERIFY2(once.spread > 40, "one brightness: not the viewport's lighting");
        }
    }

    void failingPicturesFallBackToSoftware() {
        QString error;
        exportReport(path("software.pdf"), 0, &error); // no time for any frame
        QVERIFY(!error.isEmpty());
        const QString all = text(path("software.pdf"));
        QCOMPARE(all.count("(rendered with Qt 3D)"), 0);
        QCOMPARE(all.count("(software renderer)"), 4);
        const std::vector<QImage> pages = obliquePages(path("software.pdf"), "software-page");
        QCOMPARE(pages.size(), std::size_t(2));
        for (const QImage& page : pages) {
            const ClassPixels once = classPixels(page, planning::HeatClass::Once);
            qInfo("software page: x1 %d px (brightness spread %d)", once.count, once.spread);
            QVERIFY2(once.count > 20000, "no covered plate on the page");
            QVERIFY2(once.spread < 15, "the software picture of a flat plate is evenly shaded");
        }
    }
};

int main(int argc, char** argv) {
    return geocover::viewport::test::renderTestMain<TestReportRender>(argc, argv);
}
#include "test_report_render.moc"
