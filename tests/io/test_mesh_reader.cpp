// readMeshFile: dispatch (own STL reader, assimp for the rest), node transforms, units,
// validation, and the messages for files that cannot be read.

#include "io/mesh_reader.h"
#include "io/units.h"
#include "io_test_util.h"

#include <QTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

using geocover::geometry::TriangleMesh;
using geocover::geometry::Vec3;
using geocover::io::LengthUnit;
using geocover::io::ReadResult;
using namespace iotest;

namespace {

ReadResult read(const QString& path, LengthUnit units = LengthUnit::Millimetre) {
    return geocover::io::readMeshFile(path.toStdString(), {.units = units});
}

QString errorOfRead(const QString& path) {
    return inputErrorOf([&] { read(path); });
}

constexpr const char* kObjCube = "# unit cube, quads\n"
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                 "v 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                                 "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\n"
                                 "f 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

constexpr const char* kPlyTetra = "ply\nformat ascii 1.0\nelement vertex 4\n"
                                  "property float x\nproperty float y\nproperty float z\n"
                                  "element face 4\nproperty list uchar int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                  "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

constexpr const char* kOffCube = "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                                 "0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                                 "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n"
                                 "4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

/// A unit tetrahedron instanced twice: under node a (scale 2, shift x 10) and under its child b
/// (mirror z, shift y 5), so the second copy is mirrored. (Plain literals: moc misreads raw
/// strings.)
constexpr const char* kDaeTetras =
    "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
    "  <asset><unit name=\"meter\" meter=\"1\"/><up_axis>Y_UP</up_axis></asset>\n"
    "  <library_geometries><geometry id=\"tet\"><mesh>\n"
    "    <source id=\"pos\">\n"
    "      <float_array id=\"pos-array\" count=\"12\">0 0 0 1 0 0 0 1 0 0 0 1</float_array>\n"
    "      <technique_common><accessor source=\"#pos-array\" count=\"4\" stride=\"3\">\n"
    "        <param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>\n"
    "        <param name=\"Z\" type=\"float\"/>\n"
    "      </accessor></technique_common></source>\n"
    "    <vertices id=\"vtx\"><input semantic=\"POSITION\" source=\"#pos\"/></vertices>\n"
    "    <triangles count=\"4\"><input semantic=\"VERTEX\" source=\"#vtx\" offset=\"0\"/>\n"
    "      <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>\n"
    "  </mesh></geometry></library_geometries>\n"
    "  <library_visual_scenes><visual_scene id=\"scene\">\n"
    "    <node id=\"a\"><matrix>2 0 0 10  0 2 0 0  0 0 2 0  0 0 0 1</matrix>\n"
    "      <instance_geometry url=\"#tet\"/>\n"
    "      <node id=\"b\"><matrix>1 0 0 0  0 1 0 5  0 0 -1 0  0 0 0 1</matrix>\n"
    "        <instance_geometry url=\"#tet\"/></node>\n"
    "    </node>\n"
    "  </visual_scene></library_visual_scenes>\n"
    "  <scene><instance_visual_scene url=\"#scene\"/></scene>\n"
    "</COLLADA>\n";

const double kTetraArea = 1.5 + std::sqrt(3.0) / 2.0;

} // namespace

class TestMeshReader : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }
    void objQuadsTriangulated();
    void plyAscii();
    void plyBinary();
    void offQuads();
    void nodeTransformsAndMirroring();
    void stlGoesThroughOwnReader();
    void extensionCaseAndSniffing();
    void units_data();
    void units();
    void unitNames();
    void outOfRangeIndices_data();
    void outOfRangeIndices();
    void nonFiniteThroughAssimp_data();
    void nonFiniteThroughAssimp();
    void noTriangles_data();
    void noTriangles();
    void pointsAndLinesDropped();
    void benignImporterErrorsBecomeWarnings();
    void damagedPlyHeaderDoesNotHang_data();
    void damagedPlyHeaderDoesNotHang();
    void unsupportedAndUnopenable();
    void extensionList();
    void realMeshesInMetres();

private:
    QTemporaryDir m_dir;
};

void TestMeshReader::objQuadsTriangulated() {
    const ReadResult r = read(writeFile(m_dir, "cube.obj", kObjCube));
    QCOMPARE(r.format, std::string("obj"));
    QCOMPARE(r.mesh.triangleCount(), std::size_t{12});
    QCOMPARE(r.mesh.vertexCount(), std::size_t{8});
    QCOMPARE(geocover::geometry::totalArea(r.mesh), 6.0);
    QCOMPARE(signedVolume(r.mesh), 1.0);
}

