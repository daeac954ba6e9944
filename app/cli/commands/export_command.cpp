#include "cli_support.h"
#include "commands/commands.h"
#include "commands/travel_command.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "host/plugin_lookup.h"
#include "host/program_files.h"
#include "pluginapi/post_plugin.h"

#include <QDir>
#include <QFileInfo>

namespace geocover::cli {

int runExportCommand(CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption post("post", "Post-processor plugin (kuka-krl, abb-rapid, gcode).",
                                  "ID");
    const QCommandLineOption param("param", "Post-processor parameter (repeatable).", "KEY=VALUE");
    const QCommandLineOption planner("planner", "Travel planner for a plan input.", "ID",
                                     QStringLiteral("boustrophedon"));
    const QCommandLineOption plannerParam(
        "planner-param", "Planner parameter for a plan input (repeatable).", "KEY=VALUE");
    const QCommandLineOption mesh("mesh", "The panel, for a planner with link=checked.", "MESH");
    const QCommandLineOption units("units", "Units of a unit-less mesh file.", "U",
                                   QStringLiteral("mm"));
    const QCommandLineOption output(QStringList{"o", "output"}, "Main program file to write.",
                                    "FILE");
    parser.addOptions({post, param, planner, plannerParam, mesh, units, output});
    const QString usage =
        QStringLiteral("export PATH.json|PLAN.json --post ID [--param KEY=VALUE]... [--planner ID] "
                       "[--planner-param KEY=VALUE]... [--mesh MESH] [--units U] -o FILE");
    parseOrThrow(parser, context.arguments(), 2, usage);
    if (!parser.isSet(post) || !parser.isSet(output))
        throw UsageError("export: --post and -o are required\nusage: " + usage);

    const QString input = parser.positionalArguments().at(1);
    const QJsonObject json = document::readJsonObjectFile(input);
    document::TravelResult travel;
    if (document::isTravelJson(json)) {
        travel = document::travelFromJson(json, input);
    } else {
        // A plan: the default planner (or --planner) makes the path first.
        const document::Plan plan = document::planFromJson(json, input);
        travel = planTravel(context, plan, input, parser.value(planner),
                            parser.values(plannerParam), parser.value(mesh), parser.value(units));
    }

    const QString id = parser.value(post);
    pluginapi::PostPlugin* plugin =
        &host::pluginById<pluginapi::PostPlugin>(context.plugins(), id);
    const pluginapi::ParameterValues values =
        pluginapi::parseParameterAssignments(plugin->parameters(), parser.values(param), id);
    const QFileInfo target(parser.value(output));
    const std::vector<pluginapi::PostFile> files = plugin->generate(
        pluginapi::PostRequest{travel.path, travel.setNames, target.fileName()}, values);
    const QStringList written = host::writeProgramFiles(files, target.absoluteDir());

    printJson(QJsonObject{{"post", id},
                          {"planner", travel.planner},
                          {"files", QJsonArray::fromStringList(written)},
                          {"viewpoints", static_cast<qint64>(travel.path.order.size())},
                          {"waypoints", static_cast<qint64>(travel.path.waypoints.size())},
                          {"length_mm", travel.path.lengthMm},
                          {"cycle_time_s", travel.path.cycleTimeS}});
    return kExitOk;
}

} // namespace geocover::cli
