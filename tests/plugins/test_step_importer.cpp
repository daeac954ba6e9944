// The STEP/IGES importer plugin, loaded through the real PluginManager from the build tree's
// plugin directory, on CAD files this test writes with OpenCASCADE: areas against BRepGProp,
// units, orientation, closed solids, bad files, importPanel's dispatch, the area budget on
// curved B-spline faces (a two-face wing skin), progress and Cancel.
#include "geometry/error.h"
#include "geometry/mesh.h"
#include "host/panel_import.h"
#include "host/plugin_manager.h"
#include "occt_fixtures.h"
#include "planning/cancel.h"
#include "pluginapi/importer_plugin.h"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <gp_Pnt.hxx>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <thread>

using namespace geocover;
using geometry::TriangleMesh;
using geometry::Vec3;
using pluginapi::ImporterPlugin;
using pluginapi::ParameterValues;

namespace {

const QString kPluginDir =
    QDir::cleanPath(QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins"));
constexpr double kRadius = 100.0;
// The import's area budget (the plugin's default area_tolerance, 0.05 %).
constexpr double kAreaBudget = 5e-4;

QString errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return QStringLiteral("<no error>");
}

bool writeText(const QString& path, const QByteArray& text) {
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(text) == text.size();
}

// Closed and consistently oriented: every directed edge once, and its reverse once.
bool isClosedAndOriented(const TriangleMesh& mesh) {
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            ++directed[{t[k], t[(k + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1)
            return false;
    }
    return !mesh.empty();
}

double signedVolume(const TriangleMesh& mesh) {
    double volume = 0.0;
    for (const auto& t : mesh.triangles)
        volume += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]]));
    return volume / 6.0;
}

double relativeError(double value, double reference) {
    return std::abs(value - reference) / std::abs(reference);
}

Vec3 centroid(const TriangleMesh& mesh, std::size_t f) {
    const auto& t = mesh.triangles[f];
    return (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
}

// Every fraction a monitored import reports, and a Cancel that trips at a given fraction.
struct MonitorLog {
    std::mutex mutex;
    std::vector<double> fractions;
    double cancelAt = 2.0; ///< never, by default
    std::atomic_bool cancelled = false;
    std::atomic_int polls = 0;

    pluginapi::ImportMonitor monitor() {
        pluginapi::ImportMonitor m;
        m.cancelled = [this] {
            ++polls;
            return cancelled.load();
        };
        m.progress = [this](double f) {
            const std::lock_guard<std::mutex> lock(mutex);
            fractions.push_back(f);
            if (f >= cancelAt)
                cancelled = true;
        };
        return m;
    }
    bool monotonic() const {
        return std::is_sorted(fractions.begin(), fractions.end()) &&
               (fractions.empty() || (fractions.front() >= 0.0 && fractions.back() <= 1.0));
    }
};

int faceCount(const TopoDS_Shape& shape) {
    int n = 0;
    for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next())
        ++n;
    return n;
}

} // namespace

class TestStepImporter : public QObject {
    Q_OBJECT

    std::unique_ptr<host::PluginManager> m_plugins;
    ImporterPlugin* m_importer = nullptr;
    QTemporaryDir m_dir;

    QString path(const QString& name) const { return m_dir.filePath(name); }

    const pluginapi::MonitoredImporter* monitored() const {
        return qobject_cast<pluginapi::MonitoredImporter*>(m_plugins->find(u"step")->instance);
    }

    // The wing skin, written once and shared by the tests that need a file that takes a while.
    QString wingFile() {
        const QString file = path(QStringLiteral("wing-skin.step"));
        if (!QFile::exists(file) && !fixtures::writeStep(fixtures::wingSkin(), file))
            return {};
        return file;
    }

