// The .cppproj file: round trip, unknown fields of a newer minor version kept, a newer major
// version refused, and a corpus of damaged files — each a clear InputError naming the file and
// the field, never a crash, and the document left as it was.
#include "document/json_reader.h"
#include "document/mesh_codec.h"
#include "document_test_support.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <functional>
#include <limits>

using namespace geocover;
using namespace geocover::document;

namespace {

using Path = QVariantList; // keys (QString) and array indices (int)

QJsonValue edit(QJsonValue node, const Path& path, int depth,
                const std::function<QJsonValue(QJsonValue)>& change) {
    if (depth == path.size())
        return change(node);
    const QVariant& key = path[depth];
    if (key.typeId() == QMetaType::Int) {
        QJsonArray a = node.toArray();
        a[key.toInt()] = edit(a[key.toInt()], path, depth + 1, change);
        return a;
    }
    QJsonObject o = node.toObject();
    o[key.toString()] = edit(o[key.toString()], path, depth + 1, change);
    return o;
}

QJsonObject setAt(const QJsonObject& root, const Path& path, const QJsonValue& value) {
    return edit(root, path, 0, [&](QJsonValue) { return value; }).toObject();
}

QJsonObject removeAt(const QJsonObject& root, const Path& path) {
    Path parent = path;
    const QString key = parent.takeLast().toString();
    return edit(root, parent, 0,
                [&](QJsonValue v) {
                    QJsonObject o = v.toObject();
                    o.remove(key);
                    return QJsonValue(o);
                })
        .toObject();
}

QJsonValue get(const QJsonValue& root, const Path& path) {
    QJsonValue v = root;
    for (const QVariant& key : path)
        v = key.typeId() == QMetaType::Int ? v.toArray().at(key.toInt())
                                           : v.toObject().value(key.toString());
    return v;
}

QByteArray bytes(const QJsonObject& o) {
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

void writeFile(const QString& path, const QByteArray& data) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(data);
}

QByteArray readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The panel mesh with one thing broken, re-encoded as a valid stream.
QJsonObject withMesh(const QJsonObject& root, const Document& d,
                     const std::function<void(geometry::TriangleMesh&)>& breakIt) {
    geometry::TriangleMesh mesh = d.panelMesh()->mesh();
    breakIt(mesh);
    return setAt(root, {"panel", "mesh"}, encodeMesh(mesh));
}

} // namespace

class TestDocumentFile : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void roundTripIsByteIdentical();
    void emptyDocumentRoundTrips();
    void unknownFieldsOfNewerMinorAreKept();
    void newerMajorIsRefused();
    void damagedFiles_data();
    void damagedFiles();
    void randomByteDamageNeverCrashes();
    void meshIsEmbeddedCompactly();
    void saveFailureKeepsOldFile();

private:
    test::TestCriteria m_criteria;
    QTemporaryDir m_dir;
    QString m_good;
    QJsonObject m_json;
    QByteArray m_canonical;
    std::unique_ptr<Document> m_doc;
};

void TestDocumentFile::initTestCase() {
    m_doc = std::make_unique<Document>(&m_criteria);
    test::makeRichDocument(*m_doc);
    m_good = m_dir.filePath("good.cppproj");
    m_doc->save(m_good);
    m_json = QJsonDocument::fromJson(readFile(m_good)).object();
    m_canonical = test::canonical(*m_doc);
    QVERIFY(!m_json.isEmpty());
}

void TestDocumentFile::roundTripIsByteIdentical() {
    Document loaded(&m_criteria);
    loaded.load(m_good);
    QCOMPARE(test::canonical(loaded), m_canonical);
    QCOMPARE(loaded.filePath(), QFileInfo(m_good).absoluteFilePath());
    const QString again = m_dir.filePath("again.cppproj");
    loaded.save(again);
    QCOMPARE(readFile(again), readFile(m_good));
    // The loaded start points and nodes are usable: planning works from the loaded document.
    const SessionId s = loaded.sessions().front().id;
    QVERIFY(loaded.requestPreview(s));
    QVERIFY(loaded.waitForPreview());
    QCOMPARE(loaded.preview(s).state, PreviewState::Ready);
    QCOMPARE(loaded.sets().front().nodeCount(), m_doc->sets().front().nodeCount());
}

