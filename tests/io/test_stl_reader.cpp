// GeoCover's own STL reader: binary/ASCII detection, the dialects real exporters write, and one
// clear error for each kind of broken file.

#include "io/stl_reader.h"
#include "io_test_util.h"

#include <QTest>
#include <cmath>
#include <cstring>
#include <limits>

using geocover::geometry::TriangleMesh;
using namespace iotest;

namespace {

TriangleMesh readBytes(const std::string& bytes, std::vector<std::string>* warnings = nullptr,
                       std::string* format = nullptr) {
    return geocover::io::readStl(std::span<const char>(bytes.data(), bytes.size()), "mem.stl",
                                 warnings, format);
}

QString errorOfBytes(const std::string& bytes) {
    return inputErrorOf([&] { readBytes(bytes); });
}

std::string replaceAll(std::string text, std::string_view from, std::string_view to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

/// Replaces coordinate c (0..8) of facet f in a binary STL built by binaryStl().
void setBinaryCoordinate(std::string& bytes, std::size_t f, std::size_t c, float value) {
    std::memcpy(bytes.data() + 84 + 50 * f + 12 + 4 * c, &value, 4);
}

void verifyUnitCube(const TriangleMesh& mesh) {
    QCOMPARE(mesh.triangleCount(), std::size_t{12});
    QCOMPARE(mesh.vertexCount(), std::size_t{8}); // exact duplicates share a vertex
    QCOMPARE(geocover::geometry::totalArea(mesh), 6.0);
    QCOMPARE(signedVolume(mesh), 1.0); // winding kept: outward
    const auto box = geocover::geometry::boundingBox(mesh);
    QCOMPARE(box.min, geocover::geometry::Vec3(0, 0, 0));
    QCOMPARE(box.max, geocover::geometry::Vec3(1, 1, 1));
}

} // namespace

class TestStlReader : public QObject {
    Q_OBJECT

private slots:
    void binaryCube();
    void asciiCube();
    void binaryHeaderStartingWithSolid();
    void asciiDialects_data();
    void asciiDialects();
    void multipleSolids();
    void polygonFacetIsFanned();
    void trailingBytesWarn();
    void declaredCountTooLarge();
    void truncatedBinary();
    void emptyAndTinyFiles_data();
    void emptyAndTinyFiles();
    void garbageBytes();
    void asciiErrorsNameTheLine_data();
    void asciiErrorsNameTheLine();
    void nonFiniteBinaryNamesTriangle();
    void nonFiniteAsciiNamesTriangleAndLine();
    void missingEndsolidAndTrailingText();
    void flippedNormalsWarn();
    void weldsOnlyExactlyEqualPositions();
    void binaryWeldNumbersCornersByFirstUse();
    void largeFilesCrossBlockBoundaries();
    void fileErrors();
    void realMeshes();
};

void TestStlReader::binaryCube() {
    std::vector<std::string> warnings;
    std::string format;
    verifyUnitCube(readBytes(binaryStl(cubeFacets()), &warnings, &format));
    QCOMPARE(format, std::string("stl-binary"));
    QVERIFY(warnings.empty());
}

void TestStlReader::asciiCube() {
    std::vector<std::string> warnings;
    std::string format;
    verifyUnitCube(readBytes(asciiStl(cubeFacets()), &warnings, &format));
    QCOMPARE(format, std::string("stl-ascii"));
    QVERIFY(warnings.empty());
}

void TestStlReader::binaryHeaderStartingWithSolid() {
    // SolidWorks and numpy-stl write binary files whose header begins with "solid".
    std::string format;
    verifyUnitCube(
        readBytes(binaryStl(cubeFacets(), "solid cube exported by a CAD tool"), nullptr, &format));
    QCOMPARE(format, std::string("stl-binary"));
    // ... even with trailing bytes, where the size test alone does not decide.
    std::vector<std::string> warnings;
    verifyUnitCube(readBytes(binaryStl(cubeFacets(), "solid x") + "\n\n", &warnings, &format));
    QCOMPARE(format, std::string("stl-binary"));
    QCOMPARE(warnings.size(), std::size_t{1});
}

void TestStlReader::asciiDialects_data() {
    QTest::addColumn<QString>("text");
    const auto cube = cubeFacets();
    const auto add = [&](const char* tag, const AsciiStyle& style) {
        QTest::newRow(tag) << QString::fromStdString(asciiStl(cube, style));
    };
    add("crlf", {.eol = "\r\n"});
    add("tabs", {.indent = "\t"});
    add("upper case", {.upperCase = true});
    add("no endsolid name", {.endsolidName = false});
    add("bare solid", {.name = ""});
    add("name with spaces", {.name = "my part  v2 (final)"});
    add("no indent, cr only", {.eol = "\r", .indent = ""});
    std::string text = asciiStl(cube);
    QTest::newRow("byte-order mark") << QString::fromStdString("\xEF\xBB\xBF" + text);
    QTest::newRow("leading blank lines") << QString::fromStdString("\n \n" + text);
    QTest::newRow("plus signs") << QString::fromStdString(replaceAll(text, " 0.0", " +0.0"));
    std::string noNormal = text; // "facet" alone on its line, then "outer loop"
    for (std::size_t at = noNormal.find(" normal"); at != std::string::npos;
         at = noNormal.find(" normal", at))
        noNormal.erase(at, noNormal.find('\n', at) - at);
    QTest::newRow("facet without normal") << QString::fromStdString(noNormal);
}

void TestStlReader::asciiDialects() {
    QFETCH(QString, text);
    std::string format;
    std::vector<std::string> warnings;
    verifyUnitCube(readBytes(text.toStdString(), &warnings, &format));
    QCOMPARE(format, std::string("stl-ascii"));
    QVERIFY(warnings.empty());
}

void TestStlReader::multipleSolids() {
    const std::string text = asciiStl(cubeFacets(), {.name = "a"}) +
                             asciiStl(cubeFacets(2.0f, {10, 0, 0}), {.name = "b"});
    const TriangleMesh mesh = readBytes(text);
    QCOMPARE(mesh.triangleCount(), std::size_t{24});
    QCOMPARE(mesh.vertexCount(), std::size_t{16});
    QCOMPARE(geocover::geometry::totalArea(mesh), 6.0 + 24.0);
    QCOMPARE(signedVolume(mesh), 1.0 + 8.0);
}

void TestStlReader::polygonFacetIsFanned() {
    const std::string text = "solid quad\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                             "vertex 2 0 0\nvertex 2 3 0\nvertex 0 3 0\nendloop\nendfacet\n"
                             "endsolid quad\n";
    std::vector<std::string> warnings;
    const TriangleMesh mesh = readBytes(text, &warnings);
    QCOMPARE(mesh.triangleCount(), std::size_t{2});
    QCOMPARE(mesh.vertexCount(), std::size_t{4});
    QCOMPARE(geocover::geometry::totalArea(mesh), 6.0);
    QCOMPARE(geocover::geometry::faceNormal(mesh, 1), geocover::geometry::Vec3(0, 0, 1));
    QCOMPARE(warnings.size(), std::size_t{1});
    IO_VERIFY_MESSAGE(QString::fromStdString(warnings[0]), "1 facets", "split");
}

void TestStlReader::trailingBytesWarn() {
    std::vector<std::string> warnings;
    verifyUnitCube(readBytes(binaryStl(cubeFacets()) + std::string(7, '\x01'), &warnings));
    QCOMPARE(warnings.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(warnings[0]), QStringLiteral("7 trailing bytes ignored"));
}

void TestStlReader::declaredCountTooLarge() {
    const QString message = errorOfBytes(binaryStl(cubeFacets(), "big", 1000000));
    QCOMPARE(message, QStringLiteral("mem.stl: binary STL declares 1000000 triangles but holds "
                                     "only 12 (file truncated?)"));
    // The largest count a header can declare must not be allocated before the size check.
    IO_VERIFY_MESSAGE(errorOfBytes(binaryStl(cubeFacets(), "max", 0xffffffffu)), "mem.stl",
                      "4294967295", "truncated");
}

void TestStlReader::truncatedBinary() {
    const std::string whole = binaryStl(cubeFacets());
    const QString message = errorOfBytes(whole.substr(0, 84 + 50 * 5 + 20));
    IO_VERIFY_MESSAGE(message, "mem.stl", "declares 12", "only 5", "truncated");
    // A header (with a count) and nothing else.
    IO_VERIFY_MESSAGE(errorOfBytes(whole.substr(0, 84)), "mem.stl", "only 0", "truncated");
}

void TestStlReader::emptyAndTinyFiles_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("problem");
    QTest::newRow("0 bytes") << QByteArray() << "empty";
    QTest::newRow("header with count 0") << QByteArray(84, '\0') << "no triangles";
    QTest::newRow("80-byte header only") << QByteArray(80, '\0') << "shorter than the 84-byte";
    QTest::newRow("empty solid") << QByteArray("solid empty\nendsolid empty\n") << "no triangles";
    QTest::newRow("solid alone") << QByteArray("solid") << "no triangles";
    QTest::newRow("text, not solid")
        << QByteArray("hello world, this is no mesh\n") << "does not begin with 'solid'";
    QTest::newRow("whitespace") << QByteArray(" \n\t\r\n") << "does not begin with 'solid'";
}

