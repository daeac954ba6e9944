// The report's renderer hook (issue 17; README, "The inspection plan report"): the workstation
// hands buildReport a renderer for the oblique views. Each picture it returns is used, with the
// region labels drawn on by the report at the frame's pixels; a null picture or one of another
// size is replaced by the software one; every caption names the renderer that drew it; the plan
// view (a measurement) is never asked for.

#include "document/document.h"
#include "geometry/panel_mesh.h"
#include "report/report_data.h"
#include "support/cli_runner.h"

#include <QGuiApplication>
#include <QTemporaryDir>
#include <QTest>

using namespace geocover;

namespace {

const QColor kFill(255, 0, 255); // no heat-map colour, no label colour

int pixelsOf(const QImage& image, QRgb colour) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += (image.pixel(x, y) & 0xffffff) == (colour & 0xffffff);
    return n;
}

} // namespace

class TestReportRendererHook : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    report::ReportSource m_source;

    report::ReportData build(report::PanelRenderer renderer) {
        report::ReportContext context;
        context.programVersion = QStringLiteral("test");
        context.generated = QStringLiteral("Generated now.");
        context.panelRenderer = std::move(renderer);
        context.panelRendererName = QStringLiteral("the test");
        return report::buildReport(m_source, context);
    }

private slots:
    // The flat plate with one grid at pf 1.1: gaps between the footprints, an uncovered region.
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        const QString project = m_dir.filePath("plate.cppproj");
        const QByteArray failed = testing::writePlannedProject({"--sample", "flat-plate"}, project);
        QVERIFY2(failed.isEmpty(), failed.constData());
        document::Document document;
        document.load(project);
        m_source = report::snapshotOf(document);
    }

    void obliqueViewsAreTheRenderersPictures() {
        std::vector<report::PanelPicture> asked;
        const report::ReportData r = build([&](const report::PanelPicture& picture) {
            asked.push_back(picture);
            QImage image(picture.frame.size, QImage::Format_RGB32);
            image.fill(kFill);
            return image;
        });
        QVERIFY(!r.coverage.uncovered.empty());
        QCOMPARE(asked.size(), std::size_t(3)); // the oblique views, not the plan view
        QCOMPARE(r.views.size(), std::size_t(4));
        QVERIFY2(r.views[0].caption.endsWith("(software renderer)"),
                 qPrintable(r.views[0].caption));
        QCOMPARE(pixelsOf(r.views[0].image, kFill.rgb()), 0);
        const std::size_t faces = m_source.data.panel.mesh->faceCount();
        for (std::size_t k = 0; k < asked.size(); ++k) {
            const report::PanelPicture& p = asked[k];
            QCOMPARE(p.faceColours.size(), faces);
            QVERIFY(!p.outline.empty()); // the uncovered region's boundary
            QCOMPARE(p.frame.size, r.views[k + 1].image.size());
            QVERIFY(std::abs(p.frame.towardsViewer.norm() - 1.0) < 1e-12);
            QVERIFY(std::abs(p.frame.up.dot(p.frame.towardsViewer)) < 1e-12);
            const report::ReportImage& view = r.views[k + 1];
            QVERIFY2(view.caption.endsWith("(rendered with the test)"), qPrintable(view.caption));
            // The renderer's picture with the labels on it: mostly its fill, and a label box.
            const int fill = pixelsOf(view.image, kFill.rgb());
            QVERIFY(fill > 0.95 * view.image.width() * view.image.height());
            QVERIFY2(pixelsOf(view.image, qRgb(255, 255, 255)) > 100, "no label on the picture");
        }
        // Each outline segment is a boundary edge of an uncovered (or uncoverable) face: its
        // two ends are panel vertices and project into the picture.
        const report::ViewFrame& frame = asked[0].frame;
        for (const auto& [a, b] : asked[0].outline)
            for (const geometry::Vec3& p : {a, b}) {
                const QPointF px = frame.pixel(p);
                QVERIFY(px.x() >= 0 && px.x() <= frame.size.width());
                QVERIFY(px.y() >= 0 && px.y() <= frame.size.height());
            }
    }

    void aPictureTheRendererCannotGiveIsTheSoftwareOne() {
        int calls = 0;
        const report::ReportData r = build([&](const report::PanelPicture& picture) {
            ++calls;
            if (calls == 1)
                return QImage(); // failed
            if (calls == 2)
                return QImage(picture.frame.size / 2, QImage::Format_RGB32); // wrong size
            QImage image(picture.frame.size, QImage::Format_RGB32);
            image.fill(kFill);
            return image;
        });
        QCOMPARE(calls, 3);
        for (int k = 0; k < 3; ++k) {
            QVERIFY2(r.views[k].caption.endsWith("(software renderer)"),
                     qPrintable(r.views[k].caption));
            QCOMPARE(r.views[k].image.size(), QSize(1600, 1100));
            QCOMPARE(pixelsOf(r.views[k].image, kFill.rgb()), 0);
        }
        QVERIFY(r.views[3].caption.endsWith("(rendered with the test)"));
        // Without a renderer every picture is the software one, as in geocover-cli report.
        const report::ReportData plain = build({});
        for (const report::ReportImage& view : plain.views)
            QVERIFY2(view.caption.endsWith("(software renderer)"), qPrintable(view.caption));
        QVERIFY(plain.views[1].image == r.views[1].image); // the same software picture
    }
};

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen"); // fonts for the labels, no display needed
    QGuiApplication app(argc, argv);
    TestReportRendererHook test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_report_renderer_hook.moc"
