// Complete coverage against known answers: the inspection zone, the coverable area, the
// inspected side, gap filling, the set-cover solvers and their lower bound, and the optimiser.

#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "neighbour_spacing.h"
#include "planning/auto_coverage.h"
#include "planning/coverage.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/inspection_zone.h"
#include "planning/node_insertion.h"
#include "planning/optimised_coverage.h"
#include "planning/set_cover.h"
#include "samples/samples.h"
#include "set_cover_instances.h"
#include "test_meshes.h"

#include <QTest>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

using namespace geocover;
using namespace geocover::planning;
using geometry::TriangleMesh;
using testing::bruteForce;
using testing::mixedProblem;
using testing::randomProblem;

namespace {

std::unique_ptr<geometry::PanelMesh> panel(TriangleMesh mesh) {
    geometry::cleanupMesh(mesh);
    return std::make_unique<geometry::PanelMesh>(std::move(mesh));
}

Node nodeLookingDown(double x, double y, double d0) {
    Node n;
    n.position = {x, y, 0};
    n.viewpoint = viewpointAt(n.position, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, d0);
    return n;
}

// An exact pf-1 tiling of a plate by nx × ny footprints (mesh edges on the footprint borders).
struct Tiling {
    CameraModel camera;
    double w = 0, h = 0;
    std::unique_ptr<geometry::PanelMesh> mesh;
    std::vector<Node> nodes;
};

Tiling tiling(int nx, int ny) {
    Tiling t;
    t.camera.projectionFactor = 1.0;
    t.w = t.camera.footprintWidthMm();
    t.h = t.camera.footprintHeightMm();
    t.mesh = panel(testing::plate(0, nx * t.w, 0, ny * t.h, 8 * nx, 6 * ny));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            t.nodes.push_back(
                nodeLookingDown((i + 0.5) * t.w, (j + 0.5) * t.h, t.camera.standoffMm));
    return t;
}

std::vector<ViewpointPose> posesOf(const std::vector<Node>& nodes) {
    std::vector<ViewpointPose> poses;
    for (const Node& n : nodes)
        poses.push_back(n.viewpoint);
    return poses;
}

class StartAt : public StoppageCriterion {
public:
    Verdict evaluate(const Node&, const CriterionContext&) const override {
        return Verdict::Continue;
    }
};

} // namespace

class TestCompleteCoverage : public QObject {
    Q_OBJECT
private slots:
    void holeInPlanGetsExactlyOneViewpoint() {
        Tiling t = tiling(4, 3);
        std::vector<Node> plan = t.nodes;
        plan.erase(plan.begin() + 5); // the footprint at (1, 1)
        const CoverageModel model(*t.mesh, t.camera);
        const CoverageResult before = model.summarize(model.viewCounts(posesOf(plan)));
        QVERIFY(std::abs(before.coverage - 11.0 / 12.0) < 1e-9);
        QCOMPARE(before.uncovered.size(), std::size_t(1));
        GapFillOptions options;
        options.targetCoverage = 1.0;
        const GapFillResult fill = fillGaps(model, plan, options);
        QCOMPARE(fill.nodes.size(), std::size_t(1));
        QVERIFY(std::abs(fill.coverage.coverage - 1.0) < 1e-9);
        QVERIFY((fill.nodes[0].position - Vec3(1.5 * t.w, 1.5 * t.h, 0)).norm() < 1e-6);
        // Aligned with the grid around it: image right along X (or against it).
        QVERIFY(std::abs(std::abs(fill.nodes[0].viewpoint.right.x()) - 1.0) < 1e-9);
        QCOMPARE(fill.stopReason, std::string("target coverage reached"));
    }

    void completePlanNeedsNoFilling() {
        Tiling t = tiling(3, 2);
        const CoverageModel model(*t.mesh, t.camera);
        const GapFillResult fill = fillGaps(model, t.nodes);
        QVERIFY(fill.nodes.empty());
        QVERIFY(std::abs(fill.coverage.coverableCoverage - 1.0) < 1e-9);
    }

    void gapFillingReachesTargetFromNothing() {
        Tiling t = tiling(4, 3);
        const CoverageModel model(*t.mesh, t.camera);
        const GapFillResult fill = fillGaps(model, {});
        QVERIFY(fill.coverage.coverableCoverage >= 0.995);
        // A fresh evaluation of the added viewpoints agrees with what the filler reported.
        const CoverageResult check = evaluateCoverage(*t.mesh, posesOf(fill.nodes), t.camera);
        QVERIFY(std::abs(check.coverage - fill.coverage.coverage) < 1e-12);
        QVERIFY(fill.nodes.size() >= 12);
        for (std::size_t k = 0; k < fill.nodes.size(); ++k)
            QCOMPARE(fill.nodes[k].index.i, static_cast<int>(k));
    }

    void zoneHalvesTheArea() {
        Tiling t = tiling(4, 2);
        FaceMask half(t.mesh->faceCount(), 0);
        for (std::size_t f = 0; f < half.size(); ++f) {
            const auto& tri = t.mesh->triangle(static_cast<std::int32_t>(f));
            const double cx = (t.mesh->position(tri[0]).x() + t.mesh->position(tri[1]).x() +
                               t.mesh->position(tri[2]).x()) /
                              3;
            half[f] = cx < 2 * t.w;
        }
        CoverageOptions options;
        options.faceMask = half;
        const CoverageResult whole = evaluateCoverage(*t.mesh, {}, t.camera);
        const CoverageResult halved = evaluateCoverage(*t.mesh, {}, t.camera, options);
        QVERIFY(std::abs(halved.areaMm2 - whole.areaMm2 / 2) < 1e-6 * whole.areaMm2);
        QVERIFY(std::abs(zoneArea(*t.mesh, half) - whole.areaMm2 / 2) < 1e-6 * whole.areaMm2);
        // The left half's four viewpoints cover the whole zone.
        std::vector<Node> left;
        for (const Node& n : t.nodes)
            if (n.position.x() < 2 * t.w)
                left.push_back(n);
        const CoverageResult seen = evaluateCoverage(*t.mesh, posesOf(left), t.camera, options);
        QVERIFY(std::abs(seen.coverage - 1.0) < 1e-9);
    }