void TestMeshReader::plyAscii() {
    const ReadResult r = read(writeFile(m_dir, "tetra.ply", kPlyTetra));
    QCOMPARE(r.format, std::string("ply"));
    QCOMPARE(r.mesh.triangleCount(), std::size_t{4});
    QCOMPARE(r.mesh.vertexCount(), std::size_t{4});
    QCOMPARE(geocover::geometry::totalArea(r.mesh), kTetraArea);
    QCOMPARE(signedVolume(r.mesh), 1.0 / 6.0);
}

void TestMeshReader::plyBinary() {
    std::string bytes = "ply\nformat binary_little_endian 1.0\ncomment made by a test\n"
                        "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
    const auto put = [&bytes](const auto value) {
        bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
    };
    for (const float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f})
        put(c);
    for (const auto& face : {std::array{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) {
        put(std::uint8_t{3});
        for (const std::int32_t v : face)
            put(v);
    }
    const ReadResult r = read(writeFile(m_dir, "tetra_binary.ply", bytes));
    QCOMPARE(r.mesh.triangleCount(), std::size_t{4});
    QCOMPARE(geocover::geometry::totalArea(r.mesh), kTetraArea);
    QCOMPARE(signedVolume(r.mesh), 1.0 / 6.0);
}

void TestMeshReader::offQuads() {
    const ReadResult r = read(writeFile(m_dir, "cube.off", kOffCube));
    QCOMPARE(r.format, std::string("off"));
    QCOMPARE(r.mesh.triangleCount(), std::size_t{12});
    QCOMPARE(geocover::geometry::totalArea(r.mesh), 6.0);
    QCOMPARE(signedVolume(r.mesh), 1.0);
}

void TestMeshReader::nodeTransformsAndMirroring() {
    const ReadResult r = read(writeFile(m_dir, "tetras.dae", kDaeTetras));
    QCOMPARE(r.mesh.triangleCount(), std::size_t{8});
    QCOMPARE(r.mesh.vertexCount(), std::size_t{8});
    QCOMPARE(geocover::geometry::totalArea(r.mesh), 8.0 * kTetraArea);
    // Both copies outward: the mirrored one had its winding turned back.
    QCOMPARE(signedVolume(r.mesh), 2.0 * 8.0 / 6.0);
    for (const std::string& w : r.warnings) // assimp's log prefix is taken off
        QVERIFY2(!w.starts_with("Warn") && !w.starts_with("Error"), w.c_str());
    const auto box = geocover::geometry::boundingBox(r.mesh);
    QCOMPARE(box.min, Vec3(10, 0, -2));
    QCOMPARE(box.max, Vec3(12, 12, 2));
}

void TestMeshReader::stlGoesThroughOwnReader() {
    // A binary STL with a "solid" header and trailing bytes: assimp would misread it.
    const QString path =
        writeFile(m_dir, "solid_header.stl", binaryStl(cubeFacets(), "solid cube") + "xyz");
    const ReadResult r = read(path);
    QCOMPARE(r.format, std::string("stl-binary"));
    QCOMPARE(r.mesh.triangleCount(), std::size_t{12});
    QCOMPARE(r.warnings, std::vector<std::string>{"3 trailing bytes ignored"});
    QCOMPARE(read(writeFile(m_dir, "ascii.stl", asciiStl(cubeFacets()))).format,
             std::string("stl-ascii"));
}

void TestMeshReader::extensionCaseAndSniffing() {
    QCOMPARE(read(writeFile(m_dir, "UPPER.STL", binaryStl(cubeFacets()))).format,
             std::string("stl-binary"));
    QCOMPARE(read(writeFile(m_dir, "UPPER.OBJ", kObjCube)).mesh.triangleCount(), std::size_t{12});
    // No (or an unknown) extension: STL content is still recognised.
    QCOMPARE(read(writeFile(m_dir, "noextension", asciiStl(cubeFacets()))).format,
             std::string("stl-ascii"));
    QCOMPARE(read(writeFile(m_dir, "cube.dat", binaryStl(cubeFacets()))).format,
             std::string("stl-binary"));
}

void TestMeshReader::units_data() {
    QTest::addColumn<int>("unit");
    QTest::addColumn<double>("area");
    QTest::newRow("mm") << int(LengthUnit::Millimetre) << 6.0;
    QTest::newRow("cm") << int(LengthUnit::Centimetre) << 600.0;
    QTest::newRow("m") << int(LengthUnit::Metre) << 6e6;
    QTest::newRow("in") << int(LengthUnit::Inch) << 6.0 * 25.4 * 25.4;
}

void TestMeshReader::units() {
    QFETCH(int, unit);
    QFETCH(double, area);
    const auto units = static_cast<LengthUnit>(unit);
    const double scale = geocover::io::millimetresPer(units);
    for (const QString& name : {QStringLiteral("unit.stl"), QStringLiteral("unit.obj")}) {
        const QString path =
            writeFile(m_dir, name, name.endsWith("stl") ? binaryStl(cubeFacets()) : kObjCube);
        const ReadResult r = read(path, units);
        QCOMPARE(geocover::geometry::totalArea(r.mesh), area);
        QCOMPARE(geocover::geometry::boundingBox(r.mesh).max, Vec3(scale, scale, scale));
    }
}

void TestMeshReader::unitNames() {
    using geocover::io::parseLengthUnit;
    using geocover::io::unitName;
    for (const auto unit :
         {LengthUnit::Millimetre, LengthUnit::Centimetre, LengthUnit::Metre, LengthUnit::Inch}) {
        QCOMPARE(parseLengthUnit(unitName(unit)), unit);
    }
    QCOMPARE(unitName(LengthUnit::Inch), std::string_view("in"));
    QCOMPARE(parseLengthUnit("M"), LengthUnit::Metre);
    QCOMPARE(geocover::io::millimetresPer(LengthUnit::Inch), 25.4);
    QCOMPARE(inputErrorOf([] { parseLengthUnit("ft"); }),
             QStringLiteral("unknown unit 'ft' (use mm, cm, m or in)"));
    QCOMPARE(inputErrorOf([] { parseLengthUnit(""); }),
             QStringLiteral("unknown unit '' (use mm, cm, m or in)"));
}

void TestMeshReader::outOfRangeIndices_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("content");
    QTest::newRow("obj") << "range.obj"
                         << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n";
    QTest::newRow("obj negative") << "negative.obj"
                                  << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -7\n";
    // assimp's OFF reader only logs this and clamps the index: must still be an error.
    QTest::newRow("off") << "range.off"
                         << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n";
    QTest::newRow("ply") << "range.ply"
                         << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
}

