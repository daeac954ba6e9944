// `geocover --sample cylinder-cutouts --preview --screenshot FILE.png` for real under Xvfb
// (Mesa llvmpipe): the PNG must show the window with the shaded panel, the floor grid and the
// green preview cameras with cyan footprints — checked by pixel colour classes, not by the file
// merely existing. Exits 77 (skipped) without an X server.

#include "pixel_colours.h"

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QTest>
#include <cstdio>

using namespace geocover::viewport::test;

class TestGuiScreenshot : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        if (qEnvironmentVariableIsSet("GEOCOVER_NO_XVFB") || qEnvironmentVariableIsEmpty("DISPLAY")) {
            std::fprintf(stderr, "SKIP: no X server (xvfb-run not installed)\n");
            std::exit(77);
        }
    }

    void screenshotShowsPanelGridAndPreview() {
        const QString png = QDir(GEOCOVER_RENDER_OUTPUT_DIR).filePath("gui-screenshot.png");
        QFile::remove(png);
        QProcess geocover;
        geocover.setProcessChannelMode(QProcess::ForwardedChannels);
        geocover.start(QDir(GEOCOVER_BIN_DIR).filePath("geocover"),
                       {"--sample", "cylinder-cutouts", "--preview", "--screenshot", png,
                        "--lang", "en"});
        QVERIFY(geocover.waitForFinished(240000));
        QCOMPARE(geocover.exitStatus(), QProcess::NormalExit);
        QCOMPARE(geocover.exitCode(), 0);
        const QImage image(png);
        QVERIFY2(!image.isNull(), qPrintable(png));
        QVERIFY(image.width() >= 800 && image.height() >= 600);

        const auto pixels = std::size_t(image.width()) * std::size_t(image.height());
        // Not a black or blank frame: the blue viewport background fills much of it.
        QVERIFY2(count(image, isBlue) > pixels / 10, "no blue viewport background");
        QVERIFY(count(image, [](const Colour& c) { return c.max() < 0.03; }) < pixels / 2);
        // The panel, shaded grey.
        QVERIFY2(count(image, isNeutralGrey) > pixels / 50, "no shaded panel");
        // White grid lines on the blue floor.
        QVERIFY2(count(image, isWhitish) > 500, "no grid");
        // The preview: green frusta and cyan footprints.
        QVERIFY2(count(image, isGreen) > 300, "no green preview cameras");
        QVERIFY2(count(image, isCyan) > 300, "no cyan footprints");
    }

    void badInputFailsWithOneMessage() {
        QProcess geocover;
        geocover.start(QDir(GEOCOVER_BIN_DIR).filePath("geocover"),
                       {"/nonexistent/panel.stl", "--screenshot",
                        QDir(GEOCOVER_RENDER_OUTPUT_DIR).filePath("never.png")});
        QVERIFY(geocover.waitForFinished(120000));
        QCOMPARE(geocover.exitCode(), 2);
        const QString err = QString::fromUtf8(geocover.readAllStandardError());
        QVERIFY2(err.contains("/nonexistent/panel.stl"), qPrintable(err));
    }
};

QTEST_MAIN(TestGuiScreenshot)
#include "test_gui_screenshot.moc"
