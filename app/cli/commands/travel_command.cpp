#include "commands/travel_command.h"

#include "cli_support.h"
#include "commands/commands.h"
#include "document/document.h"
#include "document/plan_json.h"
#include "document/travel_staleness.h"
#include "geometry/error.h"
#include "geometry/ray_caster.h"
#include "host/plugin_lookup.h"
#include "pluginapi/travel_plugin.h"

#include <QDir>
#include <QFileInfo>

namespace geocover::cli {
namespace {

/// The panel to check links against: --mesh, else the plan's mesh beside the plan file.
QString panelFile(const document::Plan& plan, const QString& planPath, const QString& meshPath) {
    if (!meshPath.isEmpty())
        return meshPath;
    const QString beside = plan.meshFile.isEmpty()
                               ? QString()
                               : QFileInfo(planPath).absoluteDir().filePath(plan.meshFile);
    if (beside.isEmpty() || !QFileInfo::exists(beside))
        throw InputError(("parameter 'link' = checked needs the panel: give --mesh MESH (the "
                          "plan's mesh '" +
                          plan.meshFile + "' is not beside " + planPath + ")")
                             .toStdString());
    return beside;
}

QJsonObject summary(const document::TravelResult& r, const QString& file) {
    return QJsonObject{{"file", file},
                       {"planner", r.planner},
                       {"viewpoints", static_cast<qint64>(r.path.order.size())},
                       {"moves", static_cast<qint64>(r.path.moves)},
                       {"length_mm", r.path.lengthMm},
                       {"cycle_time_s", r.path.cycleTimeS},
                       {"lifted_links", static_cast<qint64>(r.path.liftedLinks)},
                       {"blocked_links", static_cast<qint64>(r.path.blockedLinks)}};
}

} // namespace

document::TravelResult planTravel(CliContext& context, const document::Plan& plan,
                                  const QString& planPath, const QString& plannerId,
                                  const QStringList& parameters, const QString& meshPath,
                                  const QString& units) {
    pluginapi::TravelPlugin* planner =
        &host::pluginById<pluginapi::TravelPlugin>(context.plugins(), plannerId);
    const pluginapi::ParameterValues values =
        pluginapi::parseParameterAssignments(planner->parameters(), parameters, plannerId);
    pluginapi::TravelRequest request;
    request.stops = document::travelStops(plan);
    LoadedPanel panel;
    if (values.value("link").toString() == QLatin1String("checked") || !meshPath.isEmpty()) {
        panel = loadPanel(context, panelFile(plan, planPath, meshPath), units);
        request.collision = planning::panelSegmentCheck(panel.mesh->rayCaster());
    }
    document::TravelResult result;
    result.planner = plannerId;
    result.parameters = values;
    result.planFile = QFileInfo(planPath).fileName();
    result.meshFile = plan.meshFile;
    result.setNames = document::setNames(plan);
    result.path = planner->plan(request, values);
    if (result.path.blockedLinks > 0)
        printMessage(
            QString("warning: %1 link(s) still cross the panel").arg(result.path.blockedLinks));
    return result;
}

QStringList parameterAssignments(const QJsonObject& saved, const QStringList& given) {
    QStringList list;
    for (auto it = saved.begin(); it != saved.end(); ++it) {
        const QJsonValue v = it.value();
        if (v.isBool())
            list << it.key() + (v.toBool() ? "=true" : "=false");
        else if (v.isDouble())
            list << it.key() + "=" + QString::number(v.toDouble(), 'g', 17);
        else if (v.isString())
            list << it.key() + "=" + v.toString();
    }
    return list + given;
}

QCommandLineOption replanOption() {
    return {"replan", "With a project: plan its travel path afresh for this run (its planner, "
                      "its visible saved sets) instead of the stored one; the project is not "
                      "changed."};
}

std::optional<document::TravelResult>
projectTravel(CliContext& context, const document::Document& project, const QString& input,
              bool replan, const QString& plannerId, const QStringList& parameters,
              const QString& meshPath, const QString& units) {
    const document::TravelSettings& saved = project.travelSettings();
    if (replan) {
        document::TravelResult travel =
            planTravel(context, project.plan(document::PlanFrame::World, true), input,
                       plannerId.isEmpty() ? saved.plannerId : plannerId,
                       parameterAssignments(saved.parameters, parameters), meshPath, units);
        travel.placement = project.placement();
        return travel;
    }
    if (saved.result.isEmpty())
        return std::nullopt;
    document::TravelResult travel = document::travelFromJson(saved.result, input);
    const document::TravelStaleness stale = document::travelStaleness(project, travel);
    if (stale != document::TravelStaleness::Current)
        throw InputError((input + ": the project's travel path is out of date: " +
                          document::stalenessText(stale) +
                          "; plan it again (the workstation's Travel → Plan Path, then save) "
                          "or give --replan to plan it afresh for this run")
                             .toStdString());
    return travel;
}

int runTravelCommand(CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption planner("planner", "Travel planner plugin.", "ID",
                                     QStringLiteral("boustrophedon"));
    const QCommandLineOption param("param", "Planner parameter (repeatable).", "KEY=VALUE");
    const QCommandLineOption mesh("mesh", "The panel, to check links against (link=checked).",
                                  "MESH");
    const QCommandLineOption units("units", "Units of a unit-less mesh file.", "U",
                                   QStringLiteral("mm"));
    const QCommandLineOption output(QStringList{"o", "output"}, "Travel path file to write.",
                                    "PATH.json");
    parser.addOptions({planner, param, mesh, units, output});
    const QString usage = QStringLiteral(
        "travel PLAN.json [--planner ID] [--param KEY=VALUE]... [--mesh MESH] [--units U] "
        "[-o PATH.json]");
    parseOrThrow(parser, context.arguments(), 2, usage);

    const QString planPath = parser.positionalArguments().at(1);
    const document::Plan plan = document::readPlanFile(planPath);
    const document::TravelResult result =
        planTravel(context, plan, planPath, parser.value(planner), parser.values(param),
                   parser.value(mesh), parser.value(units));
    if (parser.isSet(output)) {
        document::writeTravelFile(result, parser.value(output));
        printJson(summary(result, parser.value(output)));
    } else {
        printJson(document::travelToJson(result));
    }
    return kExitOk;
}

} // namespace geocover::cli
