// Coverage evaluation against analytic areas: tilings of a plate, a shadowing wall, the
// incidence and depth limits, overlap counts and uncovered patches.

#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "planning/camera_model.h"
#include "planning/coverage.h"
#include "planning/coverage_model.h"
#include "planning/viewpoint.h"
#include "samples/samples.h"
#include "test_meshes.h"
#include "traced_coverage.h"

#include <QTest>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

using namespace geocover;
using namespace geocover::planning;
using geometry::TriangleMesh;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using testing::plate;

std::unique_ptr<geometry::PanelMesh> panel(TriangleMesh mesh) {
    geometry::cleanupMesh(mesh);
    return std::make_unique<geometry::PanelMesh>(std::move(mesh));
}

ViewpointPose lookingDown(double x, double y, double d0, double z = 0.0) {
    return viewpointAt({x, y, z}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, d0);
}

// nx × ny viewpoints at steps (sx, sy), the first node at (x0, y0), looking straight down.
std::vector<ViewpointPose> grid(double x0, double y0, double sx, double sy, int nx, int ny,
                                double d0) {
    std::vector<ViewpointPose> poses;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            poses.push_back(lookingDown(x0 + i * sx, y0 + j * sy, d0));
    return poses;
}

// A plate of nx × ny footprints of a pf-1 camera, its mesh edges on the footprint borders (the
// samples of a face then fall wholly inside or outside every footprint).
struct Tiling {
    CameraModel camera;
    double w = 0, h = 0;
    std::unique_ptr<geometry::PanelMesh> mesh;
    std::vector<ViewpointPose> poses; // row by row: index j·nx + i
};

Tiling tiling(int nx, int ny) {
    Tiling t;
    t.camera.projectionFactor = 1.0;
    t.w = t.camera.footprintWidthMm();
    t.h = t.camera.footprintHeightMm();
    t.mesh = panel(plate(0, nx * t.w, 0, ny * t.h, 16 * nx, 10 * ny));
    t.poses = grid(t.w / 2, t.h / 2, t.w, t.h, nx, ny, t.camera.standoffMm);
    return t;
}

bool near(double a, double b, double tol) {
    return std::abs(a - b) <= tol;
}

Vec3 centroid(const geometry::PanelMesh& mesh, std::int32_t f) {
    const auto& t = mesh.triangle(f);
    return (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
}

} // namespace

class TestCoverage : public QObject {
    Q_OBJECT
private slots:
    void overlappingGridCoversThePlate() {
        CameraModel cam;
        cam.projectionFactor = 0.9;
        const double ph = cam.stepHorizontalMm(), pv = cam.stepVerticalMm();
        const double width = 600, height = 400;
        const auto mesh = panel(plate(0, width, 0, height, 60, 40));
        const int nx = static_cast<int>(std::ceil(width / ph));
        const int ny = static_cast<int>(std::ceil(height / pv));
        const auto poses = grid(ph / 2, pv / 2, ph, pv, nx, ny, cam.standoffMm);
        const CoverageResult r = evaluateCoverage(*mesh, poses, cam);
        QVERIFY2(r.coverage >= 0.99, qPrintable(QString::number(r.coverage)));
        QVERIFY(near(r.areaMm2, width * height, 1e-6));
        QCOMPARE(r.viewpoints, poses.size());
        QVERIFY(r.samples >= mesh->faceCount());
        QVERIFY(r.meanOverlap > 1.0); // pf < 1 overlaps
        QVERIFY(r.uncovered.empty());
        QCOMPARE(r.faceCoverage.size(), mesh->faceCount());
        QCOMPARE(r.faceViewCount.size(), mesh->faceCount());
    }

    void removingAViewpointRemovesItsShare() {
        Tiling t = tiling(4, 4);
        const double area = t.mesh->area();
        const CoverageResult full = evaluateCoverage(*t.mesh, t.poses, t.camera);
        QVERIFY2(full.coverage > 1 - 1e-9, qPrintable(QString::number(full.coverage, 'g', 12)));
        QVERIFY(near(full.meanOverlap, 1.0, 1e-9));   // gap-free and overlap-free
        t.poses.erase(t.poses.begin() + (1 * 4 + 2)); // (2, 1): interior
        const CoverageResult holed = evaluateCoverage(*t.mesh, t.poses, t.camera);
        const double share = t.w * t.h / area;
        QVERIFY2(near(full.coverage - holed.coverage, share, 1e-9),
                 qPrintable(QString::number(full.coverage - holed.coverage - share)));
        QCOMPARE(holed.uncovered.size(), std::size_t(1));
        QVERIFY(near(holed.uncovered[0].areaMm2, t.w * t.h, 1e-6));
        QVERIFY((holed.uncovered[0].centroid - Vec3(2.5 * t.w, 1.5 * t.h, 0)).norm() < 1e-6);
        QVERIFY(near(holed.overlapHistogramMm2[0], t.w * t.h, 1e-6));
    }