void TestStlReader::emptyAndTinyFiles() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, problem);
    IO_VERIFY_MESSAGE(errorOfBytes(bytes.toStdString()), "mem.stl: ", problem);
}

void TestStlReader::garbageBytes() {
    // Deterministic noise: no structure at all, then noise behind a plausible count.
    std::string noise(1000, '\0');
    std::uint32_t state = 12345;
    for (char& c : noise) {
        state = state * 1664525u + 1013904223u;
        c = static_cast<char>(state >> 24);
    }
    IO_VERIFY_MESSAGE(errorOfBytes(noise), "mem.stl: ", "binary STL declares", "truncated");
    std::string counted = noise;
    const std::uint32_t count = (1000 - 84) / 50;
    std::memcpy(counted.data() + 80, &count, 4);
    // Noise that happens to have the right size is binary STL; all floats finite would be a
    // (meaningless) mesh, so make one non-finite to be sure of the outcome.
    std::string poisoned = counted.substr(0, 84 + 50 * count);
    setBinaryCoordinate(poisoned, 3, 4, std::numeric_limits<float>::infinity());
    IO_VERIFY_MESSAGE(errorOfBytes(poisoned), "mem.stl: ", "non-finite");
}

void TestStlReader::asciiErrorsNameTheLine_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    const std::string cube = asciiStl(cubeFacets()); // 7 lines a facet after line 1
    // Facet 3 starts on line 16: facet, outer loop, vertex x3 (18..20), endloop (21).
    const auto cutAtLine = [&](int lines) {
        std::size_t at = 0;
        for (int i = 0; i < lines; ++i)
            at = cube.find('\n', at) + 1;
        return cube.substr(0, at);
    };
    QTest::newRow("ends inside a facet")
        << QString::fromStdString(cutAtLine(18))
        << "mem.stl: line 18: unexpected end of file, expected 'vertex'";
    std::string twoVertices = cutAtLine(19) + "    endloop\n";
    QTest::newRow("loop of two vertices") << QString::fromStdString(twoVertices)
                                          << "mem.stl: line 20: expected 'vertex', found 'endloop'";
    QTest::newRow("bad number")
        << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 zero\n"
        << "mem.stl: line 5: expected a number, found 'zero'";
    QTest::newRow("number with junk")
        << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1,5 0 0\n"
        << "mem.stl: line 5: expected a number, found '1,5'";
    QTest::newRow("missing endfacet")
        << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
           "vertex 0 1 0\nendloop\nfacet normal 0 0 1\n"
        << "mem.stl: line 8: expected 'endfacet', found 'facet'";
    QTest::newRow("unknown keyword")
        << "solid x\n  color 1 0 0\n"
        << "mem.stl: line 2: expected 'facet' or 'endsolid', found 'color'";
    // Past the bytes the format is judged by, a control character is just a bad word.
    QTest::newRow("control character in text")
        << QString::fromLatin1(cutAtLine(15) + "  facet\x01 normal 0 0 1\n")
        << "mem.stl: line 16: expected 'facet' or 'endsolid', found 'facet?'";
}