    TriangleMesh import(const QString& file, const ParameterValues& values = {}) const {
        return m_importer->importFile(
            file, pluginapi::validateParameters(m_importer->parameters(), values, "step"));
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_plugins = std::make_unique<host::PluginManager>(QStringList{kPluginDir});
        m_plugins->discover();
        const host::PluginRecord* record = m_plugins->find(u"step");
        QVERIFY2(record, qPrintable(kPluginDir));
        QVERIFY2(record->state == host::PluginRecord::State::Loaded,
                 qPrintable(record->error));
        QCOMPARE(record->meta.kind, QStringLiteral("importer"));
        m_importer = m_plugins->importerForExtension(u"step");
        QVERIFY(m_importer);
    }

    void declaresItself() {
        QCOMPARE(m_importer->fileExtensions(),
                 (QStringList{QStringLiteral("step"), QStringLiteral("stp"), QStringLiteral("iges"),
                              QStringLiteral("igs")}));
        QCOMPARE(m_importer->formatName(), QStringLiteral("STEP/IGES"));
        const ParameterValues defaults = pluginapi::withDefaults(m_importer->parameters());
        QCOMPARE(defaults.keys(),
                 (QStringList{QStringLiteral("angular_deflection"),
                              QStringLiteral("area_tolerance"), QStringLiteral("linear_deflection"),
                              QStringLiteral("relative_deflection")}));
        QCOMPARE(m_importer->parameters()[0].unit, QStringLiteral("mm"));
        QCOMPARE(m_importer->parameters()[2].unit, QStringLiteral("deg"));
        QCOMPARE(m_importer->parameters()[3].unit, QStringLiteral("%"));
        QCOMPARE(defaults.value(QStringLiteral("area_tolerance")).toDouble(), 100 * kAreaBudget);
        // Progress and Cancel come through the optional second interface.
        QVERIFY(monitored());
    }

    void sphericalPatchArea_data() {
        QTest::addColumn<QString>("fileName");
        QTest::newRow("STEP") << QStringLiteral("sphere.step");
        QTest::newRow("STP") << QStringLiteral("sphere.stp");
        QTest::newRow("IGES") << QStringLiteral("sphere.iges");
        QTest::newRow("IGS") << QStringLiteral("sphere.IGS");
    }

    void sphericalPatchArea() {
        QFETCH(QString, fileName);
        const TopoDS_Face face = fixtures::sphericalPatch(kRadius);
        // The analytic patch area R²·Δλ·(sin φ1 − sin φ0) checks the fixture itself.
        const double analytic =
            kRadius * kRadius * (std::numbers::pi / 2) * std::sin(std::numbers::pi / 3);
        const double cad = fixtures::cadArea(face);
        QVERIFY(relativeError(cad, analytic) < 1e-6);

        const QString file = path(fileName);
        const bool iges = fileName.endsWith(QLatin1String("s"), Qt::CaseInsensitive);
        QVERIFY(iges ? fixtures::writeIges(face, file) : fixtures::writeStep(face, file));
        const TriangleMesh mesh = import(file);
        QVERIFY(mesh.triangleCount() > 50);
        QVERIFY2(relativeError(geometry::totalArea(mesh), cad) < 0.005,
                 qPrintable(
                     QStringLiteral("mesh %1 vs CAD %2").arg(geometry::totalArea(mesh)).arg(cad)));
        // Vertices lie on the sphere (they are surface samples), in millimetres.
        for (const Vec3& p : mesh.positions)
            QVERIFY2(std::abs(p.norm() - kRadius) < 1e-3, qPrintable(QString::number(p.norm())));
    }

