// The Quads ray index layout: faces paired into Embree quads, and every answer mapped back to
// the face it is on, the same as the triangle layout's on a corpus of ugly meshes.

#include "detail/quad_pairing.h"
#include "geometry/ray_caster.h"
#include "test_meshes.h"

#include <QTest>
#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace geocover::geometry;
using namespace geocover::testing;
using detail::Quad;
using detail::QuadPairing;

namespace {

struct Case {
    std::string name;
    TriangleMesh mesh;
};

// A mesh with one face whose corner repeats (a line, face 3): it must stay alone.
TriangleMesh withRepeatedCorner() {
    TriangleMesh m = flatGrid(4, 4, 40.0, 40.0);
    m.triangles.insert(m.triangles.begin() + 3, {m.triangles[3][0], m.triangles[3][0], 7});
    return m;
}

// The faces of a grid in a shuffled order: few neighbours in the face order share an edge.
TriangleMesh shuffledGrid() {
    TriangleMesh m = flatGrid(16, 16, 100.0, 100.0);
    std::mt19937 rng(3);
    std::shuffle(m.triangles.begin(), m.triangles.end(), rng);
    return m;
}

std::vector<Case> corpus() {
    TriangleMesh bumpy = flatGrid(24, 24, 100.0, 100.0);
    for (Vec3& p : bumpy.positions)
        p.z() = -std::abs(p.x() - 50.0) * 0.5 + 3.0 * std::sin(p.y() * 0.2);
    return {{"grid", flatGrid(12, 8, 120.0, 80.0)},
            {"bumpy roof", bumpy},
            {"shuffled grid", shuffledGrid()},
            {"slivers", sliverGrid(20, 10, 1000)},
            {"flipped (non-manifold)", flippedGrid(20, 12, 1000)},
            {"fin (non-manifold)", finGrid(20, 12, 1000)},
            {"saddle apex", apexFan(6, 0.35, -0.35)},
            {"sphere", icosphere(1000, 3)},
            {"repeated corner", withRepeatedCorner()}};
}

bool sameCornersTurned(const std::array<std::uint32_t, 3>& half, const Triangle& t) {
    for (int r = 0; r < 3; ++r)
        if (half[0] == static_cast<std::uint32_t>(t[r]) &&
            half[1] == static_cast<std::uint32_t>(t[(r + 1) % 3]) &&
            half[2] == static_cast<std::uint32_t>(t[(r + 2) % 3]))
            return true;
    return false;
}

bool sameCornerSet(std::array<std::uint32_t, 3> half, const Triangle& t) {
    std::array<std::uint32_t, 3> face{static_cast<std::uint32_t>(t[0]),
                                      static_cast<std::uint32_t>(t[1]),
                                      static_cast<std::uint32_t>(t[2])};
    std::sort(half.begin(), half.end());
    std::sort(face.begin(), face.end());
    return half == face;
}

bool repeatsCorner(const Triangle& t) {
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}

// A point inside face f at weights (u, v) of its 2nd and 3rd corner.
Vec3 pointOn(const TriangleMesh& m, std::int32_t f, double u, double v) {
    const Triangle& t = m.triangles[f];
    const Vec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    return a + u * (b - a) + v * (c - a);
}

Vec3 faceNormal(const TriangleMesh& m, std::int32_t f) {
    const Triangle& t = m.triangles[f];
    const Vec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    return (b - a).cross(c - a).normalized();
}

} // namespace