    void occludedPocketIsUncoverable() {
        // A plate 10 mm under a larger roof: no probe direction (≤ 45° tilt) gets out.
        CameraModel camera;
        TriangleMesh mesh = testing::plate(0, 200, 0, 200, 10, 10, 0.0);
        const TriangleMesh roof = testing::plate(-100, 300, -100, 300, 10, 10, 10.0);
        const auto offset = static_cast<std::int32_t>(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), roof.positions.begin(), roof.positions.end());
        for (auto tri : roof.triangles) {
            for (auto& v : tri)
                v += offset;
            mesh.triangles.push_back(tri);
        }
        const auto pm = panel(std::move(mesh));
        const CoverageModel model(*pm, camera);
        const CoverageResult r = model.summarize(model.viewCounts({}));
        QVERIFY(std::abs(r.areaMm2 - (200.0 * 200 + 400.0 * 400)) < 1e-6);
        QVERIFY(std::abs(r.coverableAreaMm2 - 400.0 * 400) < 1e-6);
        QCOMPARE(r.uncoverable.size(), std::size_t(1));
        QVERIFY(std::abs(r.uncoverable[0].areaMm2 - 200.0 * 200) < 1e-6);
        QVERIFY((r.uncoverable[0].centroid - Vec3(100, 100, 0)).norm() < 1e-6);
        // The uncovered list names only what can be seen: the roof.
        double uncovered = 0;
        for (const auto& region : r.uncovered)
            uncovered += region.areaMm2;
        QVERIFY(std::abs(uncovered - 400.0 * 400) < 1e-6);
        // Gap filling covers the roof and reports the pocket as out of reach.
        const GapFillResult fill = fillGaps(model, {});
        QVERIFY(fill.coverage.coverableCoverage >= 0.995);
        QVERIFY(fill.coverage.coverage < 0.85);
    }

    void flippedSideCoversTheSame() {
        // The same sheet planned from its other side: the same coverage, in the CLI's terms
        // (plan with flipOuterSide, then coverage with flipOuterSide).
        const auto mesh = panel(testing::plate(0, 600, 0, 400, 30, 20));
        StartAt criterion;
        InsertionOptions insertion;
        insertion.camera.projectionFactor = 0.9;
        StartSpec start;
        start.point = geometry::locateOnSurface(*mesh, Vec3(300, 200, 0));
        const InsertionResult up = insertNodes(*mesh, start, criterion, {}, insertion);
        insertion.flipOuterSide = true;
        const InsertionResult down = insertNodes(*mesh, start, criterion, {}, insertion);
        QCOMPARE(down.nodes.size(), up.nodes.size());
        QVERIFY(down.nodes[0].viewpoint.position.z() < 0);
        CoverageOptions flipped;
        flipped.flipOuterSide = true;
        const CoverageResult a = evaluateCoverage(*mesh, posesOf(up.nodes), insertion.camera);
        const CoverageResult b =
            evaluateCoverage(*mesh, posesOf(down.nodes), insertion.camera, flipped);
        QVERIFY(a.coverage > 0.9);
        QVERIFY(std::abs(a.coverage - b.coverage) < 1e-9);
        // Without the flag the flipped plan sees nothing: the bug this guards against.
        QCOMPARE(evaluateCoverage(*mesh, posesOf(down.nodes), insertion.camera).coverage, 0.0);
    }

    void thinSolidZoneIsTheOuterSkin() {
        samples::SampleOptions sheetOptions;
        const auto sheet = panel(samples::makeSample("cylinder-cutouts", sheetOptions));
        samples::SampleOptions solidOptions;
        solidOptions.thickness = 5.0;
        const auto solid = panel(samples::makeSample("cylinder-cutouts", solidOptions));
        const FaceMask outer = defaultInspectionZone(*solid);
        QVERIFY(std::abs(zoneArea(*solid, outer) - sheet->area()) < 1e-3 * sheet->area());
        ZoneOptions flip;
        flip.flipOuterSide = true;
        const FaceMask inner = defaultInspectionZone(*solid, flip);
        // The inner skin of a convex panel is a little smaller (radius R − t).
        const double innerArea = zoneArea(*solid, inner);
        QVERIFY(innerArea < sheet->area() && innerArea > 0.98 * sheet->area());
        for (std::size_t f = 0; f < outer.size(); ++f)
            QVERIFY(!(outer[f] && inner[f]));
        // An open sheet: every face.
        const FaceMask all = defaultInspectionZone(*sheet);
        QCOMPARE(static_cast<std::size_t>(std::count(all.begin(), all.end(), 1)),
                 sheet->faceCount());
    }

    void zoneEditsAndRanges() {
        samples::SampleOptions solidOptions;
        solidOptions.thickness = 5.0;
        const auto solid = panel(samples::makeSample("flat-plate", solidOptions));
        FaceMask zone = defaultInspectionZone(*solid);
        const double top = zoneArea(*solid, zone);
        QVERIFY(std::abs(top - 1000.0 * 600) < 1e-6 * top);
        // Deselect the top patch: empty; select it again: back.
        std::int32_t topFace = -1;
        for (std::size_t f = 0; f < zone.size() && topFace < 0; ++f)
            if (zone[f])
                topFace = static_cast<std::int32_t>(f);
        setPatch(*solid, zone, topFace, false);
        QCOMPARE(zoneArea(*solid, zone), 0.0);
        setPatch(*solid, zone, topFace, true);
        QVERIFY(std::abs(zoneArea(*solid, zone) - top) < 1e-9 * top);
        // Round trip through the file form.
        QCOMPARE(zoneFromRanges(zoneRanges(zone), zone.size()), zone);
        QVERIFY_THROWS_EXCEPTION(geocover::InputError, zoneFromRanges({{5, 3}}, zone.size()));
        QVERIFY_THROWS_EXCEPTION(geocover::InputError, zoneFromRanges({{0, 1 << 30}}, zone.size()));
    }

    void coverageConvergesWithSampleDensity() {
        samples::SampleOptions o;
        const auto mesh = panel(samples::makeSample("octant", o));
        CameraModel camera;
        StartAt criterion;
        InsertionOptions insertion;
        insertion.camera = camera;
        StartSpec start;
        start.point = geometry::locateOnSurface(*mesh, Vec3(400, 400, 800));
        const InsertionResult grid = insertNodes(*mesh, start, criterion, {}, insertion);
        CoverageOptions coarse;
        coarse.sampleSpacingMm =
            std::min(camera.footprintWidthMm(), camera.footprintHeightMm()) / 8;
        CoverageOptions fine = coarse;
        fine.sampleSpacingMm /= std::sqrt(2.0); // twice the samples
        const double a = evaluateCoverage(*mesh, posesOf(grid.nodes), camera, coarse).coverage;
        const double b = evaluateCoverage(*mesh, posesOf(grid.nodes), camera, fine).coverage;
        QVERIFY(a > 0.3 && a < 1.0);
        QVERIFY2(std::abs(a - b) < 0.001, qPrintable(QString("%1 vs %2").arg(a).arg(b)));
    }

    void neighbourhoodSearchKeepsTheTargetAndReachesTheOptimum() {
        std::mt19937 rng(23);
        int improvedSomewhere = 0;
        for (int trial = 0; trial < 40; ++trial) {
            const double share = trial % 3 == 0 ? 1.0 : (trial % 3 == 1 ? 0.9 : 0.7);
            const SetCoverProblem p = randomProblem(rng, 12, 18, share);
            const std::size_t optimum = bruteForce(p);
            // From every set (a plan far from the optimum) and from greedy.
            SetCoverSolution all;
            for (std::uint32_t s = 0; s < p.sets.size(); ++s)
                all.chosen.push_back(s);
            all.coveredWeight = coveredWeight(p, all.chosen);
            all.reachedTarget = true;
            for (const SetCoverSolution& start : {all, lazyGreedyCover(p)}) {
                // Small windows: never larger, never short of the target.
                NeighbourhoodSearchOptions small;
                small.windowSets = 3;
                small.rounds = 2;
                small.timeLimitS = 60.0;
                const SetCoverSolution local = neighbourhoodSearch(p, start, small);
                QVERIFY(local.reachedTarget);
                QVERIFY(coveredWeight(p, local.chosen) >= p.target * (1 - 1e-12));
                QVERIFY(local.chosen.size() <= start.chosen.size());
                QVERIFY(local.chosen.size() >= optimum);
                improvedSomewhere += local.chosen.size() < start.chosen.size() ? 1 : 0;
                // One window holding the whole plan: the exact optimum.
                NeighbourhoodSearchOptions whole = small;
                whole.windowSets = p.sets.size();
                whole.windowTimeLimitS = 30.0;
                const SetCoverSolution best = neighbourhoodSearch(p, start, whole);
                QVERIFY(best.reachedTarget);
                QCOMPARE(best.chosen.size(), optimum);
            }
        }
        QVERIFY(improvedSomewhere > 0); // the small windows do exchange sets
        // exactCover's secondary objective: of the fewest sets, the most covered weight.
        for (int trial = 0; trial < 20; ++trial) {
            const SetCoverProblem p = randomProblem(rng, 9, 14, 0.6);
            const std::size_t optimum = bruteForce(p);
            double most = 0;
            for (std::uint32_t mask = 0; mask < (1u << p.sets.size()); ++mask) {
                std::vector<std::uint32_t> chosen;
                for (std::uint32_t s = 0; s < p.sets.size(); ++s)
                    if (mask & (1u << s))
                        chosen.push_back(s);
                if (chosen.size() == optimum)
                    most = std::max(most, coveredWeight(p, chosen));
            }
            const SetCoverSolution best = exactCover(p, lazyGreedyCover(p), 30.0, true);
            QVERIFY(best.optimal);
            QCOMPARE(best.chosen.size(), optimum);
            QVERIFY2(best.coveredWeight >= most * (1 - 1e-9),
                     qPrintable(QString("%1 < %2").arg(best.coveredWeight).arg(most)));
        }
        // A solution short of the target is returned as it is.
        const SetCoverProblem p = randomProblem(rng, 6, 10, 1.0);
        SetCoverSolution shortOf;
        shortOf.chosen = {0};
        shortOf.coveredWeight = coveredWeight(p, shortOf.chosen);
        NeighbourhoodSearchOptions any;
        QCOMPARE(neighbourhoodSearch(p, shortOf, any).chosen, shortOf.chosen);
    }

    void exactEqualsBruteForceAndBoundsHold() {
        std::mt19937 rng(7);
        for (int trial = 0; trial < 40; ++trial) {
            const SetCoverProblem p = randomProblem(rng, 9, 14, trial % 2 ? 1.0 : 0.8);
            const std::size_t optimum = bruteForce(p);
            const SetCoverSolution greedy = lazyGreedyCover(p);
            QVERIFY(greedy.reachedTarget);
            QVERIFY(greedy.chosen.size() >= optimum);
            const SetCoverSolution pruned = swapImprove(p, pruneCover(p, greedy));
            QVERIFY(pruned.reachedTarget);
            QVERIFY(pruned.chosen.size() <= greedy.chosen.size());
            const SetCoverSolution exact = exactCover(p, pruned, 30.0);
            QVERIFY(exact.optimal);
            QCOMPARE(exact.chosen.size(), optimum);
            const double bound = setCoverLowerBound(p);
            QVERIFY(bound > 0);
            QVERIFY(bound <= static_cast<double>(optimum) + 1e-6);
            // Merging identical elements changes neither the optimum nor the bound.
            const SetCoverProblem merged = mergeIdenticalElements(p);
            QVERIFY(merged.weight.size() <= p.weight.size());
            QCOMPARE(bruteForce(merged), optimum);
            QVERIFY(std::abs(setCoverLowerBound(merged) - bound) < 1e-6);
            // Nor does dropping dominated sets (full and partial targets alike).
            SetCoverProblem withCopies = p; // a duplicate and a subset of set 0 join
            withCopies.sets.push_back(p.sets[0]);
            withCopies.sets.push_back({p.sets[0].begin(), p.sets[0].begin() + 1});
            std::vector<std::uint32_t> kept;
            const SetCoverProblem lean = withoutDominatedSets(withCopies, &kept);
            QVERIFY(lean.sets.size() < withCopies.sets.size() - 1);
            QCOMPARE(lean.sets.size(), kept.size());
            QVERIFY(std::find(kept.begin(), kept.end(), p.sets.size()) == kept.end());
            QCOMPARE(bruteForce(lean), optimum);
            QVERIFY(std::abs(setCoverLowerBound(lean) - bound) < 1e-6);
        }
    }

    void lagrangianBoundNeverExceedsTheOptimum() {
        // Tiny instances: the bound against brute force and against the LP it relaxes (CLP);
        // full and partial targets, skewed weights (the knapsack side matters for partial).
        std::mt19937 rng(11), draws(12);
        double worstGap = 0;
        for (int trial = 0; trial < 120; ++trial) {
            const SetCoverProblem p = mixedProblem(rng, trial, 4 + trial % 7, 6 + trial % 11);
            const std::size_t optimum = bruteForce(p);
            const double lp = setCoverLowerBound(p);
            // With and without the optimum as the step's aim.
            for (const double upper : {0.0, static_cast<double>(optimum)}) {
                const double bound = lagrangianLowerBound(p, upper);
                QVERIFY2(
                    bound <= static_cast<double>(optimum) + 1e-9,
                    qPrintable(QString("trial %1: %2 > %3").arg(trial).arg(bound).arg(optimum)));
                QVERIFY2(bound <= lp + 1e-6 * lp, // CLP solves to its tolerances
                         qPrintable(QString("trial %1: %2 > LP %3").arg(trial).arg(bound).arg(lp)));
                QVERIFY2(bound > 0, qPrintable(QString("trial %1: %2").arg(trial).arg(bound)));
                worstGap = std::max(worstGap, (lp - bound) / lp);
            }
            // The start raised towards a maximal packing only raises the first step's value.
            const double plainStart = lagrangianLowerBound(p, 0.0, 60.0, 1, nullptr, nullptr, 0);
            const double raisedStart = lagrangianLowerBound(p, 0.0, 60.0, 1, nullptr, nullptr, 3);
            QVERIFY(raisedStart >= plainStart - 1e-9 * plainStart);
            QVERIFY(raisedStart <= lp + 1e-6 * lp);
            // The dual's value at any λ ≥ 0 is a bound, wherever λ came from.
            std::uniform_real_distribution<double> any(0.0, 2.0);
            std::vector<double> lambda(p.weight.size());
            for (int draw = 0; draw < 5; ++draw) {
                for (double& l : lambda)
                    l = any(draws) * (draw % 2 ? 1.0 : 1.0 / static_cast<double>(p.weight.size()));
                QVERIFY(lagrangianValue(p, lambda) <= lp + 1e-9 * lp);
            }
            // The packing form's bound meets the LP (CLP on the sets' rows, prices bisected).
            PackingBoundOptions packing;
            packing.priceTolerance = 1e-9;
            packing.maxSolves = 200;
            std::vector<double> best;
            packing.multipliers = &best;
            const double packed = packingLowerBound(p, packing);
            QVERIFY2(
                packed <= static_cast<double>(optimum) + 1e-9 && packed <= lp + 1e-6 * lp &&
                    packed >= lp - 1e-6 * lp,
                qPrintable(QString("trial %1: packing %2, LP %3").arg(trial).arg(packed).arg(lp)));
            QVERIFY(std::abs(lagrangianValue(p, best) - packed) < 1e-12 + 1e-9 * packed);
        }
        qInfo("Lagrangian within %.1f %% of the LP on every tiny instance", 100 * worstGap);
        QVERIFY(worstGap < 0.1);
        // Larger instances against CBC's proven optimum.
        for (int trial = 0; trial < 10; ++trial) {
            const SetCoverProblem p = randomProblem(rng, 30, 60, trial % 2 ? 0.95 : 1.0);
            const SetCoverSolution exact =
                exactCover(p, swapImprove(p, pruneCover(p, lazyGreedyCover(p))), 30.0);
            QVERIFY(exact.optimal);
            const double bound = lagrangianLowerBound(p, 0.0);
            QVERIFY(bound <= static_cast<double>(exact.chosen.size()) + 1e-9);
            QVERIFY(bound <= setCoverLowerBound(p) * (1 + 1e-6));
        }
        // Unreachable target: said. No target: 0.
        SetCoverProblem p;
        p.weight = {1, 1, 1};
        p.sets = {{0}, {1}};
        p.target = 2.5;
        QVERIFY(lagrangianLowerBound(p) < 0);
        p.target = 2.0;
        QVERIFY(std::abs(lagrangianLowerBound(p) - 2.0) < 1e-6);
        p.target = 0;
        QCOMPARE(lagrangianLowerBound(p), 0.0);
    }

    void swapReplacesTwoByOne() {
        // Two halves chosen where one set covers both: the 2-for-1 exchange finds it, whatever
        // the order of the chosen sets.
        SetCoverProblem p;
        p.weight = {1, 1, 1, 1, 1, 1};
        p.sets = {{0, 1, 2}, {3, 4, 5}, {0, 1, 2, 3, 4, 5}, {0, 1}, {4, 5}};
        p.target = 6;
        for (const std::vector<std::uint32_t>& chosen :
             {std::vector<std::uint32_t>{0, 1}, std::vector<std::uint32_t>{1, 0}}) {
            SetCoverSolution s;
            s.chosen = chosen;
            s.coveredWeight = coveredWeight(p, s.chosen);
            s.reachedTarget = true;
            const SetCoverSolution better = swapImprove(p, s);
            QVERIFY(better.reachedTarget);
            QCOMPARE(better.chosen, std::vector<std::uint32_t>{2});
        }
        // A partial target of 4 from {0,1} and {4,5}: neither half-cover of 3 will do, the
        // whole one replaces the pair.
        SetCoverSolution s;
        s.chosen = {3, 4};
        s.coveredWeight = coveredWeight(p, s.chosen);
        s.reachedTarget = true;
        p.target = 4;
        QCOMPARE(swapImprove(p, s).chosen, std::vector<std::uint32_t>{2});
        // Nothing to gain: left as it is.
        p.target = 6;
        s.chosen = {2};
        s.coveredWeight = 6;
        QCOMPARE(swapImprove(p, s).chosen, std::vector<std::uint32_t>{2});
    }

    void boundsMeetKnownFractionalOptima() {
        // Set covers whose LP optimum is fractional and known (by symmetry: averaging an
        // optimal solution over the rotations gives one with every x alike): the triangle's
        // three pairs need 1.5 in the LP, 2 as sets; the 5-cycle's five pairs 2.5 against 3;
        // the 5-cycle at a partial target of 4.5 elements x = 0.45 each (2x ≥ 0.9), 2.25
        // against 3. CLP meets them; the Lagrangian dual stays below and comes within 2 %.
        struct Known {
            SetCoverProblem p;
            double lp;
            std::size_t optimum;
        };
        SetCoverProblem triangle;
        triangle.weight = {1, 1, 1};
        triangle.sets = {{0, 1}, {1, 2}, {0, 2}};
        triangle.target = 3;
        SetCoverProblem cycle;
        cycle.weight = {1, 1, 1, 1, 1};
        cycle.sets = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}};
        cycle.target = 5;
        SetCoverProblem partial = cycle;
        partial.target = 4.5;
        for (const Known& k :
             {Known{triangle, 1.5, 2}, Known{cycle, 2.5, 3}, Known{partial, 2.25, 3}}) {
            QCOMPARE(bruteForce(k.p), k.optimum);
            QVERIFY2(std::abs(setCoverLowerBound(k.p) - k.lp) < 1e-6,
                     qPrintable(QString("LP %1, known %2").arg(setCoverLowerBound(k.p)).arg(k.lp)));
            for (const double upper : {0.0, static_cast<double>(k.optimum)}) {
                const double dual = lagrangianLowerBound(k.p, upper);
                QVERIFY2(dual <= k.lp + 1e-9 && dual >= 0.98 * k.lp,
                         qPrintable(QString("dual %1, LP %2").arg(dual).arg(k.lp)));
            }
            const SetCoverSolution exact = exactCover(k.p, lazyGreedyCover(k.p));
            QVERIFY(exact.optimal);
            QCOMPARE(exact.chosen.size(), k.optimum);
        }
    }

    void mergeGroupsExactlyTheIdenticalRows() {
        // Elements 0, 2, 5 lie in sets {0, 1}; 1 and 4 in {1}; 3 in {0}; 6 in none (dropped);
        // 7 weighs nothing (dropped). Atoms by first element: {0,2,5}, {1,4}, {3}.
        SetCoverProblem p;
        p.weight = {1, 2, 3, 4, 5, 6, 7, 0};
        p.sets = {{0, 2, 3, 5, 7}, {0, 1, 2, 4, 5, 7}};
        p.target = 20;
        std::vector<std::uint32_t> atomOf;
        const SetCoverProblem merged = mergeIdenticalElements(p, &atomOf);
        QCOMPARE(merged.weight, (std::vector<double>{10, 7, 4}));
        QCOMPARE(merged.sets[0], (std::vector<std::uint32_t>{0, 2}));
        QCOMPARE(merged.sets[1], (std::vector<std::uint32_t>{0, 1}));
        constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
        QCOMPARE(atomOf, (std::vector<std::uint32_t>{0, 1, 0, 2, 1, 0, none, none}));
        QCOMPARE(merged.target, 20.0);
        // The overload that takes the problem's sets gives the same, on random problems too
        // (their rows compared as lists: each atom's elements lie in the same sets).
        std::vector<std::uint32_t> again;
        SetCoverProblem copy = p;
        const SetCoverProblem moved = mergeIdenticalElements(std::move(copy), &again);
        QCOMPARE(moved.sets, merged.sets);
        QCOMPARE(again, atomOf);
        std::mt19937 rng(5);
        for (int trial = 0; trial < 20; ++trial) {
            const SetCoverProblem r = randomProblem(rng, 6, 40, 1.0);
            std::vector<std::uint32_t> of;
            const SetCoverProblem m = mergeIdenticalElements(r, &of);
            std::vector<std::vector<std::uint32_t>> lists(r.weight.size());
            for (std::uint32_t s = 0; s < r.sets.size(); ++s)
                for (const std::uint32_t e : r.sets[s])
                    lists[e].push_back(s);
            for (std::size_t a = 0; a < r.weight.size(); ++a)
                for (std::size_t b = 0; b < r.weight.size(); ++b)
                    QCOMPARE(of[a] == of[b], lists[a] == lists[b]);
            double total = 0;
            for (const double w : m.weight)
                total += w;
            QVERIFY(std::abs(total - r.target) < 1e-9);
        }
    }

    void greedyIsExactOnDisjointSets() {
        SetCoverProblem p;
        p.weight = {1, 1, 1, 1, 1, 1};
        p.sets = {{0, 1}, {2, 3}, {4, 5}, {0}, {3}};
        p.target = 6;
        const SetCoverSolution greedy = lazyGreedyCover(p);
        QCOMPARE(greedy.chosen.size(), std::size_t(3));
        QCOMPARE(exactCover(p, greedy).chosen.size(), std::size_t(3));
        QCOMPARE(bruteForce(p), std::size_t(3));
        QVERIFY(std::abs(setCoverLowerBound(p) - 3.0) < 1e-6);
        // Unreachable: said, not pretended.
        p.target = 7;
        QVERIFY(!lazyGreedyCover(p).reachedTarget);
    }

    void completeCoverageAfterAGappyPlanIsMinimal() {
        // A pf-1.1 grid leaves strips between its footprints by design. The automatic mode from
        // it grows no tiny grids in the strips (they are left to gap filling) and ends pruned:
        // dropping any viewpoint it added loses the target; the existing plan stays whole.
        const auto mesh = panel(testing::plate(0, 1000, 0, 600, 50, 30));
        StartAt criterion;
        InsertionOptions insertion;
        insertion.camera.projectionFactor = 1.1;
        StartSpec start;
        start.point = geometry::locateOnSurface(*mesh, Vec3(500, 300, 0));
        const std::vector<Node> first = insertNodes(*mesh, start, criterion, {}, insertion).nodes;
        const CoverageModel model(*mesh, insertion.camera);
        AutoCoverageOptions options;
        options.insertion = insertion;
        options.targetCoverage = 0.995;
        const CompleteCoverageResult r = completeCoverage(model, criterion, first, options);
        QVERIFY(r.coverage.coverableCoverage >= 0.995);
        QVERIFY(r.viewpoints() > 0);
        for (const AutoSet& set : r.grids.sets)
            QVERIFY(set.insertion.nodes.size() >= kCompleteCoverageMinGridNodes);
        std::vector<ViewpointPose> all = posesOf(first), added;
        for (const AutoSet& set : r.grids.sets)
            for (const Node& n : set.insertion.nodes) {
                added.push_back(n.viewpoint);
                // Re-linked to a kept node of its own set.
                QVERIFY(n.parent < static_cast<std::int32_t>(set.insertion.nodes.size()));
            }
        for (const Node& n : r.gapFill)
            added.push_back(n.viewpoint);
        all.insert(all.end(), added.begin(), added.end());
        QCOMPARE(r.coverage.viewpoints, all.size());
        const CoverageResult check = model.summarize(model.viewCounts(all));
        QVERIFY(std::abs(check.coverableCoverage - r.coverage.coverableCoverage) < 1e-12);
        for (std::size_t k = first.size(); k < all.size(); ++k) {
            std::vector<ViewpointPose> without = all;
            without.erase(without.begin() + static_cast<long>(k));
            QVERIFY2(
                model.summarize(model.viewCounts(without)).coverableCoverage < 0.995,
                qPrintable(QString("viewpoint %1 of %2 is not needed").arg(k).arg(all.size())));
        }
        for (std::size_t k = 0; k < r.gapFill.size(); ++k)
            QCOMPARE(r.gapFill[k].index.i, static_cast<int>(k));
    }

    void noseConeWithinTheTargetOfIdeal() {
        // Issue 12's target on the one reference panel that missed it: the automatic mode (the
        // geodesic planner, direct criterion, as `geocover-cli results` runs it) completes the
        // nose cone at ≤ 1.3 × the ideal count (zone area / one pf-1 footprint). A grid wrapping
        // the cone overlaps itself along its seam; pf 1.02 among the spacings brings it to 146.
        const auto mesh = panel(samples::makeSample("nose-cone"));
        AutoCoverageOptions options;
        options.insertion.camera.projectionFactor = 0.9;
        options.targetCoverage = 0.995;
        const CoverageModel model(*mesh, options.insertion.camera);
        const NeighbourSpacing criterion;
        const CompleteCoverageResult r = completeCoverage(model, criterion, {}, options);
        const CameraModel& c = options.insertion.camera;
        const double ideal = r.coverage.areaMm2 / (c.footprintWidthMm() * c.footprintHeightMm());
        qInfo("nose cone: %zu viewpoints (grid pf %.2f), ideal %.1f, %.3f × ideal, %.2f %%",
              r.viewpoints(), r.gridPf, ideal, r.viewpoints() / ideal,
              100 * r.coverage.coverableCoverage);
        QVERIFY(ideal > 100 && ideal < 130); // the panel is the one the docs describe
        QVERIFY(r.coverage.coverableCoverage >= 0.995);
        QVERIFY(static_cast<double>(r.viewpoints()) <= 1.3 * ideal);
        // An independent evaluation of the plan agrees.
        std::vector<ViewpointPose> poses;
        for (const AutoSet& set : r.grids.sets)
            for (const Node& n : set.insertion.nodes)
                poses.push_back(n.viewpoint);
        for (const Node& n : r.gapFill)
            poses.push_back(n.viewpoint);
        QCOMPARE(poses.size(), r.viewpoints());
        QVERIFY(model.summarize(model.viewCounts(poses)).coverableCoverage >= 0.995);
    }

    void optimiserReachesTargetAboveItsBound() {
        Tiling t = tiling(4, 3);
        const CoverageModel model(*t.mesh, t.camera);
        StartAt criterion;
        OptimiseOptions options;
        options.insertion.camera = t.camera;
        options.exactTimeLimitS = 5;
        const OptimiseResult r = optimiseCoverage(model, criterion, {}, options);
        qInfo("optimiser: %zu viewpoints (greedy %zu), bound %.2f, %zu candidates, %zu elements, "
              "optimal %d, %.0f ms (candidates %.0f, heuristics %.0f, exact %.0f, bound %.0f)",
              r.viewpoints, r.greedyViewpoints, r.lowerBound, r.candidates, r.elements,
              int(r.optimal), r.elapsedMs, r.candidatesMs, r.heuristicsMs, r.exactMs, r.boundMs);
        QVERIFY(r.coverage.coverableCoverage >= 0.995);
        QVERIFY(r.lowerBound > 0);
        QVERIFY(static_cast<double>(r.viewpoints) >= std::ceil(r.lowerBound - 1e-6));
        // The ideal is 12 footprints (the plate's own tiling); the candidates' grids are not
        // aligned with it, so the bound is above 12 and the plan within twice the ideal.
        QVERIFY(r.lowerBound > 11.0);
        QVERIFY(r.viewpoints <= 24);
        // Seeded with the geodesic planner's plan, the optimiser never needs more than it.
        AutoCoverageOptions geodesic;
        geodesic.insertion = options.insertion;
        geodesic.targetCoverage = options.targetCoverage;
        const CompleteCoverageResult seed = completeCoverage(model, criterion, {}, geodesic);
        QVERIFY(r.viewpoints <= seed.viewpoints());
        QCOMPARE(r.seedViewpoints, seed.viewpoints());
        std::size_t nodes = 0;
        for (const auto& set : r.sets)
            nodes += set.nodes.size();
        QCOMPARE(nodes, r.viewpoints);
    }

    void optimiserRimGridsTileAnExactPlate() {
        // A plate of exactly 4 × 3 pf-1 footprints: the grid started half a footprint in from a
        // corner along its rim is the plate's own tiling, 12 viewpoints — the optimum (the
        // footprints cannot overlap less). Grids started inside the plate are out of phase.
        Tiling t = tiling(4, 3);
        const CoverageModel model(*t.mesh, t.camera);
        StartAt criterion;
        OptimiseOptions options;
        options.insertion.camera = t.camera;
        options.gridPfs = {1.0};
        options.seedWithGeodesic = false;
        options.exact = false;
        OptimiseResult r = optimiseCoverage(model, criterion, {}, options);
        QCOMPARE(r.viewpoints, std::size_t(12));
        QVERIFY(r.coverage.coverableCoverage >= 0.995);
        QVERIFY(r.lowerBound > 0 && r.lowerBound <= 12.0 + 1e-9);
        bool rimSet = false;
        for (const OptimisedSet& set : r.sets)
            rimSet = rimSet || set.name.find("rim grid") != std::string::npos;
        QVERIFY(rimSet);
        options.rimAlignedGrids = false;
        r = optimiseCoverage(model, criterion, {}, options);
        qInfo("without rim grids: %zu viewpoints", r.viewpoints);
        QVERIFY(r.viewpoints >= 12);
    }

    void optimiserBudgetIsSplitAndReported() {
        // The bound is the run's last stage: the phases the result reports add up to the whole
        // run, the bound was given what the budget left after the rest (no timed assertion: the
        // figures are checked against each other), and the dual says why it stopped.
        Tiling t = tiling(4, 3);
        const CoverageModel model(*t.mesh, t.camera);
        StartAt criterion;
        OptimiseOptions options;
        options.insertion.camera = t.camera;
        options.maxBoundElements = 0; // the Lagrangian dual, not CLP's LP
        options.timeBudgetS = 1e-3;   // spent by planning already
        OptimiseResult r = optimiseCoverage(model, criterion, {}, options);
        const auto phases = [](const OptimiseResult& x) {
            return x.beforeCallMs + x.coverModelMs + x.candidatesMs + x.heuristicsMs + x.exactMs +
                   x.evaluationMs + x.boundMs;
        };
        QVERIFY2(std::abs(phases(r) - r.elapsedMs) <= 0.01 * r.elapsedMs + 0.5,
                 qPrintable(QString("%1 vs %2 ms").arg(phases(r)).arg(r.elapsedMs)));
        QCOMPARE(r.boundMethod, std::string("Lagrangian"));
        QCOMPARE(r.boundBudgetS, 0.0); // nothing left: one step, still a valid bound
        QCOMPARE(r.boundSteps, 1);
        QCOMPARE(r.boundStopReason, std::string("time"));
        QVERIFY(r.lowerBound > 0 && r.lowerBound <= static_cast<double>(r.viewpoints));
        // The rim grids' plans are the optional part: a spent budget skips them, and the plan
        // still reaches the target.
        QCOMPARE(r.rimPlans, std::size_t(0));
        QVERIFY(r.coverage.coverableCoverage >= options.targetCoverage);
        // A run that began before the call (the plugin's admissible zone): that time is spent
        // from the budget too — here an hour ago, so a 5 s budget leaves the bound nothing.
        QCOMPARE(r.beforeCallMs, 0.0);
        options.timeBudgetS = 5;
        options.runStart = std::chrono::steady_clock::now() - std::chrono::hours(1);
        r = optimiseCoverage(model, criterion, {}, options);
        QVERIFY(r.beforeCallMs >= 3.6e6);
        QVERIFY(r.elapsedMs >= r.beforeCallMs);
        QVERIFY(std::abs(phases(r) - r.elapsedMs) <= 0.01 * r.elapsedMs + 0.5);
        QCOMPARE(r.boundBudgetS, 0.0);
        QCOMPARE(r.boundSteps, 1);
        QVERIFY(r.lowerBound > 0 && r.lowerBound <= static_cast<double>(r.viewpoints));
        options.runStart.reset();
        // No budget: the dual's own limit, and it ends by converging or meeting the plan (a
        // limit it never nears, so that a slow build, e.g. under a sanitizer, converges too).
        options.timeBudgetS = 0;
        options.boundTimeLimitS = 600;
        r = optimiseCoverage(model, criterion, {}, options);
        qInfo("the dual without a budget: %d steps in %.0f ms (%s)", r.boundSteps, r.boundMs,
              r.boundStopReason.c_str());
        QVERIFY(std::abs(phases(r) - r.elapsedMs) <= 0.01 * r.elapsedMs + 0.5);
        QCOMPARE(r.boundBudgetS, options.boundTimeLimitS);
        QVERIFY(r.rimPlans > 0); // the plate's four corners, along both rims, at each pf
        QVERIFY2(r.boundStopReason == "converged" || r.boundStopReason == "plan size reached" ||
                     r.boundStopReason == "step size exhausted",
                 r.boundStopReason.c_str());
        QVERIFY(r.boundSteps > 1);
        QVERIFY(r.lowerBound > 11.0 && r.lowerBound <= static_cast<double>(r.viewpoints));
        // The neighbourhood search in the run: never a larger plan, the target still met.
        options.searchShare = 0.5;
        options.search.timeLimitS = 60;
        const OptimiseResult searched = optimiseCoverage(model, criterion, {}, options);
        QVERIFY(searched.search.windows > 0);
        QVERIFY(searched.viewpoints <= searched.beforeSearchViewpoints);
        QVERIFY(searched.coverage.coverableCoverage >= options.targetCoverage);
        options.searchShare = 0;
        // Small enough for CLP: its LP, no dual (coarse samples, few candidates and time to
        // spare, so CLP finishes under a sanitizer too: half the bound's limit is CLP's).
        CoverageOptions coarse;
        coarse.sampleSpacingMm = std::min(t.w, t.h) / 3;
        const CoverageModel small(*t.mesh, t.camera, coarse);
        options.rimAlignedGrids = false;
        options.gridAnglesDeg = {0.0};
        options.boundTimeLimitS = 120;
        options.maxBoundElements = 100000;
        r = optimiseCoverage(small, criterion, {}, options);
        qInfo("LP on %zu rows, %zu candidates: %.0f ms", r.elements, r.candidates, r.boundMs);
        QCOMPARE(r.boundMethod, std::string("LP"));
        QCOMPARE(r.boundStopReason, std::string("LP solved"));
        QCOMPARE(r.boundSteps, 0);
        // The dual alone: no time, one step; its own reasons otherwise.
        SetCoverProblem cycle;
        cycle.weight = {1, 1, 1, 1, 1};
        cycle.sets = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}};
        cycle.target = 5;
        LagrangianStats stats;
        const double once = lagrangianLowerBound(cycle, 0.0, 0.0, 1000000, nullptr, &stats);
        QCOMPARE(stats.steps, 1);
        QCOMPARE(stats.stopReason, std::string("time"));
        QVERIFY(std::abs(once - 2.5) < 1e-6); // λ = w / heaviest set is already optimal here
        lagrangianLowerBound(cycle, 0.0, 10.0, 5, nullptr, &stats);
        QVERIFY(stats.steps <= 5);
        cycle.target = 6;
        QVERIFY(lagrangianLowerBound(cycle, 0.0, 10.0, 5, nullptr, &stats) < 0);
        QCOMPARE(stats.stopReason, std::string("unreachable target"));
    }

    void optimiserOnFineSamplesPlansOnCoarserOnes() {
        // A model sampled 4× finer than the automatic spacing, with a cap below its count: the
        // cover runs on coarser samples of its own, the plan is judged on every fine sample.
        Tiling t = tiling(4, 3);
        CoverageOptions fine;
        fine.sampleSpacingMm = std::min(t.w, t.h) / 16;
        const CoverageModel model(*t.mesh, t.camera, fine);
        StartAt criterion;
        OptimiseOptions options;
        options.insertion.camera = t.camera;
        options.timeBudgetS = 0;
        options.maxCoverSamples = model.sampleCount() / 3;
        const OptimiseResult r = optimiseCoverage(model, criterion, {}, options);
        QVERIFY(r.coverSamples > 0 && r.coverSamples <= model.sampleCount() / 2);
        std::vector<ViewpointPose> poses;
        for (const auto& set : r.sets)
            for (const Node& n : set.nodes)
                poses.push_back(n.viewpoint);
        QCOMPARE(poses.size(), r.viewpoints);
        const CoverageResult onFine = model.summarize(model.viewCounts(poses));
        QVERIFY(onFine.coverableCoverage >= 0.995);
        QVERIFY(std::abs(onFine.coverableCoverage - r.coverage.coverableCoverage) < 1e-12);
        QVERIFY(r.lowerBound > 11.0);
        QVERIFY(r.viewpoints <= 24);
        // Without the cap the cover runs on the model's own samples.
        options.maxCoverSamples = 0;
        QCOMPARE(optimiseCoverage(model, criterion, {}, options).coverSamples, model.sampleCount());
    }
};

QTEST_APPLESS_MAIN(TestCompleteCoverage)
#include "test_complete_coverage.moc"
