// The geodesic walk reads a reordered copy of the mesh (WalkOrder::Locality, issue #18) on panels
// from walkLayoutMinFaces() up, and the panel's own arrays below: every trace must come out the
// same, bit for bit and in the user's numbering, from the reordered copy, from a copy in the
// mesh's own order and from the arrays themselves, on every mesh of the corpus (curved, closed,
// folded, apexes, slivers, non-manifold). The corpus is small, so the threshold is moved to put
// each mesh on both sides of it. traceGeodesics, which interleaves several walks in one thread,
// must give each trace exactly what traceGeodesic gives it, on all three.
#include "geometry/error.h"
#include "geometry/geodesic_trace.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "test_meshes.h"

#ifdef GEOCOVER_HAVE_SAMPLES
#include "samples/samples.h"
#endif

#include <QTest>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace geocover;
using namespace geocover::geometry;

namespace {

struct Case {
    std::string name;
    std::function<TriangleMesh()> mesh; // as the panel holds it, cleaned or not
};

std::vector<Case> corpus() {
    using namespace geocover::testing;
    auto panel = [](TriangleMesh m, bool clean = true) {
        return [m, clean] { return makePanel(m, clean)->mesh(); };
    };
    std::vector<Case> c = {
        {"flat grid", panel(flatGrid(30, 20, 1000, 600))},
        {"closed cylinder", panel(cylinderSheet(160, 6.283185307179586, 1000, 60, 40))},
        {"closed sphere", panel(icosphere(1000, 3))},
        {"thin slab", panel(slab(1000, 600, 5, 30, 20))},
        {"folded 40°", panel(foldedPlate(500, 0.7, 8))},
        {"saddle apex", panel(apexFan(6, 0.35, -0.35))},
        {"slivers raw", panel(sliverGrid(20, 10, 1000), false)},
        {"fin raw", panel(finGrid(20, 12, 1000), false)},
        {"flipped raw", panel(flippedGrid(20, 12, 1000), false)},
    };
#ifdef GEOCOVER_HAVE_SAMPLES
    for (const samples::SampleInfo& info : samples::sampleCatalog())
        c.push_back({info.name, panel(samples::makeSample(info.name))});
#endif
    return c;
}

// Starts inside faces, on edges and on vertices (classified), each with a random direction, a
// random length up to twice the panel's size, and now and then a small step cap.
struct Request {
    SurfacePoint start;
    Vec3 direction;
    double length;
    TraceOptions options;
};

std::vector<Request> requests(const PanelMesh& mesh, std::size_t count) {
    std::mt19937_64 rng(18);
    std::uniform_int_distribution<std::int32_t> face(0, std::int32_t(mesh.faceCount()) - 1);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::vector<Request> out;
    for (std::size_t i = 0; i < count; ++i) {
        double u = uni(rng), v = uni(rng);
        if (u + v > 1.0) {
            u = 1.0 - u;
            v = 1.0 - v;
        }
        if (i % 5 == 1)
            v = 0.0; // on an edge
        if (i % 5 == 2)
            u = v = 0.0; // on a vertex
        Request r{classifySurfacePoint(mesh, face(rng), u, v),
                  testing::randomUnit(rng),
                  2.0 * mesh.bounds().diagonal() * uni(rng),
                  {}};
        r.options.recordPolyline = i % 7 != 3;
        if (i % 11 == 4)
            r.options.maxSteps = 5;
        out.push_back(r);
    }
    return out;
}

bool same(const Vec3& a, const Vec3& b) {
    return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

// Exact equality of everything a trace reports; the first difference named.
QString difference(const TraceResult& a, const TraceResult& b) {
    if (a.status != b.status || a.onSurface != b.onSurface)
        return "status";
    const SurfacePoint &p = a.endPoint, &q = b.endPoint;
    if (p.face != q.face || p.u != q.u || p.v != q.v || p.location != q.location ||
        p.halfedge != q.halfedge || p.vertex != q.vertex)
        return "end point";
    if (!same(a.end, b.end) || !same(a.endDirection, b.endDirection))
        return "end";
    if (a.facesCrossed != b.facesCrossed || a.surfaceLength != b.surfaceLength ||
        a.exitHalfedge != b.exitHalfedge || a.stepLimitReached != b.stepLimitReached)
        return "counts";
    if (a.polyline.size() != b.polyline.size())
        return "polyline length";
    for (std::size_t i = 0; i < a.polyline.size(); ++i)
        if (!same(a.polyline[i].position, b.polyline[i].position) ||
            a.polyline[i].face != b.polyline[i].face)
            return QString("polyline point %1").arg(i);
    return {};
}

} // namespace

class TestWalkOrder : public QObject {
    Q_OBJECT

private slots:
    void tracesAreIdenticalInEitherOrder_data();
    void tracesAreIdenticalInEitherOrder();
    void batchesMatchOneByOne_data() { tracesAreIdenticalInEitherOrder_data(); }
    void batchesMatchOneByOne();
    void batchRejectsBadRequests();
    void defaultOrderIsLocality();
    void layoutOnlyFromTheThresholdUp();
};

void TestWalkOrder::tracesAreIdenticalInEitherOrder_data() {
    QTest::addColumn<int>("index");
    const auto c = corpus();
    for (std::size_t i = 0; i < c.size(); ++i)
        QTest::newRow(c[i].name.c_str()) << int(i);
}

void TestWalkOrder::tracesAreIdenticalInEitherOrder() {
    QFETCH(int, index);
    const TriangleMesh mesh = corpus()[std::size_t(index)].mesh();
    setWalkLayoutMinFaces(0); // every panel above the threshold: the layout
    const PanelMesh reordered(mesh, WalkOrder::Locality);
    const PanelMesh given(mesh, WalkOrder::Input);
    setWalkLayoutMinFaces(mesh.triangleCount() + 1); // below it: the user's arrays
    const PanelMesh direct(mesh, WalkOrder::Locality);
    setWalkLayoutMinFaces(kWalkLayoutMinFaces);
    QVERIFY(reordered.walkLayout() && given.walkLayout() && !direct.walkLayout());
    std::size_t faces = 0;
    for (const Request& r : requests(given, 400)) {
        const TraceResult a = traceGeodesic(reordered, r.start, r.direction, r.length, r.options);
        const TraceResult b = traceGeodesic(given, r.start, r.direction, r.length, r.options);
        const TraceResult c = traceGeodesic(direct, r.start, r.direction, r.length, r.options);
        const QString diff = difference(a, b);
        QVERIFY2(
            diff.isEmpty(),
            qPrintable(
                QString("face %1: %2 differs between the orders").arg(r.start.face).arg(diff)));
        const QString diffDirect = difference(a, c);
        QVERIFY2(diffDirect.isEmpty(), qPrintable(QString("face %1: %2 differs without the layout")
                                                      .arg(r.start.face)
                                                      .arg(diffDirect)));
        faces += a.facesCrossed;
    }
    QVERIFY(faces > 400); // the traces walked, not only started
}

// Each option set of the requests as one batch (more requests than walks interleaved, so lanes
// are handed on), with starts that end at once (no direction, no length) among them.
void TestWalkOrder::batchesMatchOneByOne() {
    QFETCH(int, index);
    const TriangleMesh mesh = corpus()[std::size_t(index)].mesh();
    setWalkLayoutMinFaces(0);
    const PanelMesh reordered(mesh, WalkOrder::Locality);
    const PanelMesh given(mesh, WalkOrder::Input);
    setWalkLayoutMinFaces(mesh.triangleCount() + 1);
    const PanelMesh direct(mesh, WalkOrder::Locality);
    setWalkLayoutMinFaces(kWalkLayoutMinFaces);
    const std::vector<Request> all = requests(given, 400);
    std::size_t compared = 0;
    for (const PanelMesh* panel : {&reordered, &given, &direct}) {
        for (const bool polyline : {true, false}) {
            for (const std::size_t cap : {std::size_t{0}, std::size_t{5}}) {
                TraceOptions options;
                options.recordPolyline = polyline;
                options.maxSteps = cap;
                std::vector<TraceRequest> batch;
                for (const Request& r : all)
                    batch.push_back({r.start, r.direction, r.length});
                batch[3].direction = Vec3::Zero();
                batch[7].length = 0.0;
                const std::vector<TraceResult> got = traceGeodesics(*panel, batch, options);
                QCOMPARE(got.size(), batch.size());
                for (std::size_t i = 0; i < batch.size(); ++i) {
                    const TraceRequest& r = batch[i];
                    const TraceResult one =
                        traceGeodesic(*panel, r.start, r.direction, r.length, options);
                    const QString diff = difference(got[i], one);
                    QVERIFY2(diff.isEmpty(),
                             qPrintable(QString("request %1 (face %2): %3 differs in a batch")
                                            .arg(i)
                                            .arg(r.start.face)
                                            .arg(diff)));
                    compared += one.facesCrossed > 1 ? 1 : 0;
                }
            }
        }
    }
    QVERIFY(compared > 400); // most traces crossed edges
    QVERIFY(traceGeodesics(given, std::vector<TraceRequest>{}).empty());
}

// A bad request anywhere in the batch throws what traceGeodesic throws for it.
void TestWalkOrder::batchRejectsBadRequests() {
    const PanelMesh panel(testing::makePanel(testing::flatGrid(30, 20, 1000, 600))->mesh());
    std::vector<TraceRequest> batch(
        10, {classifySurfacePoint(panel, 0, 0.2, 0.2), Vec3::UnitX(), 100.0});
    batch[6].length = -1.0;
    QVERIFY_THROWS_EXCEPTION(InputError, traceGeodesics(panel, batch));
    batch[6].length = 100.0;
    batch[8].start.face = std::int32_t(panel.faceCount());
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, traceGeodesics(panel, batch));
    batch[8].start.face = 0;
    QCOMPARE(traceGeodesics(panel, batch).size(), batch.size());
}

