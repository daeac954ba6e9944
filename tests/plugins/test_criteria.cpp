// The stoppage-criterion plugins, loaded through the real PluginManager, on the hemisphere
// where both must stop the grid: indirect where the normal leaves the cone, direct where the
// neighbour spacing drifts out of [rmin, rmax].

#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "geometry/surface_point.h"
#include "host/plugin_manager.h"
#include "planning/node_insertion.h"
#include "pluginapi/criterion_plugin.h"
#include "samples/samples.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace geocover;

class TestCriteria : public QObject {
    Q_OBJECT
    std::unique_ptr<host::PluginManager> m_plugins;
    std::unique_ptr<geometry::PanelMesh> m_hemisphere;

    const pluginapi::CriterionPlugin* criterion(const char* id) const {
        for (const auto& [record, plugin] : m_plugins->instancesOf<pluginapi::CriterionPlugin>())
            if (record->meta.id == QLatin1String(id))
                return plugin;
        return nullptr;
    }

    planning::InsertionResult grow(const char* id, const QStringList& params) const {
        const pluginapi::CriterionPlugin* plugin = criterion(id);
        const auto values = pluginapi::parseParameterAssignments(plugin->parameters(), params, id);
        const auto rule = plugin->create(values);
        const geometry::Vec3 top(0, 0, m_hemisphere->bounds().max.z() + 10.0);
        planning::StartSpec start;
        const auto hit = m_hemisphere->rayCaster().intersect(top, {0, 0, -1});
        start.point = geometry::classifySurfacePoint(*m_hemisphere, hit->face, hit->u, hit->v);
        return planning::insertNodes(*m_hemisphere, start, *rule, planning::SavedNodeIndex{}, {});
    }

private slots:
    void initTestCase() {
        m_plugins = std::make_unique<host::PluginManager>(
            QStringList{QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins")});
        m_plugins->discover();
        QVERIFY(criterion("indirect"));
        QVERIFY(criterion("direct"));
        geometry::TriangleMesh mesh = samples::makeSample("hemisphere");
        geometry::cleanupMesh(mesh);
        m_hemisphere = std::make_unique<geometry::PanelMesh>(std::move(mesh));
    }

    void indirectStopsAtTheNormalCone() {
        for (double theta : {30.0, 60.0}) {
            const planning::InsertionResult r =
                grow("indirect", {QString("theta_n=%1").arg(theta)});
            const geometry::Vec3 n0 = r.nodes.front().normal;
            std::size_t leaves = 0;
            for (const planning::Node& n : r.nodes) {
                const double angle =
                    std::acos(std::clamp(n.normal.dot(n0), -1.0, 1.0)) * 180.0 / std::numbers::pi;
                QCOMPARE(n.leaf, angle > theta); // leaf exactly where the cone is left
                leaves += n.leaf ? 1 : 0;
            }
            QVERIFY(leaves > 10);
        }
        // A wider cone reaches further down the sphere.
        QVERIFY(grow("indirect", {"theta_n=60"}).nodes.size() >
                grow("indirect", {"theta_n=30"}).nodes.size());
    }

    void directStopsWhereSpacingDrifts() {
        const planning::InsertionResult r = grow("direct", {});
        const planning::CameraModel camera;
        QVERIFY(r.stats.leaves > 0);
        for (const planning::Node& n : r.nodes) {
            if (n.parent < 0 || n.leaf)
                continue;
            // Expanded nodes kept every neighbour that existed then in range; their parent
            // always existed.
            const planning::Node& p = r.nodes[static_cast<std::size_t>(n.parent)];
            const double step = n.index.j == p.index.j ? camera.stepHorizontalMm()
                                                       : camera.stepVerticalMm();
            const double d = (p.position - n.position).norm();
            QVERIFY(d >= 0.8 * step && d <= 1.2 * step);
        }
        // A much narrower band stops the grid far sooner (a slightly narrower one need not:
        // earlier leaves also change which paths reach a grid position).
        QVERIFY(grow("direct", {"rmin=0.995", "rmax=1.005"}).nodes.size() < r.nodes.size() / 2);
    }

    void parametersAreValidated() {
        const pluginapi::CriterionPlugin* direct = criterion("direct");
        QVERIFY_THROWS_EXCEPTION(InputError, pluginapi::parseParameterAssignments(
                                                 direct->parameters(), {"rmax=99"}, "direct"));
        QVERIFY_THROWS_EXCEPTION(InputError, pluginapi::parseParameterAssignments(
                                                 direct->parameters(), {"bogus=1"}, "direct"));
        const auto inverted = pluginapi::parseParameterAssignments(
            direct->parameters(), {"rmin=1.5", "rmax=1.1"}, "direct");
        QVERIFY_THROWS_EXCEPTION(InputError, direct->create(inverted));
    }
};

QTEST_GUILESS_MAIN(TestCriteria)
#include "test_criteria.moc"