void TestDocumentFile::emptyDocumentRoundTrips() {
    Document empty(&m_criteria);
    const QString path = m_dir.filePath("empty.cppproj");
    empty.save(path);
    Document loaded(&m_criteria);
    loaded.load(path);
    QVERIFY(!loaded.hasPanel());
    QCOMPARE(test::canonical(loaded), test::canonical(empty));
}

void TestDocumentFile::unknownFieldsOfNewerMinorAreKept() {
    QJsonObject j = setAt(m_json, {"version", "minor"}, 7);
    j = setAt(j, {"future_root"}, QJsonObject{{"a", 1}});
    j = setAt(j, {"panel", "future_panel"}, "x");
    j = setAt(j, {"panel", "source", "future_source"}, true);
    j = setAt(j, {"camera", "future_lens"}, 2.5);
    j = setAt(j, {"sessions", 0, "future_session"}, "s");
    j = setAt(j, {"sessions", 0, "start", "future_start"}, 3);
    j = setAt(j, {"sets", 0, "future_set"}, QJsonArray{1, 2});
    j = setAt(j, {"sets", 0, "origin", "future_origin"}, "o");
    j = setAt(j, {"sets", 0, "nodes", 3, "future_node"}, 0.25);
    j = setAt(j, {"sets", 0, "nodes", 3, "viewpoint", "future_vp"}, "v");
    j = setAt(j, {"travel", "future_travel"}, 1);
    const QString path = m_dir.filePath("future-minor.cppproj");
    writeFile(path, bytes(j));
    Document d(&m_criteria);
    d.load(path);
    d.renameSet(d.sets().front().id, "edited"); // editing an entity keeps its unknown fields
    const QString out = m_dir.filePath("future-minor-out.cppproj");
    d.save(out);
    const QJsonObject w = QJsonDocument::fromJson(readFile(out)).object();
    QCOMPARE(w["future_root"].toObject()["a"].toInt(), 1);
    QCOMPARE(get(w, {"panel", "future_panel"}).toString(), QString("x"));
    QCOMPARE(get(w, {"panel", "source", "future_source"}).toBool(), true);
    QCOMPARE(get(w, {"camera", "future_lens"}).toDouble(), 2.5);
    QCOMPARE(get(w, {"sessions", 0, "future_session"}).toString(), QString("s"));
    QCOMPARE(get(w, {"sessions", 0, "start", "future_start"}).toInt(), 3);
    QCOMPARE(get(w, {"sets", 0, "future_set"}).toArray().size(), 2);
    QCOMPARE(get(w, {"sets", 0, "name"}).toString(), QString("edited"));
    QCOMPARE(get(w, {"sets", 0, "origin", "future_origin"}).toString(), QString("o"));
    QCOMPARE(get(w, {"sets", 0, "nodes", 3, "future_node"}).toDouble(), 0.25);
    QCOMPARE(get(w, {"sets", 0, "nodes", 3, "viewpoint", "future_vp"}).toString(), QString("v"));
    QCOMPARE(get(w, {"sets", 0, "nodes", 2}).toObject().contains("future_node"), false);
    QCOMPARE(get(w, {"travel", "future_travel"}).toInt(), 1);
    // Undoing the edit keeps them too.
    d.undoStack()->undo();
    QCOMPARE(get(d.toJson(), {"sets", 0, "future_set"}).toArray().size(), 2);
}

void TestDocumentFile::newerMajorIsRefused() {
    const QString path = m_dir.filePath("future-major.cppproj");
    writeFile(path, bytes(setAt(m_json, {"version"}, QJsonObject{{"major", 2}, {"minor", 0}})));
    Document d(&m_criteria);
    try {
        d.load(path);
        QFAIL("a newer major version was accepted");
    } catch (const InputError& e) {
        const QString message = QString::fromStdString(e.what());
        QVERIFY2(message.startsWith(path), qPrintable(message));
        QVERIFY2(message.contains("version") && message.contains("newer") &&
                     message.contains("2.0"),
                 qPrintable(message));
    }
}