    void coarseFacesKeepTheirHeatBySample() {
        // A plate of two long triangles (a coarse CAD tessellation) and one camera near a
        // corner: the heat map of each face follows its samples, so exactly the sub-triangles
        // inside the footprint are seen, and they add up to the covered area.
        CameraModel cam;
        const auto mesh = panel(plate(0, 1200, 0, 800, 1, 1));
        const Vec3 c(300.0, 250.0, 0.0);
        const auto poses = std::vector{lookingDown(c.x(), c.y(), cam.standoffMm)};
        const CoverageResult r = evaluateCoverage(*mesh, poses, cam);
        QCOMPARE(r.sampleHeat.size(), mesh->faceCount());
        const double halfW = cam.footprintWidthMm() / 2, halfH = cam.footprintHeightMm() / 2;
        double seenArea = 0.0;
        for (const FaceSampleHeat& h : r.sampleHeat) {
            QVERIFY(h.k > 10);
            QCOMPARE(h.views.size(), static_cast<std::size_t>(h.k * h.k));
            const auto& t = mesh->triangle(h.face);
            const Vec3& a = mesh->position(t[0]);
            const Vec3 e1 = mesh->position(t[1]) - a, e2 = mesh->position(t[2]) - a;
            const double cellArea = mesh->faceArea(h.face) / (h.k * h.k);
            const double margin = 1.5 * std::sqrt(2.0 * cellArea); // a cell's size
            for (std::int32_t i = 0; i < h.k * h.k; ++i) {
                Vec3 centre = Vec3::Zero();
                for (const auto& w : subTriangle(h.k, i))
                    centre += (a + w[0] * e1 + w[1] * e2) / 3.0;
                const double dx = std::abs(centre.x() - c.x()), dy = std::abs(centre.y() - c.y());
                const bool inside = dx < halfW - margin && dy < halfH - margin;
                const bool outside = dx > halfW + margin || dy > halfH + margin;
                const std::uint16_t v = h.views[static_cast<std::size_t>(i)];
                QVERIFY2(!inside || v == 1,
                         qPrintable(QString("cell %1 inside, views %2").arg(i).arg(v)));
                QVERIFY2(!outside || v == 0,
                         qPrintable(QString("cell %1 outside, views %2").arg(i).arg(v)));
                seenArea += v == 1 ? cellArea : 0.0;
            }
        }
        QVERIFY2(near(seenArea, r.coveredAreaMm2, 1e-6 * r.areaMm2),
                 qPrintable(QString("%1 vs %2").arg(seenArea).arg(r.coveredAreaMm2)));
        // The sub-triangles tile the face: their areas add up and the corners are the face's.
        for (const std::int32_t k : {1, 2, 5}) {
            double area = 0.0;
            for (std::int32_t i = 0; i < k * k; ++i) {
                const auto w = subTriangle(k, i);
                area += std::abs((w[1][0] - w[0][0]) * (w[2][1] - w[0][1]) -
                                 (w[2][0] - w[0][0]) * (w[1][1] - w[0][1])) /
                        2.0;
            }
            QVERIFY(near(area, 0.5, 1e-12));
            for (std::int32_t i = 0; i < k * k; ++i) {
                const auto w = subTriangle(k, i);
                QCOMPARE(subTriangleAt(k, (w[0][0] + w[1][0] + w[2][0]) / 3,
                                       (w[0][1] + w[1][1] + w[2][1]) / 3),
                         i);
            }
        }
        // A fine tessellation has no face with more than one sample: nothing extra to keep.
        const auto fine = panel(plate(0, 1200, 0, 800, 300, 200));
        QVERIFY(evaluateCoverage(*fine, poses, cam).sampleHeat.empty());
    }