void TestMeshReader::outOfRangeIndices() {
    QFETCH(QString, name);
    QFETCH(QString, content);
    const QString path = writeFile(m_dir, name, content.toStdString());
    IO_VERIFY_MESSAGE(errorOfRead(path), path + ": ", "range");
}

void TestMeshReader::nonFiniteThroughAssimp_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("content");
    QTest::newRow("obj") << "nan.obj"
                         << "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    QTest::newRow("ply") << "inf.ply"
                         << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n";
}

void TestMeshReader::nonFiniteThroughAssimp() {
    QFETCH(QString, name);
    QFETCH(QString, content);
    const QString path = writeFile(m_dir, name, content.toStdString());
    IO_VERIFY_MESSAGE(errorOfRead(path), path + ": ", "non-finite");
}

void TestMeshReader::noTriangles_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("content");
    QTest::addColumn<QString>("problem");
    QTest::newRow("lines only") << "lines.obj"
                                << "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n"
                                << "no triangles found";
    QTest::newRow("vertices only") << "points.obj"
                                   << "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                   << "no triangles found";
    QTest::newRow("empty obj") << "empty.obj"
                               << ""
                               << "small";
    QTest::newRow("empty stl") << "empty.stl"
                               << ""
                               << "empty";
    QTest::newRow("garbage ply") << "garbage.ply"
                                 << "this is not a ply file at all\n"
                                 << "ply";
}

void TestMeshReader::noTriangles() {
    QFETCH(QString, name);
    QFETCH(QString, content);
    QFETCH(QString, problem);
    const QString path = writeFile(m_dir, name, content.toStdString());
    IO_VERIFY_MESSAGE(errorOfRead(path), path + ": ", problem);
}

void TestMeshReader::pointsAndLinesDropped() {
    const QString path =
        writeFile(m_dir, "mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\nl 1 4\n");
    const ReadResult r = read(path);
    QCOMPARE(r.mesh.triangleCount(), std::size_t{1});
    QCOMPARE(r.mesh.vertexCount(), std::size_t{3}); // the line's far end is not kept
    QVERIFY(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
        return w == "1 points and lines ignored (only triangles are kept)";
    }));
}

void TestMeshReader::benignImporterErrorsBecomeWarnings() {
    // assimp logs a missing material library as an error, but the geometry is complete.
    const QString path =
        writeFile(m_dir, "no_mtl.obj", std::string("mtllib missing.mtl\nusemtl red\n") + kObjCube);
    const ReadResult r = read(path);
    QCOMPARE(r.mesh.triangleCount(), std::size_t{12});
    QVERIFY(std::find(r.warnings.begin(), r.warnings.end(),
                      "OBJ: Unable to locate material file missing.mtl") != r.warnings.end());
    QVERIFY(r.warnings.size() <= 6); // a few distinct lines, not a flood
}