    void bsplineSaddleArea() {
        const TopoDS_Face face = fixtures::saddleBSpline();
        const double cad = fixtures::cadArea(face);
        // Flat 200 x 200 would be 40,000 mm²; the saddle adds a few per cent.
        QVERIFY(cad > 40000.0 && cad < 46000.0);
        for (const char* name : {"saddle.step", "saddle.igs"}) {
            const QString file = path(QString::fromLatin1(name));
            QVERIFY(file.endsWith(QLatin1String("step")) ? fixtures::writeStep(face, file)
                                                         : fixtures::writeIges(face, file));
            const TriangleMesh mesh = import(file);
            QVERIFY2(relativeError(geometry::totalArea(mesh), cad) < 0.005,
                     qPrintable(QStringLiteral("%1: mesh %2 vs CAD %3")
                                    .arg(QString::fromLatin1(name))
                                    .arg(geometry::totalArea(mesh))
                                    .arg(cad)));
            const geometry::Aabb box = geometry::boundingBox(mesh);
            QVERIFY(box.min.isApprox(Vec3(-100, -100, -25), 1e-3));
            QVERIFY(box.max.isApprox(Vec3(100, 100, 25), 1e-3));
        }
    }

    void fileInMetresImportsInMillimetres() {
        const TopoDS_Face face = fixtures::sphericalPatch(kRadius);
        const QString file = path(QStringLiteral("sphere-metres.step"));
        QVERIFY(fixtures::writeStep(face, file, "M"));
        QFile text(file);
        QVERIFY(text.open(QIODevice::ReadOnly));
        const QByteArray content = text.readAll();
        // The file really is in metres: SI metre with no prefix, and coordinates of 0.1.
        QVERIFY(content.contains("SI_UNIT($,.METRE.)"));
        QVERIFY(!content.contains(".MILLI."));
        const TriangleMesh mesh = import(file);
        for (const Vec3& p : mesh.positions)
            QVERIFY2(std::abs(p.norm() - kRadius) < 1e-3, qPrintable(QString::number(p.norm())));
        QVERIFY(relativeError(geometry::totalArea(mesh), fixtures::cadArea(face)) < 0.005);
    }

    void igesInInchesImportsInMillimetres() {
        const TopoDS_Face face = fixtures::sphericalPatch(kRadius);
        const QString file = path(QStringLiteral("sphere-inches.igs"));
        QVERIFY(fixtures::writeIges(face, file, "IN"));
        const TriangleMesh mesh = import(file);
        QVERIFY(!mesh.empty());
        for (const Vec3& p : mesh.positions)
            QVERIFY2(std::abs(p.norm() - kRadius) < 1e-3, qPrintable(QString::number(p.norm())));
    }

    void orientationFollowsTheFace_data() {
        QTest::addColumn<bool>("reversed");
        QTest::addColumn<bool>("iges");
        QTest::newRow("forward STEP") << false << false;
        QTest::newRow("reversed STEP") << true << false;
        QTest::newRow("forward IGES") << false << true;
        QTest::newRow("reversed IGES") << true << true;
    }

