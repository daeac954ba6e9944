// Coverage on a kept model (CoverageModelCache, evaluateCoverage on a prepared model): the same
// answers, sample for sample, as a fresh evaluation; a new model for any change of its inputs.
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "planning/camera_model.h"
#include "planning/coverage.h"
#include "planning/coverage_model.h"
#include "planning/coverage_model_cache.h"
#include "planning/viewpoint.h"
#include "test_meshes.h"

#include <QTest>
#include <algorithm>
#include <chrono>
#include <future>
#include <memory>
#include <thread>
#include <utility>

using namespace geocover;
using namespace geocover::planning;
using geometry::TriangleMesh;

namespace {

std::shared_ptr<const geometry::PanelMesh> panel(TriangleMesh mesh) {
    geometry::cleanupMesh(mesh);
    return std::make_shared<const geometry::PanelMesh>(std::move(mesh));
}

// A 600 × 400 plate with a lid 20 mm above its left part (out of the zone, but it occludes):
// the plate under the lid, more than 20 mm from the lid's edge, is hidden from every probe
// direction (uncoverable); the rest is coverable, seen or not.
struct LidScene {
    std::shared_ptr<const geometry::PanelMesh> mesh;
    CoverageOptions options;
    std::size_t plateFaces = 0;
};

LidScene lidScene() {
    TriangleMesh scene = testing::plate(0, 600, 0, 400, 60, 40);
    const auto plateFaces = scene.triangles.size();
    TriangleMesh lid = testing::plate(-50, 250, -50, 450, 30, 50);
    for (geometry::Vec3& p : lid.positions)
        p.z() = 20.0;
    geometry::appendMesh(scene, lid);
    LidScene s;
    s.mesh = panel(std::move(scene));
    s.options.sampleSpacingMm = 5.0;
    s.options.faceMask.assign(s.mesh->faceCount(), 0);
    for (std::size_t f = 0; f < s.mesh->faceCount(); ++f) {
        const auto& t = s.mesh->triangle(static_cast<std::int32_t>(f));
        s.options.faceMask[f] = s.mesh->position(t[0]).z() < 10.0; // the plate, not the lid
    }
    s.plateFaces = plateFaces;
    return s;
}

ViewpointPose lookingDown(double x, double y, double d0) {
    return viewpointAt({x, y, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, d0);
}

std::vector<ViewpointPose> row(double y, int count, double d0) {
    std::vector<ViewpointPose> poses;
    for (int k = 0; k < count; ++k)
        poses.push_back(lookingDown(60.0 + 70.0 * k, y, d0));
    return poses;
}

void compareRegions(const std::vector<UncoveredRegion>& a, const std::vector<UncoveredRegion>& b) {
    QCOMPARE(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        QCOMPARE(a[k].areaMm2, b[k].areaMm2);
        QCOMPARE(a[k].seedFace, b[k].seedFace);
        QCOMPARE(a[k].faceCount, b[k].faceCount);
        QVERIFY(a[k].centroid == b[k].centroid);
    }
}

void compareResults(const CoverageResult& a, const CoverageResult& b) {
    QCOMPARE(a.samples, b.samples);
    QCOMPARE(a.viewpoints, b.viewpoints);
    QCOMPARE(a.areaMm2, b.areaMm2);
    QCOMPARE(a.coveredAreaMm2, b.coveredAreaMm2);
    QCOMPARE(a.coverableAreaMm2, b.coverableAreaMm2);
    QCOMPARE(a.coverableCoverage, b.coverableCoverage);
    QCOMPARE(a.meanOverlap, b.meanOverlap);
    QCOMPARE(a.overlapHistogramMm2, b.overlapHistogramMm2);
    QCOMPARE(a.faceCoverage, b.faceCoverage);
    QCOMPARE(a.faceViewCount, b.faceViewCount);
    QCOMPARE(a.faceUncoverable, b.faceUncoverable);
    QCOMPARE(a.faceInZone, b.faceInZone);
    compareRegions(a.uncovered, b.uncovered);
    compareRegions(a.uncoverable, b.uncoverable);
    QCOMPARE(a.sampleHeat.size(), b.sampleHeat.size());
    for (std::size_t k = 0; k < a.sampleHeat.size(); ++k) {
        QCOMPARE(a.sampleHeat[k].face, b.sampleHeat[k].face);
        QCOMPARE(a.sampleHeat[k].views, b.sampleHeat[k].views);
    }
}

} // namespace

class TestCoverageModelCache : public QObject {
    Q_OBJECT
private slots:
    void keptModelAnswersLikeAFreshOne() {
        const LidScene s = lidScene();
        QCOMPARE(static_cast<std::size_t>(
                     std::count(s.options.faceMask.begin(), s.options.faceMask.end(), 1)),
                 s.plateFaces);
        const CameraModel camera;
        const double d0 = camera.standoffMm;
        CoverageModelCache cache;
        const std::vector<std::vector<ViewpointPose>> plans{
            row(100, 8, d0), row(300, 5, d0), row(100, 8, d0), {}};
        for (const auto& poses : plans) {
            const auto kept = cache.model(s.mesh, camera, s.options);
            const CoverageModel fresh(*s.mesh, camera, s.options);
            QCOMPARE(kept->sampleCount(), fresh.sampleCount());
            for (std::uint32_t i = 0; i < fresh.sampleCount(); ++i) {
                QVERIFY(kept->samplePoint(i) == fresh.samplePoint(i));
                QCOMPARE(kept->sampleFace(i), fresh.sampleFace(i));
            }
            QCOMPARE(kept->viewCounts(poses), fresh.viewCounts(poses));
            const CoverageResult onKept = evaluateCoverage(*kept, poses);
            compareResults(onKept, evaluateCoverage(*s.mesh, poses, camera, s.options));
            // The scene has all three kinds of sample, so the kept probe answers are used.
            QVERIFY(onKept.coverableAreaMm2 < onKept.areaMm2);
            QVERIFY(onKept.coveredAreaMm2 < onKept.coverableAreaMm2);
            QVERIFY(poses.empty() || onKept.coveredAreaMm2 > 0.0);
        }
        QCOMPARE(cache.builds(), std::size_t{1});
        // Under the lid more than 20 mm in (probes tilt at most 45°): 180 × 400 of the plate at
        // least, minus the band the sampling and the 45° edge leave open.
        const CoverageResult none = evaluateCoverage(*cache.model(s.mesh, camera, s.options), {});
        const double hidden = none.areaMm2 - none.coverableAreaMm2;
        QVERIFY2(hidden > 220.0 * 400.0 && hidden < 240.0 * 400.0,
                 qPrintable(QString::number(hidden)));
    }