void TestMeshReader::damagedPlyHeaderDoesNotHang_data() {
    // assimp 5.2 loops forever on these (found by mutating kPlyTetra): refused before it.
    QTest::addColumn<QString>("header");
    QTest::newRow("misspelt") << "end_heade7\n";
    QTest::newRow("glued to data") << "end_header1 0 0\n";
    QTest::newRow("missing") << "";
}

void TestMeshReader::damagedPlyHeaderDoesNotHang() {
    QFETCH(QString, header);
    std::string text = kPlyTetra;
    text.replace(text.find("end_header\n"), 11, header.toStdString());
    const QString path = writeFile(m_dir, "damaged.ply", text);
    QCOMPARE(errorOfRead(path), path + ": damaged PLY header (no 'end_header' line)");
}

void TestMeshReader::unsupportedAndUnopenable() {
    const QString xyz = writeFile(m_dir, "cloud.xyz", "1 2 3\n4 5 6\n");
    const QString message = errorOfRead(xyz);
    QVERIFY2(message.startsWith(xyz + ": unsupported format '.xyz' (readable: stl, obj, ply, "),
             qPrintable(message));
    IO_VERIFY_MESSAGE(errorOfRead(writeFile(m_dir, "README", "no mesh here\n")),
                      "README: no file extension (readable: stl, obj");
    // STEP is for the OpenCASCADE importer plugin, not assimp.
    IO_VERIFY_MESSAGE(errorOfRead(writeFile(m_dir, "part.step", "ISO-10303-21;\n")),
                      "part.step: unsupported format '.step'");
    const QString missing = m_dir.filePath("missing.obj");
    QCOMPARE(errorOfRead(missing), missing + ": cannot open (No such file or directory)");
    QCOMPARE(errorOfRead(m_dir.path()), m_dir.path() + ": cannot open (Is a directory)");
}

void TestMeshReader::extensionList() {
    const std::vector<std::string> list = geocover::io::readableExtensions();
    QCOMPARE(list.front(), std::string("stl"));
    for (const char* ext : {"obj", "ply", "off", "3mf", "gltf", "glb", "fbx", "dae"})
        QVERIFY2(std::find(list.begin(), list.end(), ext) != list.end(), ext);
    QCOMPARE(std::count(list.begin(), list.end(), std::string("stl")), 1);
    for (const std::string& ext : list) {
        QVERIFY2(!ext.empty() && ext.front() != '.' && ext.front() != '*', ext.c_str());
        QVERIFY(std::none_of(ext.begin(), ext.end(), [](char c) { return c >= 'A' && c <= 'Z'; }));
    }
    QVERIFY(geocover::io::isReadableExtension("obj"));
    QVERIFY(geocover::io::isReadableExtension(".OBJ"));
    QVERIFY(geocover::io::isReadableExtension("Stl"));
    QVERIFY(!geocover::io::isReadableExtension("xyz"));
    QVERIFY(!geocover::io::isReadableExtension("step"));
    QVERIFY(!geocover::io::isReadableExtension(""));
}

void TestMeshReader::realMeshesInMetres() {
    const QString real = QStringLiteral(GEOCOVER_SHARED_DATA_DIR "/real/");
    // CI has ../shared beside the clone: missing meshes are a broken checkout, not a skip.
    QVERIFY2(QFile::exists(real + "straight_wing.stl"),
             qPrintable("shared real meshes missing: " + real));
    const ReadResult wing = read(real + "straight_wing.stl", LengthUnit::Metre);
    QCOMPARE(wing.format, std::string("stl-binary"));
    QCOMPARE(wing.mesh.triangleCount(), std::size_t{4960});
    // "1 × 4.05 m": the span is the largest extent, in millimetres now.
    const Vec3 size = geocover::geometry::boundingBox(wing.mesh).size();
    QVERIFY2(std::abs(size.maxCoeff() - 4050.0) < 5.0,
             qPrintable(QString::number(size.maxCoeff())));
    const ReadResult sphere = read(real + "1250_polygon_sphere.stl");
    QCOMPARE(sphere.format, std::string("stl-ascii"));
    QCOMPARE(sphere.mesh.triangleCount(), std::size_t{2400});
    QCOMPARE(read(real + "supersonic_wing_body.stl").mesh.triangleCount(), std::size_t{6320});
}

QTEST_APPLESS_MAIN(TestMeshReader)
#include "test_mesh_reader.moc"