void TestStlReader::asciiErrorsNameTheLine() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    QCOMPARE(errorOfBytes(text.toStdString()), expected);
}

void TestStlReader::nonFiniteBinaryNamesTriangle() {
    std::string bytes = binaryStl(cubeFacets());
    setBinaryCoordinate(bytes, 4, 7, std::numeric_limits<float>::quiet_NaN());
    QCOMPARE(errorOfBytes(bytes),
             QStringLiteral("mem.stl: triangle 5 has a non-finite coordinate"));
    bytes = binaryStl(cubeFacets());
    setBinaryCoordinate(bytes, 11, 0, -std::numeric_limits<float>::infinity());
    QCOMPARE(errorOfBytes(bytes),
             QStringLiteral("mem.stl: triangle 12 has a non-finite coordinate"));
    // A NaN in a stored normal is harmless: normals are not used.
    bytes = binaryStl(cubeFacets());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(bytes.data() + 84, &nan, 4);
    verifyUnitCube(readBytes(bytes));
}

void TestStlReader::nonFiniteAsciiNamesTriangleAndLine() {
    const std::string text = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                             "vertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\n"
                             "vertex 0 0 0\nvertex 1 nan 0\n";
    QCOMPARE(errorOfBytes(text),
             QStringLiteral("mem.stl: line 12: triangle 2 has a non-finite coordinate"));
    QCOMPARE(errorOfBytes("solid x\nfacet normal 0 0 1\nouter loop\nvertex -inf 0 0\n"),
             QStringLiteral("mem.stl: line 4: triangle 1 has a non-finite coordinate"));
    QCOMPARE(errorOfBytes("solid x\nfacet normal 0 0 1\nouter loop\nvertex 1e999 0 0\n"),
             QStringLiteral("mem.stl: line 4: triangle 1 has a non-finite coordinate"));
}

