#include "cli_support.h"
#include "commands/commands.h"
#include "commands/reachable_options.h"
#include "coverage_output.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "host/plugin_lookup.h"
#include "planning/coverage_model.h"
#include "planning_options.h"
#include "pluginapi/coverage_planner_plugin.h"

#include <QFileInfo>
#include <algorithm>
#include <cmath>

namespace geocover::cli {
namespace {

// The geodesic planner's parameters have options of their own (the command line had them before
// planners were plugins); each is passed on only when given, so a planner without them is told.
QStringList plannerAssignments(const QCommandLineParser& parser, const QCommandLineOption& gridPf,
                               const QCommandLineOption& maxSets, const QCommandLineOption& noFill,
                               const QCommandLineOption& plannerParam) {
    QStringList assignments;
    if (parser.isSet(gridPf))
        assignments << QStringLiteral("grid_pf=") + parser.value(gridPf);
    if (parser.isSet(maxSets))
        assignments << QStringLiteral("max_sets=") + parser.value(maxSets);
    if (parser.isSet(noFill))
        assignments << QStringLiteral("fill=false");
    return assignments + parser.values(plannerParam);
}

} // namespace

int runAutoCommand(CliContext& context) {
    QCommandLineParser parser;
    PlanningOptions planning;
    planning.addTo(parser);
    CoverageCliOptions coverage;
    coverage.addTo(parser);
    const QCommandLineOption planner("planner",
                                     "Coverage planner plugin: geodesic (grids, then gap "
                                     "filling) or optimise (set cover over candidates, with a "
                                     "lower bound); `geocover-cli plugins` lists them.",
                                     "ID", "geodesic");
    const QCommandLineOption plannerParam(
        "planner-param", "Coverage planner parameter KEY=VALUE (repeatable).", "KEY=VALUE");
    const QCommandLineOption target("target-coverage", "Fraction of the coverable zone to see.",
                                    "F", "0.995");
    const QCommandLineOption maxSets("max-sets", "geodesic: most grid sets to add (max_sets).", "N",
                                     "40");
    const QCommandLineOption gridPf("grid-pf",
                                    "geodesic: pf of the grids (grid_pf; default: the best of "
                                    "1.0, 0.95, 0.9 and 1.02).",
                                    "F");
    const QCommandLineOption noFill("no-fill",
                                    "geodesic: the grids alone, as far as they go (fill=false; "
                                    "no gap filling; the paper's method).");
    const QCommandLineOption output(QStringList{"o", "output"}, "Plan file to write.", "PLAN.json");
    parser.addOptions({planner, plannerParam, target, maxSets, gridPf, noFill, output});
    parser.addOptions(reachableOptions());
    const QString usage = QStringLiteral("auto MESH [--planner geodesic|optimise] "
                                         "[--planner-param KEY=VALUE]... [--criterion ID] "
                                         "[--param KEY=VALUE]... [--pf F] [--grid-pf F] "
                                         "[--target-coverage F] [--max-sets N] [--no-fill] "
                                         "[--zone outer|all|FILE] [-o PLAN.json] ") +
                          QLatin1String(kReachableUsage);
    parseOrThrow(parser, context.arguments(), 2, usage);
    const QString plannerId = parser.value(planner);
    const auto& plannerPlugin =
        host::pluginById<pluginapi::CoveragePlannerPlugin>(context.plugins(), plannerId);
    const pluginapi::ParameterValues plannerValues = pluginapi::parseParameterAssignments(
        plannerPlugin.parameters(),
        plannerAssignments(parser, gridPf, maxSets, noFill, plannerParam), plannerId);
    planning::InsertionOptions insertion;
    insertion.camera = planning.camera(parser);
    insertion.searchAngleDeg = planning.searchAngleDeg(parser);
    insertion.flipOuterSide = planning.flipSide(parser);
    const double targetCoverage = parseNumber(parser.value(target), "target-coverage");
    if (targetCoverage <= 0.0 || targetCoverage > 1.0)
        throw InputError("--target-coverage: must lie in (0, 1]");
    const auto criterion = planning.criterion(context, parser);

    const QString meshPath = parser.positionalArguments().at(1);
    const LoadedPanel panel = loadPanel(context, meshPath, planning.units(parser));
    planning::CoverageOptions coverageOptions = coverage.options(parser);
    coverageOptions.flipOuterSide = insertion.flipOuterSide;
    coverageOptions.faceMask =
        coverage.zone(parser, *panel.mesh, insertion.flipOuterSide, insertion.searchAngleDeg);
    const planning::CoverageModel model(*panel.mesh, insertion.camera, coverageOptions);
    // The cell's world is the mesh's frame: the viewpoints are checked as they are planned.
    const std::unique_ptr<ReachableCell> reachable = parseReachable(
        context, parser, QStringLiteral("auto"), usage, meshPath, panel.mesh->mesh());

    pluginapi::CoverageRequest request{
        .model = model,
        .criterion = *criterion,
        .insertion = insertion,
        .existing = {},
        .targetCoverage = targetCoverage,
        .progress =
            [](double, double covered) {
                if (covered >= 0.0)
                    printMessage(QString("auto: %1% of the coverable "
                                         "zone")
                                     .arg(covered * 100, 0, 'f', 1));
                return true;
            },
        .admissible = reachable ? reachable->viewpoints->filter() : planning::ViewpointFilter{}};
    const pluginapi::CoveragePlan result = plannerPlugin.plan(request, plannerValues);

    document::Plan plan;
    plan.meshFile = QFileInfo(meshPath).fileName();
    plan.camera = insertion.camera;
    plan.camera.projectionFactor = result.gridPf.value_or(insertion.camera.projectionFactor);
    plan.outerSideFlipped = insertion.flipOuterSide;
    const QString criterionId = planning.criterionId(parser);
    const QVariantMap criterionParameters = planning.criterionParameters(context, parser);
    for (const pluginapi::CoveragePlanSet& s : result.sets) {
        plan.sets.push_back(planSet(s.name, s.nodes, s.startAngleDeg,
                                    s.grid ? criterionId : QStringLiteral("gap-fill")));
        if (s.stats) {
            plan.sets.back().criterionParameters = criterionParameters;
            plan.sets.back().stats = *s.stats;
        }
    }
    const std::string stopReason = result.stopReason.toStdString();
    const double elapsed = result.elapsedMs;
    const planning::CoverageResult& final = result.coverage;
    const QJsonObject extra = QJsonObject::fromVariantMap(result.figures);
    const planning::CameraModel grids = insertion.camera;
    if (result.admissible) {
        const planning::AdmissibleCoverage& r = *result.admissible;
        printMessage(
            QString("auto: reachable viewpoints only: %1% of the coverable zone is out "
                    "of the robot's reach; %2% of the reachable part covered")
                .arg(100.0 * r.unreachableAreaMm2() / std::max(r.coverableAreaMm2, 1e-9), 0, 'f', 1)
                .arg(r.admissibleCoverage() * 100, 0, 'f', 2));
    } else if (final.coverableCoverage < targetCoverage) {
        printMessage(QString("auto: the target %1% of the coverable zone was not reached (%2%): %3")
                         .arg(targetCoverage * 100, 0, 'f', 1)
                         .arg(final.coverableCoverage * 100, 0, 'f', 2)
                         .arg(QString::fromStdString(stopReason)));
    }

    QJsonObject out = document::planToJson(plan);
    out.insert("planner", plannerId);
    out.insert("coverage", coverageToJson(final));
    out.insert("stop_reason", QString::fromStdString(stopReason));
    out.insert("viewpoints", static_cast<qint64>(plan.nodeCount()));
    out.insert("ideal", idealViewpoints(final, grids));
    for (auto it = extra.begin(); it != extra.end(); ++it)
        out.insert(it.key(), it.value());
    if (result.admissible)
        out.insert("reachability", reachabilityJson(*result.admissible, reachable->robot,
                                                    reachable->viewpoints->checksCollisions()));
    QJsonObject stats = out.value("stats").toObject();
    stats.insert("elapsed_ms", elapsed);
    out.insert("stats", stats);
    if (parser.isSet(output)) {
        document::writePlanFile(plan, parser.value(output));
        out.remove("sets");
        out.insert("file", parser.value(output));
    }
    printJson(out);
    return kExitOk;
}

} // namespace geocover::cli
