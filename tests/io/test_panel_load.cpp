// Opening a panel (read, clean-up, PanelMesh, ray index) was made faster for large meshes
// (issue #18) on the promise that no answer changes: every mesh of the corpus (analytic meshes,
// non-manifold, flipped and sliver grids raw and cleaned, the sample panels, the real meshes in
// the shared data folder in millimetres and in metres, and STL round trips through GeoCover's
// own reader) must give the same cleaned mesh, clean-up report, topology, normals, areas, fold
// angles, ray hits, closest points and geodesic traces, bit for bit, as the code before that
// work. The expected digests were printed by this test built against the code of a185040 (main
// before the work); GEOCOVER_PRINT_DIGESTS=1 prints them again after a deliberate change.
//
// One deliberate change since: the ray digests (the fourth of each mesh) were printed again
// when RayCaster began to settle ties by a rule of its own (issue #18, 2026-12-17). A ray through
// a shared edge or vertex meets several faces at one point; Embree reported whichever its tree
// reached first, so a faster tree or leaf layout changed the face (half of the digest's rays are
// aimed at vertices, and closest points above a vertex tie too). Now the lowest face number
// among them is reported, whatever the tree: sameRayAnswersWithEveryIndexLayout checks that the
// other layouts answer the same. Every other digest is unchanged.
//
// A second, for three meshes' ray digests (raw slivers, the real wing in mm and in metres):
// the rule took a face whose edge lines the crossing lay within the tolerance of, which beyond a
// needle face's sharp corner reaches far out (faces 70-230 mm from the crossing were reported);
// now a candidate must lie within the tolerance of the crossing. Which far faces the point
// query's leaves happened to hold depended on the tree, so the Morton layout answered otherwise.
//
// A third, for 16 meshes' ray digests: the point and (u, v) reported for a winner whose crossing
// lies beyond its boundary (a tie's face up to the tolerance away, or a crossing Embree's float
// test put on the wrong side of an edge) are the face's point closest to the crossing where
// clamping u, then v, would move them more than the tolerance (on a needle, the whole face's
// length; aTiesNeedleReportsItsPointNearestTheRay in test_ray_caster). Faces are unchanged.
//
// A fourth, for 4 meshes' ray digests (closed sphere, sphere in metres, saddle apex, real wing
// body): the default ray index became RayIndexLayout::Quads (2026-12-18). Every ray both
// layouts hit answers the same (sameRayAnswersWithEveryIndexLayout); what changed is which rays
// aimed exactly at a vertex slip through Embree's float test: on the saddle apex 38 of 600 that
// the triangle layout let through are hit now, and on the spheres and the wing single rays go
// either way.
#include "geometry/geodesic_trace.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "geometry/surface_point.h"
#include "io/mesh_reader.h"
#include "io/stl_writer.h"
#include "samples/samples.h"
#include "test_meshes.h"

#include <QTemporaryDir>
#include <QTest>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace geocover;
using namespace geocover::geometry;

namespace {

/// FNV-1a over the bytes of everything added: any changed bit changes it.
class Digest {
public:
    template <class T> void add(const T& value) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
        for (std::size_t i = 0; i < sizeof(T); ++i)
            m_hash = (m_hash ^ bytes[i]) * 0x100000001b3ull;
    }
    void add(const Vec3& p) {
        for (int k = 0; k < 3; ++k)
            add(std::bit_cast<std::uint64_t>(p[k]));
    }
    std::string hex() const {
        char text[17];
        std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(m_hash));
        return text;
    }

private:
    std::uint64_t m_hash = 0xcbf29ce484222325ull;
};

struct Digests {
    std::string mesh, topology, derived, rays, traces;
};

std::string meshDigest(const TriangleMesh& mesh, const CleanupReport& report) {
    Digest d;
    for (const Vec3& p : mesh.positions)
        d.add(p);
    for (const Triangle& t : mesh.triangles)
        d.add(t);
    for (const std::size_t n :
         {report.weldedVertices, report.unreferencedVertices, report.degenerateTriangles,
          report.duplicateTriangles, report.flippedTriangles, report.nonOrientableComponents})
        d.add(n);
    return d.hex();
}

