// Node insertion (paper Algorithm 7) against grids whose answer geometry gives exactly.

#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "planning/camera_model.h"
#include "planning/node_insertion.h"
#include "samples/samples.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace geocover;
using namespace geocover::planning;
using geometry::Vec3;

namespace {

std::unique_ptr<geometry::PanelMesh> panel(const char* name) {
    geometry::TriangleMesh mesh = samples::makeSample(name);
    geometry::cleanupMesh(mesh);
    return std::make_unique<geometry::PanelMesh>(std::move(mesh));
}

struct AlwaysContinue final : StoppageCriterion {
    Verdict evaluate(const Node&, const CriterionContext&) const override {
        return Verdict::Continue;
    }
};

// The indirect rule, written out here so the core test needs no plugin.
struct NormalCone final : StoppageCriterion {
    double limitDeg;
    explicit NormalCone(double deg) : limitDeg(deg) {}
    Verdict evaluate(const Node& n, const CriterionContext& c) const override {
        const double angle = std::acos(std::clamp(n.normal.dot(c.startNode().normal), -1.0, 1.0));
        return angle * 180.0 / std::numbers::pi > limitDeg ? Verdict::Leaf : Verdict::Continue;
    }
};

StartSpec startAt(const geometry::PanelMesh& mesh, const Vec3& p, double angle = 0.0) {
    StartSpec s;
    s.point = geometry::locateOnSurface(mesh, p);
    s.angleDeg = angle;
    return s;
}

const Node* find(const InsertionResult& r, int i, int j) {
    for (const Node& n : r.nodes)
        if (n.index.i == i && n.index.j == j)
            return &n;
    return nullptr;
}

} // namespace

