// The inspection zone in the Document and the .cppproj: the default follows the panel and the
// inspected side, edits are undo steps, a zone equal to the default stays the default, bad zones
// are refused before anything changes, format 1.1 saves the zone and 1.0 files still open.
#include "document_test_support.h"
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "samples/samples.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <initializer_list>
#include <numeric>

using namespace geocover;
using namespace geocover::document;

namespace {

std::size_t zoneFaces(const planning::FaceMask& zone) {
    return static_cast<std::size_t>(std::count(zone.begin(), zone.end(), std::uint8_t{1}));
}

std::shared_ptr<const geometry::PanelMesh> thinSolidPlate() {
    samples::SampleOptions options;
    options.density = 0.1;
    options.thickness = 5.0;
    geometry::TriangleMesh mesh = samples::makeSample("flat-plate", options);
    geometry::cleanupMesh(mesh);
    return std::make_shared<const geometry::PanelMesh>(std::move(mesh));
}

/// Every face whose centroid has x < 0: half the flat plate (centred on the origin).
planning::FaceMask leftHalf(const geometry::PanelMesh& mesh) {
    planning::FaceMask zone(mesh.faceCount(), 0);
    const geometry::TriangleMesh& m = mesh.mesh();
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto& t = m.triangles[f];
        const double x = (m.positions[t[0]].x() + m.positions[t[1]].x() + m.positions[t[2]].x());
        zone[f] = x < 0.0 ? 1 : 0;
    }
    return zone;
}

QJsonObject readJson(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).object();
}

/// An array of the given arrays. Not QJsonArray{QJsonArray{...}}: with one element, compilers
/// differ on whether that is a copy of the inner array (CWG 1467) or an array holding it.
QJsonValue ranges(std::initializer_list<QJsonArray> items) {
    QJsonArray outer;
    for (const QJsonArray& item : items)
        outer.append(item);
    return outer;
}

void writeJson(const QString& path, const QJsonObject& json) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(QJsonDocument(json).toJson());
}

} // namespace

class TestDocumentZone : public QObject {
    Q_OBJECT
private slots:
    void noPanelNoZone();
    void defaultZoneOfASheetIsEveryFace();
    void defaultZoneOfAThinSolidIsOneSkinAndFollowsTheSide();
    void editIsOneUndoStep();
    void zoneEqualToTheDefaultStaysTheDefault();
    void badZonesAreRefused();
    void importStartsFromTheDefaultAndUndoBringsTheZoneBack();
    void savedZoneRoundTrips();
    void version10FileOpensWithTheDefaultZone();
    void damagedZoneIsOneClearMessage_data();
    void damagedZoneIsOneClearMessage();
};

void TestDocumentZone::noPanelNoZone() {
    Document d;
    QVERIFY(d.inspectionZone().empty());
    QVERIFY_THROWS_EXCEPTION(InputError, d.setInspectionZone(planning::FaceMask{1}));
    QCOMPARE(d.undoStack()->count(), 0);
}

void TestDocumentZone::defaultZoneOfASheetIsEveryFace() {
    Document d;
    const auto mesh = test::samplePanel("flat-plate", 0.1);
    d.importPanel(mesh, "/x/plate.stl", "mm", {});
    QCOMPARE(d.inspectionZone().size(), mesh->faceCount());
    QCOMPARE(zoneFaces(d.inspectionZone()), mesh->faceCount());
    QVERIFY(!d.hasCustomZone());
}