    void faceIsCutByItsLongestEdgeOverTheSpacing() {
        // A 30-40-50 triangle is cut k × k, k = ⌈50 / spacing⌉: one sample up to a spacing of
        // exactly 50, four just below it (by 10⁻¹³: the shortcut that settles one sample
        // without a root must not round that up), nine below 25.
        TriangleMesh m;
        m.positions = {{0, 0, 0}, {40, 0, 0}, {0, 30, 0}};
        m.triangles = {{0, 1, 2}};
        const auto mesh = panel(m);
        const CameraModel cam;
        const auto samplesAt = [&](double spacing) {
            CoverageOptions o;
            o.sampleSpacingMm = spacing;
            return CoverageModel(*mesh, cam, o).sampleCount();
        };
        QCOMPARE(samplesAt(50.0 * (1.0 + 1e-9)), std::size_t{1});
        QCOMPARE(samplesAt(50.0), std::size_t{1});
        QCOMPARE(samplesAt(50.0 * (1.0 - 1e-13)), std::size_t{4});
        QCOMPARE(samplesAt(25.0), std::size_t{4});
        QCOMPARE(samplesAt(25.0 * (1.0 - 1e-13)), std::size_t{9});
    }

    void partialCoverageIsMeasuredAcrossFaces() {
        // Footprint borders crossing the faces: the sampled area converges on the exact one.
        CameraModel cam;
        const auto mesh = panel(plate(0, 600, 0, 400, 37, 23));
        const auto poses = std::vector{lookingDown(211.3, 187.7, cam.standoffMm)};
        CoverageOptions fine;
        fine.sampleSpacingMm = 1.0;
        const CoverageResult r = evaluateCoverage(*mesh, poses, cam, fine);
        const double exact = cam.footprintWidthMm() * cam.footprintHeightMm();
        QVERIFY2(near(r.coveredAreaMm2, exact, 0.003 * exact),
                 qPrintable(QString::number(r.coveredAreaMm2 / exact - 1)));
        const CoverageResult coarse = evaluateCoverage(*mesh, poses, cam);
        QVERIFY2(near(coarse.coveredAreaMm2, exact, 0.03 * exact),
                 qPrintable(QString::number(coarse.coveredAreaMm2 / exact - 1)));
    }

    void wallShadowsItsStrip() {
        // Two cameras, far apart; a wall in the plane x = xw, heights [z1, z2], beside camera B
        // casts a shadow strip u = x − xB in [w/(1 − z1/d0), w/(1 − z2/d0)] (w = xw − xB).
        CameraModel cam;
        const double d0 = cam.standoffMm, xB = 450, yB = 200, w = 30, z1 = 50, z2 = 150;
        TriangleMesh scene = plate(0, 600, 0, 400, 60, 40);
        TriangleMesh wall = plate(-100, 500, z1, z2, 60, 10); // (y, z) in the plane x = xw
        for (Vec3& p : wall.positions)
            p = Vec3(xB + w, p.x(), p.y());
        geometry::appendMesh(scene, wall);
        const auto withWall = panel(scene);
        const auto bare = panel(plate(0, 600, 0, 400, 60, 40));
        const std::vector poses{lookingDown(150, yB, d0), lookingDown(xB, yB, d0)};

        CoverageOptions options;
        options.sampleSpacingMm = 1.0;
        options.faceMask.resize(withWall->faceCount());
        for (std::size_t f = 0; f < withWall->faceCount(); ++f)
            options.faceMask[f] = withWall->faceNormal(static_cast<std::int32_t>(f)).z() > 0.5;
        const CoverageResult shadowed = evaluateCoverage(*withWall, poses, cam, options);
        CoverageOptions bareOptions;
        bareOptions.sampleSpacingMm = 1.0;
        const CoverageResult open = evaluateCoverage(*bare, poses, cam, bareOptions);
        QVERIFY(near(shadowed.areaMm2, 600.0 * 400.0, 1e-6)); // the wall is masked out
        const double uNear = w / (1 - z1 / d0),
                     uFar = std::min(w / (1 - z2 / d0), cam.footprintWidthMm() / 2);
        const double shadow = (uFar - uNear) * cam.footprintHeightMm();
        const double drop = open.coveredAreaMm2 - shadowed.coveredAreaMm2;
        QVERIFY2(near(drop, shadow, 0.02 * shadow),
                 qPrintable(QString("drop %1, shadow %2").arg(drop).arg(shadow)));
        // Without occlusion tests the wall changes nothing.
        options.checkOcclusion = false;
        const CoverageResult xray = evaluateCoverage(*withWall, poses, cam, options);
        QVERIFY(near(xray.coveredAreaMm2, open.coveredAreaMm2, 1e-6));
        // Unmasked, the wall's area counts (and, seen edge-on, stays uncovered).
        const CoverageResult all = evaluateCoverage(*withWall, poses, cam, bareOptions);
        QVERIFY(near(all.areaMm2, 600.0 * 400.0 + 600.0 * (z2 - z1), 1e-6));
        QVERIFY(near(all.coveredAreaMm2, shadowed.coveredAreaMm2, 1e-6));
    }

