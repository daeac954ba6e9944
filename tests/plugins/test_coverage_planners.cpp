// The coverage planner plugins (kind "coverage"): each loads through QPluginLoader and through
// the PluginManager, and on a small plate gives exactly what the planning function it wraps gives
// when called directly (geodesic: planning::completeCoverage, optimise:
// planning::optimiseCoverage); an unknown id gets the host's one message naming the known planners.
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "host/plugin_lookup.h"
#include "host/plugin_manager.h"
#include "planning/auto_coverage.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/optimised_coverage.h"
#include "pluginapi/coverage_planner_plugin.h"
#include "pluginapi/criterion_plugin.h"
#include "test_meshes.h"

#include <QDir>
#include <QPluginLoader>
#include <QTest>

using namespace geocover;

namespace {

const QString kPluginDir =
    QDir::cleanPath(QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins"));

std::vector<planning::ViewpointPose> posesOf(const std::vector<planning::Node>& nodes) {
    std::vector<planning::ViewpointPose> poses;
    for (const planning::Node& n : nodes)
        poses.push_back(n.viewpoint);
    return poses;
}

void compareNodes(const std::vector<planning::Node>& a, const std::vector<planning::Node>& b) {
    QCOMPARE(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        QCOMPARE(a[k].index.i, b[k].index.i);
        QCOMPARE(a[k].index.j, b[k].index.j);
        QVERIFY((a[k].viewpoint.position - b[k].viewpoint.position).norm() < 1e-9);
    }
}

} // namespace

class TestCoveragePlanners : public QObject {
    Q_OBJECT

    host::PluginManager m_plugins{QStringList{kPluginDir}};
    std::unique_ptr<geometry::PanelMesh> m_plate;
    planning::InsertionOptions m_insertion;
    std::unique_ptr<planning::StoppageCriterion> m_criterion;

    pluginapi::CoverageRequest request(const planning::CoverageModel& model,
                                       std::vector<planning::Node> existing = {},
                                       double target = 0.995) const {
        return pluginapi::CoverageRequest{.model = model,
                                          .criterion = *m_criterion,
                                          .insertion = m_insertion,
                                          .existing = std::move(existing),
                                          .targetCoverage = target,
                                          .progress = {},
                                          .admissible = {}};
    }

    // The plugin's plan on the plate, with its defaults changed by `assignments`.
    pluginapi::CoveragePlan planBy(const char* id, const planning::CoverageModel& model,
                                   const QStringList& assignments = {},
                                   std::vector<planning::Node> existing = {},
                                   double target = 0.995) const {
        const auto& plugin =
            host::pluginById<pluginapi::CoveragePlannerPlugin>(m_plugins, QString::fromLatin1(id));
        return plugin.plan(
            request(model, std::move(existing), target),
            pluginapi::parseParameterAssignments(plugin.parameters(), assignments, id));
    }

    std::vector<planning::Node> planNodes(const pluginapi::CoveragePlan& plan) const {
        std::vector<planning::Node> nodes;
        for (const pluginapi::CoveragePlanSet& set : plan.sets)
            nodes.insert(nodes.end(), set.nodes.begin(), set.nodes.end());
        return nodes;
    }

private slots:
    void initTestCase() {
        m_plugins.discover();
        m_insertion.camera.projectionFactor = 1.0;
        // A plate of 3 × 2 footprints: a few viewpoints, so the optimiser's exact stage is quick.
        const double w = m_insertion.camera.footprintWidthMm();
        const double h = m_insertion.camera.footprintHeightMm();
        geometry::TriangleMesh mesh = testing::plate(0, 3 * w, 0, 2 * h, 24, 12);
        geometry::cleanupMesh(mesh);
        m_plate = std::make_unique<geometry::PanelMesh>(std::move(mesh));
        const auto& direct = host::pluginById<pluginapi::CriterionPlugin>(m_plugins, u"direct");
        m_criterion = direct.create(pluginapi::withDefaults(direct.parameters()));
    }