std::string topologyDigest(const PanelMesh& panel) {
    const MeshTopology& topology = panel.topology();
    Digest d;
    for (std::int32_t h = 0; h < static_cast<std::int32_t>(3 * panel.faceCount()); ++h) {
        d.add(topology.twin(h));
        d.add(topology.edge(h));
    }
    for (std::int32_t v = 0; v < static_cast<std::int32_t>(panel.vertexCount()); ++v) {
        for (const std::int32_t f : topology.vertexFaces(v))
            d.add(f);
        d.add(topology.isBoundaryVertex(v));
    }
    for (std::int32_t f = 0; f < static_cast<std::int32_t>(panel.faceCount()); ++f)
        d.add(topology.component(f));
    for (const std::size_t n :
         {topology.edgeCount(), topology.componentCount(), topology.boundaryEdgeCount(),
          topology.nonManifoldEdgeCount(), topology.boundaryLoopCount(), topology.vertexCount()})
        d.add(n);
    return d.hex();
}

std::string derivedDigest(const PanelMesh& panel) {
    Digest d;
    for (std::int32_t f = 0; f < static_cast<std::int32_t>(panel.faceCount()); ++f) {
        d.add(panel.faceNormal(f));
        d.add(panel.faceArea(f));
        for (int k = 0; k < 3; ++k)
            d.add(panel.foldAngle(3 * f + k));
    }
    d.add(panel.area());
    d.add(panel.meanEdgeLength());
    d.add(panel.bounds().min);
    d.add(panel.bounds().max);
    d.add(panel.sharpEdgeCount(0.5));
    return d.hex();
}

double unitRandom(std::mt19937_64& rng) {
    return static_cast<double>(rng() >> 11) * 0x1p-53;
}

/// A point inside a random face: (face, u, v).
std::tuple<std::int32_t, double, double> randomFacePoint(const PanelMesh& panel,
                                                         std::mt19937_64& rng) {
    const auto f = static_cast<std::int32_t>(rng() % panel.faceCount());
    double u = unitRandom(rng), v = unitRandom(rng);
    if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
    }
    return {f, u, v};
}

Vec3 pointOn(const PanelMesh& panel, std::int32_t f, double u, double v) {
    const Triangle& t = panel.triangle(f);
    return (1.0 - u - v) * panel.position(t[0]) + u * panel.position(t[1]) +
           v * panel.position(t[2]);
}

// The ray queries: rays from outside the bounding box at points on faces and at vertices (where
// shared edges make ties), each ray(origin, target), and closest(point) to points off the surface.
template <class Ray, class Closest>
void forEachRayQuery(const PanelMesh& panel, Ray&& ray, Closest&& closest) {
    std::mt19937_64 rng(7);
    const double reach = 2.0 * panel.bounds().diagonal() + 1.0;
    for (int i = 0; i < 300; ++i) {
        const auto [f, u, v] = randomFacePoint(panel, rng);
        const Vec3 target = pointOn(panel, f, u, v);
        const Vec3 origin = target + reach * testing::randomUnit(rng);
        ray(origin, target);
        const Vec3 atVertex = panel.position(panel.triangle(f)[i % 3]);
        ray(atVertex + panel.faceNormal(f) * reach + Vec3(1e-3, 0, 0) * (i % 2), atVertex);
        closest(origin);
    }
}

std::string rayDigest(const PanelMesh& panel) {
    const RayCaster& rays = panel.rayCaster();
    Digest d;
    auto addHit = [&](const Vec3& origin, const Vec3& target) {
        const Vec3 dir = (target - origin).normalized();
        const std::optional<RayHit> hit = rays.intersect(origin, dir);
        d.add(hit.has_value());
        if (hit) {
            d.add(hit->face);
            d.add(hit->u);
            d.add(hit->v);
            d.add(hit->distance);
        }
        d.add(rays.occluded(origin, dir, (target - origin).norm() * 0.999));
    };
    auto addClosest = [&](const Vec3& p) {
        const ClosestPoint closest = rays.closestPoint(p);
        d.add(closest.face);
        d.add(closest.point);
    };
    forEachRayQuery(panel, addHit, addClosest);
    return d.hex();
}