    void thinSolidSeenFromItsInspectedSide() {
        // The cylinder panel as a 5 mm solid: the back skin and side walls are never seen and do
        // not shadow the upper skin, so masked to the upper skin the solid is covered exactly as
        // the open sheet is.
        const auto sheet = panel(samples::makeSample("cylinder-cutouts"));
        const auto solid = panel(samples::makeSample("cylinder-cutouts", {5.0, 1.0}));
        const geometry::Aabb& box = sheet->bounds();
        const Vec3 axisPoint(box.center().x(), 0, box.max.z() - 1000.0);
        CameraModel cam;
        std::vector<ViewpointPose> poses;
        for (const double phiDeg : {-40.0, -20.0, 0.0, 20.0, 40.0})
            for (const double y : {0.1, 0.5, 0.9}) {
                const double phi = phiDeg * kDeg;
                const Vec3 n(std::sin(phi), 0, std::cos(phi));
                const Vec3 t(std::cos(phi), 0, -std::sin(phi));
                const Vec3 node =
                    axisPoint + 1000.0 * n + Vec3(0, box.min.y() + y * box.size().y(), 0);
                poses.push_back(viewpointAt(node, n, t, n.cross(t), cam.standoffMm));
            }
        CoverageOptions upper;
        upper.faceMask.resize(solid->faceCount());
        for (std::size_t f = 0; f < solid->faceCount(); ++f) {
            const auto face = static_cast<std::int32_t>(f);
            const Vec3 c = centroid(*solid, face) - axisPoint;
            const Vec3 radial = Vec3(c.x(), 0, c.z()).normalized();
            upper.faceMask[f] = std::hypot(c.x(), c.z()) > 1000.0 - 1.0 &&
                                solid->faceNormal(face).dot(radial) > 0.5;
        }
        const CoverageResult open = evaluateCoverage(*sheet, poses, cam);
        const CoverageResult masked = evaluateCoverage(*solid, poses, cam, upper);
        const CoverageResult whole = evaluateCoverage(*solid, poses, cam);
        QVERIFY(near(masked.areaMm2, sheet->area(), 1e-6 * sheet->area()));
        QVERIFY(open.coverage > 0.05);
        QVERIFY2(near(masked.coveredAreaMm2, open.coveredAreaMm2, 1e-6 * open.coveredAreaMm2),
                 qPrintable(QString("%1 %2").arg(masked.coveredAreaMm2).arg(open.coveredAreaMm2)));
        QVERIFY(near(whole.coveredAreaMm2, open.coveredAreaMm2, 1e-6 * open.coveredAreaMm2));
        QVERIFY(whole.coverage < 0.5 * masked.coverage);
        for (std::size_t f = 0; f < solid->faceCount(); ++f)
            if (!upper.faceMask[f])
                QCOMPARE(whole.faceViewCount[f], std::uint16_t(0));
    }