class TestRayCasterQuads : public QObject {
    Q_OBJECT
private slots:
    // Every face is in exactly one quad: the quad in its own slot, as its first half (v0, v1,
    // v3) with its own corners in its own turning order, or as the second half (v2, v3, v1) of
    // the quad in the slot before, sharing the diagonal v1 v3 with it, its own slot then
    // invalid; a face alone is the quad (a, b, c, c).
    void everyFaceIsInExactlyOneQuad() {
        for (const Case& c : corpus()) {
            const QuadPairing pairing(c.mesh);
            const std::uint32_t none = pairing.unusedVertex();
            QCOMPARE(none, static_cast<std::uint32_t>(c.mesh.positions.size()));
            const QByteArray what = QByteArray::fromStdString(c.name);
            QCOMPARE(pairing.slotCount(), c.mesh.triangleCount());
            std::vector<int> seen(c.mesh.triangleCount(), 0);
            std::size_t pairs = 0;
            for (std::uint32_t q = 0; q < pairing.slotCount(); ++q) {
                const Quad& quad = pairing.quads()[q];
                if (quad[0] == none) { // the second half of the quad before
                    QVERIFY2(q > 0 && pairing.paired(q - 1) && !pairing.paired(q), what);
                    QVERIFY2(quad == (Quad{none, none, none, none}), what);
                    continue;
                }
                const Triangle& first = c.mesh.triangles[q];
                ++seen[q];
                QVERIFY2(sameCornersTurned({quad[0], quad[1], quad[3]}, first), what);
                if (!pairing.paired(q)) {
                    QCOMPARE(quad[3], quad[2]);
                    QCOMPARE(quad[0], static_cast<std::uint32_t>(first[0]));
                    continue;
                }
                ++pairs;
                QVERIFY2(q + 1 < pairing.slotCount(), what);
                const Triangle& second = c.mesh.triangles[q + 1];
                ++seen[q + 1];
                QVERIFY2(sameCornerSet({quad[2], quad[3], quad[1]}, second), what);
                QVERIFY2(!repeatsCorner(first) && !repeatsCorner(second), what);
            }
            QVERIFY2(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }), what);
            QCOMPARE(pairing.pairCount(), pairs);
            if (c.name == "grid" || c.name == "bumpy roof") // written quad by quad: all paired
                QCOMPARE(2 * pairs, c.mesh.triangleCount());
            if (c.name == "repeated corner") // the line (face 3) stays alone, and so does 2
                QVERIFY(!pairing.paired(2) && !pairing.paired(3));
        }
    }

    // Embree's (u, v) on a quad picks the half: u + v <= 1 the first, else the second, whose
    // weights come back in its own face's corner order.
    void embreeWeightsMapToTheFace() {
        const TriangleMesh m = flatGrid(2, 1, 20.0, 10.0);
        const QuadPairing pairing(m);
        QCOMPARE(pairing.pairCount(), std::size_t{2});
        for (const std::uint32_t q : {0u, 2u}) {
            QVERIFY(pairing.paired(q));
            const Quad& quad = pairing.quads()[q];
            const Vec3 &p0 = m.positions[quad[0]], &p1 = m.positions[quad[1]],
                       &p3 = m.positions[quad[3]];
            for (const auto& [u, v] : {std::pair{0.2f, 0.3f}, std::pair{0.7f, 0.6f}}) {
                // Embree's quad point: p0 + u (p1 − p0) + v (p3 − p0) on the first half; on the
                // second, p2 + (1 − u)(p3 − p2) + (1 − v)(p1 − p2).
                const Vec3& p2 = m.positions[quad[2]];
                const Vec3 point = u + v <= 1.0f
                                       ? Vec3(p0 + u * (p1 - p0) + v * (p3 - p0))
                                       : Vec3(p2 + (1 - u) * (p3 - p2) + (1 - v) * (p1 - p2));
                const std::int32_t face = pairing.faceAt(q, u, v);
                QCOMPARE(face, static_cast<std::int32_t>(u + v <= 1.0f ? q : q + 1));
                const std::array<float, 2> w = pairing.faceWeights(m, q, u, v);
                QVERIFY((pointOn(m, face, w[0], w[1]) - point).norm() < 1e-5);
            }
        }
    }

    // A ray into the middle of either half reports that face, with the triangle layout's exact
    // weights and distance; one through the middle of a quad's diagonal reports the lower of
    // the two faces, as the tie rule says and the triangle layout does.
    void hitsOnEitherHalfAndOnTheDiagonal() {
        for (const Case& c : corpus()) {
            const TriangleMesh& m = c.mesh;
            const QuadPairing pairing(m);
            const RayCaster quads(m, {RayIndexLayout::Quads});
            const RayCaster triangles(m, {RayIndexLayout::Copied});
            const QByteArray what = QByteArray::fromStdString(c.name);
            for (std::uint32_t q = 0; q < pairing.slotCount(); ++q) {
                if (pairing.quads()[q][0] == pairing.unusedVertex())
                    continue;
                const auto first = static_cast<std::int32_t>(q);
                for (const std::int32_t f : {first, pairing.paired(q) ? first + 1 : -1}) {
                    if (f < 0 || repeatsCorner(m.triangles[f]))
                        continue;
                    const Vec3 target = pointOn(m, f, 1.0 / 3.0, 1.0 / 3.0);
                    const Vec3 origin = target + 50.0 * faceNormal(m, f);
                    const auto got = quads.intersect(origin, target - origin);
                    const auto want = triangles.intersect(origin, target - origin);
                    QVERIFY2(got && want, what);
                    QCOMPARE(got->face, want->face);
                    QCOMPARE(got->u, want->u);
                    QCOMPARE(got->v, want->v);
                    QCOMPARE(got->distance, want->distance);
                }
                if (!pairing.paired(q))
                    continue;
                const Quad& quad = pairing.quads()[q];
                const Vec3 mid = 0.5 * (m.positions[quad[1]] + m.positions[quad[3]]);
                const Vec3 origin = mid + 50.0 * faceNormal(m, first) + Vec3(1e-3, 2e-3, 0.0);
                const auto got = quads.intersect(origin, mid - origin);
                const auto want = triangles.intersect(origin, mid - origin);
                QCOMPARE(got.has_value(), want.has_value());
                if (got) {
                    QCOMPARE(got->face, want->face);
                    QCOMPARE(got->distance, want->distance);
                }
            }
        }
    }

    // Many random rays (a third aimed at vertices, a third at edge midpoints), occlusion and
    // closest points: the same faces, weights, distances and points in both layouts, bit for
    // bit. Where one layout's float test lets a ray aimed exactly at a vertex slip through (no
    // hit, or a farther face) and the other does not, no answer is compared; slips stay rare.
    void sameAnswersAsTheTriangleLayout() {
        for (const Case& c : corpus()) {
            const TriangleMesh& m = c.mesh;
            const RayCaster quads(m, {RayIndexLayout::Quads});
            const RayCaster triangles(m, {RayIndexLayout::Copied});
            const QByteArray what = QByteArray::fromStdString(c.name);
            const Aabb box = boundingBox(m);
            const double reach = 2.0 * box.diagonal() + 1.0;
            const double slack = 1e-6 * (box.diagonal() + 1.0);
            std::mt19937_64 rng(17);
            std::uniform_int_distribution<std::size_t> face(0, m.triangleCount() - 1);
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            const PanelMesh panel{TriangleMesh(m)};
            int rays = 0, slips = 0, fartherPoints = 0;
            for (int i = 0; i < 1500; ++i) {
                const auto f = static_cast<std::int32_t>(face(rng));
                const Triangle& t = m.triangles[f];
                const double u = unit(rng), v = unit(rng) * (1.0 - u);
                Vec3 target = pointOn(m, f, u, v);
                if (i % 3 == 1)
                    target = m.positions[t[i % 2]];
                else if (i % 3 == 2)
                    target = 0.5 * (m.positions[t[1]] + m.positions[t[2]]);
                const Vec3 dir(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
                const Vec3 origin = target + reach * dir.normalized();
                const auto got = quads.intersect(origin, target - origin);
                const auto want = triangles.intersect(origin, target - origin);
                ++rays;
                // A slip: one layout misses, or passes through to a farther face.
                const double length = (target - origin).norm();
                if (got.has_value() != want.has_value() ||
                    (got && std::abs(got->distance - want->distance) * length > slack)) {
                    ++slips;
                    continue;
                }
                if (got) {
                    QCOMPARE(got->face, want->face);
                    QCOMPARE(got->u, want->u);
                    QCOMPARE(got->v, want->v);
                    QCOMPARE(got->distance, want->distance);
                    QCOMPARE(got->point, want->point);
                }
                // Closest points: the quads' is the nearest face by brute force; the triangle
                // layout's the same, or farther where its tree misses the nearest face (found
                // here: a BVH8 of triangle4v beside a face whose corner repeats).
                const Vec3 p = box.center() + reach * 0.3 * (dir - Vec3(0.1, -0.2, 0.3));
                const ClosestPoint cq = quads.closestPoint(p), ct = triangles.closestPoint(p);
                double nearest = std::numeric_limits<double>::infinity();
                for (std::size_t g = 0; g < m.triangleCount(); ++g)
                    if (!repeatsCorner(m.triangles[g])) // a line: its point is a corner's
                        nearest = std::min(nearest, distanceToFace(panel, static_cast<int>(g), p));
                QVERIFY2(std::abs(cq.distance - nearest) <= 1e-9 * (1.0 + nearest), what);
                if (ct.distance != cq.distance) {
                    ++fartherPoints;
                    QVERIFY2(ct.distance > cq.distance, what);
                    continue;
                }
                QCOMPARE(cq.face, ct.face);
                QCOMPARE(cq.point, ct.point);
            }
            QVERIFY2(slips * 100 <= rays, what + ": " + QByteArray::number(slips) + " slips");
            QVERIFY2(fartherPoints == 0 || c.name == "repeated corner",
                     what + ": " + QByteArray::number(fartherPoints) + " closest points farther");
            // Occlusion: the same segments, one at a time and in packets.
            std::vector<Segment> segments;
            for (int i = 0; i < 200; ++i) {
                const Vec3 a = box.center() + reach * Vec3(unit(rng) - 0.5, unit(rng) - 0.5, 0.4);
                const Vec3 b = box.center() - reach * Vec3(unit(rng) - 0.5, unit(rng) - 0.5, 0.4);
                segments.push_back({a, b - a, 1.0, 0.0});
            }
            std::vector<std::uint8_t> gotBlocked(segments.size()), wantBlocked(segments.size());
            quads.occluded(segments.data(), segments.size(), gotBlocked.data());
            triangles.occluded(segments.data(), segments.size(), wantBlocked.data());
            QVERIFY2(gotBlocked == wantBlocked, what);
        }
    }
};

QTEST_GUILESS_MAIN(TestRayCasterQuads)
#include "test_ray_caster_quads.moc"