std::string traceDigest(const PanelMesh& panel) {
    std::mt19937_64 rng(11);
    Digest d;
    for (int i = 0; i < 200; ++i) {
        const auto [f, u, v] = randomFacePoint(panel, rng);
        const SurfacePoint start = classifySurfacePoint(panel, f, u, v);
        const double length = unitRandom(rng) * panel.bounds().diagonal();
        const TraceResult r = traceGeodesic(panel, start, testing::randomUnit(rng), length);
        d.add(static_cast<int>(r.status));
        d.add(r.end);
        d.add(r.endDirection);
        d.add(r.endPoint.face);
        d.add(r.facesCrossed);
        d.add(r.surfaceLength);
        d.add(r.exitHalfedge);
        for (const TraceCrossing& c : r.polyline) {
            d.add(c.position);
            d.add(c.face);
        }
    }
    return d.hex();
}

Digests digestsOf(TriangleMesh mesh, bool clean, RayIndexBuild rayIndex) {
    CleanupReport report;
    if (clean)
        report = cleanupMesh(mesh);
    Digests out;
    out.mesh = meshDigest(mesh, report);
    const PanelMesh panel(std::move(mesh), rayIndex);
    out.topology = topologyDigest(panel);
    out.derived = derivedDigest(panel);
    out.rays = rayDigest(panel);
    out.traces = traceDigest(panel);
    return out;
}

struct Case {
    std::string name;
    std::function<TriangleMesh()> mesh; // as read or built, before any clean-up
    bool clean = true;
};

TriangleMesh readFile(const std::string& path, io::LengthUnit units = io::LengthUnit::Millimetre) {
    return io::readMeshFile(path, {units}).mesh;
}

// Written to STL and read back by GeoCover's reader: the path a user's file takes.
TriangleMesh throughStl(const TriangleMesh& mesh, const QString& file) {
    io::writeStlBinary(mesh, file.toStdString());
    return readFile(file.toStdString());
}

std::vector<Case> corpus(const QTemporaryDir& dir) {
    using namespace geocover::testing;
    const std::string real = GEOCOVER_SHARED_DATA_DIR "/real/";
    const QString tmp = dir.path() + "/";
    std::vector<Case> c = {
        {"flat grid", [] { return flatGrid(30, 20, 1000, 600); }},
        // Large enough (from 20k faces) for PanelMesh's two threads.
        {"flat grid 60k", [] { return flatGrid(200, 150, 2000, 1500); }},
        {"cylinder-cutouts 50k",
         [] {
             return samples::makeSample("cylinder-cutouts", {0.0, 5.0});
         }},
        {"closed cylinder", [] { return cylinderSheet(160, 6.283185307179586, 1000, 60, 40); }},
        {"closed sphere", [] { return icosphere(1000, 3); }},
        {"thin slab", [] { return slab(1000, 600, 5, 30, 20); }},
        {"folded 40°", [] { return foldedPlate(500, 0.7, 8); }},
        {"saddle apex", [] { return apexFan(6, 0.35, -0.35); }},
        {"slivers raw", [] { return sliverGrid(20, 10, 1000); }, false},
        {"slivers cleaned", [] { return sliverGrid(20, 10, 1000); }},
        {"fin raw (non-manifold)", [] { return finGrid(20, 12, 1000); }, false},
        {"fin cleaned", [] { return finGrid(20, 12, 1000); }},
        {"flipped raw", [] { return flippedGrid(20, 12, 1000); }, false},
        {"flipped cleaned", [] { return flippedGrid(20, 12, 1000); }},
        {"flipped through STL",
         [tmp] { return throughStl(flippedGrid(20, 12, 1000), tmp + "f.stl"); }},
        {"fin through STL", [tmp] { return throughStl(finGrid(20, 12, 1000), tmp + "n.stl"); }},
        {"sphere in metres",
         [] {
             TriangleMesh m = icosphere(1.0, 3);
             scaleMesh(m, 1000.0);
             return m;
         }},
        {"real wing (metres)",
         [real] { return readFile(real + "straight_wing.stl", io::LengthUnit::Metre); }},
        {"real wing (mm)", [real] { return readFile(real + "straight_wing.stl"); }},
        {"real sphere", [real] { return readFile(real + "1250_polygon_sphere.stl"); }},
        {"real wing body", [real] { return readFile(real + "supersonic_wing_body.stl"); }},
    };
    for (const samples::SampleInfo& info : samples::sampleCatalog())
        c.push_back(
            {"sample " + info.name, [name = info.name] { return samples::makeSample(name); }});
    c.push_back({"cylinder-cutouts through STL", [tmp] {
                     return throughStl(samples::makeSample("cylinder-cutouts"), tmp + "c.stl");
                 }});
    return c;
}