    // The samples each pose sees, culled by grid cell against its frustum, are exactly those a
    // test of every sample against the rules (frustum, depth band, incidence, free ray) keeps:
    // poses around a curved panel, straight and tilted, near and far, inside and outside.
    void frustumCullingDropsNoSample() {
        geometry::TriangleMesh m = samples::makeSample("hemisphere", {0.0, 3.0});
        const auto mesh = panel(std::move(m));
        const CameraModel cam;
        const CoverageModel model(*mesh, cam);
        const geometry::Aabb& box = mesh->bounds();
        const Vec3 centre(box.center().x(), box.center().y(), box.min.z());
        const double radius = 0.5 * box.size().x();
        std::mt19937 rng(18);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        const auto randomUnit = [&] {
            Vec3 v;
            do
                v = Vec3(unit(rng), unit(rng), unit(rng));
            while (v.norm() < 0.1 || v.norm() > 1.0);
            return Vec3(v.normalized());
        };
        std::vector<ViewpointPose> poses;
        std::vector<std::uint32_t> expected(model.sampleCount(), 0), seen;
        std::size_t total = 0;
        for (int k = 0; k < 60; ++k) {
            Vec3 n = randomUnit();
            n.z() = std::abs(n.z());
            const Vec3 target = centre + radius * n.normalized();
            // Tilted up to ~50° off the normal, at 0.8–1.2 d0, some from inside the dome.
            const Vec3 axis = -(n + 0.6 * randomUnit()).normalized();
            const double dist =
                cam.standoffMm * (k % 7 == 0 ? -1.0 : 0.8 + 0.4 * (unit(rng) + 1) / 2);
            ViewpointPose pose;
            pose.axis = axis;
            pose.position = target - dist * axis;
            pose.right = axis.cross(randomUnit()).normalized();
            pose.up = pose.right.cross(pose.axis);
            poses.push_back(pose);
            const std::vector<std::uint32_t> brute = testing::tracedVisible(model, pose);
            for (const std::uint32_t i : brute)
                ++expected[i];
            model.visibleSamples(pose, seen);
            QCOMPARE(seen, brute);
            total += brute.size();
        }
        QVERIFY2(total > 20000, qPrintable(QString::number(total))); // the poses see the panel
        QCOMPARE(model.viewCounts(poses), expected);
    }

    void incidenceLimit() {
        // A 30 mm plate on the axis at d0, its normal 70° from the direction to the camera
        // (±3° across the plate).
        CameraModel cam;
        const double tilt = 70 * kDeg;
        TriangleMesh small = plate(-15, 15, -15, 15, 6, 6);
        for (Vec3& p : small.positions) // rotate about x: normal (0, 0, 1) → (0, sin, cos)
            p = Vec3(p.x(), p.y() * std::cos(tilt), -p.y() * std::sin(tilt));
        const auto mesh = panel(small);
        const std::vector poses{lookingDown(0, 0, cam.standoffMm)};
        CoverageOptions options;
        options.maxIncidenceDeg = 60;
        QCOMPARE(evaluateCoverage(*mesh, poses, cam, options).coverage, 0.0);
        options.maxIncidenceDeg = 80;
        QCOMPARE(evaluateCoverage(*mesh, poses, cam, options).coverage, 1.0);
    }

    void depthBand() {
        CameraModel cam;
        const auto mesh = panel(plate(0, 600, 0, 400, 60, 40));
        CoverageOptions options;
        options.sampleSpacingMm = 1.0;
        const double area = cam.footprintWidthMm() * cam.footprintHeightMm();
        const auto at = [&](double distance) {
            return evaluateCoverage(*mesh, {lookingDown(300, 200, distance)}, cam, options);
        };
        QCOMPARE(at(2 * cam.standoffMm).coveredAreaMm2, 0.0);
        QVERIFY(near(at(1.2 * cam.standoffMm).coveredAreaMm2, 1.44 * area, 0.003 * area));
        QCOMPARE(at(1.3 * cam.standoffMm).coveredAreaMm2, 0.0); // beyond d0·(1 + 0.25)
        options.depthTolerance = 0.35;
        QVERIFY(near(at(1.3 * cam.standoffMm).coveredAreaMm2, 1.69 * area, 0.003 * area));
    }

    void bothSides() {
        CameraModel cam;
        const auto mesh = panel(plate(0, 600, 0, 400, 60, 40));
        // From below, looking up at the side the normals turn away from.
        const std::vector poses{
            viewpointAt({300, 200, 0}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, cam.standoffMm)};
        CoverageOptions options;
        options.sampleSpacingMm = 2.0;
        QCOMPARE(evaluateCoverage(*mesh, poses, cam, options).coverage, 0.0);
        options.bothSides = true;
        const double area = cam.footprintWidthMm() * cam.footprintHeightMm();
        QVERIFY(
            near(evaluateCoverage(*mesh, poses, cam, options).coveredAreaMm2, area, 0.005 * area));
    }