class TestNodeInsertion : public QObject {
    Q_OBJECT
private slots:
    void cameraModelMatchesPaper() {
        CameraModel camera;
        QVERIFY(std::abs(camera.hfovDeg() - 30.72) < 0.01);
        camera.projectionFactor = 1.0;
        QVERIFY(std::abs(camera.stepHorizontalMm() - 164.8) < 0.1);
        QVERIFY(std::abs(camera.stepVerticalMm() - 95.0) < 0.1);
        camera.projectionFactor = -1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, camera.validate());
    }

    void flatPlateGridIsExactlyRegular() {
        const auto mesh = panel("flat-plate");
        InsertionOptions options;
        const double ph = options.camera.stepHorizontalMm(), pv = options.camera.stepVerticalMm();
        const Vec3 centre = mesh->bounds().center();
        const InsertionResult r = insertNodes(*mesh, startAt(*mesh, centre), AlwaysContinue{},
                                              SavedNodeIndex{}, options);
        // Every grid point centre + (i·ph, j·pv) that lies on the 1000 × 600 plate.
        const int columns = 2 * static_cast<int>(std::floor(500.0 / ph)) + 1;
        const int rows = 2 * static_cast<int>(std::floor(300.0 / pv)) + 1;
        QCOMPARE(r.nodes.size(), std::size_t(columns * rows));
        for (const Node& n : r.nodes) {
            const Vec3 expected = centre + Vec3(n.index.i * ph, n.index.j * pv, 0.0);
            QVERIFY2((n.position - expected).norm() < 1e-9, qPrintable(QString::number(n.index.i)));
            QVERIFY(n.normal.isApprox(Vec3::UnitZ(), 1e-12));
            QVERIFY(n.tangent.isApprox(Vec3::UnitX(), 1e-9));
            QVERIFY(n.tangent.cross(n.binormal).isApprox(n.normal, 1e-12));
            QVERIFY((n.viewpoint.position - (n.position + 300.0 * n.normal)).norm() < 1e-9);
            QVERIFY(n.viewpoint.axis.isApprox(-n.normal));
            QVERIFY(!n.active);
        }
        QVERIFY(r.stats.rejectedOffMesh > 0);
    }

    void startAngleRotatesTheGrid() {
        const auto mesh = panel("flat-plate");
        InsertionOptions options;
        const Vec3 centre = mesh->bounds().center();
        const InsertionResult r = insertNodes(*mesh, startAt(*mesh, centre, 90.0),
                                              AlwaysContinue{}, SavedNodeIndex{}, options);
        const Node* right = find(r, 1, 0);
        QVERIFY(right);
        QVERIFY((right->position - (centre + Vec3(0, options.camera.stepHorizontalMm(), 0)))
                    .norm() < 1e-9);
    }

    void cylinderKeepsGeodesicSpacing() {
        const auto mesh = panel("cylinder-cutouts");
        InsertionOptions options;
        const double ph = options.camera.stepHorizontalMm(), pv = options.camera.stepVerticalMm();
        const Vec3 top(0, mesh->bounds().center().y() - 200.0, mesh->bounds().max.z() + 10);
        const InsertionResult r = insertNodes(*mesh, startAt(*mesh, top), AlwaysContinue{},
                                              SavedNodeIndex{}, options);
        QVERIFY(r.nodes.size() > 50);
        // On the developable cylinder, the unrolled coordinates are the exact grid: the arc
        // (x direction) and the axis (y) distances from the start are i·ph and j·pv.
        const Node& s = r.nodes.front();
        const double R = 1000.0;
        const double zAxis = s.position.z() - R; // start on the crown (x ≈ 0)
        const double phi0 = std::atan2(s.position.x(), s.position.z() - zAxis);
        double worst = 0.0;
        for (const Node& n : r.nodes) {
            const double phi = std::atan2(n.position.x(), n.position.z() - zAxis);
            const double arc = R * (phi - phi0);
            worst = std::max({worst, std::abs(arc - n.index.i * ph) / ph,
                              std::abs((n.position.y() - s.position.y()) - n.index.j * pv) / pv});
        }
        QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));
    }

    void hemisphereIndirectStopsAtNormalCone() {
        const auto mesh = panel("hemisphere");
        InsertionOptions options;
        const Vec3 pole(0, 0, mesh->bounds().max.z() + 10);
        const InsertionResult r = insertNodes(*mesh, startAt(*mesh, pole), NormalCone(60.0),
                                              SavedNodeIndex{}, options);
        const Vec3 n0 = r.nodes.front().normal;
        for (const Node& n : r.nodes) {
            const double angle = std::acos(std::clamp(n.normal.dot(n0), -1.0, 1.0)) * 180 / std::numbers::pi;
            // Continue nodes are inside the cone; leaves are the first step past it. (Every
            // node is inactive once insertion ends, so the leaf flag is what tells them apart.)
            if (n.index.i != 0 || n.index.j != 0)
                QVERIFY(angle <= 60.0 + 15.0);
            QCOMPARE(n.leaf, angle > 60.0);
        }
        QVERIFY(r.stats.leaves > 0);
    }

    void secondStartAvoidsSavedNodes() {
        const auto mesh = panel("flat-plate");
        InsertionOptions options;
        const Vec3 lo = mesh->bounds().min;
        const InsertionResult first = insertNodes(*mesh, startAt(*mesh, lo + Vec3(250, 300, 0)),
                                                  NormalCone(60), SavedNodeIndex{}, options);
        std::vector<Vec3> saved;
        for (const Node& n : first.nodes)
            saved.push_back(n.position);
        const SavedNodeIndex index(saved);
        const InsertionResult second = insertNodes(*mesh, startAt(*mesh, lo + Vec3(900, 300, 0)),
                                                   NormalCone(60), index, options);
        QVERIFY(second.stats.rejectedNearSaved > 0);
        const double pv = options.camera.stepVerticalMm();
        for (std::size_t k = 1; k < second.nodes.size(); ++k)
            QVERIFY(index.nearestDistance(second.nodes[k].position) >= pv);
    }

    void savedIndexMatchesBruteForce() {
        std::vector<Vec3> points;
        for (int k = 0; k < 500; ++k)
            points.emplace_back(std::sin(k * 1.3) * 100, std::cos(k * 0.7) * 100, k * 0.1);
        const SavedNodeIndex index(points);
        for (int q = 0; q < 100; ++q) {
            const Vec3 p(q * 2.0 - 100, 50 - q, q * 0.5);
            double best = 1e300;
            for (const Vec3& x : points)
                best = std::min(best, (x - p).norm());
            QVERIFY(std::abs(index.nearestDistance(p) - best) < 1e-9);
        }
        QVERIFY(!SavedNodeIndex{}.anyWithin({0, 0, 0}, 1e9));
    }

    void directionAlongNormalIsAnError() {
        const auto mesh = panel("flat-plate");
        StartSpec s = startAt(*mesh, mesh->bounds().center());
        s.direction = Vec3(0, 0, 1);
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 insertNodes(*mesh, s, AlwaysContinue{}, SavedNodeIndex{}, {}));
    }
};

QTEST_APPLESS_MAIN(TestNodeInsertion)
#include "test_node_insertion.moc"