// Printed by this test built against a185040 (GEOCOVER_PRINT_DIGESTS=1); the ray digests again
// with the tie rule (see the top of the file).
const std::map<std::string, Digests>& expectedDigests() {
    static const std::map<std::string, Digests> expected = {
        {"flat grid 60k",
         {"3b923c166f6f11b2", "6b3814424eee9829", "c27eeee1688f7f3b", "6c14771d1f06d5f0",
          "792fd39287dca6e2"}},
        {"cylinder-cutouts 50k",
         {"5143713cb08615ee", "db4f0de3f6367002", "11bffe5d719d356f", "e3797e2ddfb059ec",
          "6bc88c05318fd3a7"}},
        {"flat grid",
         {"8adea5f1ed5871b8", "c69b22d4e87adbe9", "9c7d57dda5a0eb4e", "6ab6938a89bd1fd6",
          "fe78ef12529617b7"}},
        {"closed cylinder",
         {"c796439e70360397", "fed7325e106d0581", "0cf1cf33ca1718a2", "561af249558e208d",
          "3ced255148e57cd3"}},
        {"closed sphere",
         {"af2214f8b510e1c6", "bfdee47e8107e597", "e25275d1494bde3e", "0b974a5c0425e3d6",
          "bc6d135e8c245eef"}},
        {"thin slab",
         {"ef04401e1ec0b59e", "9e40c42274a2a470", "44862625578bf80d", "64a0dba26273a4fd",
          "d629c0ccc909a630"}},
        {"folded 40°",
         {"3dfdd1f7e1860071", "7d89cab1a61610e6", "342aad86777c76fc", "be0269dc22cff466",
          "45909e0172677fe6"}},
        {"saddle apex",
         {"06a5ac0349e9cd4d", "d28ec72ecd826f25", "52458523161935a5", "99f132dd77ab91e9",
          "2c387ca7496d9c1c"}},
        {"slivers raw",
         {"a3c3693a10e28411", "f32a39f263bc3595", "95baea7693ec0595", "d26b8c46497e22fd",
          "e9f84f8263e865ce"}},
        {"slivers cleaned",
         {"2cb397aea6784a9f", "f614071e51d2b3c6", "fba71ff188032f89", "ada0f04f23eed380",
          "926c0be585c0c5a9"}},
        {"fin raw (non-manifold)",
         {"774e2ac4b6bb0cf2", "43d5d9bb364a3948", "8a3139db72bb395b", "8080982fd1375a2c",
          "6395da888ecf6021"}},
        {"fin cleaned",
         {"677d302cd47c8291", "a4e98df06cde67a6", "8a3139db72bb395b", "8080982fd1375a2c",
          "6395da888ecf6021"}},
        {"flipped raw",
         {"70412144dc9e45f9", "15cc72a0618024ea", "dcb79e0959ddc968", "f3cc0b771466745a",
          "ba79251f979de071"}},
        {"flipped cleaned",
         {"33b396ea9b1826fc", "4772e61e34030c49", "e117a16fb0ce7288", "96cf76ddde4a207f",
          "489757b754b323a8"}},
        {"flipped through STL",
         {"e5f8e2a29005b015", "4772e61e34030c49", "6664c2c4f37db82a", "8c0f3803b85ae2a2",
          "8999171187786093"}},
        {"fin through STL",
         {"5368bb176f18079c", "a4e98df06cde67a6", "368a1244670a6644", "bdd97ef6af79b170",
          "ef60b5f257a13f61"}},
        {"sphere in metres",
         {"af2214f8b510e1c6", "bfdee47e8107e597", "e25275d1494bde3e", "0b974a5c0425e3d6",
          "bc6d135e8c245eef"}},
        {"real wing (metres)",
         {"0c860fd99ecdfcd6", "5b6e85c930acc79a", "685e7a73175e3e25", "2647623301a56474",
          "d69d73e3fa37bebf"}},
        {"real wing (mm)",
         {"cc25e2f85e8cfd3e", "5b6e85c930acc79a", "9f99b0611373a486", "965975dd4a58d0c3",
          "f34b2ce3e827bb99"}},
        {"real sphere",
         {"392a20c0693618ff", "6e9b1ed6277fbe48", "0ead2c5b188e4975", "5c0574c01d188d2e",
          "a5fbf8cfa5e83a5c"}},
        {"real wing body",
         {"bbf58d8059b2d902", "f27d61fb32362bbd", "5e537fe9f15d6cf8", "e6a95fe11ea5ead9",
          "62ee05ffd68fc072"}},
        {"sample cylinder-cutouts",
         {"779dfd6bb1c8a2b3", "9db54c50e1577aa0", "2fa2fe854fa6930f", "449bffe419daf38c",
          "786fd01a84451186"}},
        {"sample cylinder-cutouts-concave",
         {"21c0afa0aa883ca2", "036218c968c7ed05", "362ec99b573bda27", "ddf3024ab39917a2",
          "7af9570493c20590"}},
        {"sample octant",
         {"e1de39874770c9ed", "04427880e8be9ebc", "6623d5ea1460650a", "77bde9ab6c037241",
          "d7fafbe157ea329f"}},
        {"sample octant-concave",
         {"c3a8acca5c049428", "e675ee0cd859db32", "96b9bbe14c285cee", "14ce1c7045d5372c",
          "46b8adb46cbfaa16"}},
        {"sample hemisphere",
         {"863cb0b046f1fa4e", "d7acc08efe5cfe6e", "4a5faf0f0d88a6b8", "266ffcfdec3edcc6",
          "397d0edbb567da98"}},
        {"sample nose-cone",
         {"4ebf4db082e319f8", "5e9b1f2cb0d1cafd", "80123670b472caa8", "aeaa71acc0cb78f4",
          "bc327008319f3a91"}},
        {"sample saddle",
         {"c0bf8623f440e339", "f13d434275b7b2b4", "71f11c46b4916826", "0bbc4211b19c404b",
          "435c53a3e78aed76"}},
        {"sample flat-plate",
         {"e694d12d1c2e7d34", "85612220bea66fc7", "523a6db9c82f1c84", "2357529d286f050e",
          "9b88431330661fea"}},
        {"cylinder-cutouts through STL",
         {"8d4074a1c10aa6ab", "9db54c50e1577aa0", "6af3868aa0fc7d16", "5d96233b99fb295e",
          "a056d0720195c07b"}},
    };
    return expected;
}

} // namespace