    void identicalViewpointsOverlapTwice() {
        Tiling t = tiling(3, 3);
        const std::vector poses{t.poses[4], t.poses[4]};
        const CoverageResult r = evaluateCoverage(*t.mesh, poses, t.camera);
        QVERIFY(near(r.meanOverlap, 2.0, 1e-12));
        QCOMPARE(r.overlapHistogramMm2.size(), std::size_t(3));
        QVERIFY(near(r.overlapHistogramMm2[2], t.w * t.h, 1e-6));
        QCOMPARE(r.overlapHistogramMm2[1], 0.0);
        QVERIFY(near(r.overlapHistogramMm2[0], 8 * t.w * t.h, 1e-6));
        QVERIFY(near(r.coveredAreaMm2, t.w * t.h, 1e-6));
        const auto most = *std::max_element(r.faceViewCount.begin(), r.faceViewCount.end());
        QCOMPARE(most, std::uint16_t(2));
    }

    void uncoveredStripsAreSeparateRegions() {
        // 6 × 2 footprints; column 1 and columns 3–4 left out: two strips, the wider first.
        Tiling t = tiling(6, 2);
        std::vector<ViewpointPose> poses;
        for (int j = 0; j < 2; ++j)
            for (const int i : {0, 2, 5})
                poses.push_back(t.poses[j * 6 + i]);
        const CoverageResult r = evaluateCoverage(*t.mesh, poses, t.camera);
        QCOMPARE(r.uncovered.size(), std::size_t(2));
        const double strip = t.w * 2 * t.h;
        QVERIFY(near(r.uncovered[0].areaMm2, 2 * strip, 1e-6));
        QVERIFY(near(r.uncovered[1].areaMm2, strip, 1e-6));
        QVERIFY((r.uncovered[0].centroid - Vec3(4 * t.w, t.h, 0)).norm() < 1e-6);
        QVERIFY((r.uncovered[1].centroid - Vec3(1.5 * t.w, t.h, 0)).norm() < 1e-6);
        QCOMPARE(r.uncovered[0].faceCount, std::size_t(2 * 16 * 2 * 10 * 2));
        QCOMPARE(r.uncovered[1].faceCount, std::size_t(16 * 2 * 10 * 2));
        for (const UncoveredRegion& region : r.uncovered) {
            QVERIFY(region.seedFace >= 0);
            QCOMPARE(r.faceCoverage[region.seedFace], 0.0f);
        }
        QVERIFY(near(r.coverage, 0.5, 1e-9));
    }

    void cancellation() {
        Tiling t = tiling(4, 4);
        QVERIFY_THROWS_EXCEPTION(Cancelled, evaluateCoverage(*t.mesh, t.poses, t.camera, {},
                                                             [](double) { return false; }));
        std::vector<ViewpointPose> many;
        for (int k = 0; k < 40; ++k)
            many.insert(many.end(), t.poses.begin(), t.poses.end());
        int calls = 0;
        double last = -1;
        bool monotone = true;
        const auto stopLater = [&](double progress) {
            monotone = monotone && progress >= last && progress <= 1.0;
            last = progress;
            return ++calls < 3;
        };
        QVERIFY_THROWS_EXCEPTION(Cancelled,
                                 evaluateCoverage(*t.mesh, many, t.camera, {}, stopLater));
        QCOMPARE(calls, 3);
        QVERIFY(monotone);
        // Polled, never cancelled: the same answer as without a callback.
        const CoverageResult polled =
            evaluateCoverage(*t.mesh, many, t.camera, {}, [](double) { return true; });
        const CoverageResult plain = evaluateCoverage(*t.mesh, many, t.camera);
        QCOMPARE(polled.faceViewCount, plain.faceViewCount);
        QCOMPARE(polled.coveredAreaMm2, plain.coveredAreaMm2);
    }

    void noViewpoints() {
        const auto mesh = panel(plate(0, 600, 0, 400, 30, 20));
        const CoverageResult r = evaluateCoverage(*mesh, {}, CameraModel{});
        QCOMPARE(r.coverage, 0.0);
        QCOMPARE(r.coveredAreaMm2, 0.0);
        QCOMPARE(r.meanOverlap, 0.0);
        QCOMPARE(r.viewpoints, std::size_t(0));
        QCOMPARE(r.uncovered.size(), std::size_t(1));
        QVERIFY(near(r.uncovered[0].areaMm2, 600.0 * 400.0, 1e-6));
        QCOMPARE(r.uncovered[0].faceCount, mesh->faceCount());
        QVERIFY((r.uncovered[0].centroid - Vec3(300, 200, 0)).norm() < 1e-6);
        QVERIFY(near(r.overlapHistogramMm2[0], 600.0 * 400.0, 1e-6));
    }