void TestDocumentZone::defaultZoneOfAThinSolidIsOneSkinAndFollowsTheSide() {
    Document d;
    const auto mesh = thinSolidPlate();
    d.importPanel(mesh, "/x/solid.stl", "mm", {});
    const planning::FaceMask up = d.inspectionZone();
    // The sheet's faces come first in a sample solid; the upper skin is that sheet.
    const std::size_t skin = zoneFaces(up);
    QVERIFY2(skin > mesh->faceCount() / 3 && skin < mesh->faceCount() / 2 + 1,
             qPrintable(QString("%1 of %2 faces").arg(skin).arg(mesh->faceCount())));
    QSignalSpy changed(&d, &Document::zoneChanged);
    d.setOuterSideFlipped(true);
    QCOMPARE(changed.count(), 1);
    const planning::FaceMask down = d.inspectionZone();
    QCOMPARE(zoneFaces(down), skin);
    for (std::size_t f = 0; f < up.size(); ++f)
        QVERIFY(!(up[f] && down[f])); // the two skins share no face
}

void TestDocumentZone::editIsOneUndoStep() {
    Document d;
    const auto mesh = test::samplePanel("flat-plate", 0.1);
    d.importPanel(mesh, "/x/plate.stl", "mm", {});
    const int steps = d.undoStack()->count();
    QSignalSpy changed(&d, &Document::zoneChanged);
    const planning::FaceMask half = leftHalf(*mesh);
    d.setInspectionZone(half);
    QCOMPARE(d.undoStack()->count(), steps + 1);
    QCOMPARE(changed.count(), 1);
    QVERIFY(d.hasCustomZone());
    QVERIFY(d.inspectionZone() == half);
    QVERIFY(d.isModified());
    d.setInspectionZone(half); // the same zone: no step
    QCOMPARE(d.undoStack()->count(), steps + 1);
    d.undoStack()->undo();
    QVERIFY(!d.hasCustomZone());
    QCOMPARE(zoneFaces(d.inspectionZone()), mesh->faceCount());
    d.undoStack()->redo();
    QVERIFY(d.inspectionZone() == half);
    d.resetInspectionZone();
    QVERIFY(!d.hasCustomZone());
    QCOMPARE(d.undoStack()->undoText(), QStringLiteral("Reset inspection zone"));
    QCOMPARE(changed.count(), 4);
}

void TestDocumentZone::zoneEqualToTheDefaultStaysTheDefault() {
    Document d;
    const auto mesh = thinSolidPlate();
    d.importPanel(mesh, "/x/solid.stl", "mm", {});
    planning::FaceMask zone = d.inspectionZone();
    zone[0] = zone[0] ? 0 : 1;
    d.setInspectionZone(zone);
    QVERIFY(d.hasCustomZone());
    zone[0] = zone[0] ? 0 : 1; // painted back: the default again
    d.setInspectionZone(zone);
    QVERIFY(!d.hasCustomZone());
    d.setOuterSideFlipped(true); // and so it follows the side
    QVERIFY(d.inspectionZone() != zone);
}

void TestDocumentZone::badZonesAreRefused() {
    Document d;
    const auto mesh = test::samplePanel("flat-plate", 0.1);
    d.importPanel(mesh, "/x/plate.stl", "mm", {});
    const int steps = d.undoStack()->count();
    QVERIFY_THROWS_EXCEPTION(InputError,
                             d.setInspectionZone(planning::FaceMask(mesh->faceCount() - 1, 1)));
    QVERIFY_THROWS_EXCEPTION(InputError,
                             d.setInspectionZone(planning::FaceMask(mesh->faceCount(), 0)));
    QCOMPARE(d.undoStack()->count(), steps);
    QVERIFY(!d.hasCustomZone());
}

void TestDocumentZone::importStartsFromTheDefaultAndUndoBringsTheZoneBack() {
    Document d;
    const auto mesh = test::samplePanel("flat-plate", 0.1);
    d.importPanel(mesh, "/x/plate.stl", "mm", {});
    const planning::FaceMask half = leftHalf(*mesh);
    d.setInspectionZone(half);
    const auto other = test::samplePanel("flat-plate", 0.2);
    d.reimportPanel(other, "/x/plate.stl", "mm", {});
    QVERIFY(!d.hasCustomZone());
    QCOMPARE(d.inspectionZone().size(), other->faceCount());
    d.undoStack()->undo();
    QVERIFY(d.inspectionZone() == half);
}