void TestDocumentFile::damagedFiles_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("expected"); // part of the message: the field and the reason

    const QByteArray good = bytes(m_json);
    const Document& d = *m_doc;
    auto row = [](const char* name, const QByteArray& content, const QString& expected) {
        QTest::newRow(name) << content << expected;
    };
    row("empty file", QByteArray(), "not valid JSON");
    row("truncated", good.left(good.size() / 2), "not valid JSON");
    row("truncated early", good.left(40), "not valid JSON");
    static constexpr char kPng[] = "\x89PNG\r\n\x1a\n\0\0binary"; // 16 bytes, zeros inside
    row("garbage", QByteArray(kPng, sizeof kPng - 1), "not valid JSON");
    row("array at the top", "[1, 2, 3]", "expected a JSON object");
    row("not a project", bytes(setAt(m_json, {"format"}, "geocover-plan")),
        "format: not a GeoCover project");
    row("version missing", bytes(removeAt(m_json, {"version"})), "version: missing");
    row("version wrong type", bytes(setAt(m_json, {"version", "major"}, "1")),
        "version.major: expected a number, found a string");
    row("version zero", bytes(setAt(m_json, {"version", "major"}, 0)), "version.major: unknown");
    row("camera missing", bytes(removeAt(m_json, {"camera"})), "camera: missing");
    row("camera d0 negative", bytes(setAt(m_json, {"camera", "d0_mm"}, -5)), "camera.d0_mm");
    row("camera width fraction", bytes(setAt(m_json, {"camera", "width_px"}, 12.5)),
        "camera.width_px: expected a whole number");
    row("camera wrong type", bytes(setAt(m_json, {"camera"}, "big")), "camera: expected an object");
    row("panel missing", bytes(removeAt(m_json, {"panel"})), "panel: missing");
    row("mesh bad base64", bytes(setAt(m_json, {"panel", "mesh", "positions"}, "@@@not base64")),
        "panel.mesh.positions: not valid base64");
    row("mesh base64 of junk", bytes(setAt(m_json, {"panel", "mesh", "indices"}, "AAAA")),
        "panel.mesh.indices: compressed data is truncated");
    const int vertices = get(m_json, {"panel", "mesh", "vertices"}).toInt();
    row("mesh vertex count wrong",
        bytes(setAt(m_json, {"panel", "mesh", "vertices"}, vertices + 1)),
        "panel.mesh.positions: holds");
    row("mesh triangle count wrong",
        bytes(setAt(m_json, {"panel", "mesh", "triangles"},
                    get(m_json, {"panel", "mesh", "triangles"}).toInt() - 1)),
        "panel.mesh.indices: holds");
    row("mesh count huge", bytes(setAt(m_json, {"panel", "mesh", "vertices"}, 1e12)),
        "panel.mesh.vertices: expected a whole number");
    row("mesh encoding unknown", bytes(setAt(m_json, {"panel", "mesh", "encoding"}, "f32")),
        "panel.mesh.encoding: unknown mesh encoding");
    {
        // Keep the 4-byte size header, damage the zlib stream behind it.
        QByteArray packed = QByteArray::fromBase64(
            get(m_json, {"panel", "mesh", "positions"}).toString().toLatin1());
        for (qsizetype k = 10; k < packed.size(); k += 7)
            packed[k] = char(packed[k] ^ 0x5a);
        row("mesh zlib damaged",
            bytes(setAt(m_json, {"panel", "mesh", "positions"},
                        QString::fromLatin1(packed.toBase64()))),
            "panel.mesh.positions: compressed data is damaged");
    }
    row("mesh index out of range",
        bytes(withMesh(m_json, d,
                       [](geometry::TriangleMesh& m) {
                           m.triangles[5][1] = static_cast<int>(m.positions.size()) + 3;
                       })),
        "panel.mesh.indices: triangle 5 uses vertex");
    row("mesh negative index",
        bytes(withMesh(m_json, d, [](geometry::TriangleMesh& m) { m.triangles[0][0] = -1; })),
        "panel.mesh.indices: triangle 0 uses vertex -1");
    row("mesh repeated index",
        bytes(withMesh(m_json, d,
                       [](geometry::TriangleMesh& m) { m.triangles[2][1] = m.triangles[2][0]; })),
        "panel.mesh.indices: triangle 2 repeats a vertex");
    row("mesh NaN",
        bytes(withMesh(m_json, d,
                       [](geometry::TriangleMesh& m) {
                           m.positions[7].y() = std::numeric_limits<double>::quiet_NaN();
                       })),
        "panel.mesh.positions: vertex 7 has a coordinate that is not finite");
    row("placement not rigid", bytes(setAt(m_json, {"panel", "placement", 0}, 2.0)),
        "panel.placement: not a valid placement: not a rigid transform");
    row("placement short", bytes(setAt(m_json, {"panel", "placement"}, QJsonArray{1, 0, 0})),
        "panel.placement: expected 16 numbers");
    row("placement NaN as null", bytes(setAt(m_json, {"panel", "placement", 3}, QJsonValue())),
        "panel.placement[3]: expected a number, found null");
    row("outer side", bytes(setAt(m_json, {"panel", "outer_side"}, "sideways")),
        "panel.outer_side");
    row("units", bytes(setAt(m_json, {"panel", "units"}, "furlong")),
        "panel.units: unknown unit 'furlong'");
    row("source hash", bytes(setAt(m_json, {"panel", "source", "sha256"}, "xyz")),
        "panel.source.sha256");
    row("start face out of range", bytes(setAt(m_json, {"sessions", 0, "start", "face"}, 999999)),
        "sessions[0].start.face");
    row("start barycentric", bytes(setAt(m_json, {"sessions", 0, "start", "u"}, 1.5)),
        "sessions[0].start.u");
    row("start moved", bytes(setAt(m_json, {"sessions", 0, "start", "position", 0}, 123456.0)),
        "sessions[0].start.position: does not lie");
    row("session pf zero", bytes(setAt(m_json, {"sessions", 1, "pf"}, 0)), "sessions[1].pf");
    row("session id twice",
        bytes(setAt(m_json, {"sessions", 1, "id"}, get(m_json, {"sessions", 0, "id"}))),
        "sessions[1].id: id");
    row("session unknown criterion",
        bytes(setAt(m_json, {"sessions", 0, "criterion", "id"}, "nope")),
        "sessions[0].criterion.id: unknown criterion 'nope'");
    row("session bad parameter",
        bytes(setAt(m_json, {"sessions", 0, "criterion", "parameters", "rmin"}, "abc")),
        "sessions[0].criterion.parameters:");
    row("session unknown parameter",
        bytes(setAt(m_json, {"sessions", 0, "criterion", "parameters", "bogus"}, 1)),
        "sessions[0].criterion.parameters:");
    {
        QByteArray text = good;
        const QByteArray needle = "\"angle_deg\": 0";
        QVERIFY(text.contains(needle));
        text.replace(text.indexOf(needle), needle.size(), "\"angle_deg\": 1e999");
        row("number overflow", text, "not valid JSON"); // Qt's parser refuses 1e999 itself
    }
    row("node normal not unit",
        bytes(setAt(m_json, {"sets", 0, "nodes", 2, "normal"}, QJsonArray{0, 0, 2})),
        "sets[0].nodes[2].normal: expected a unit vector");
    row("node position wrong type",
        bytes(setAt(m_json, {"sets", 0, "nodes", 1, "position", 0}, "a")),
        "sets[0].nodes[1].position[0]: expected a number, found a string");
    row("node position two values",
        bytes(setAt(m_json, {"sets", 0, "nodes", 1, "position"}, QJsonArray{1, 2})),
        "sets[0].nodes[1].position: expected [x, y, z]");
    row("node index fraction", bytes(setAt(m_json, {"sets", 0, "nodes", 0, "i"}, 0.5)),
        "sets[0].nodes[0].i: expected a whole number");
    row("node twice",
        bytes(setAt(m_json, {"sets", 0, "nodes", 1}, get(m_json, {"sets", 0, "nodes", 0}))),
        "sets[0].nodes[1]: a second node at grid position");
    row("node viewpoint axis",
        bytes(setAt(m_json, {"sets", 1, "nodes", 0, "viewpoint", "axis"}, QJsonArray{0, 0, 0})),
        "sets[1].nodes[0].viewpoint.axis: expected a unit vector");
    row("nodes missing", bytes(removeAt(m_json, {"sets", 0, "nodes"})), "sets[0].nodes: missing");
    row("set colour", bytes(setAt(m_json, {"sets", 0, "colour"}, "blue-ish")), "sets[0].colour");
    row("set visible", bytes(setAt(m_json, {"sets", 0, "visible"}, "yes")),
        "sets[0].visible: expected true or false, found a string");
    row("set stats", bytes(setAt(m_json, {"sets", 0, "stats", "nodes"}, -3)),
        "sets[0].stats.nodes");
    row("sets wrong type", bytes(setAt(m_json, {"sets"}, QJsonObject{})),
        "sets: expected an array");
    row("travel missing", bytes(removeAt(m_json, {"travel"})), "travel: missing");
    row("export parameters", bytes(setAt(m_json, {"export", "parameters"}, 5)),
        "export.parameters: expected an object");
}

