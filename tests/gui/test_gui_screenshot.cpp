// `geocover --sample cylinder-cutouts --preview --screenshot FILE.png` for real under Xvfb
// (Mesa llvmpipe): the PNG must show the window with the shaded panel, the floor grid and the
// green preview cameras with cyan footprints — checked by pixel colour classes, not by the file
// merely existing. Exits 77 (skipped) without an X server.

#include "geometry/mesh.h"
#include "pixel_colours.h"
#include "samples/samples.h"

#include <QDir>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>
#include <cstdio>

using namespace geocover::viewport::test;

class TestGuiScreenshot : public QObject {
    Q_OBJECT

    static int run(const QString& program, const QStringList& arguments) {
        QProcess process;
        process.setProcessChannelMode(QProcess::ForwardedChannels);
        process.start(program, arguments);
        if (!process.waitForFinished(240000) || process.exitStatus() != QProcess::NormalExit)
            return -1;
        return process.exitCode();
    }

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
        // Not a black or blank frame: the blue floor fills much of the viewport (the docks
        // around it are as wide as their values).
        QVERIFY2(count(image, isBlue) > pixels / 20, "no blue viewport background");
        QVERIFY(count(image, [](const Colour& c) { return c.max() < 0.03; }) < pixels / 2);
        // The panel, shaded grey.
        QVERIFY2(count(image, isNeutralGrey) > pixels / 50, "no shaded panel");
        // White grid lines on the blue floor.
        QVERIFY2(count(image, isWhitish) > 500, "no grid");
        // The preview: green frusta and cyan footprints.
        QVERIFY2(count(image, isGreen) > 300, "no green preview cameras");
        QVERIFY2(count(image, isCyan) > 300, "no cyan footprints");
    }

    void savedSetsInTheirOwnColours() {
        // Issue 14: saved sets were all drawn yellow while the tree showed their colours. Two
        // sets planned by the CLI on the cylinder, recoloured magenta and orange in the file,
        // opened in the window: both colours must be on screen.
        const QDir out(GEOCOVER_RENDER_OUTPUT_DIR);
        const QString planned = out.filePath("gui-colours-planned.cppproj");
        const QString coloured = out.filePath("gui-colours.cppproj");
        geocover::geometry::Aabb box;
        for (const auto& p : geocover::samples::makeSample("cylinder-cutouts").positions)
            box.add(p);
        const auto start = [&](double fraction) {
            const auto c = box.center();
            return QString("%1,%2,%3")
                .arg(box.min.x() + fraction * (box.max.x() - box.min.x()))
                .arg(c.y())
                .arg(box.max.z() + 1.0);
        };
        const QString cli = QDir(GEOCOVER_BIN_DIR).filePath("geocover-cli");
        QCOMPARE(run(cli, {"project", "new", "--sample", "cylinder-cutouts", "--start", start(0.3),
                           "--start", start(0.75), "-o", planned}),
                 0);
        QCOMPARE(run(cli, {"project", "run", planned, "-o", coloured}), 0);
        // The same project twice: sets in a neutral grey-blue (the baseline: the start marker
        // is orange too), then magenta and orange. The difference is the sets' own colours.
        const auto shoot = [&](const QStringList& setColours, const QString& name) {
            QFile file(coloured);
            if (!file.open(QIODevice::ReadOnly))
                return QImage();
            QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
            file.close();
            QJsonArray sets = json.value("sets").toArray();
            for (int k = 0; k < sets.size() && k < setColours.size(); ++k) {
                QJsonObject set = sets[k].toObject();
                set.insert("colour", setColours[k]);
                sets[k] = set;
            }
            json.insert("sets", sets);
            const QString project = out.filePath(name + ".cppproj");
            QFile target(project);
            if (!target.open(QIODevice::WriteOnly | QIODevice::Truncate))
                return QImage();
            target.write(QJsonDocument(json).toJson());
            target.close();
            const QString image = out.filePath(name + ".png");
            QFile::remove(image);
            if (run(QDir(GEOCOVER_BIN_DIR).filePath("geocover"),
                    {project, "--screenshot", image, "--lang", "en"}) != 0)
                return QImage();
            return QImage(image);
        };
        {
            // The first set covers most of the cylinder, the second gets one node: split the
            // first into two sets of many viewpoints each, so both colours have cameras to show.
            QFile file(coloured);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
            file.close();
            const QJsonObject first = json.value("sets").toArray().at(0).toObject();
            const QJsonArray nodes = first.value("nodes").toArray();
            QVERIFY(nodes.size() > 20);
            QJsonArray front, back;
            for (qsizetype k = 0; k < nodes.size(); ++k)
                (k < nodes.size() / 2 ? front : back).append(nodes[k]);
            QJsonObject a = first, b = first;
            a.insert("nodes", front);
            b.insert("nodes", back);
            b.insert("id", 99);
            b.insert("name", "set B");
            b.insert("session", 0);
            json.insert("sets", QJsonArray{a, b});
            QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
            file.write(QJsonDocument(json).toJson());
        }
        const QImage baseline = shoot({"#8c8c8c", "#8c8c8c"}, "gui-screenshot-colours-grey");
        const QImage image = shoot({"#ff00ff", "#ff8000"}, "gui-screenshot-colours");
        QVERIFY2(!baseline.isNull() && !image.isNull(), "no screenshot");
        const auto pixels = std::size_t(image.width()) * std::size_t(image.height());
        QVERIFY2(count(image, isBlue) > pixels / 20, "no blue viewport background");
        QVERIFY2(count(image, isNeutralGrey) > pixels / 50, "no shaded panel");
        const std::size_t magenta = count(image, isMagenta), orange = count(image, isOrange);
        const std::size_t magenta0 = count(baseline, isMagenta), orange0 = count(baseline, isOrange);
        std::fprintf(stderr, "magenta %zu (grey sets: %zu), orange %zu (grey sets: %zu)\n", magenta,
                     magenta0, orange, orange0);
        QVERIFY2(magenta > magenta0 + 200, "the magenta set is not drawn in its colour");
        QVERIFY2(orange > orange0 + 200, "the orange set is not drawn in its colour");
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