void TestDocumentZone::savedZoneRoundTrips() {
    QTemporaryDir dir;
    const QString path = dir.filePath("zone.cppproj");
    Document d;
    const auto mesh = test::samplePanel("flat-plate", 0.1);
    d.importPanel(mesh, "/x/plate.stl", "mm", {});
    const planning::FaceMask half = leftHalf(*mesh);
    d.setInspectionZone(half);
    d.save(path);
    const QJsonObject json = readJson(path);
    QVERIFY(json["version"]["minor"].toInt() >= 1); // 1.1 brought the zone
    const QJsonArray ranges = json["panel"]["zone"].toArray();
    QVERIFY(!ranges.isEmpty());
    std::size_t inRanges = 0;
    for (const QJsonValue& r : ranges)
        inRanges += static_cast<std::size_t>(r[1].toInt() - r[0].toInt());
    QCOMPARE(inRanges, zoneFaces(half));

    Document loaded;
    loaded.load(path);
    QVERIFY(loaded.hasCustomZone());
    QVERIFY(loaded.inspectionZone() == half);
    QCOMPARE(test::canonical(loaded), test::canonical(d));

    // The default zone writes no "zone": a file without an edit looks as before.
    d.resetInspectionZone();
    d.save(path);
    QVERIFY(!readJson(path)["panel"].toObject().contains("zone"));
}

void TestDocumentZone::version10FileOpensWithTheDefaultZone() {
    QTemporaryDir dir;
    const QString path = dir.filePath("old.cppproj");
    Document d;
    d.importPanel(thinSolidPlate(), "/x/solid.stl", "mm", {});
    d.save(path);
    QJsonObject json = readJson(path);
    json["version"] = QJsonObject{{"major", 1}, {"minor", 0}};
    writeJson(path, json);
    Document loaded;
    loaded.load(path);
    QVERIFY(!loaded.hasCustomZone());
    QVERIFY(loaded.inspectionZone() == d.inspectionZone());
}

void TestDocumentZone::damagedZoneIsOneClearMessage_data() {
    QTest::addColumn<QJsonValue>("zone");
    QTest::addColumn<QString>("expected");
    QTest::newRow("not an array") << QJsonValue("left half") << "panel.zone";
    QTest::newRow("empty") << QJsonValue(QJsonArray{}) << "holds no face";
    QTest::newRow("not a pair") << ranges({QJsonArray{0, 4, 8}}) << "[begin, end)";
    QTest::newRow("beyond the panel")
        << ranges({QJsonArray{0, 1000000}}) << "beyond the panel";
    QTest::newRow("out of order") << ranges({QJsonArray{10, 20}, QJsonArray{0, 5}})
                                  << "out of order";
    QTest::newRow("negative") << ranges({QJsonArray{-3, 5}}) << "panel.zone[0][0]";
}

void TestDocumentZone::damagedZoneIsOneClearMessage() {
    QFETCH(QJsonValue, zone);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString path = dir.filePath("damaged.cppproj");
    Document d;
    d.importPanel(test::samplePanel("flat-plate", 0.1), "/x/plate.stl", "mm", {});
    d.save(path);
    QJsonObject json = readJson(path);
    QJsonObject panel = json["panel"].toObject();
    panel["zone"] = zone;
    json["panel"] = panel;
    writeJson(path, json);
    Document loaded;
    try {
        loaded.load(path);
        QFAIL("a damaged zone was accepted");
    } catch (const InputError& e) {
        const QString message = QString::fromStdString(e.what());
        QVERIFY2(message.contains(path) && message.contains(expected), qPrintable(message));
    }
    QVERIFY(!loaded.hasPanel());
}

QTEST_GUILESS_MAIN(TestDocumentZone)
#include "test_document_zone.moc"
