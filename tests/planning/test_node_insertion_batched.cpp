// Node insertion with its steps traced ahead in batches (InsertionOptions::traceBatchParents,
// geometry::traceGeodesics) against the one-at-a-time order (traceBatchParents = 0): the same
// plan node for node and bit for bit, the same counts, on the corpus meshes and every sample
// panel, with and without the walk layout (whose batches interleave the walks), under the
// direct, indirect and no stopping rule, at several pf, with a saved set that rejects
// candidates and with maxNodes caps, for batches of one parent to more than the front holds.
// And the self-overlap rule's postcondition on grids that wrap round, by a scan of the plan.
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "neighbour_spacing.h"
#include "planning/cancel.h"
#include "planning/node_insertion.h"
#include "samples/samples.h"
#include "test_meshes.h"

#include <QTest>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

using namespace geocover;
using namespace geocover::planning;
using geometry::Vec3;

namespace {

struct AlwaysContinue final : StoppageCriterion {
    Verdict evaluate(const Node&, const CriterionContext&) const override {
        return Verdict::Continue;
    }
};

// The indirect rule (a cone about the start normal), and a rejection of every fifth grid
// column, so that a rejected claim leaves its index to a later parent of the same batch.
struct ConeRejectingColumns final : StoppageCriterion {
    Verdict evaluate(const Node& n, const CriterionContext& c) const override {
        if (n.index.i % 5 == 3)
            return Verdict::Reject;
        const double angle = std::acos(std::clamp(n.normal.dot(c.startNode().normal), -1.0, 1.0));
        return angle * 180.0 / std::numbers::pi > 50.0 ? Verdict::Leaf : Verdict::Continue;
    }
};

std::vector<std::pair<std::string, geometry::TriangleMesh>> corpus() {
    using namespace geocover::testing;
    std::vector<std::pair<std::string, geometry::TriangleMesh>> c;
    c.emplace_back("closed cylinder",
                   makePanel(cylinderSheet(160, 2 * std::numbers::pi, 1000, 60, 40))->mesh());
    c.emplace_back("closed sphere", makePanel(icosphere(1000, 3))->mesh());
    c.emplace_back("thin slab", makePanel(slab(1000, 600, 5, 30, 20))->mesh());
    c.emplace_back("folded 40°", makePanel(foldedPlate(500, 0.7, 8))->mesh());
    for (const samples::SampleInfo& info : samples::sampleCatalog())
        c.emplace_back(info.name, makePanel(samples::makeSample(info.name))->mesh());
    return c;
}

bool same(const Vec3& a, const Vec3& b) {
    return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

// Exactly equal, or the first difference.
QString difference(const InsertionResult& a, const InsertionResult& b) {
    const InsertionStats &x = a.stats, &y = b.stats;
    if (x.nodes != y.nodes || x.leaves != y.leaves || x.rejectedOffMesh != y.rejectedOffMesh ||
        x.rejectedNearSaved != y.rejectedNearSaved || x.rejectedOverlap != y.rejectedOverlap ||
        x.rejectedByCriterion != y.rejectedByCriterion || x.traces != y.traces ||
        x.facesCrossed != y.facesCrossed || x.capped != y.capped)
        return QStringLiteral("stats (nodes %1 / %2, traces %3 / %4)")
            .arg(x.nodes)
            .arg(y.nodes)
            .arg(x.traces)
            .arg(y.traces);
    if (a.nodes.size() != b.nodes.size())
        return QStringLiteral("node count");
    for (std::size_t k = 0; k < a.nodes.size(); ++k) {
        const Node &n = a.nodes[k], &m = b.nodes[k];
        const geometry::SurfacePoint &p = n.surfacePoint, &q = m.surfacePoint;
        bool equal = n.index == m.index && p.face == q.face && p.u == q.u && p.v == q.v &&
                     p.location == q.location && p.halfedge == q.halfedge && p.vertex == q.vertex &&
                     same(n.position, m.position) && same(n.normal, m.normal) &&
                     same(n.tangent, m.tangent) && same(n.binormal, m.binormal) &&
                     n.active == m.active && n.leaf == m.leaf && n.parent == m.parent &&
                     same(n.viewpoint.position, m.viewpoint.position) &&
                     same(n.viewpoint.axis, m.viewpoint.axis) &&
                     same(n.viewpoint.right, m.viewpoint.right) &&
                     same(n.viewpoint.up, m.viewpoint.up) && n.geodesic.size() == m.geodesic.size();
        for (std::size_t g = 0; equal && g < n.geodesic.size(); ++g)
            equal = same(n.geodesic[g], m.geodesic[g]);
        if (!equal)
            return QStringLiteral("node %1 (%2, %3)").arg(k).arg(n.index.i).arg(n.index.j);
    }
    return {};
}

StartSpec startOn(const geometry::PanelMesh& mesh, std::int32_t face, double angleDeg) {
    StartSpec s;
    s.point = geometry::classifySurfacePoint(mesh, face, 1.0 / 3.0, 1.0 / 3.0);
    s.angleDeg = angleDeg;
    return s;
}

} // namespace

class TestNodeInsertionBatched : public QObject {
    Q_OBJECT
private slots:
    void batchesMatchOneAtATime() {
        const AlwaysContinue always;
        const NeighbourSpacing direct;
        const ConeRejectingColumns indirect;
        const std::pair<const char*, const StoppageCriterion*> criteria[] = {
            {"none", &always}, {"direct", &direct}, {"indirect", &indirect}};
        const std::size_t threshold = geometry::walkLayoutMinFaces();
        std::size_t comparisons = 0, ahead = 0, nearSaved = 0, capped = 0, layouts = 0;
        for (const auto& [name, triangles] : corpus()) {
            for (const bool layout : {false, true}) {
                // The corpus is small: the threshold puts each mesh on both sides of it.
                geometry::setWalkLayoutMinFaces(layout ? 0 : threshold);
                geometry::PanelMesh mesh(triangles);
                mesh.prepareWalkLayout();
                geometry::setWalkLayoutMinFaces(threshold);
                layouts += mesh.walkLayout() ? 1 : 0;
                const auto faces = static_cast<std::int32_t>(mesh.faceCount());
                InsertionOptions options;
                // A saved set from a first grid elsewhere, for near-saved rejections.
                const InsertionResult first =
                    insertNodes(mesh, startOn(mesh, faces / 5, 0.0), indirect, {}, options);
                std::vector<Vec3> savedPoints;
                for (const Node& n : first.nodes)
                    savedPoints.push_back(n.position);
                const SavedNodeIndex savedSet(savedPoints), noSavedSet;
                int variant = 0;
                for (const auto& [criterionName, criterion] : criteria)
                    for (const double pf : {0.7, 1.1, 1.6}) {
                        ++variant;
                        options.camera.projectionFactor = pf;
                        options.maxNodes = variant % 3 == 0 ? 7 + variant : 20000;
                        options.recordGeodesics = variant % 2 == 0;
                        const SavedNodeIndex& saved = variant % 4 == 1 ? savedSet : noSavedSet;
                        const StartSpec start =
                            startOn(mesh, (faces * 3) / 4 - variant, 15.0 * variant);
                        options.traceBatchParents = 0;
                        const InsertionResult reference =
                            insertNodes(mesh, start, *criterion, saved, options);
                        QCOMPARE(reference.stats.tracesAhead, std::size_t(0));
                        QCOMPARE(reference.stats.tracesDiscarded, std::size_t(0));
                        nearSaved += reference.stats.rejectedNearSaved;
                        capped += reference.stats.capped ? 1 : 0;
                        for (const std::size_t batch : {1, 3, 64, 100000}) {
                            options.traceBatchParents = batch;
                            const InsertionResult batched =
                                insertNodes(mesh, start, *criterion, saved, options);
                            const QString diff = difference(reference, batched);
                            QVERIFY2(diff.isEmpty(),
                                     qPrintable(QStringLiteral("%1, layout %2, %3, pf %4, batch "
                                                               "%5: %6")
                                                    .arg(QString::fromStdString(name))
                                                    .arg(layout)
                                                    .arg(criterionName)
                                                    .arg(pf)
                                                    .arg(batch)
                                                    .arg(diff)));
                            QVERIFY(batched.stats.tracesAhead <= batched.stats.traces);
                            ahead += batched.stats.tracesAhead;
                            ++comparisons;
                        }
                    }
            }
        }
        // The cases the comparison is meant to cover did occur: walks interleaved, candidates
        // near the saved set, caps reached, and traces walked ahead in batches.
        QVERIFY(layouts > 0);
        QVERIFY(nearSaved > 0);
        QVERIFY(capped > 0);
        QVERIFY(ahead > 0);
        QVERIFY(comparisons > 100);
    }

