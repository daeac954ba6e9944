#include "cli_support.h"
#include "commands/commands.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "geometry/surface_point.h"
#include "planning/node_insertion.h"
#include "planning_options.h"

#include <QFileInfo>

namespace geocover::cli {

int runPlanCommand(CliContext& context) {
    QCommandLineParser parser;
    PlanningOptions planning;
    planning.addTo(parser);
    const QCommandLineOption start("start", "Start point (snapped to the mesh).", "X,Y,Z");
    const QCommandLineOption dir("dir", "Start direction (default: global X).", "X,Y,Z");
    const QCommandLineOption angle("angle", "Start direction turned about the normal.", "DEG",
                                   "0");
    const QCommandLineOption saved("saved", "A plan whose sets are kept (repeatable).",
                                   "PLAN.json");
    const QCommandLineOption name("name", "Name of the new set.", "NAME");
    const QCommandLineOption output(QStringList{"o", "output"}, "Plan file to write.", "PLAN.json");
    parser.addOptions({start, dir, angle, saved, name, output});
    const QString usage = QStringLiteral(
        "plan MESH --start X,Y,Z [--dir X,Y,Z | --angle DEG] [--criterion ID] "
        "[--param KEY=VALUE]... [--pf F] [--d0 MM] [--vfov DEG] [--width PX] [--height PX] "
        "[--search-angle DEG] [--flip-side] [--units U] [--saved PLAN.json]... [--name NAME] "
        "[-o PLAN.json]");
    parseOrThrow(parser, context.arguments(), 2, usage);
    if (!parser.isSet(start))
        throw UsageError("plan: --start is required\nusage: " + usage);

    const QString meshPath = parser.positionalArguments().at(1);
    document::Plan plan;
    plan.meshFile = QFileInfo(meshPath).fileName();
    plan.camera = planning.camera(parser);
    plan.outerSideFlipped = planning.flipSide(parser);
    planning::StartSpec spec;
    spec.angleDeg = parseNumber(parser.value(angle), "angle");
    if (parser.isSet(dir))
        spec.direction = parseVec3(parser.value(dir), "dir");
    const geometry::Vec3 startPoint = parseVec3(parser.value(start), "start");
    const auto criterion = planning.criterion(context, parser);
    for (const QString& file : parser.values(saved)) {
        document::Plan previous = document::readPlanFile(file);
        for (document::ViewpointSet& set : previous.sets)
            plan.sets.push_back(std::move(set));
    }

    const LoadedPanel panel = loadPanel(context, meshPath, planning.units(parser));
    spec.point = geometry::locateOnSurface(*panel.mesh, startPoint);
    planning::InsertionOptions options;
    options.camera = plan.camera;
    options.searchAngleDeg = planning.searchAngleDeg(parser);
    options.flipOuterSide = planning.flipSide(parser);
    const planning::SavedNodeIndex savedIndex(plan.nodePositions());
    planning::InsertionResult result =
        planning::insertNodes(*panel.mesh, spec, *criterion, savedIndex, options);

    document::ViewpointSet set;
    set.name = parser.isSet(name) ? parser.value(name)
                                  : QString("set %1").arg(plan.sets.size() + 1);
    set.startPosition = result.nodes.front().position;
    set.startAngleDeg = spec.angleDeg;
    set.criterionId = planning.criterionId(parser);
    set.criterionParameters = planning.criterionParameters(context, parser);
    set.nodes = std::move(result.nodes);
    set.stats = result.stats;
    plan.sets.push_back(std::move(set));

    if (parser.isSet(output)) {
        document::writePlanFile(plan, parser.value(output));
        printJson(QJsonObject{{"file", parser.value(output)},
                              {"sets", static_cast<qint64>(plan.sets.size())},
                              {"nodes", static_cast<qint64>(plan.nodeCount())},
                              {"new_set_nodes", static_cast<qint64>(plan.sets.back().nodes.size())},
                              {"elapsed_ms", plan.sets.back().stats.elapsedMs}});
    } else {
        printJson(document::planToJson(plan));
    }
    return kExitOk;
}

} // namespace geocover::cli