    void anyChangedInputBuildsANewModel() {
        const LidScene s = lidScene();
        const CameraModel camera;
        CoverageModelCache cache;
        const auto first = cache.model(s.mesh, camera, s.options);
        QVERIFY(cache.model(s.mesh, camera, s.options) == first);
        QCOMPARE(cache.builds(), std::size_t{1});
        std::size_t builds = 1;
        const auto rebuilds = [&](const std::shared_ptr<const geometry::PanelMesh>& mesh,
                                  const CameraModel& c, const CoverageOptions& o) {
            const auto model = cache.model(mesh, c, o);
            const bool built = cache.builds() == ++builds;
            // and kept: the same inputs again give the same model
            return built && cache.model(mesh, c, o) == model && cache.builds() == builds;
        };
        CoverageOptions zone = s.options; // one more face in the zone
        zone.faceMask[zone.faceMask.size() - 1] = 1;
        QVERIFY(rebuilds(s.mesh, camera, zone));
        CoverageOptions flipped = s.options;
        flipped.flipOuterSide = true;
        QVERIFY(rebuilds(s.mesh, camera, flipped));
        CoverageOptions both = s.options;
        both.bothSides = true;
        QVERIFY(rebuilds(s.mesh, camera, both));
        CoverageOptions denser = s.options;
        denser.sampleSpacingMm = 4.0;
        QVERIFY(rebuilds(s.mesh, camera, denser));
        CoverageOptions xray = s.options;
        xray.checkOcclusion = false;
        QVERIFY(rebuilds(s.mesh, camera, xray));
        CameraModel further = camera;
        further.standoffMm += 10.0;
        QVERIFY(rebuilds(s.mesh, further, s.options));
        // The same geometry in another mesh object (an edited panel is a new PanelMesh).
        QVERIFY(rebuilds(lidScene().mesh, camera, s.options));
        // One model is kept: back to the first inputs is a new build, not the first model.
        QVERIFY(rebuilds(s.mesh, camera, s.options));
        QVERIFY(cache.model(s.mesh, camera, s.options) != first);
        cache.clear();
        QVERIFY(rebuilds(s.mesh, camera, s.options));
    }

