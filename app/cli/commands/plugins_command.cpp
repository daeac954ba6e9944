#include "cli_support.h"
#include "commands/commands.h"
#include "host/plugin_manager.h"
#include "pluginapi/coverage_planner_plugin.h"
#include "pluginapi/criterion_plugin.h"
#include "pluginapi/importer_plugin.h"
#include "pluginapi/kinematics_plugin.h"
#include "pluginapi/post_plugin.h"
#include "pluginapi/travel_plugin.h"

namespace geocover::cli {
namespace {

// The parameter schema of whichever interface the plugin implements.
std::optional<pluginapi::ParameterSchema> schemaOf(QObject* instance) {
    if (!instance)
        return std::nullopt;
    if (auto* p = qobject_cast<pluginapi::ImporterPlugin*>(instance))
        return p->parameters();
    if (auto* p = qobject_cast<pluginapi::CriterionPlugin*>(instance))
        return p->parameters();
    if (auto* p = qobject_cast<pluginapi::TravelPlugin*>(instance))
        return p->parameters();
    if (auto* p = qobject_cast<pluginapi::PostPlugin*>(instance))
        return p->parameters();
    if (auto* p = qobject_cast<pluginapi::KinematicsPlugin*>(instance))
        return p->parameters();
    if (auto* p = qobject_cast<pluginapi::CoveragePlannerPlugin*>(instance))
        return p->parameters();
    return std::nullopt;
}

} // namespace

int runPluginsCommand(CliContext& context) {
    QCommandLineParser parser;
    parseOrThrow(parser, context.arguments(), 1, QStringLiteral("plugins"));
    QJsonArray list;
    for (const host::PluginRecord& record : context.plugins().plugins()) {
        QJsonObject entry{
            {"id", record.meta.id},
            {"kind", record.meta.kind},
            {"version", record.meta.version},
            {"compat_version", record.meta.compatVersion},
            {"api_version", record.meta.apiVersion},
            {"display_name", record.meta.displayName},
            {"description", record.meta.description},
            {"file", record.file},
            {"state", host::pluginStateName(record.state)},
            {"error", record.error},
        };
        if (const auto schema = schemaOf(record.instance))
            entry.insert("parameters", pluginapi::schemaToJson(*schema));
        list.append(entry);
    }
    printJson(list);
    return kExitOk;
}

} // namespace geocover::cli