class TestPanelLoad : public QObject {
    Q_OBJECT
private slots:
    void sameAnswersAsBefore();
    void sameAnswersWithTheRayIndexBuiltWithThePanel();
    void sameRayAnswersWithEveryIndexLayout();

private:
    void compareWithBefore(RayIndexBuild rayIndex);
};

void TestPanelLoad::sameAnswersAsBefore() {
    compareWithBefore(RayIndexBuild::OnFirstUse);
}

// The open path of the GUI and the CLI: Embree on a second thread beside the topology, then the
// per-face quantities; the same answers.
void TestPanelLoad::sameAnswersWithTheRayIndexBuiltWithThePanel() {
    compareWithBefore(RayIndexBuild::WithPanel);
}

// Embree's other trees and leaves (4-wide, indexed) answer the digest's queries as
// the default layout does, bit for bit: ties are settled by the ray caster's rule, not by the
// tree. Not compared: a ray that one layout finds at the aimed point and the other does not
// (a slanted ray aimed exactly at a vertex slips through Embree's float test now and then, in a
// different place for each tree), at most 1 in 30 of the rays here.
void TestPanelLoad::sameRayAnswersWithEveryIndexLayout() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    for (const Case& c : corpus(dir)) {
        TriangleMesh mesh = c.mesh();
        if (c.clean)
            cleanupMesh(mesh);
        const PanelMesh panel(std::move(mesh));
        const RayCaster& reference = panel.rayCaster();
        const double slack = 1e-6 * (panel.bounds().diagonal() + 1.0);
        for (const RayIndexLayout layout :
             {RayIndexLayout::Copied, RayIndexLayout::Compact, RayIndexLayout::Bvh4,
              RayIndexLayout::Morton, RayIndexLayout::Quads}) {
            if (layout == defaultRayIndexLayout())
                continue;
            const RayCaster other(panel.mesh(), {layout});
            // A slip is the layout that missed the aimed point: no hit, or a farther one.
            int rays = 0, defaultSlips = 0, otherSlips = 0, different = 0;
            auto compareRay = [&](const Vec3& origin, const Vec3& target) {
                const Vec3 towards = (target - origin).normalized();
                const auto want = reference.intersect(origin, towards);
                const auto got = other.intersect(origin, towards);
                ++rays;
                if (want.has_value() != got.has_value() ||
                    (want && std::abs(want->distance - got->distance) > slack)) {
                    const bool defaultMissed = !want || (got && got->distance < want->distance);
                    ++(defaultMissed ? defaultSlips : otherSlips);
                    return;
                }
                const double length = (target - origin).norm() * 0.999;
                different += want && (got->face != want->face || got->u != want->u ||
                                      got->v != want->v || got->distance != want->distance);
                different += other.occluded(origin, towards, length) !=
                             reference.occluded(origin, towards, length);
            };
            auto compareClosest = [&](const Vec3& p) {
                const ClosestPoint want = reference.closestPoint(p);
                const ClosestPoint got = other.closestPoint(p);
                different += got.face != want.face || got.point != want.point;
            };
            forEachRayQuery(panel, compareRay, compareClosest);
            const QByteArray what = QByteArray::fromStdString(c.name) + ", layout " +
                                    QByteArray::number(static_cast<int>(layout));
            QVERIFY2(different == 0, what + ": " + QByteArray::number(different) + " differ");
            const QByteArray counts = ": " + QByteArray::number(defaultSlips) + " / " +
                                      QByteArray::number(otherSlips) + " slips of " +
                                      QByteArray::number(rays);
            QVERIFY2(defaultSlips * 30 <= rays, what + counts);
            // The triangle layouts let up to 38 of the saddle's 600 rays, aimed exactly at its
            // vertices, slip through that the default (Quads) hits (docs/performance.md).
            const int budget = c.name == "saddle apex" ? 15 : 30;
            QVERIFY2(otherSlips * budget <= rays, what + counts);
        }
    }
}