    // The self-overlap rule's postcondition, checked by a scan: no node lies closer than its
    // limit to a node inserted before it that is not its grid neighbour (a spatial hash that
    // left out a cell the limit reaches would let one through), while some were rejected.
    void overlapRuleHoldsOnWrappingGrids() {
        for (const double fraction : {0.3, 0.5, 1.0, 1.6}) {
            for (auto triangles :
                 {testing::icosphere(1000, 3),
                  testing::cylinderSheet(160, 2 * std::numbers::pi, 1000, 60, 40)}) {
                const geometry::PanelMesh mesh(testing::makePanel(std::move(triangles))->mesh());
                InsertionOptions options;
                options.selfOverlapFraction = fraction;
                options.camera.projectionFactor = 0.8;
                const InsertionResult r =
                    insertNodes(mesh, startOn(mesh, 7, 10.0), AlwaysContinue{}, {}, options);
                QVERIFY(r.stats.rejectedOverlap > 0);
                const double limit = fraction * std::min(options.camera.stepHorizontalMm(),
                                                         options.camera.stepVerticalMm());
                for (std::size_t k = 1; k < r.nodes.size(); ++k)
                    for (std::size_t m = 0; m < k; ++m) {
                        const Node &a = r.nodes[k], &b = r.nodes[m];
                        const int manhattan =
                            std::abs(a.index.i - b.index.i) + std::abs(a.index.j - b.index.j);
                        QVERIFY(manhattan <= 1 || (a.position - b.position).norm() >= limit);
                    }
            }
        }
    }

    void cancelledDuringABatchThrows() {
        const geometry::PanelMesh mesh(testing::makePanel(testing::icosphere(1000, 3))->mesh());
        InsertionOptions options;
        int polls = 0;
        const auto cancelAtThird = [&polls] { return ++polls == 3; };
        QVERIFY_THROWS_EXCEPTION(
            Cancelled,
            insertNodes(mesh, startOn(mesh, 0, 0.0), AlwaysContinue{}, {}, options, cancelAtThird));
        QCOMPARE(polls, 3);
    }
};

QTEST_APPLESS_MAIN(TestNodeInsertionBatched)
#include "test_node_insertion_batched.moc"
