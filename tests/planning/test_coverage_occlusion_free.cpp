// Coverage's proof that a panel hides none of its samples (CoverageModel::occlusionFree): where
// it holds, no sample ray is traced, and every answer must still be the one the rays give.

#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "planning/camera_model.h"
#include "planning/coverage.h"
#include "planning/coverage_model.h"
#include "samples/samples.h"
#include "test_meshes.h"
#include "traced_coverage.h"

#include <Eigen/Geometry>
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

std::unique_ptr<geometry::PanelMesh> panel(TriangleMesh mesh) {
    geometry::cleanupMesh(mesh);
    return std::make_unique<geometry::PanelMesh>(std::move(mesh));
}

// A plate of n × n quads over [−w, w]², lifted to z = slope·|x| (a valley along y when the
// slope is positive, a ridge when negative).
TriangleMesh vee(double w, int n, double slope) {
    TriangleMesh m = testing::plate(-w, w, -w, w, n, n);
    for (Vec3& p : m.positions)
        p.z() = slope * std::abs(p.x());
    return m;
}

// The mesh turned and shifted by a fixed, arbitrary rigid motion.
TriangleMesh moved(TriangleMesh m) {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
    for (Vec3& p : m.positions)
        p = turn * p + Vec3(123.4, -56.7, 890.1);
    return m;
}

// Poses aimed at random samples from up to ~45° off their normal, at 0.8–1.2 d0.
std::vector<ViewpointPose> tiltedPoses(const CoverageModel& model, int count) {
    std::mt19937 rng(18);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::normal_distribution<double> gauss;
    std::uniform_int_distribution<std::uint32_t> sample(
        0, static_cast<std::uint32_t>(model.sampleCount() - 1));
    const auto randomUnit = [&] { // isotropic: a normalised Gaussian vector
        return Vec3(Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized());
    };
    std::vector<ViewpointPose> poses;
    for (int k = 0; k < count; ++k) {
        const std::uint32_t i = sample(rng);
        ViewpointPose pose;
        pose.axis = -(model.sampleNormal(i) + 0.7 * randomUnit()).normalized();
        const double dist = model.camera().standoffMm * (1.0 + 0.2 * unit(rng));
        pose.position = model.samplePoint(i) - dist * pose.axis;
        pose.right = pose.axis.cross(randomUnit()).normalized();
        pose.up = pose.right.cross(pose.axis);
        poses.push_back(pose);
    }
    return poses;
}

// visibleSamples and viewCounts against the traced rules, pose by pose; returns the total seen.
std::size_t compareWithRays(const CoverageModel& model) {
    const std::vector<ViewpointPose> poses = tiltedPoses(model, 40);
    std::vector<std::uint32_t> expected(model.sampleCount(), 0), seen;
    std::size_t total = 0;
    for (const ViewpointPose& pose : poses) {
        const std::vector<std::uint32_t> traced = testing::tracedVisible(model, pose);
        model.visibleSamples(pose, seen);
        if (seen != traced)
            return 0;
        for (const std::uint32_t i : traced)
            ++expected[i];
        total += traced.size();
    }
    return model.viewCounts(poses) == expected ? total : 0;
}

} // namespace