    void orientationFollowsTheFace() {
        QFETCH(bool, reversed);
        QFETCH(bool, iges);
        TopoDS_Face face = fixtures::sphericalPatch(kRadius);
        if (reversed)
            face = TopoDS::Face(face.Reversed());
        Vec3 cadNormal;
        fixtures::faceNormalAtCentre(face, cadNormal.x(), cadNormal.y(), cadNormal.z());
        // At the middle of the patch (longitude 45°, latitude 30°) the radial direction is known.
        const double lat = std::numbers::pi / 6, lon = std::numbers::pi / 4;
        const Vec3 radial(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                          std::sin(lat));
        const double expectedSide = cadNormal.dot(radial);
        QVERIFY(std::abs(expectedSide) > 0.99); // the fixture's normal is radial
        QCOMPARE(expectedSide < 0, reversed);

        const QString file = path(QStringLiteral("orientation-%1-%2.%3")
                                      .arg(int(reversed))
                                      .arg(int(iges))
                                      .arg(iges ? QStringLiteral("igs") : QStringLiteral("step")));
        QVERIFY(iges ? fixtures::writeIges(face, file) : fixtures::writeStep(face, file));
        const TriangleMesh mesh = import(file);
        QVERIFY(!mesh.empty());
        for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
            const double side = geometry::faceNormal(mesh, f).dot(centroid(mesh, f).normalized());
            QVERIFY2(side * expectedSide > 0.9,
                     qPrintable(QStringLiteral("triangle %1: %2").arg(f).arg(side)));
        }
    }

    void reversedBSplineKeepsItsOrientation() {
        const TopoDS_Face forward = fixtures::saddleBSpline();
        for (const TopoDS_Face& face : {forward, TopoDS::Face(forward.Reversed())}) {
            Vec3 cadNormal;
            fixtures::faceNormalAtCentre(face, cadNormal.x(), cadNormal.y(), cadNormal.z());
            const QString file =
                path(face.Orientation() == TopAbs_REVERSED ? "saddle-rev.step" : "saddle-fwd.step");
            QVERIFY(fixtures::writeStep(face, file));
            const TriangleMesh mesh = import(file);
            // z = (x² − y²)/400 never tilts past 45° here: every normal keeps the sign of its z.
            for (std::size_t f = 0; f < mesh.triangleCount(); ++f)
                QVERIFY(geometry::faceNormal(mesh, f).z() * cadNormal.z() > 0.5);
        }
    }

    void closedSolidsImportClosedAndOutward_data() {
        QTest::addColumn<int>("solid");
        QTest::addColumn<double>("volume");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("box") << 0 << 100.0 * 50.0 * 20.0 << 1e-9;
        QTest::newRow("sphere") << 1 << 4.0 / 3.0 * std::numbers::pi * 50.0 * 50.0 * 50.0 << 0.01;
    }

    void closedSolidsImportClosedAndOutward() {
        QFETCH(int, solid);
        QFETCH(double, volume);
        QFETCH(double, tolerance);
        const TopoDS_Shape shape = solid == 0
                                       ? TopoDS_Shape(BRepPrimAPI_MakeBox(100, 50, 20).Shape())
                                       : TopoDS_Shape(BRepPrimAPI_MakeSphere(50).Shape());
        const QString file = path(QStringLiteral("solid-%1.step").arg(solid));
        QVERIFY(fixtures::writeStep(shape, file));

        host::PanelImportResult result = host::importPanel(file, *m_plugins);
        QVERIFY(isClosedAndOriented(result.mesh));
        QCOMPARE(result.cleanup.flippedTriangles, std::size_t(0)); // the plugin got it right
        QVERIFY2(relativeError(signedVolume(result.mesh), volume) < tolerance,
                 qPrintable(QStringLiteral("%1 vs %2").arg(signedVolume(result.mesh)).arg(volume)));
        // The plugin's own welding already stitches the faces together through the topology: the
        // sphere's seam and poles close, the box has exactly its 8 corners.
        const TriangleMesh direct = import(file);
        QVERIFY(isClosedAndOriented(direct));
        QCOMPARE(result.cleanup.weldedVertices, std::size_t(0));
        if (solid == 0) {
            QCOMPARE(direct.vertexCount(), std::size_t(8));
            QCOMPARE(direct.triangleCount(), std::size_t(12));
        }
    }

    void coarserDeflectionGivesFewerTriangles() {
        const TopoDS_Face face = fixtures::sphericalPatch(kRadius);
        const QString file = path(QStringLiteral("deflection.step"));
        QVERIFY(fixtures::writeStep(face, file));
        const TriangleMesh fine = import(file);
        // The area check off: it would refine the coarse mesh back towards the fine one.
        const ParameterValues coarseValues{{QStringLiteral("linear_deflection"), 2.0},
                                           {QStringLiteral("relative_deflection"), 0.0},
                                           {QStringLiteral("angular_deflection"), 60.0},
                                           {QStringLiteral("area_tolerance"), 0.0}};
        const TriangleMesh coarse = import(file, coarseValues);
        QVERIFY2(
            coarse.triangleCount() * 4 < fine.triangleCount(),
            qPrintable(
                QStringLiteral("%1 vs %2").arg(coarse.triangleCount()).arg(fine.triangleCount())));
        // Chords stay within the asked deflection (with slack for BRepMesh's own estimate).
        double worst = 0.0;
        for (std::size_t f = 0; f < coarse.triangleCount(); ++f)
            worst = std::max(worst, kRadius - centroid(coarse, f).norm());
        QVERIFY2(worst < 2.0 * 2.0 && worst > 0.0, qPrintable(QString::number(worst)));
        QVERIFY(geometry::totalArea(coarse) < geometry::totalArea(fine));
        // Bad values never reach OpenCASCADE, even on a direct call.
        QCOMPARE(
            errorOf([&] {
                m_importer->importFile(file, {{QStringLiteral("linear_deflection"), 0.0}});
            }),
            QStringLiteral("parameter 'linear_deflection' = 0 is out of range [0.0001, 1000] mm"));
    }

    void badFilesGiveClearErrors_data() {
        QTest::addColumn<QString>("fileName");
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("reason");
        QTest::newRow("junk STEP") << QStringLiteral("junk.step") << QByteArray("hello, world\n")
                                   << "not a STEP file (it does not start with ISO-10303-21;)";
        QTest::newRow("broken STEP body")
            << QStringLiteral("broken.stp")
            << QByteArray("ISO-10303-21;\nHEADER;\nthis is ( not ; STEP\nENDSEC;\n") << "";
        QTest::newRow("empty STEP")
            << QStringLiteral("empty.step") << QByteArray() << "the file is empty";
        QTest::newRow("empty IGES")
            << QStringLiteral("empty.igs") << QByteArray() << "the file is empty";
        QTest::newRow("junk IGES")
            << QStringLiteral("junk.iges")
            << QByteArray("Lorem ipsum dolor sit amet\nconsectetur adipiscing elit\n") << "";
        QTest::newRow("wrong extension")
            << QStringLiteral("sphere.txt") << QByteArray("x\n")
            << "not a STEP or IGES file name (.step, .stp, .iges, .igs)";
    }

    void badFilesGiveClearErrors() {
        QFETCH(QString, fileName);
        QFETCH(QByteArray, content);
        QFETCH(QString, reason);
        const QString file = path(fileName);
        QVERIFY(writeText(file, content));
        const QString error = errorOf([&] { import(file); });
        qInfo("%s", qPrintable(error)); // the log shows what a user would read
        QVERIFY2(error.startsWith(file + QStringLiteral(": ")), qPrintable(error));
        QVERIFY(!error.contains(QLatin1Char('\n')));
        if (!reason.isEmpty())
            QCOMPARE(error, file + QStringLiteral(": ") + reason);
        else
            QVERIFY2(error.size() > file.size() + 10, qPrintable(error));
    }

    void byteOrderMarkIsTolerated() {
        const QString file = path(QStringLiteral("bom.step"));
        QVERIFY(fixtures::writeStep(fixtures::sphericalPatch(kRadius), file));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray content = f.readAll();
        f.close();
        // Some exporters start the file with a UTF-8 byte order mark.
        QVERIFY(writeText(file, QByteArray("\xEF\xBB\xBF") + content));
        const TriangleMesh mesh = import(file);
        QVERIFY(relativeError(geometry::totalArea(mesh),
                              fixtures::cadArea(fixtures::sphericalPatch(kRadius))) < 0.005);
    }

    void missingAndDirectory() {
        const QString missing = path(QStringLiteral("missing.step"));
        QCOMPARE(errorOf([&] { import(missing); }), missing + QStringLiteral(": no such file"));
        const QString dir = path(QStringLiteral("folder.step"));
        QVERIFY(QDir().mkpath(dir));
        QCOMPARE(errorOf([&] { import(dir); }),
                 dir + QStringLiteral(": is a directory, not a file"));
    }

    void wireframeHasNoSurfaces() {
        const TopoDS_Shape edge = BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0)).Edge();
        const QString file = path(QStringLiteral("wire.step"));
        QVERIFY(fixtures::writeStep(edge, file));
        const QString error = errorOf([&] { import(file); });
        qInfo("%s", qPrintable(error));
        QVERIFY2(error.startsWith(file + QStringLiteral(": ")), qPrintable(error));
        QVERIFY2(error.contains(QLatin1String("no surfaces")) ||
                     error.contains(QLatin1String("no geometry")),
                 qPrintable(error));
    }

    void importsFromSeveralThreadsAtOnce() {
        const QString step = path(QStringLiteral("threads.step"));
        const QString iges = path(QStringLiteral("threads.igs"));
        QVERIFY(fixtures::writeStep(fixtures::saddleBSpline(), step));
        QVERIFY(fixtures::writeIges(fixtures::sphericalPatch(kRadius), iges));
        const std::size_t stepTriangles = import(step).triangleCount();
        const std::size_t igesTriangles = import(iges).triangleCount();
        std::size_t results[4] = {};
        std::thread threads[4];
        for (int i = 0; i < 4; ++i)
            threads[i] =
                std::thread([&, i] { results[i] = import(i % 2 ? iges : step).triangleCount(); });
        for (std::thread& t : threads)
            t.join();
        for (int i = 0; i < 4; ++i)
            QCOMPARE(results[i], i % 2 ? igesTriangles : stepTriangles);
    }

    void importPanelSendsCadToThePlugin() {
        const TopoDS_Face face = fixtures::sphericalPatch(kRadius);
        const QString file = path(QStringLiteral("panel.STEP"));
        QVERIFY(fixtures::writeStep(face, file));
        host::PanelImportOptions options;
        options.units = io::LengthUnit::Metre; // ignored: STEP carries its unit
        options.importerParameters = {
            {QStringLiteral("linear_deflection"), QStringLiteral("0.05")}};
        const host::PanelImportResult result =
            host::importPanel(file, *m_plugins, options);
        QCOMPARE(result.format, QStringLiteral("STEP/IGES"));
        QVERIFY(result.unitsFromFile);
        QVERIFY(result.warnings.isEmpty());
        QVERIFY(relativeError(geometry::totalArea(result.mesh), fixtures::cadArea(face)) < 0.005);
        QVERIFY(std::abs(result.mesh.positions[0].norm() - kRadius) < 1e-3);

        options.importerParameters = {{QStringLiteral("foo"), 1}};
        QCOMPARE(errorOf([&] { host::importPanel(file, *m_plugins, options); }),
                 QStringLiteral("unknown parameter 'foo' for step (known: linear_deflection, "
                                "relative_deflection, angular_deflection, area_tolerance)"));
    }

    void curvedBSplineAreaWithinBudget_data() {
        QTest::addColumn<int>("fixture");
        QTest::newRow("wing skin, 2 faces, 2.5 x 3 m") << 0;
        QTest::newRow("saddle, 200 x 200 mm") << 1;
    }

    void curvedBSplineAreaWithinBudget() {
        QFETCH(int, fixture);
        const TopoDS_Shape shape =
            fixture == 0 ? fixtures::wingSkin() : TopoDS_Shape(fixtures::saddleBSpline());
        const double cad = fixtures::cadArea(shape);
        if (fixture == 0) {
            QCOMPARE(faceCount(shape), 2);
            // 2.5 m of curved chord by 3 m of span: a little more than the flat 7.4 m².
            QVERIFY2(cad > 7.4e6 && cad < 8.4e6, qPrintable(QString::number(cad)));
        }
        const QString file = fixture == 0 ? wingFile() : path(QStringLiteral("saddle-area.step"));
        QVERIFY(fixture == 0 || fixtures::writeStep(shape, file));
        const host::PanelImportResult result = host::importPanel(file, *m_plugins);
        const double error = relativeError(geometry::totalArea(result.mesh), cad);
        qInfo("%zu triangles, area %.1f mm² vs CAD %.1f mm²: %.4f %%", result.mesh.triangleCount(),
              geometry::totalArea(result.mesh), cad, 100 * error);
        QVERIFY2(error < kAreaBudget, qPrintable(QString::number(100 * error) + " %"));
        // The two faces come out as one sheet: sewn in the CAD, welded through the topology.
        QCOMPARE(result.cleanup.weldedVertices, std::size_t(0));
        if (fixture == 0) {
            const geometry::Aabb box = geometry::boundingBox(result.mesh);
            QVERIFY(box.max.y() - box.min.y() > 2999.0);
            QVERIFY(box.max.x() - box.min.x() > 2800.0); // 2.46 m of chord, swept 8°
            // Not wasted on detail the camera cannot use (a 165 x 95 mm footprint at pf 1):
            // on average a triangle of the wing is well above 10 x 10 mm.
            QVERIFY2(cad / double(result.mesh.triangleCount()) > 100.0,
                     qPrintable(QString::number(result.mesh.triangleCount())));
        }
    }

    void areaCheckRefinesACoarseRequest() {
        // 60° and 50 mm let BRepMesh span the leading edge with a few chords: far over budget,
        // so the check refines until it holds; without it the coarse mesh stays.
        const QString file = wingFile();
        QVERIFY(!file.isEmpty());
        const double cad = fixtures::cadArea(fixtures::wingSkin());
        ParameterValues coarse{{QStringLiteral("linear_deflection"), 50.0},
                               {QStringLiteral("relative_deflection"), 0.0},
                               {QStringLiteral("angular_deflection"), 60.0},
                               {QStringLiteral("area_tolerance"), 0.0}};
        const double unchecked = relativeError(geometry::totalArea(import(file, coarse)), cad);
        QVERIFY2(unchecked > kAreaBudget, qPrintable(QString::number(unchecked)));
        coarse[QStringLiteral("area_tolerance")] = 100 * kAreaBudget;
        const double checked = relativeError(geometry::totalArea(import(file, coarse)), cad);
        QVERIFY2(checked < kAreaBudget, qPrintable(QString::number(checked)));
    }

    void progressIsMonotonic() {
        const QString file = wingFile();
        QVERIFY(!file.isEmpty());
        MonitorLog log;
        const TriangleMesh mesh = monitored()->importMonitored(
            file, pluginapi::withDefaults(m_importer->parameters()), log.monitor());
        QVERIFY(!mesh.empty());
        QVERIFY(log.monotonic());
        // Reported along the way (transfer, meshing, welding), not just at the end.
        QVERIFY2(log.fractions.size() >= 5, qPrintable(QString::number(log.fractions.size())));
        QCOMPARE(log.fractions.back(), 1.0);
        QVERIFY(log.polls > 0); // OCCT asked whether to stop

        // The whole of importPanel, reading to clean-up, on the same scale.
        MonitorLog panelLog;
        host::PanelImportOptions options;
        options.monitor = panelLog.monitor();
        QCOMPARE(host::importPanel(file, *m_plugins, options).mesh.triangleCount(),
                 mesh.triangleCount());
        QVERIFY(panelLog.monotonic());
        QCOMPARE(panelLog.fractions.front(), 0.0);
        QCOMPARE(panelLog.fractions.back(), 1.0);
        QVERIFY(panelLog.fractions.size() >= 5);
    }

    void cancelStopsTheImport_data() {
        QTest::addColumn<double>("cancelAt");
        QTest::newRow("before it starts") << -1.0;
        QTest::newRow("after the transfer, while meshing") << 0.1;
        QTest::newRow("half way") << 0.5;
    }

    void cancelStopsTheImport() {
        QFETCH(double, cancelAt);
        const QString file = wingFile();
        QVERIFY(!file.isEmpty());
        MonitorLog log;
        log.cancelAt = cancelAt;
        log.cancelled = cancelAt < 0;
        bool stopped = false;
        try {
            monitored()->importMonitored(file, pluginapi::withDefaults(m_importer->parameters()),
                                         log.monitor());
        } catch (const planning::Cancelled&) {
            stopped = true;
        }
        QVERIFY(stopped);
        QVERIFY(log.monotonic());
        // It stopped where it was asked to: the end (1.0) was never reached.
        QVERIFY(log.fractions.empty() || log.fractions.back() < 1.0);
        if (cancelAt < 0)
            QVERIFY(log.fractions.empty());

        // The same through importPanel, as the GUI's loader calls it.
        MonitorLog panelLog;
        panelLog.cancelAt = cancelAt < 0 ? -1.0 : cancelAt;
        panelLog.cancelled = cancelAt < 0;
        host::PanelImportOptions options;
        options.monitor = panelLog.monitor();
        bool panelStopped = false;
        try {
            host::importPanel(file, *m_plugins, options);
        } catch (const planning::Cancelled&) {
            panelStopped = true;
        }
        QVERIFY(panelStopped);
        QVERIFY(panelLog.fractions.empty() || panelLog.fractions.back() < 1.0);
    }

    void importPanelSendsMeshesToCoreIo() {
        const QString file = path(QStringLiteral("tetra.stl"));
        QVERIFY(writeText(file, "solid tetra\n"
                                "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0.1 0\n"
                                "vertex 0.1 0 0\nendloop\nendfacet\n"
                                "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\n"
                                "vertex 0 0 0.1\nendloop\nendfacet\n"
                                "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 0.1\n"
                                "vertex 0 0.1 0\nendloop\nendfacet\n"
                                "facet normal 0 0 0\nouter loop\nvertex 0.1 0 0\nvertex 0 0.1 0\n"
                                "vertex 0 0 0.1\nendloop\nendfacet\n"
                                "endsolid tetra\n"));
        host::PanelImportOptions options;
        options.units = io::LengthUnit::Metre;
        const host::PanelImportResult result =
            host::importPanel(file, *m_plugins, options);
        QVERIFY(result.format.startsWith(QLatin1String("stl")));
        QVERIFY(!result.unitsFromFile);
        QCOMPARE(result.mesh.triangleCount(), std::size_t(4));
        QCOMPARE(result.mesh.vertexCount(), std::size_t(4)); // STL corners welded
        QVERIFY(isClosedAndOriented(result.mesh));
        QVERIFY(std::abs(signedVolume(result.mesh) - 100.0 * 100.0 * 100.0 / 6.0) < 1e-6);
        QVERIFY(geometry::boundingBox(result.mesh).max.isApprox(Vec3(100, 100, 100)));

        options.importerParameters = {{QStringLiteral("linear_deflection"), 1.0}};
        const host::PanelImportResult warned =
            host::importPanel(file, *m_plugins, options);
        QCOMPARE(warned.warnings.size(), 1);
        QVERIFY(warned.warnings[0].contains(QLatin1String("linear_deflection")));
    }

    void importPanelWithoutThePlugin() {
        const QString file = path(QStringLiteral("no-plugin.step"));
        QVERIFY(fixtures::writeStep(fixtures::sphericalPatch(kRadius), file));
        host::PluginManager empty({path(QStringLiteral("no-plugins-here"))});
        empty.discover();
        QCOMPARE(errorOf([&] { host::importPanel(file, empty); }),
                 file + QStringLiteral(": reading .step files needs the 'step' importer plugin, "
                                       "but it was not found"));
    }
};

QTEST_GUILESS_MAIN(TestStepImporter)
#include "test_step_importer.moc"
