// Embree ray queries: hits, occlusion and closest points against analytic answers.

#include "geometry/mesh.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"

#include <QTest>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace geocover::geometry;

namespace {

// A flat square [0, size]² at height z, split into n×n quads.
TriangleMesh plate(int n, double size, double z) {
    TriangleMesh mesh;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            mesh.positions.emplace_back(size * i / n, size * j / n, z);
    auto id = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}

// The same plate with its faces in a shuffled order, so that face numbers have nothing to do
// with where a face sits in Embree's tree.
TriangleMesh shuffledPlate(int n, double size, unsigned seed) {
    TriangleMesh mesh = plate(n, size, 0.0);
    std::mt19937 rng(seed);
    std::shuffle(mesh.triangles.begin(), mesh.triangles.end(), rng);
    return mesh;
}

// The lowest face of a flat mesh (z = 0) holding the point (x, y), exactly (grid coordinates).
std::int32_t lowestFaceAt(const TriangleMesh& mesh, double x, double y) {
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        const Triangle& t = mesh.triangles[f];
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
            const Vec3& a = mesh.positions[t[k]];
            const Vec3& b = mesh.positions[t[(k + 1) % 3]];
            inside = inside && (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x()) >= 0;
        }
        if (inside)
            return static_cast<std::int32_t>(f);
    }
    return -1;
}

constexpr RayIndexLayout kLayouts[] = {RayIndexLayout::Copied, RayIndexLayout::Compact,
                                       RayIndexLayout::Bvh4, RayIndexLayout::Morton,
                                       RayIndexLayout::Quads};

} // namespace

class TestRayCaster : public QObject {
    Q_OBJECT
private slots:
    void hitIsExactInDouble() {
        // Far from the origin, where float alone would lose the sub-micrometre digits.
        TriangleMesh mesh = plate(10, 1000.0, 123.456789);
        for (Vec3& p : mesh.positions)
            p += Vec3(50000.0, -20000.0, 0.0);
        const RayCaster caster(mesh);
        const Vec3 origin(50321.123456, -19654.654321, 500.0);
        const auto hit = caster.intersect(origin, Vec3(0, 0, -1));
        QVERIFY(hit.has_value());
        QVERIFY(std::abs(hit->point.z() - 123.456789) < 1e-9);
        QVERIFY(std::abs(hit->point.x() - origin.x()) < 1e-9);
        QVERIFY(std::abs(hit->distance - (500.0 - 123.456789)) < 1e-9);
        const Triangle& t = mesh.triangles[hit->face];
        const Vec3 fromBary = (1 - hit->u - hit->v) * mesh.positions[t[0]] +
                              hit->u * mesh.positions[t[1]] + hit->v * mesh.positions[t[2]];
        QVERIFY((fromBary - hit->point).norm() < 1e-9);
    }

    void missesAndRangeLimits() {
        const TriangleMesh mesh = plate(4, 100.0, 0.0);
        const RayCaster caster(mesh);
        QVERIFY(!caster.intersect({50, 50, 10}, {0, 0, 1}).has_value());       // pointing away
        QVERIFY(!caster.intersect({150, 50, 10}, {0, 0, -1}).has_value());     // beside the plate
        QVERIFY(!caster.intersect({50, 50, 10}, {0, 0, -1}, 5.0).has_value()); // too short
        QVERIFY(caster.intersect({50, 50, 10}, {0, 0, -2}, 5.1).has_value());  // t in units of dir
        QVERIFY(!caster.intersect({50, 50, 10}, {0, 0, 0}).has_value());       // no direction
        QVERIFY(caster.occluded({50, 50, 10}, {0, 0, -1}, 20.0));
        QVERIFY(!caster.occluded({50, 50, 10}, {0, 0, -1}, 9.0));
    }