void TestDocumentFile::damagedFiles() {
    QFETCH(QByteArray, content);
    QFETCH(QString, expected);
    const QString path = m_dir.filePath(QString("damaged-%1.cppproj").arg(QTest::currentDataTag()));
    writeFile(path, content);
    Document d(&m_criteria);
    d.load(m_good);
    d.renameSet(d.sets().front().id, "unsaved edit");
    const QByteArray before = test::canonical(d);
    try {
        d.load(path);
        QFAIL("the damaged file was accepted");
    } catch (const InputError& e) {
        const QString message = QString::fromStdString(e.what());
        QVERIFY2(message.startsWith(path + ": "), qPrintable(message));
        QVERIFY2(message.contains(expected), qPrintable(message));
        QVERIFY2(!message.contains('\n'), qPrintable(message));
    }
    // Untouched: the same data, file, undo history.
    QCOMPARE(test::canonical(d), before);
    QCOMPARE(d.filePath(), QFileInfo(m_good).absoluteFilePath());
    QCOMPARE(d.undoStack()->count(), 1);
    QVERIFY(d.isModified());
}

void TestDocumentFile::randomByteDamageNeverCrashes() {
    const QByteArray good = readFile(m_good);
    QRandomGenerator rng(42);
    int refused = 0;
    for (int k = 0; k < 300; ++k) {
        QByteArray damaged = good;
        const int changes = 1 + int(rng.bounded(4));
        for (int c = 0; c < changes; ++c)
            damaged[int(rng.bounded(int(damaged.size())))] = char(rng.bounded(256));
        if (k % 3 == 0)
            damaged.truncate(int(rng.bounded(int(damaged.size()))));
        try {
            projectFromBytes(damaged, "fuzz", &m_criteria);
        } catch (const InputError& e) {
            QVERIFY(QString::fromStdString(e.what()).startsWith("fuzz: "));
            ++refused;
        }
    }
    QVERIFY(refused > 100); // most damage is noticed; what is not is harmless (e.g. in a name)
}