    void loadThroughQPluginLoader() {
        for (const char* id : {"geodesic", "optimise"}) {
            QPluginLoader loader(
                kPluginDir + QStringLiteral("/libgeocover_coverage_%1.so").arg(QLatin1String(id)));
            QVERIFY2(loader.load(), qPrintable(loader.errorString()));
            QCOMPARE(loader.metaData().value(QLatin1String("IID")).toString(),
                     QStringLiteral(GEOCOVER_COVERAGE_PLANNER_IID));
            QCOMPARE(loader.metaData()
                         .value(QLatin1String("MetaData"))
                         .toObject()
                         .value(QLatin1String("Kind"))
                         .toString(),
                     QStringLiteral("coverage"));
            QVERIFY(qobject_cast<pluginapi::CoveragePlannerPlugin*>(loader.instance()));
        }
        QCOMPARE(host::pluginIds<pluginapi::CoveragePlannerPlugin>(m_plugins),
                 (QStringList{"geodesic", "optimise"}));
    }

    void unknownPlannerNamesTheKnownOnes() {
        try {
            host::pluginById<pluginapi::CoveragePlannerPlugin>(m_plugins, u"annealing");
            QFAIL("an unknown planner was found");
        } catch (const InputError& e) {
            QCOMPARE(QString::fromStdString(e.what()),
                     QStringLiteral("unknown coverage planner 'annealing' (known: geodesic, "
                                    "optimise)"));
        }
    }

    void geodesicEqualsCompleteCoverage() {
        const planning::CoverageModel model(*m_plate, m_insertion.camera);
        const pluginapi::CoveragePlan plan = planBy("geodesic", model);

        planning::AutoCoverageOptions options;
        options.insertion = m_insertion;
        options.targetCoverage = 0.995;
        const planning::CompleteCoverageResult direct =
            planning::completeCoverage(model, *m_criterion, {}, options);
        QCOMPARE(plan.viewpoints(), direct.viewpoints());
        std::vector<planning::Node> directNodes;
        for (const planning::AutoSet& s : direct.grids.sets)
            directNodes.insert(directNodes.end(), s.insertion.nodes.begin(),
                               s.insertion.nodes.end());
        directNodes.insert(directNodes.end(), direct.gapFill.begin(), direct.gapFill.end());
        compareNodes(planNodes(plan), directNodes);
        QCOMPARE(plan.coverage.coverableCoverage, direct.coverage.coverableCoverage);
        QVERIFY(plan.coverage.coverableCoverage >= 0.995);
        QCOMPARE(*plan.gridPf, direct.gridPf);
        QVERIFY(!plan.lowerBound);
        // The plan's own figures agree with a fresh evaluation of its viewpoints.
        const planning::CoverageResult check =
            model.summarize(model.viewCounts(posesOf(planNodes(plan))));
        QVERIFY(std::abs(check.coverableCoverage - plan.coverage.coverableCoverage) < 1e-12);
    }

    void geodesicWithoutFillIsTheGridsAlone() {
        const planning::CoverageModel model(*m_plate, m_insertion.camera);
        const pluginapi::CoveragePlan plan = planBy("geodesic", model, {"fill=false"});
        // The paper's method: autoCover's grids at the camera's own pf, as far as they go.
        planning::AutoCoverageOptions options;
        options.insertion = m_insertion;
        options.targetCoverage = 1.0;
        const planning::AutoCoverageResult direct =
            planning::autoCover(model, *m_criterion, {}, options);
        QVERIFY(!direct.sets.empty());
        QCOMPARE(plan.sets.size(), direct.sets.size());
        for (std::size_t k = 0; k < plan.sets.size(); ++k) {
            QVERIFY(plan.sets[k].grid);
            compareNodes(plan.sets[k].nodes, direct.sets[k].insertion.nodes);
        }
        QCOMPARE(plan.coverage.coverableCoverage, direct.coverage.coverableCoverage);
        QCOMPARE(*plan.gridPf, m_insertion.camera.projectionFactor);
        QCOMPARE(plan.figures.value(QStringLiteral("gap_fill_viewpoints")).toLongLong(), 0);
        // grid_pf given: the grids at that spacing.
        const pluginapi::CoveragePlan at09 =
            planBy("geodesic", model, {"fill=false", "grid_pf=0.9"});
        QCOMPARE(*at09.gridPf, 0.9);
    }

