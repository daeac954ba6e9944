// Coverage restricted to admissible viewpoints (planning::ViewpointFilter) against known
// answers: a filter that admits only the normal views over the left half of a plate must give a
// plan that covers that half and nothing beyond the reach of its footprints, whatever planner;
// a filter admitting everything changes nothing, bit for bit; grids keep their i, j.

#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "planning/auto_coverage.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/optimised_coverage.h"
#include "planning/viewpoint_filter.h"
#include "test_meshes.h"

#include <QTest>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

using namespace geocover;
using namespace geocover::planning;

namespace {

class Continue : public StoppageCriterion {
public:
    Verdict evaluate(const Node&, const CriterionContext&) const override {
        return Verdict::Continue;
    }
};

// A plate of 6 × 2 footprints at pf 1 (mesh edges on the footprint borders).
struct Plate {
    CameraModel camera;
    double w = 0.0, h = 0.0;
    std::unique_ptr<geometry::PanelMesh> mesh;
    std::unique_ptr<CoverageModel> model;

    Plate() {
        camera.projectionFactor = 1.0;
        w = camera.footprintWidthMm();
        h = camera.footprintHeightMm();
        geometry::TriangleMesh m = testing::plate(0, 6 * w, 0, 2 * h, 48, 12);
        geometry::cleanupMesh(m);
        mesh = std::make_unique<geometry::PanelMesh>(std::move(m));
        model = std::make_unique<CoverageModel>(*mesh, camera);
    }
    double centroidX(std::int32_t f) const {
        const auto& t = mesh->triangle(f);
        return (mesh->position(t[0]).x() + mesh->position(t[1]).x() + mesh->position(t[2]).x()) /
               3.0;
    }
    // The zone's area where the face centroids lie left of x (faces do not straddle 3w).
    double areaLeftOf(double x) const {
        double a = 0.0;
        for (std::int32_t f = 0; f < static_cast<std::int32_t>(mesh->faceCount()); ++f)
            if (centroidX(f) < x)
                a += mesh->faceArea(f);
        return a;
    }
    // Covered area of the faces whose centroid is left (or right) of x.
    double coveredArea(const CoverageResult& r, double x, bool left) const {
        double a = 0.0;
        for (std::int32_t f = 0; f < static_cast<std::int32_t>(mesh->faceCount()); ++f)
            if ((centroidX(f) < x) == left)
                a += mesh->faceArea(f) * r.faceCoverage[static_cast<std::size_t>(f)];
        return a;
    }
};

// Admits a camera looking straight down from above the left half (x < 3 footprints).
ViewpointFilter leftHalfNormalViews(double xMax, std::atomic<int>* calls = nullptr) {
    return [xMax, calls](const ViewpointPose& p) {
        if (calls)
            ++*calls;
        return p.position.x() < xMax && p.axis.z() < -1.0 + 1e-9;
    };
}

std::vector<ViewpointPose> posesOf(const std::vector<Node>& nodes) {
    std::vector<ViewpointPose> poses;
    for (const Node& n : nodes)
        poses.push_back(n.viewpoint);
    return poses;
}

bool samePoses(const std::vector<Node>& a, const std::vector<Node>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].viewpoint.position != b[k].viewpoint.position ||
            a[k].viewpoint.axis != b[k].viewpoint.axis ||
            a[k].viewpoint.right != b[k].viewpoint.right || !(a[k].index == b[k].index))
            return false;
    return true;
}

} // namespace

