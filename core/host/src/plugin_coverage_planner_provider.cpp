#include "host/plugin_coverage_planner_provider.h"

#include "host/plugin_lookup.h"
#include "host/plugin_manager.h"
#include "pluginapi/coverage_planner_plugin.h"
#include "pluginapi/parameter_schema.h"

namespace geocover::host {

PluginCoveragePlannerProvider::PluginCoveragePlannerProvider(const PluginManager& plugins)
    : m_plugins(plugins) {}

QStringList PluginCoveragePlannerProvider::ids() const {
    return pluginIds<pluginapi::CoveragePlannerPlugin>(m_plugins);
}

const pluginapi::CoveragePlannerPlugin&
PluginCoveragePlannerProvider::plugin(const QString& id) const {
    return pluginById<pluginapi::CoveragePlannerPlugin>(m_plugins, id);
}

QVariantMap PluginCoveragePlannerProvider::validate(const QString& id,
                                                    const QVariantMap& values) const {
    return pluginapi::validateParameters(plugin(id).parameters(), values, id);
}

document::CoveragePlan
PluginCoveragePlannerProvider::plan(const QString& id, const QVariantMap& values,
                                    const document::CoverageRequest& request) const {
    return plugin(id).plan(request, values);
}

} // namespace geocover::host