    void closestPointMatchesBruteForce() {
        TriangleMesh mesh = plate(8, 100.0, 0.0);
        // Bend the plate into a roof so the closest feature is sometimes an edge.
        for (Vec3& p : mesh.positions)
            p.z() = -std::abs(p.x() - 50.0) * 0.5;
        const RayCaster caster(mesh);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> coord(-50.0, 150.0);
        for (int trial = 0; trial < 200; ++trial) {
            const Vec3 q(coord(rng), coord(rng), coord(rng) * 0.3);
            const ClosestPoint cp = caster.closestPoint(q);
            // Brute force over dense samples of every triangle gives an upper bound.
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
                const Triangle& t = mesh.triangles[f];
                for (int a = 0; a <= 20; ++a)
                    for (int b = 0; a + b <= 20; ++b) {
                        const Vec3 p = mesh.positions[t[0]] +
                                       a / 20.0 * (mesh.positions[t[1]] - mesh.positions[t[0]]) +
                                       b / 20.0 * (mesh.positions[t[2]] - mesh.positions[t[0]]);
                        best = std::min(best, (p - q).norm());
                    }
            }
            QVERIFY(cp.face >= 0);
            QVERIFY(cp.distance <= best + 1e-9);
            QVERIFY(cp.distance >= best - 1.0); // within the sampling resolution
            QVERIFY(std::abs((cp.point - q).norm() - cp.distance) < 1e-9);
        }
    }

    void raysThroughSharedEdgesAndVerticesHit() {
        // Exactly through grid vertices and along shared edges: robust traversal must not let
        // these slip between the faces.
        const TriangleMesh mesh = plate(10, 100.0, 0.0);
        const RayCaster caster(mesh);
        for (int i = 1; i < 10; ++i)
            for (int j = 1; j < 10; ++j) {
                QVERIFY(caster.intersect({10.0 * i, 10.0 * j, 50}, {0, 0, -1}).has_value());
                QVERIFY(caster.intersect({10.0 * i + 5.0, 10.0 * j, 50}, {0, 0, -1}).has_value());
                QVERIFY(caster.occluded({10.0 * i, 10.0 * j + 5.0, 50}, {0, 0, -1}, 100.0));
            }
    }

    // The packet query answers as the one-ray query does, segment for segment: rays from points
    // of a bumpy roof to one camera (coherent, as coverage casts them), at random, through grid
    // vertices and edges, ending just short of or just past the surface, and degenerate ones.
    void occludedManyMatchesOneByOne() {
        TriangleMesh mesh = plate(24, 100.0, 0.0);
        for (Vec3& p : mesh.positions)
            p.z() = -std::abs(p.x() - 50.0) * 0.5 + 3.0 * std::sin(p.y() * 0.2);
        const RayCaster caster(mesh);
        std::mt19937 rng(16);
        std::uniform_real_distribution<double> coord(-20.0, 120.0), uni(0.0, 1.0);
        const Vec3 camera(40.0, 60.0, 80.0);
        std::vector<Segment> segments;
        for (int i = 0; i < 1500; ++i) {
            const Vec3 p(coord(rng), coord(rng), 40.0 * uni(rng) - 30.0);
            switch (i % 5) {
            case 0: // to the camera, as coverage asks
            case 1:
                segments.push_back({p, camera - p, 1.0, 1e-3 * uni(rng)});
                break;
            case 2: // anywhere
                segments.push_back({p, Vec3(coord(rng), coord(rng), coord(rng)) - p, uni(rng)});
                break;
            case 3: { // straight down onto a grid vertex or edge, ending near the surface
                const Vec3 q(100.0 / 24 * std::floor(coord(rng) / 4), 100.0 / 24 * 7, 50.0);
                const double surface = -std::abs(q.x() - 50.0) * 0.5 + 3.0 * std::sin(q.y() * 0.2);
                const double depth = 50.0 - surface + (uni(rng) - 0.5) * 2.0;
                segments.push_back({q, Vec3(0, 0, -depth), 1.0});
                break;
            }
            default: // degenerate: no direction, a NaN, beyond Embree's range
                if (i % 15 == 4)
                    segments.push_back({p, Vec3::Zero(), 1.0});
                else if (i % 15 == 9)
                    segments.push_back({p, Vec3(0, 0, std::nan("")), 1.0});
                else
                    segments.push_back({Vec3(1e30, 0, 0), Vec3(0, 0, -1), 1.0});
            }
        }
        std::vector<std::uint8_t> blocked(segments.size(), 7);
        caster.occluded(segments.data(), segments.size(), blocked.data());
        std::size_t hits = 0;
        for (std::size_t i = 0; i < segments.size(); ++i) {
            const Segment& s = segments[i];
            const bool one = caster.occluded(s.origin, s.direction, s.tMax, s.tMin);
            QVERIFY2(blocked[i] == (one ? 1 : 0), qPrintable(QString("segment %1").arg(i)));
            hits += one;
        }
        QVERIFY(hits > 100 && hits < segments.size() - 100); // both answers well represented
    }

    void occludedTowardsMatchesItsSegments() {
        // Points above, on and below a folded surface, towards one camera; picked through an
        // index list (not in order, some twice), one on the camera itself, one non-finite.
        TriangleMesh mesh = plate(24, 100.0, 0.0);
        for (Vec3& p : mesh.positions)
            p.z() = -std::abs(p.x() - 50.0) * 0.5 + 3.0 * std::sin(p.y() * 0.2);
        const RayCaster caster(mesh);
        std::mt19937 rng(18);
        std::uniform_real_distribution<double> coord(-20.0, 120.0), uni(0.0, 1.0);
        const Vec3 camera(40.0, 60.0, 80.0);
        std::vector<Vec3> points;
        for (int i = 0; i < 1200; ++i)
            points.emplace_back(coord(rng), coord(rng), 40.0 * uni(rng) - 30.0);
        points.push_back(camera);
        points.emplace_back(std::nan(""), 0.0, 0.0);
        std::vector<std::uint32_t> indices;
        for (std::uint32_t i = 0; i < points.size(); ++i)
            indices.push_back((i * 7u) % static_cast<std::uint32_t>(points.size()));
        indices.push_back(3);
        const double offset = 0.05;
        std::vector<std::uint8_t> blocked(indices.size(), 7);
        caster.occludedTowards(points.data(), indices.data(), indices.size(), camera, offset,
                               blocked.data());
        std::vector<Segment> segments;
        for (const std::uint32_t i : indices) {
            const Vec3 toCamera = camera - points[i];
            segments.push_back({points[i], toCamera, 1.0, offset / toCamera.norm()});
        }
        std::vector<std::uint8_t> expected(segments.size(), 7);
        caster.occluded(segments.data(), segments.size(), expected.data());
        QCOMPARE(blocked, expected);
        const auto hits = std::count(blocked.begin(), blocked.end(), std::uint8_t{1});
        QVERIFY(hits > 100 && hits < static_cast<long>(blocked.size()) - 100);
    }

    // Rays through a shared vertex or edge meet several faces at one point: each layout reports
    // the lowest face number among them (not whichever its traversal reached first), straight
    // down and slanted, and closestPoint does the same for a point above a vertex.
    void tiesGoToTheLowestFace() {
        const TriangleMesh mesh = shuffledPlate(12, 120.0, 3);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> tilt(-30.0, 30.0);
        for (const RayIndexLayout layout : kLayouts) {
            const RayCaster caster(mesh, {layout});
            for (int i = 1; i < 24; ++i)
                for (int j = 1; j < 24; ++j) {
                    // Vertices, and the midpoints of the edges along, across and diagonal.
                    const double x = 5.0 * i, y = 5.0 * j;
                    const std::int32_t want = lowestFaceAt(mesh, x, y);
                    for (const Vec3& above : {Vec3(x, y, 40.0), Vec3(x + tilt(rng), y, 40.0)}) {
                        const auto hit = caster.intersect(above, Vec3(x, y, 0.0) - above);
                        QVERIFY(hit.has_value());
                        QCOMPARE(hit->face, want);
                        QVERIFY((hit->point - Vec3(x, y, 0.0)).norm() < 1e-9);
                    }
                    if (i % 2 == 0 && j % 2 == 0) // every face of the fan exactly 7 away
                        QCOMPARE(caster.closestPoint({x, y, 7.0}).face, want);
                }
        }
    }

    // A needle face pointing at a tie does not take part in it: the crossing lies within the
    // tolerance of its two long edges' lines (they meet at an angle of ~1e-7 rad), but 45 mm
    // beyond its tip. It has the lowest number and shares the leaf, so a rule testing the edge
    // lines alone reported it, and which far faces a leaf holds depends on the layout.
    void aNeedlePointingAtATieIsNotInIt() {
        TriangleMesh mesh;
        mesh.positions = {{-100.0, 5.0 - 3e-6, 0.0}, {-40.0, 5.0, 0.0}, {-100.0, 5.0 + 3e-6, 0.0},
                          {0.0, 0.0, 0.0},           {10.0, 0.0, 0.0},  {10.0, 10.0, 0.0},
                          {0.0, 10.0, 0.0}};
        mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {3, 5, 6}};
        for (const RayIndexLayout layout : kLayouts) {
            const RayCaster caster(mesh, {layout});
            for (const Vec3& above : {Vec3(5.0, 5.0, 30.0), Vec3(-5.0, 5.0, 30.0)}) {
                const auto hit = caster.intersect(above, Vec3(5.0, 5.0, 0.0) - above);
                QVERIFY(hit.has_value());
                QCOMPARE(hit->face, 1); // the lower of the two plate faces meeting there
                QVERIFY((hit->point - Vec3(5.0, 5.0, 0.0)).norm() < 1e-9);
            }
        }
    }

    // The point reported for a tie's winner lies on the ray, within the tolerance, when the
    // winner is a needle whose tip only comes within the tolerance of the crossing: the face's
    // point closest to the crossing, not its (u, v) clamped one after the other (which put it at
    // the needle's far end, 50 mm away; found in review).
    void aTiesNeedleReportsItsPointNearestTheRay() {
        for (const double width : {1e-6, 2e-4}) {
            const double gap = 1e-4, length = 50.0; // the tolerance here is about 1.7e-4 mm
            TriangleMesh mesh;
            mesh.positions = {{5.0, 5.0 + gap, 0.0},
                              {5.0 + length, 5.0 + gap, 0.0},
                              {5.0 + length, 5.0 + gap + width, 0.0},
                              {0.0, 0.0, 0.0},
                              {10.0, 0.0, 0.0},
                              {10.0, 10.0, 0.0},
                              {0.0, 10.0, 0.0}};
            mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {3, 5, 6}};
            for (const RayIndexLayout layout : kLayouts) {
                const RayCaster caster(mesh, {layout});
                const Vec3 above(5.0, 5.0, 30.0), down = Vec3(5.0, 5.0, 0.0) - above;
                const auto hit = caster.intersect(above, down);
                QVERIFY(hit.has_value());
                QVERIFY2((hit->point - (above + hit->distance * down)).norm() < 1e-3,
                         qPrintable(QString::number(hit->face)));
                QVERIFY((hit->point - Vec3(5.0, 5.0, 0.0)).norm() < 1e-3);
            }
        }
    }

    // Every layout answers every query the same, bit for bit, on a bumpy roof: slanted random
    // rays, rays straight down through vertices and slanted through edge midpoints (ties),
    // occlusion and closest points. Where one layout misses and the other hits, nothing is
    // compared: slanted rays aimed exactly at a vertex or an edge slip through the surface now
    // and then in Embree's float test (at a vertex about one in 200 with the copied leaves, one
    // in 600 with the compact or 4-wide trees), and no tie rule can mend a miss.
    void everyLayoutGivesTheSameAnswers() {
        TriangleMesh mesh = plate(30, 100.0, 0.0);
        for (Vec3& p : mesh.positions)
            p.z() = -std::abs(p.x() - 50.0) * 0.5 + 3.0 * std::sin(p.y() * 0.2);
        std::mt19937 shuffle(9);
        std::shuffle(mesh.triangles.begin(), mesh.triangles.end(), shuffle);
        const RayCaster reference(mesh, {RayIndexLayout::Copied});
        for (const RayIndexLayout layout : kLayouts) {
            const RayCaster caster(mesh, {layout});
            std::mt19937 rng(21);
            std::uniform_real_distribution<double> coord(-20.0, 120.0);
            std::uniform_int_distribution<std::size_t> vertex(0, mesh.positions.size() - 1);
            int misses = 0, compared = 0;
            for (int i = 0; i < 2000; ++i) {
                Vec3 origin(coord(rng), coord(rng), 60.0 + coord(rng));
                Vec3 target(coord(rng), coord(rng), -20.0);
                const Triangle& t = mesh.triangles[vertex(rng) % mesh.triangleCount()];
                if (i % 3 == 1) { // straight down through a vertex
                    target = mesh.positions[t[0]];
                    origin = target + Vec3(0, 0, 50.0);
                } else if (i % 3 == 2) { // slanted through the middle of an edge
                    target = 0.5 * (mesh.positions[t[1]] + mesh.positions[t[2]]);
                }
                const auto want = reference.intersect(origin, target - origin);
                const auto got = caster.intersect(origin, target - origin);
                misses += got.has_value() != want.has_value();
                if (got && want) {
                    QCOMPARE(got->face, want->face);
                    QVERIFY(got->u == want->u && got->v == want->v); // bit for bit
                    QVERIFY(got->distance == want->distance);
                    QCOMPARE(caster.occluded(origin, target - origin, 0.999),
                             reference.occluded(origin, target - origin, 0.999));
                    ++compared;
                }
                const ClosestPoint near = caster.closestPoint(origin - Vec3(0, 0, 60.0));
                const ClosestPoint nearWant = reference.closestPoint(origin - Vec3(0, 0, 60.0));
                QCOMPARE(near.face, nearWant.face);
                QVERIFY(near.point == nearWant.point);
            }
            QVERIFY2(misses < 20 && compared > 1000, qPrintable(QString::number(misses)));
        }
    }

    void panelMeshBuildsCasterOnce() {
        const PanelMesh panel(plate(2, 10.0, 0.0));
        const RayCaster* first = &panel.rayCaster();
        QCOMPARE(&panel.rayCaster(), first);
        QVERIFY(first->intersect({5, 5, 5}, {0, 0, -1}).has_value());
    }
};

QTEST_APPLESS_MAIN(TestRayCaster)
#include "test_ray_caster.moc"