void TestDocumentFile::meshIsEmbeddedCompactly() {
    const QJsonObject mesh = get(m_json, {"panel", "mesh"}).toObject();
    const auto& panel = *m_doc->panelMesh();
    QCOMPARE(mesh["vertices"].toInt(), int(panel.vertexCount()));
    QCOMPARE(mesh["triangles"].toInt(), int(panel.faceCount()));
    // Raw data is 24 bytes a vertex and 12 a triangle; compressed and base64 it is smaller.
    const qsizetype raw = 24 * qsizetype(panel.vertexCount()) + 12 * qsizetype(panel.faceCount());
    const qsizetype stored =
        mesh["positions"].toString().size() + mesh["indices"].toString().size();
    QVERIFY2(stored < raw, qPrintable(QString("%1 >= %2").arg(stored).arg(raw)));
    // Bit-exact: the decoded mesh equals the original.
    const geometry::TriangleMesh decoded = decodeMesh(JsonField(mesh, "m"));
    QCOMPARE(meshDigest(decoded), meshDigest(panel.mesh()));
    QCOMPARE(decoded.positions[17].x(), panel.mesh().positions[17].x());
}

void TestDocumentFile::saveFailureKeepsOldFile() {
    const QString path = m_dir.filePath("keep.cppproj");
    m_doc->save(path);
    const QByteArray old = readFile(path);
    Document d(&m_criteria);
    QVERIFY_THROWS_EXCEPTION(InputError, d.save(m_dir.filePath("no/such/dir/x.cppproj")));
    QVERIFY_THROWS_EXCEPTION(InputError, d.save()); // untitled, no name
    QCOMPARE(readFile(path), old);
}

QTEST_GUILESS_MAIN(TestDocumentFile)
#include "test_document_file.moc"