void TestPanelLoad::compareWithBefore(RayIndexBuild rayIndex) {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const bool print = std::getenv("GEOCOVER_PRINT_DIGESTS") != nullptr;
    const std::vector<Case> cases = corpus(dir);
    QVERIFY(cases.size() > 20);
    for (const Case& c : cases) {
        const Digests got = digestsOf(c.mesh(), c.clean, rayIndex);
        if (print) {
            if (rayIndex == RayIndexBuild::OnFirstUse)
                std::printf("        {\"%s\", {\"%s\", \"%s\", \"%s\", \"%s\", \"%s\"}},\n",
                            c.name.c_str(), got.mesh.c_str(), got.topology.c_str(),
                            got.derived.c_str(), got.rays.c_str(), got.traces.c_str());
            continue;
        }
        const auto it = expectedDigests().find(c.name);
        QVERIFY2(it != expectedDigests().end(),
                 qPrintable("no expected digests: " + QString::fromStdString(c.name)));
        const Digests& want = it->second;
        const QByteArray what = QByteArray::fromStdString(c.name);
        QVERIFY2(got.mesh == want.mesh, what + ": cleaned mesh or clean-up report");
        QVERIFY2(got.topology == want.topology, what + ": topology");
        QVERIFY2(got.derived == want.derived, what + ": normals, areas, folds");
        QVERIFY2(got.rays == want.rays, what + ": ray hits, occlusion, closest points");
        QVERIFY2(got.traces == want.traces, what + ": geodesic traces");
    }
}

QTEST_GUILESS_MAIN(TestPanelLoad)
#include "test_panel_load.moc"