class TestReachableCoverage : public QObject {
    Q_OBJECT
private slots:
    void admissibleZoneIsTheLeftHalfAndAFootprintStrip() {
        const Plate p;
        std::atomic<int> calls{0};
        const AdmissibleZone zone = admissibleZone(*p.model, leftHalfNormalViews(3 * p.w, &calls));
        const double half = p.areaLeftOf(3 * p.w);
        // Normal views from x < 3w see the left half and at most half a footprint beyond
        // (rolled 90°: h/2 < w/2); never the far strip.
        QVERIFY(std::abs(zone.coverableAreaMm2 - p.mesh->area()) < 1e-6 * p.mesh->area());
        QVERIFY2(zone.admissibleAreaMm2 >= half * (1 - 1e-9),
                 qPrintable(QString("%1 < %2").arg(zone.admissibleAreaMm2).arg(half)));
        QVERIFY(zone.admissibleAreaMm2 <= p.areaLeftOf(3.5 * p.w + 1e-6) * (1 + 1e-9));
        QCOMPARE(zone.probesTried, static_cast<std::size_t>(calls.load()));
        QVERIFY(zone.probesAdmitted > 0 && zone.probesAdmitted < zone.probesTried);
        // The target as a share of what admissible views see.
        QVERIFY(std::abs(zone.restrictedTarget(1.0) - zone.admissibleAreaMm2 / p.mesh->area()) <
                1e-12);
        // Without a filter the admissible zone is the coverable zone.
        const AdmissibleZone all = admissibleZone(*p.model, {});
        QCOMPARE(all.admissibleAreaMm2, all.coverableAreaMm2);
        QCOMPARE(all.probesTried, std::size_t(0));
    }

    void gapFillingCoversExactlyTheAdmissibleHalf() {
        const Plate p;
        const ViewpointFilter filter = leftHalfNormalViews(3 * p.w);
        const AdmissibleZone zone = admissibleZone(*p.model, filter);
        GapFillOptions options;
        options.admissible = filter;
        options.zone = &zone;
        options.targetCoverage = zone.restrictedTarget(0.995);
        const GapFillResult r = fillGaps(*p.model, {}, options);
        QVERIFY(!r.nodes.empty());
        for (const Node& n : r.nodes)
            QVERIFY(filter(n.viewpoint));
        const double half = p.areaLeftOf(3 * p.w);
        const AdmissibleCoverage figures = admissibleCoverage(*p.model, zone, posesOf(r.nodes));
        QVERIFY2(figures.admissibleCoverage() >= 0.995,
                 qPrintable(QString::number(figures.admissibleCoverage())));
        // The left half is covered up to the target's slack; beyond 3.5 w nothing is.
        QVERIFY(p.coveredArea(r.coverage, 3 * p.w, true) >= half - 0.005 * zone.admissibleAreaMm2);
        QCOMPARE(p.coveredArea(r.coverage, 3.5 * p.w + 1e-6, false), 0.0);
        QVERIFY(std::abs(figures.unreachableAreaMm2() -
                         (p.mesh->area() - figures.admissibleAreaMm2)) < 1e-6);
        QVERIFY(figures.unreachableAreaMm2() >=
                p.mesh->area() - p.areaLeftOf(3.5 * p.w + 1e-6) - 1e-6);
    }

    void admitAllChangesNothingBitForBit() {
        const Plate p;
        const ViewpointFilter all = [](const ViewpointPose&) { return true; };
        GapFillOptions plain;
        GapFillOptions filtered;
        filtered.admissible = all;
        QVERIFY(
            samePoses(fillGaps(*p.model, {}, plain).nodes, fillGaps(*p.model, {}, filtered).nodes));
        const Continue criterion;
        AutoCoverageOptions a;
        a.insertion.camera = p.camera;
        a.targetCoverage = 0.995;
        AutoCoverageOptions b = a;
        b.admissible = all;
        const CompleteCoverageResult ra = completeCoverage(*p.model, criterion, {}, a);
        const CompleteCoverageResult rb = completeCoverage(*p.model, criterion, {}, b);
        QCOMPARE(ra.grids.sets.size(), rb.grids.sets.size());
        for (std::size_t s = 0; s < ra.grids.sets.size(); ++s)
            QVERIFY(samePoses(ra.grids.sets[s].insertion.nodes, rb.grids.sets[s].insertion.nodes));
        QVERIFY(samePoses(ra.gapFill, rb.gapFill));
        QCOMPARE(ra.coverage.coveredAreaMm2, rb.coverage.coveredAreaMm2);
    }