    void deterministic() {
        CameraModel cam;
        const auto mesh = panel(plate(0, 600, 0, 400, 37, 23));
        std::vector<ViewpointPose> poses;
        for (int k = 0; k < 60; ++k) // a spiral of overlapping, slightly tilted views
            poses.push_back(
                viewpointAt({300 + 2.5 * k * std::cos(k), 200 + 2.0 * k * std::sin(k), 0},
                            Vec3(0.1 * std::sin(k), 0.1 * std::cos(k), 1).normalized(), {1, 0, 0},
                            {0, 1, 0}, cam.standoffMm));
        const CoverageResult a = evaluateCoverage(*mesh, poses, cam);
        for (int run = 0; run < 3; ++run) {
            const CoverageResult b = evaluateCoverage(*mesh, poses, cam);
            QCOMPARE(b.coveredAreaMm2, a.coveredAreaMm2);
            QCOMPARE(b.meanOverlap, a.meanOverlap);
            QCOMPARE(b.faceCoverage, a.faceCoverage);
            QCOMPARE(b.faceViewCount, a.faceViewCount);
            QCOMPARE(b.overlapHistogramMm2, a.overlapHistogramMm2);
        }
        QVERIFY(a.meanOverlap > 2.0);
    }

    void badInputIsRefused() {
        const auto mesh = panel(plate(0, 10, 0, 10, 1, 1));
        const std::vector poses{lookingDown(5, 5, 300)};
        CoverageOptions incidence;
        incidence.maxIncidenceDeg = 95;
        QVERIFY_THROWS_EXCEPTION(InputError, evaluateCoverage(*mesh, poses, {}, incidence));
        CoverageOptions depth;
        depth.depthTolerance = -0.1;
        QVERIFY_THROWS_EXCEPTION(InputError, evaluateCoverage(*mesh, poses, {}, depth));
        CoverageOptions mask;
        mask.faceMask = {1};
        QVERIFY_THROWS_EXCEPTION(InputError, evaluateCoverage(*mesh, poses, {}, mask));
        ViewpointPose nan = poses[0];
        nan.position.x() = std::nan("");
        QVERIFY_THROWS_EXCEPTION(InputError, evaluateCoverage(*mesh, {nan}, {}));
    }

    void heatmapColours() {
        // Every legend class has its own colour; none is the saved sets' yellow (235, 215, 40)
        // or the footprints' cyan, and uncovered is a saturated red, not a shade of grey.
        const HeatClass all[] = {HeatClass::OutsideZone, HeatClass::Uncoverable,
                                 HeatClass::Uncovered,   HeatClass::Once,
                                 HeatClass::Twice,       HeatClass::ThreeOrMore};
        for (const HeatClass a : all) {
            const auto c = heatmapColour(a);
            QVERIFY(!(c[0] > 200 && c[1] > 180 && c[2] < 100)); // not yellow
            QVERIFY(!(c[0] < 100 && c[1] > 180 && c[2] > 180)); // not cyan
            for (const HeatClass b : all)
                if (a != b)
                    QVERIFY(heatmapColour(a) != heatmapColour(b));
        }
        const auto red = heatmapColour(HeatClass::Uncovered);
        QVERIFY(red[0] > 200 && red[1] < 60 && red[2] < 60);
        QCOMPARE(heatmapColour(std::uint16_t(0)), red);
        QCOMPARE(heatmapColour(std::uint16_t(1)), heatmapColour(HeatClass::Once));
        QCOMPARE(heatmapColour(std::uint16_t(2)), heatmapColour(HeatClass::Twice));
        QCOMPARE(heatmapColour(std::uint16_t(500)), heatmapColour(HeatClass::ThreeOrMore));
        const auto outside = heatmapColour(HeatClass::OutsideZone);
        QVERIFY(outside[0] == outside[1] && outside[1] == outside[2]);
    }

    void heatClassesFollowZoneAndCoverability() {
        CoverageResult r;
        r.faceViewCount = {0, 0, 1, 2, 5, 3};
        r.faceUncoverable = {0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f};
        const std::vector<HeatClass> c = heatClasses(r, {1, 1, 1, 1, 1, 0});
        const std::vector<HeatClass> expected = {HeatClass::Uncovered,   HeatClass::Uncoverable,
                                                 HeatClass::Once,        HeatClass::Twice,
                                                 HeatClass::ThreeOrMore, HeatClass::OutsideZone};
        QVERIFY(c == expected);
    }
};

QTEST_APPLESS_MAIN(TestCoverage)
#include "test_coverage.moc"