    void heldModelOutlivesTheCacheAndItsMesh() {
        CoverageModelCache cache;
        std::shared_ptr<const CoverageModel> held;
        std::size_t samples = 0;
        {
            LidScene s = lidScene();
            held = cache.model(s.mesh, CameraModel{}, s.options);
            samples = held->sampleCount();
            s.mesh.reset(); // the caller's mesh gone; the model holds its own
            cache.clear();
        }
        QCOMPARE(held->sampleCount(), samples);
        QVERIFY(held->mesh().faceCount() > 0);
        QVERIFY(!evaluateCoverage(*held, {lookingDown(300, 200, 300)}).faceCoverage.empty());
    }

    void noCallerWaitsForAnothersBuild() {
        // A build held at its first progress call; another caller's build still finishes.
        const LidScene s = lidScene();
        CoverageModelCache cache;
        std::promise<void> started, release;
        std::shared_future<void> released = release.get_future().share();
        std::thread slow([&] {
            bool signalled = false;
            cache.model(s.mesh, CameraModel{}, s.options, [&](double) {
                if (!std::exchange(signalled, true))
                    started.set_value();
                released.wait();
                return true;
            });
        });
        started.get_future().wait();
        CoverageOptions other = s.options;
        other.sampleSpacingMm = 8.0;
        auto quick = std::async(std::launch::async,
                                [&] { return cache.model(s.mesh, CameraModel{}, other); });
        const bool finished = quick.wait_for(std::chrono::seconds(20)) == std::future_status::ready;
        release.set_value();
        slow.join();
        QVERIFY(finished);
        QVERIFY(quick.get()->sampleCount() > 0);
        QCOMPARE(cache.builds(), std::size_t{2});
        // The later store wins: the slow build's inputs are kept now.
        QVERIFY(cache.model(s.mesh, CameraModel{}, s.options) != nullptr);
        QCOMPARE(cache.builds(), std::size_t{2});
    }

    void cancelledOrRefusedBuildKeepsNothing() {
        const LidScene s = lidScene();
        CoverageModelCache cache;
        QVERIFY_THROWS_EXCEPTION(
            Cancelled, cache.model(s.mesh, CameraModel{}, s.options, [](double) { return false; }));
        CoverageOptions bad = s.options;
        bad.depthTolerance = -1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, cache.model(s.mesh, CameraModel{}, bad));
        QVERIFY_THROWS_EXCEPTION(InputError, cache.model(nullptr, CameraModel{}, s.options));
        QCOMPARE(cache.builds(), std::size_t{0});
        QVERIFY(cache.model(s.mesh, CameraModel{}, s.options)->sampleCount() > 0);
        QCOMPARE(cache.builds(), std::size_t{1});
    }
};

QTEST_APPLESS_MAIN(TestCoverageModelCache)
#include "test_coverage_model_cache.moc"
