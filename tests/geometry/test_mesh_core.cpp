// Mesh clean-up, connectivity and derived quantities against meshes whose answers are known.

#include "geometry/error.h"
#include "geometry/huge_page_allocator.h"
#include "geometry/mesh.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/mesh_topology.h"
#include "geometry/panel_mesh.h"

#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace geocover;
using namespace geocover::geometry;

namespace {

// A unit-spaced n×m grid of quads in the z = 0 plane, normals +z, shared vertices.
TriangleMesh grid(int n, int m, double spacing = 1.0) {
    TriangleMesh mesh;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i <= n; ++i)
            mesh.positions.emplace_back(i * spacing, j * spacing, 0.0);
    auto id = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}

// An axis-aligned box as a closed shell, with every face's corners duplicated (as STL has it).
TriangleMesh soupBox(const Vec3& lo, const Vec3& hi) {
    const Vec3 c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                       {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                       {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
    const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                              {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    TriangleMesh mesh;
    for (const auto& f : faces) {
        const auto base = static_cast<std::int32_t>(mesh.positions.size());
        for (int k = 0; k < 3; ++k)
            mesh.positions.push_back(c[f[k]]);
        mesh.triangles.push_back({base, base + 1, base + 2});
    }
    return mesh;
}

double signedVolume(const TriangleMesh& mesh) {
    double v = 0;
    for (const Triangle& t : mesh.triangles)
        v += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
    return v;
}

} // namespace

class TestMeshCore : public QObject {
    Q_OBJECT
private slots:
    void areaAndBounds() {
        const TriangleMesh mesh = grid(10, 5, 2.0);
        QCOMPARE(mesh.triangleCount(), std::size_t(100));
        QVERIFY(std::abs(totalArea(mesh) - 200.0) < 1e-12);
        const Aabb box = boundingBox(mesh);
        QCOMPARE(box.min, Vec3(0, 0, 0));
        QCOMPARE(box.max, Vec3(20, 10, 0));
        QVERIFY(faceNormal(mesh, 7).isApprox(Vec3(0, 0, 1)));
    }

    void topologyOfGrid() {
        const TriangleMesh mesh = grid(4, 3);
        const MeshTopology topo(mesh.triangles, mesh.vertexCount());
        // Edges of an n×m grid with diagonals: horizontal n(m+1), vertical m(n+1), diagonal nm.
        QCOMPARE(topo.edgeCount(), std::size_t(4 * 4 + 3 * 5 + 12));
        QCOMPARE(topo.boundaryEdgeCount(), std::size_t(2 * (4 + 3)));
        QCOMPARE(topo.boundaryLoopCount(), std::size_t(1));
        QCOMPARE(topo.nonManifoldEdgeCount(), std::size_t(0));
        QCOMPARE(topo.componentCount(), std::size_t(1));
        for (std::int32_t h = 0; h < static_cast<std::int32_t>(3 * mesh.triangleCount()); ++h) {
            const std::int32_t t = topo.twin(h);
            if (t >= 0) {
                QCOMPARE(topo.twin(t), h);
                QCOMPARE(topo.edge(t), topo.edge(h));
                QVERIFY(MeshTopology::face(t) != MeshTopology::face(h));
            }
        }
        QCOMPARE(topo.vertexFaces(0).size(), std::size_t(2)); // corner with the diagonal
        QCOMPARE(topo.vertexFaces(6).size(), std::size_t(6)); // interior vertex (1,1)
        QVERIFY(topo.isBoundaryVertex(0));
        QVERIFY(!topo.isBoundaryVertex(6));
    }

    void gridWithHoleHasTwoLoops() {
        TriangleMesh mesh = grid(5, 5);
        // Remove the two triangles of the central quad (2,2): one hole.
        mesh.triangles.erase(mesh.triangles.begin() + 2 * (2 * 5 + 2),
                             mesh.triangles.begin() + 2 * (2 * 5 + 2) + 2);
        const MeshTopology topo(mesh.triangles, mesh.vertexCount());
        QCOMPARE(topo.boundaryLoopCount(), std::size_t(2));
        QCOMPARE(topo.boundaryEdgeCount(), std::size_t(20 + 4));
    }

    void nonManifoldFinIsMarked() {
        TriangleMesh mesh = grid(2, 1);
        // A fin standing on the shared diagonal of the first quad: a third face on that edge.
        mesh.positions.emplace_back(0.5, 0.5, 1.0);
        const auto apex = static_cast<std::int32_t>(mesh.positions.size() - 1);
        mesh.triangles.push_back({0, 4, apex});
        const MeshTopology topo(mesh.triangles, mesh.vertexCount());
        QCOMPARE(topo.nonManifoldEdgeCount(), std::size_t(1));
        QCOMPARE(topo.componentCount(), std::size_t(1));
        int nonManifoldHalves = 0;
        for (std::int32_t h = 0; h < static_cast<std::int32_t>(3 * mesh.triangleCount()); ++h)
            nonManifoldHalves += topo.twin(h) == MeshTopology::kNonManifold ? 1 : 0;
        QCOMPARE(nonManifoldHalves, 3);
    }

    void cleanupWeldsSoupIntoClosedOutwardBox() {
        TriangleMesh mesh = soupBox({0, 0, 0}, {3, 2, 1});
        QCOMPARE(mesh.vertexCount(), std::size_t(36));
        const CleanupReport report = cleanupMesh(mesh);
        QCOMPARE(mesh.vertexCount(), std::size_t(8));
        QCOMPARE(report.weldedVertices, std::size_t(28));
        QCOMPARE(report.flippedTriangles, std::size_t(0));
        const MeshTopology topo(mesh.triangles, mesh.vertexCount());
        QCOMPARE(topo.boundaryEdgeCount(), std::size_t(0));
        QCOMPARE(topo.nonManifoldEdgeCount(), std::size_t(0));
        QVERIFY(std::abs(signedVolume(mesh) - 6.0) < 1e-12);
    }

    void cleanupFixesFlippedFacesAndInsideOutShells() {
        TriangleMesh mesh = soupBox({0, 0, 0}, {1, 1, 1});
        std::swap(mesh.triangles[3][1], mesh.triangles[3][2]);
        std::swap(mesh.triangles[8][1], mesh.triangles[8][2]);
        CleanupReport report = cleanupMesh(mesh);
        QCOMPARE(report.flippedTriangles, std::size_t(2));
        QVERIFY(signedVolume(mesh) > 0.99);

        TriangleMesh inside = soupBox({0, 0, 0}, {1, 1, 1});
        flipOrientation(inside);
        report = cleanupMesh(inside);
        QCOMPARE(report.flippedTriangles, std::size_t(12));
        QVERIFY(signedVolume(inside) > 0.99);
    }

    void cleanupKeepsMajorityOrientationOfOpenSheet() {
        TriangleMesh mesh = grid(6, 6);
        std::swap(mesh.triangles[10][1], mesh.triangles[10][2]);
        const CleanupReport report = cleanupMesh(mesh);
        QCOMPARE(report.flippedTriangles, std::size_t(1));
        for (std::size_t f = 0; f < mesh.triangleCount(); ++f)
            QVERIFY(faceNormal(mesh, f).z() > 0.99);
    }

    void cleanupDropsDegenerateAndDuplicateTriangles() {
        TriangleMesh mesh = grid(2, 2);
        mesh.triangles.push_back(mesh.triangles[0]); // exact duplicate
        mesh.triangles.push_back({mesh.triangles[1][0], mesh.triangles[1][2],
                                  mesh.triangles[1][1]}); // reversed duplicate
        mesh.triangles.push_back({0, 1, 2});              // collinear: zero area
        mesh.triangles.push_back({4, 4, 5});              // repeated index
        const CleanupReport report = cleanupMesh(mesh);
        QCOMPARE(report.duplicateTriangles, std::size_t(2));
        QCOMPARE(report.degenerateTriangles, std::size_t(2));
        QCOMPARE(mesh.triangleCount(), std::size_t(8));
    }

    void cleanupKeepsGenuineSlivers() {
        TriangleMesh mesh;
        mesh.positions = {{0, 0, 0}, {1000, 0, 0}, {500, 1e-6, 0}};
        mesh.triangles = {{0, 1, 2}};
        const CleanupReport report = cleanupMesh(mesh);
        QCOMPARE(report.degenerateTriangles, std::size_t(0));
        QCOMPARE(mesh.triangleCount(), std::size_t(1));
    }

    void weldToleranceIsRelativeToModelSize() {
        for (double scale : {1e-6, 1.0, 1e6}) {
            TriangleMesh mesh = soupBox({0, 0, 0}, {scale, scale, scale});
            mesh.positions[5] += Vec3::Constant(1e-9 * scale); // well within 1e-7 of the size
            cleanupMesh(mesh);
            QCOMPARE(mesh.vertexCount(), std::size_t(8));
        }
    }

    void weldFindsPairsAcrossCellBorders() {
        // Pairs 0.9 tolerance apart along 13 directions (axes, face and body diagonals), their
        // first points swept in steps far finer than the weld's grid cells, so that many pairs
        // straddle a cell border, an edge or a corner: every one welds. The same pairs 1.1
        // tolerances apart never do.
        TriangleMesh mesh;
        mesh.positions = {{0, 0, 0}, {1000, 0, 0}, {0, 1000, 1000}};
        mesh.triangles = {{0, 1, 2}};
        const double tolerance = 1e-7 * boundingBox(mesh).diagonal();
        std::vector<Vec3> directions;
        for (int x = -1; x <= 1; ++x)
            for (int y = -1; y <= 1; ++y)
                for (int z = 0; z <= 1; ++z)
                    if (z == 1 || y == 1 || (y == 0 && x == 1))
                        directions.push_back(Vec3(x, y, z).normalized());
        QCOMPARE(directions.size(), std::size_t(13));
        const int pairs = 2000;
        for (const double factor : {0.9, 1.1}) {
            const double z = factor < 1.0 ? 100.0 : 600.0;
            for (int k = 0; k < pairs; ++k) {
                const Vec3 p(300.0 + 3e-5 * k, 300.0 + 10.0 * tolerance * k, z + 1e-5 * k);
                mesh.positions.push_back(p);
                mesh.positions.push_back(p + factor * tolerance * directions[k % 13]);
            }
        }
        const CleanupReport report = cleanupMesh(mesh);
        QCOMPARE(report.weldedVertices, std::size_t(pairs));
    }

    void weldMatchesBruteForceOnClusters() {
        // Clusters of points a fraction to a few tolerances wide, in random order: a vertex is
        // welded exactly when an earlier kept vertex lies within the tolerance.
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        TriangleMesh mesh;
        mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};
        mesh.triangles = {{0, 1, 2}};
        const double fraction = 1e-3;
        const double tolerance = fraction * boundingBox(mesh).diagonal();
        auto inside = [&] { return 0.05 + 0.9 * unit(rng); };
        for (int c = 0; c < 600; ++c) {
            const Vec3 centre(inside(), inside(), inside());
            const double radius = tolerance * (c % 3 == 0 ? 0.4 : c % 3 == 1 ? 0.8 : 2.0);
            const int count = 1 + c % 5;
            for (int k = 0; k < count; ++k)
                mesh.positions.push_back(centre + radius * Vec3(unit(rng), unit(rng), unit(rng)));
        }
        std::shuffle(mesh.positions.begin() + 3, mesh.positions.end(), rng);
        std::vector<Vec3> kept;
        std::size_t welded = 0;
        for (const Vec3& p : mesh.positions) {
            const bool near = std::any_of(kept.begin(), kept.end(), [&](const Vec3& q) {
                return (q - p).squaredNorm() <= tolerance * tolerance;
            });
            if (near)
                ++welded;
            else
                kept.push_back(p);
        }
        QVERIFY(welded > 800);      // the clusters do merge (969)...
        QVERIFY(kept.size() > 700); // ...and the wide ones keep several points (834 from 600)
        CleanupOptions cleanup;
        cleanup.weldTolerance = fraction;
        QCOMPARE(cleanupMesh(mesh, cleanup).weldedVertices, welded);
    }

    void validateRejectsNonFiniteAndBadIndices() {
        TriangleMesh mesh = grid(1, 1);
        mesh.positions[2].y() = std::numeric_limits<double>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(InputError, validateMesh(mesh));
        try {
            validateMesh(mesh);
        } catch (const InputError& e) {
            QVERIFY(QString(e.what()).contains("vertex 2"));
            QVERIFY(QString(e.what()).contains("non-finite"));
        }
        TriangleMesh bad = grid(1, 1);
        bad.triangles.push_back({0, 1, 99});
        QVERIFY_THROWS_EXCEPTION(InputError, cleanupMesh(bad));
        TriangleMesh empty;
        QVERIFY_THROWS_EXCEPTION(InputError, cleanupMesh(empty));
    }

    void panelMeshFoldAngles() {
        // Two faces folded by 90° along the y axis: one sharp edge at 30°, none at 100°.
        TriangleMesh mesh;
        mesh.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
        mesh.triangles = {{0, 2, 1}, {0, 1, 3}};
        const PanelMesh panel(mesh);
        std::int32_t shared = -1;
        for (std::int32_t h = 0; h < 6; ++h)
            if (panel.topology().twin(h) >= 0)
                shared = h;
        QVERIFY(shared >= 0);
        QVERIFY(std::abs(panel.foldAngle(shared) - std::numbers::pi / 2) < 1e-12);
        QCOMPARE(panel.sharpEdgeCount(30.0 * std::numbers::pi / 180), std::size_t(1));
        QCOMPARE(panel.sharpEdgeCount(100.0 * std::numbers::pi / 180), std::size_t(0));
        QVERIFY(std::abs(panel.area() - 1.0) < 1e-12);
    }

    // LargeVector's room is whole huge pages, and a freed room of one size serves the next
    // array of that size (coverage's temporaries, remade at every evaluation), not an array of
    // another size; a small array (plain heap) holds its values too.
    void largeVectorRoomIsAlignedAndReused() {
        constexpr std::size_t kHugePage = std::size_t{2} << 20;
        const std::size_t n = 3 * kHugePage / sizeof(std::uint32_t) + 5; // 4 huge pages of room
        const void* first = nullptr;
        {
            geocover::geometry::LargeVector<std::uint32_t> a;
            a.assign(n, 7u);
            first = a.data();
            QCOMPARE(reinterpret_cast<std::uintptr_t>(first) % kHugePage, std::uintptr_t{0});
            QCOMPARE(std::count(a.begin(), a.end(), 7u), static_cast<std::ptrdiff_t>(n));
        }
        {
            geocover::geometry::LargeVector<std::uint32_t> other;
            other.assign(n / 2, 1u); // another size: not the kept room
            QVERIFY(static_cast<const void*>(other.data()) != first);
            geocover::geometry::LargeVector<std::uint32_t> b;
            b.assign(n, 3u);
            QCOMPARE(static_cast<const void*>(b.data()), first); // the same size: reused
            QCOMPARE(std::count(b.begin(), b.end(), 3u), static_cast<std::ptrdiff_t>(n));
        }
        geocover::geometry::LargeVector<std::uint8_t> small;
        small.assign(1000, 1);
        QCOMPARE(std::count(small.begin(), small.end(), 1), std::ptrdiff_t{1000});
    }
};

QTEST_APPLESS_MAIN(TestMeshCore)
#include "test_mesh_core.moc"