void TestWalkOrder::defaultOrderIsLocality() {
    QCOMPARE(defaultWalkOrder(), WalkOrder::Locality);
    setDefaultWalkOrder(WalkOrder::Input);
    QCOMPARE(defaultWalkOrder(), WalkOrder::Input);
    setDefaultWalkOrder(WalkOrder::Locality);
}

// The threshold is read when a panel is made: at it the panel has the layout, one face short of
// it none (and the default puts the corpus's small meshes below it).
void TestWalkOrder::layoutOnlyFromTheThresholdUp() {
    const TriangleMesh mesh = testing::makePanel(testing::flatGrid(30, 20, 1000, 600))->mesh();
    QCOMPARE(walkLayoutMinFaces(), kWalkLayoutMinFaces);
    QVERIFY(!PanelMesh(mesh).walkLayout());
    setWalkLayoutMinFaces(mesh.triangleCount());
    const PanelMesh at(mesh);
    setWalkLayoutMinFaces(mesh.triangleCount() + 1);
    const PanelMesh below(mesh);
    setWalkLayoutMinFaces(kWalkLayoutMinFaces);
    QVERIFY(at.walkLayout());
    QVERIFY(at.walkLayout() == at.walkLayout()); // built once
    QVERIFY(!below.walkLayout());
}

QTEST_APPLESS_MAIN(TestWalkOrder)
#include "test_walk_order.moc"