void TestStlReader::missingEndsolidAndTrailingText() {
    std::string text = asciiStl(cubeFacets());
    std::vector<std::string> warnings;
    verifyUnitCube(readBytes(text.substr(0, text.rfind("endsolid")), &warnings));
    QCOMPARE(warnings.size(), std::size_t{1});
    IO_VERIFY_MESSAGE(QString::fromStdString(warnings[0]), "missing 'endsolid'");
    warnings.clear();
    verifyUnitCube(readBytes(text + "exported by some tool\n", &warnings));
    QCOMPARE(warnings.size(), std::size_t{1});
    IO_VERIFY_MESSAGE(QString::fromStdString(warnings[0]), "line 87", "after the last 'endsolid'");
}

void TestStlReader::flippedNormalsWarn() {
    for (const bool ascii : {false, true}) {
        const auto facets = withFlippedNormals(cubeFacets());
        std::vector<std::string> warnings;
        const TriangleMesh mesh =
            readBytes(ascii ? asciiStl(facets) : binaryStl(facets), &warnings);
        verifyUnitCube(mesh); // still wound outward: the vertex order decides
        QCOMPARE(warnings.size(), std::size_t{1});
        IO_VERIFY_MESSAGE(QString::fromStdString(warnings[0]), "normals", "12 of 12");
    }
    // Zero normals (many exporters write them) say nothing.
    auto zero = cubeFacets();
    for (Facet& f : zero)
        f.normal = {0, 0, 0};
    std::vector<std::string> warnings;
    readBytes(binaryStl(zero), &warnings);
    QVERIFY(warnings.empty());
}

void TestStlReader::weldsOnlyExactlyEqualPositions() {
    auto facets = cubeFacets();
    // -0 equals +0: still one vertex.
    facets[0].corners[0] = {-0.0f, -0.0f, -0.0f};
    QCOMPARE(readBytes(binaryStl(facets)).vertexCount(), std::size_t{8});
    // One ulp apart: two vertices (tolerance welding is cleanupMesh's job).
    facets[0].corners[0] = {std::nextafter(0.0f, 1.0f), 0.0f, 0.0f};
    const TriangleMesh mesh = readBytes(binaryStl(facets));
    QCOMPARE(mesh.vertexCount(), std::size_t{9});
    QCOMPARE(mesh.triangleCount(), std::size_t{12});
}

void TestStlReader::binaryWeldNumbersCornersByFirstUse() {
    // A soup of 3,000 triangles with 9,000 distinct corners, far more than the binary reader
    // expects (about half the triangle count): its weld table grows several times on the way.
    // Then the same triangles again, zeros of the other sign: no new vertex, the same numbers.
    const int n = 3000;
    std::vector<Facet> facets(2 * n);
    for (int f = 0; f < n; ++f)
        for (int k = 0; k < 3; ++k) {
            const float x = static_cast<float>(3 * f + k), y = static_cast<float>(f % 7);
            facets[f].corners[k] = {x, y, f % 2 ? 0.0f : -0.0f};
            facets[n + f].corners[k] = {x, y, f % 2 ? -0.0f : 0.0f};
        }
    const TriangleMesh mesh = readBytes(binaryStl(facets));
    QCOMPARE(mesh.vertexCount(), std::size_t(3 * n));
    QCOMPARE(mesh.triangleCount(), std::size_t(2 * n));
    for (int f = 0; f < 2 * n; ++f)
        for (int k = 0; k < 3; ++k) {
            const int v = 3 * (f % n) + k; // numbered in the order the corners first appear
            QCOMPARE(mesh.triangles[static_cast<std::size_t>(f)][k], v);
            const auto& p = mesh.positions[static_cast<std::size_t>(v)];
            QCOMPARE(p.x(), double(v));
            QCOMPARE(p.y(), double((f % n) % 7));
            QCOMPARE(p.z(), 0.0);
        }
}