    void gridsKeepTheirIndicesAndLeaveHoles() {
        // One grid from the plate's middle, one direction: with a filter admitting x < 4w its
        // nodes are exactly the unfiltered grid's nodes there, with the same i, j.
        const Plate p;
        const Continue criterion;
        AutoCoverageOptions options;
        options.insertion.camera = p.camera;
        options.maxSets = 1;
        options.candidateAnglesDeg = {0.0};
        options.targetCoverage = 1.0;
        const AutoCoverageResult whole = autoCover(*p.model, criterion, {}, options);
        options.admissible = [x = 4 * p.w](const ViewpointPose& v) { return v.position.x() < x; };
        const AutoCoverageResult part = autoCover(*p.model, criterion, {}, options);
        QCOMPARE(whole.sets.size(), std::size_t(1));
        QCOMPARE(part.sets.size(), std::size_t(1));
        std::vector<Node> expected;
        for (const Node& n : whole.sets[0].insertion.nodes)
            if (n.viewpoint.position.x() < 4 * p.w)
                expected.push_back(n);
        const std::vector<Node>& kept = part.sets[0].insertion.nodes;
        QVERIFY(expected.size() < whole.sets[0].insertion.nodes.size());
        QVERIFY(samePoses(expected, kept));
        QCOMPARE(part.sets[0].insertion.stats.nodes, kept.size());
        for (const Node& n : kept)
            QVERIFY(n.parent < static_cast<std::int32_t>(kept.size()));
    }

    void completeCoverageAndOptimiserPlaceOnlyAdmissibleViewpoints() {
        const Plate p;
        const Continue criterion;
        const ViewpointFilter filter = leftHalfNormalViews(3 * p.w);
        const AdmissibleZone zone = admissibleZone(*p.model, filter);
        const double half = p.areaLeftOf(3 * p.w);

        AutoCoverageOptions geodesic;
        geodesic.insertion.camera = p.camera;
        geodesic.targetCoverage = zone.restrictedTarget(0.995);
        geodesic.admissible = filter;
        geodesic.zone = &zone;
        const CompleteCoverageResult g = completeCoverage(*p.model, criterion, {}, geodesic);
        std::vector<Node> placed = g.gapFill;
        for (const AutoSet& s : g.grids.sets)
            placed.insert(placed.end(), s.insertion.nodes.begin(), s.insertion.nodes.end());
        QVERIFY(!placed.empty());
        for (const Node& n : placed)
            QVERIFY(filter(n.viewpoint));
        QVERIFY(admissibleCoverage(*p.model, zone, posesOf(placed)).admissibleCoverage() >= 0.995);
        QCOMPARE(p.coveredArea(g.coverage, 3.5 * p.w + 1e-6, false), 0.0);
        QVERIFY(p.coveredArea(g.coverage, 3 * p.w, true) >= half - 0.005 * zone.admissibleAreaMm2);

        OptimiseOptions optimise;
        optimise.insertion.camera = p.camera;
        optimise.targetCoverage = zone.restrictedTarget(0.995);
        optimise.admissible = filter;
        optimise.zone = &zone;
        optimise.exact = false;
        optimise.boundTimeLimitS = 2;
        const OptimiseResult o = optimiseCoverage(*p.model, criterion, {}, optimise);
        std::vector<Node> chosen;
        for (const OptimisedSet& s : o.sets)
            chosen.insert(chosen.end(), s.nodes.begin(), s.nodes.end());
        QVERIFY(!chosen.empty());
        for (const Node& n : chosen)
            QVERIFY(filter(n.viewpoint));
        QVERIFY(admissibleCoverage(*p.model, zone, posesOf(chosen)).admissibleCoverage() >= 0.995);
        QCOMPARE(p.coveredArea(o.coverage, 3.5 * p.w + 1e-6, false), 0.0);
        // The bound is of the restricted problem: the plan needs at least it.
        QVERIFY(o.lowerBound > 0 && static_cast<double>(o.viewpoints) >= o.lowerBound - 1e-6);
    }
};

QTEST_APPLESS_MAIN(TestReachableCoverage)
#include "test_reachable_coverage.moc"
