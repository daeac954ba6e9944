#include "cli_support.h"
#include "commands/commands.h"
#include "coverage_output.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "planning/auto_coverage.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"
#include "planning/optimised_coverage.h"
#include "planning_options.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace geocover::cli {

int runAutoCommand(CliContext& context) {
    QCommandLineParser parser;
    PlanningOptions planning;
    planning.addTo(parser);
    CoverageCliOptions coverage;
    coverage.addTo(parser);
    const QCommandLineOption planner("planner",
                                     "Coverage planner: geodesic (grids, then gap filling) or "
                                     "optimise (set cover over candidates, with a lower bound).",
                                     "ID", "geodesic");
    const QCommandLineOption target("target-coverage", "Fraction of the coverable zone to see.",
                                    "F", "0.995");
    const QCommandLineOption maxSets("max-sets", "Most grid sets to add.", "N", "40");
    const QCommandLineOption gridPf("grid-pf",
                                    "geodesic: pf of the grids (default: the best of 1.0, 0.95 "
                                    "and 0.9).", "F");
    const QCommandLineOption noFill("no-fill",
                                    "geodesic: the grids alone, as far as they go (no gap "
                                    "filling; the paper's method).");
    const QCommandLineOption output(QStringList{"o", "output"}, "Plan file to write.", "PLAN.json");
    parser.addOptions({planner, target, maxSets, gridPf, noFill, output});
    parseOrThrow(parser, context.arguments(), 2,
                 QStringLiteral("auto MESH [--planner geodesic|optimise] [--criterion ID] "
                                "[--param KEY=VALUE]... [--pf F] [--grid-pf F] "
                                "[--target-coverage F] [--max-sets N] [--no-fill] "
                                "[--zone outer|all|FILE] [-o PLAN.json]"));
    const QString plannerId = parser.value(planner);
    if (plannerId != QLatin1String("geodesic") && plannerId != QLatin1String("optimise"))
        throw InputError(("--planner: unknown coverage planner '" + plannerId +
                          "' (available: geodesic, optimise)").toStdString());
    planning::AutoCoverageOptions options;
    options.insertion.camera = planning.camera(parser);
    options.insertion.searchAngleDeg = planning.searchAngleDeg(parser);
    options.insertion.flipOuterSide = planning.flipSide(parser);
    options.targetCoverage = parseNumber(parser.value(target), "target-coverage");
    if (options.targetCoverage <= 0.0 || options.targetCoverage > 1.0)
        throw InputError("--target-coverage: must lie in (0, 1]");
    const double sets = parseNumber(parser.value(maxSets), "max-sets");
    if (sets < 1 || sets > 10000 || sets != std::floor(sets))
        throw InputError("--max-sets: a whole number from 1 to 10000 expected");
    options.maxSets = static_cast<std::size_t>(sets);
    const planning::CameraModel grids = options.insertion.camera;
    std::vector<double> gridPfs = planning::kCompleteCoverageGridPfs;
    if (parser.isSet(gridPf)) {
        planning::CameraModel check = grids;
        check.projectionFactor = parseNumber(parser.value(gridPf), "grid-pf");
        check.validate();
        gridPfs = {check.projectionFactor};
    }
    const auto criterion = planning.criterion(context, parser);

    const QString meshPath = parser.positionalArguments().at(1);
    const LoadedPanel panel = loadPanel(context, meshPath, planning.units(parser));
    options.coverage = coverage.options(parser);
    options.coverage.flipOuterSide = options.insertion.flipOuterSide;
    options.coverage.faceMask = coverage.zone(parser, *panel.mesh, options.insertion.flipOuterSide,
                                              options.insertion.searchAngleDeg);
    const planning::CoverageModel model(*panel.mesh, grids, options.coverage);

    document::Plan plan;
    plan.meshFile = QFileInfo(meshPath).fileName();
    plan.camera = grids;
    plan.outerSideFlipped = options.insertion.flipOuterSide;
    const QString criterionId = planning.criterionId(parser);
    QJsonObject extra;
    std::string stopReason;
    double elapsed = 0.0;
    planning::CoverageResult final;
    if (plannerId == QLatin1String("geodesic")) {
        if (parser.isSet(noFill))
            options.targetCoverage = 1.0; // grids only: as far as they go
        const planning::CompleteCoverageResult r = planning::completeCoverage(
            model, *criterion, {}, options, gridPfs, [](std::size_t n, double covered) {
                printMessage(QString("auto: %1 sets, %2% of the coverable zone")
                                 .arg(n).arg(covered * 100, 0, 'f', 1));
                return true;
            });
        std::size_t gridNodes = 0;
        for (const planning::AutoSet& s : r.grids.sets) {
            plan.sets.push_back(planSet(QString("auto %1").arg(plan.sets.size() + 1),
                                        s.insertion.nodes, s.start.angleDeg, criterionId));
            plan.sets.back().criterionParameters = planning.criterionParameters(context, parser);
            plan.sets.back().stats = s.insertion.stats;
            gridNodes += s.insertion.nodes.size();
        }
        std::vector<planning::Node> gaps = r.gapFill;
        if (parser.isSet(noFill))
            gaps.clear();
        if (!gaps.empty())
            plan.sets.push_back(planSet("gap fill", gaps, 0.0, "gap-fill"));
        stopReason = parser.isSet(noFill) ? r.grids.stopReason : r.stopReason;
        elapsed = r.elapsedMs;
        final = parser.isSet(noFill) ? r.grids.coverage : r.coverage;
        plan.camera.projectionFactor = r.gridPf;
        extra.insert("grid_pf", r.gridPf);
        extra.insert("grid_viewpoints", static_cast<qint64>(gridNodes));
        extra.insert("gap_fill_viewpoints", static_cast<qint64>(gaps.size()));
    } else {
        planning::OptimiseOptions optimise;
        optimise.insertion = options.insertion;
        optimise.targetCoverage = options.targetCoverage;
        const planning::OptimiseResult r = planning::optimiseCoverage(model, *criterion, {}, optimise);
        for (const planning::OptimisedSet& s : r.sets)
            plan.sets.push_back(planSet(QString::fromStdString(s.name), s.nodes, s.startAngleDeg,
                                        criterionId));
        stopReason = r.stopReason;
        elapsed = r.elapsedMs;
        final = r.coverage;
        extra.insert("lower_bound", r.lowerBound);
        extra.insert("lower_bound_rows", static_cast<qint64>(r.boundElements));
        extra.insert("candidates", static_cast<qint64>(r.candidates));
        extra.insert("greedy_viewpoints", static_cast<qint64>(r.greedyViewpoints));
        extra.insert("optimal", r.optimal);
    }
    if (final.coverableCoverage < options.targetCoverage)
        printMessage(QString("auto: the target %1% of the coverable zone was not reached (%2%): %3")
                         .arg(options.targetCoverage * 100, 0, 'f', 1)
                         .arg(final.coverableCoverage * 100, 0, 'f', 2)
                         .arg(QString::fromStdString(stopReason)));

    QJsonObject out = document::planToJson(plan);
    out.insert("planner", plannerId);
    out.insert("coverage", coverageToJson(final));
    out.insert("stop_reason", QString::fromStdString(stopReason));
    out.insert("viewpoints", static_cast<qint64>(plan.nodeCount()));
    out.insert("ideal", idealViewpoints(final, grids));
    for (auto it = extra.begin(); it != extra.end(); ++it)
        out.insert(it.key(), it.value());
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