void TestStlReader::largeFilesCrossBlockBoundaries() {
    // 2·190² = 72,200 triangles: more than one binary block (65,536) and, as text (~18 MB),
    // many refills of the 1 MiB scanner buffer, tokens cut at every possible place.
    // Both from memory and from a file (the two byte sources).
    const int n = 190;
    const auto facets = gridFacets(n);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    for (const int variant : {0, 1, 2, 3}) {
        const bool ascii = variant & 1;
        const std::string bytes = ascii ? asciiStl(facets) : binaryStl(facets);
        const TriangleMesh mesh =
            variant < 2 ? readBytes(bytes)
                        : geocover::io::readStl(writeFile(dir, "grid.stl", bytes).toStdString());
        QCOMPARE(mesh.triangleCount(), std::size_t(2 * n * n));
        QCOMPARE(mesh.vertexCount(), std::size_t((n + 1) * (n + 1)));
        QCOMPARE(geocover::geometry::totalArea(mesh), double(n * n));
        QCOMPARE(geocover::geometry::boundingBox(mesh).max, geocover::geometry::Vec3(n, n, 0));
    }
}

void TestStlReader::fileErrors() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString missing = dir.filePath("missing.stl");
    QCOMPARE(inputErrorOf([&] { geocover::io::readStl(missing.toStdString()); }),
             missing + ": cannot open (No such file or directory)");
    QCOMPARE(inputErrorOf([&] { geocover::io::readStl(dir.path().toStdString()); }),
             dir.path() + ": cannot open (Is a directory)");
    // From a file, the same as from memory, with the path in every message.
    const QString cube = writeFile(dir, "cube.stl", binaryStl(cubeFacets()));
    std::string format;
    verifyUnitCube(geocover::io::readStl(cube.toStdString(), nullptr, &format));
    QCOMPARE(format, std::string("stl-binary"));
    const QString cut = writeFile(dir, "cut.stl", binaryStl(cubeFacets()).substr(0, 300));
    IO_VERIFY_MESSAGE(inputErrorOf([&] { geocover::io::readStl(cut.toStdString()); }), cut + ": ",
                      "truncated");
    const QString empty = writeFile(dir, "empty.stl", "");
    IO_VERIFY_MESSAGE(inputErrorOf([&] { geocover::io::readStl(empty.toStdString()); }),
                      empty + ": ", "empty");
}

void TestStlReader::realMeshes() {
    const QString real = QStringLiteral(GEOCOVER_SHARED_DATA_DIR "/real/");
    // CI has ../shared beside the clone: missing meshes are a broken checkout, not a skip.
    QVERIFY2(QFile::exists(real + "straight_wing.stl"),
             qPrintable("shared real meshes missing: " + real));
    struct Expect {
        const char* file;
        const char* format;
        std::size_t triangles;
    };
    for (const Expect& e : {Expect{"straight_wing.stl", "stl-binary", 4960},
                            Expect{"supersonic_wing_body.stl", "stl-binary", 6320},
                            Expect{"1250_polygon_sphere.stl", "stl-ascii", 2400}}) {
        std::string format;
        std::vector<std::string> warnings;
        const TriangleMesh mesh =
            geocover::io::readStl((real + e.file).toStdString(), &warnings, &format);
        QCOMPARE(format, std::string(e.format));
        QCOMPARE(mesh.triangleCount(), e.triangles);
        QVERIFY(mesh.vertexCount() < mesh.triangleCount()); // corners were welded
        QVERIFY2(warnings.empty(), warnings.empty() ? "" : warnings[0].c_str());
    }
}

QTEST_APPLESS_MAIN(TestStlReader)
#include "test_stl_reader.moc"