    void geodesicWithoutGridsFillsTheGaps() {
        // A plan with a hole: the plate's grid at pf 1.2 leaves strips between its footprints.
        planning::InsertionOptions sparse = m_insertion;
        sparse.camera.projectionFactor = 1.2;
        const planning::CoverageModel model(*m_plate, m_insertion.camera);
        planning::AutoCoverageOptions options;
        options.insertion = sparse;
        options.maxSets = 1;
        const planning::AutoCoverageResult grid =
            planning::autoCover(model, *m_criterion, {}, options);
        QVERIFY(!grid.sets.empty());
        const std::vector<planning::Node> existing = grid.sets.front().insertion.nodes;
        QVERIFY(grid.coverage.coverableCoverage < 0.99);
        const pluginapi::CoveragePlan plan =
            planBy("geodesic", model, {"grids=false"}, existing, 0.999);
        QCOMPARE(plan.sets.size(), std::size_t(1));
        QVERIFY(!plan.sets.front().grid);
        planning::GapFillOptions fill;
        fill.targetCoverage = 0.999;
        const planning::GapFillResult direct = planning::fillGaps(model, existing, fill);
        compareNodes(plan.sets.front().nodes, direct.nodes);
        QVERIFY(plan.coverage.coverableCoverage >= 0.999);
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 planBy("geodesic", model, {"grids=false", "fill=false"}));
    }

    void optimiseEqualsOptimiseCoverage() {
        const planning::CoverageModel model(*m_plate, m_insertion.camera);
        // Limits far beyond what this plate needs, so the bound and the exact cover stop on
        // their iteration counts and proofs, not on the clock: the same answer however slow the
        // machine (the sanitizer build is several times slower).
        const pluginapi::CoveragePlan plan =
            planBy("optimise", model,
                   {"bound_time_limit=600", "exact_time_limit=600", "time_budget=0"});

        planning::OptimiseOptions options;
        options.insertion = m_insertion;
        options.targetCoverage = 0.995;
        options.boundTimeLimitS = 600.0;
        options.exactTimeLimitS = 600.0;
        options.timeBudgetS = 0.0;
        const planning::OptimiseResult direct =
            planning::optimiseCoverage(model, *m_criterion, {}, options);
        QCOMPARE(plan.viewpoints(), direct.viewpoints);
        std::vector<planning::Node> directNodes;
        for (const planning::OptimisedSet& s : direct.sets)
            directNodes.insert(directNodes.end(), s.nodes.begin(), s.nodes.end());
        compareNodes(planNodes(plan), directNodes);
        QCOMPARE(*plan.lowerBound, direct.lowerBound);
        QVERIFY(plan.coverage.coverableCoverage >= 0.995);
        QVERIFY(plan.lowerBound);
        QVERIFY(*plan.lowerBound > 0.0);
        QVERIFY(static_cast<double>(plan.viewpoints()) >= std::ceil(*plan.lowerBound - 1e-6));
    }

    void optimiseSpendsTheZoneFromItsBudget() {
        // With a filter the plugin computes the admissible zone first: that is part of the run
        // the budget is for, so the plan's time and the planning share include it.
        const planning::CoverageModel model(*m_plate, m_insertion.camera);
        const auto& plugin = host::pluginById<pluginapi::CoveragePlannerPlugin>(
            m_plugins, QStringLiteral("optimise"));
        pluginapi::CoverageRequest filtered = request(model);
        filtered.admissible = [](const planning::ViewpointPose&) { return true; };
        const pluginapi::CoveragePlan plan =
            plugin.plan(filtered, pluginapi::parseParameterAssignments(
                                      plugin.parameters(), {"time_budget=0"}, "optimise"));
        QVERIFY(plan.figures.contains(QStringLiteral("zone_s")));
        const double zoneS = plan.figures.value(QStringLiteral("zone_s")).toDouble();
        QVERIFY(zoneS > 0.0);
        QVERIFY(plan.elapsedMs >= 1000.0 * zoneS);
        QVERIFY(plan.figures.value(QStringLiteral("planning_s")).toDouble() >= zoneS);
        QVERIFY(plan.admissible);
        QVERIFY(plan.coverage.coverableCoverage >= 0.995);
    }
};

QTEST_GUILESS_MAIN(TestCoveragePlanners)
#include "test_coverage_planners.moc"