class TestCoverageOcclusionFree : public QObject {
    Q_OBJECT
private slots:
    void convexPanelsAreProvedAndAnswerAsTheRays() {
        const CameraModel cam;
        struct Case {
            const char* name;
            TriangleMesh mesh;
            CoverageOptions options;
        };
        CoverageOptions flipped;
        flipped.flipOuterSide = true;
        std::vector<Case> cases;
        cases.push_back({"hemisphere", samples::makeSample("hemisphere", {0.0, 1.0}), {}});
        cases.push_back({"plate", testing::plate(0, 1000, 0, 600, 40, 24), {}});
        cases.push_back({"ridge", vee(400, 20, -0.5), {}});
        // Folded towards the cameras, but by a slope jump of 0.005 along 20 edges: K = 0.1,
        // under half the 0.5 of the 60° incidence limit, so no ray can meet the other side.
        cases.push_back({"shallow valley", vee(400, 20, 0.0025), {}});
        // The other side inspected: the plate's underside, a valley seen from below (a ridge).
        cases.push_back({"plate, flipped", testing::plate(0, 1000, 0, 600, 40, 24), flipped});
        cases.push_back({"valley from below", vee(400, 20, 0.5), flipped});
        // Moved off the axes: its straight rims' vertices turn by rounding either way.
        cases.push_back({"plate, moved", moved(testing::plate(0, 1000, 0, 600, 40, 24)), {}});
        for (Case& c : cases) {
            const auto mesh = panel(std::move(c.mesh));
            const CoverageModel model(*mesh, cam, c.options);
            QVERIFY2(model.occlusionFree(), c.name);
            const std::size_t seen = compareWithRays(model);
            QVERIFY2(seen > 1000, qPrintable(QString("%1: %2").arg(c.name).arg(seen)));
            // The summary's probes: every sample's normal probe is free, so all are coverable.
            const double offset = 1e-5 * std::max(mesh->bounds().diagonal(), 1e-3);
            for (std::uint32_t i = 0; i < model.sampleCount(); ++i) {
                const Vec3 up = cam.standoffMm * model.sampleNormal(i);
                QVERIFY(!mesh->rayCaster().occluded(model.samplePoint(i), up, 1.0,
                                                    offset / cam.standoffMm));
                QVERIFY(model.probeCoverable(i));
            }
        }
    }

    void panelsThatMayHideSamplesAreTraced() {
        const CameraModel cam;
        struct Case {
            const char* name;
            TriangleMesh mesh;
            CoverageOptions options;
        };
        CoverageOptions inside, both, wide, off;
        inside.flipOuterSide = true;
        both.bothSides = true;
        wide.maxIncidenceDeg = 80.0; // rays too grazing for the margin over Embree's rounding
        off.checkOcclusion = false;  // nothing traced anyway: not "proved"
        std::vector<Case> cases;
        cases.push_back(
            {"hemisphere from inside", samples::makeSample("hemisphere", {0, 1}), inside});
        cases.push_back({"octant-concave", samples::makeSample("octant-concave", {0, 1}), {}});
        cases.push_back(
            {"cylinder-cutouts (holes)", samples::makeSample("cylinder-cutouts", {0, 1}), {}});
        cases.push_back({"valley", vee(400, 20, 0.3), {}});
        cases.push_back({"closed slab", testing::slab(600, 400, 5, 30, 20), {}});
        cases.push_back({"both sides", testing::plate(0, 1000, 0, 600, 40, 24), both});
        cases.push_back({"grazing limit", testing::plate(0, 1000, 0, 600, 40, 24), wide});
        cases.push_back({"no occlusion", testing::plate(0, 1000, 0, 600, 40, 24), off});
        cases.push_back({"ridge from below", vee(400, 20, -0.5), inside});
        for (Case& c : cases) {
            const auto mesh = panel(std::move(c.mesh));
            const CoverageModel model(*mesh, cam, c.options);
            QVERIFY2(!model.occlusionFree(), c.name);
        }
    }

    void aValleyHidesWhatTheProofWouldNotSkip() {
        // The steep valley's far side blocks grazing rays: traced, it must show occlusion, so a
        // wrongly "proved" panel would have failed the comparison above.
        const CameraModel cam;
        const auto mesh = panel(vee(400, 40, 1.0));
        const CoverageModel model(*mesh, cam);
        CoverageOptions noRays;
        noRays.checkOcclusion = false;
        const CoverageModel unblocked(*mesh, cam, noRays);
        const std::vector<ViewpointPose> poses = tiltedPoses(model, 40);
        const auto blocked = model.viewCounts(poses), free = unblocked.viewCounts(poses);
        std::size_t hidden = 0;
        for (std::size_t i = 0; i < blocked.size(); ++i)
            hidden += free[i] - blocked[i];
        QVERIFY2(hidden > 100, qPrintable(QString::number(hidden)));
        QVERIFY(compareWithRays(model) > 1000); // fails first if the panel were "proved"
        QVERIFY(!model.occlusionFree());
    }
};

QTEST_APPLESS_MAIN(TestCoverageOcclusionFree)
#include "test_coverage_occlusion_free.moc"
