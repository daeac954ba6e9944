#include "host/plugin_criterion_provider.h"

#include "host/plugin_lookup.h"
#include "host/plugin_manager.h"
#include "pluginapi/criterion_plugin.h"
#include "pluginapi/parameter_schema.h"

namespace geocover::host {

PluginCriterionProvider::PluginCriterionProvider(const PluginManager& plugins)
    : m_plugins(plugins) {}

QStringList PluginCriterionProvider::ids() const {
    return pluginIds<pluginapi::CriterionPlugin>(m_plugins);
}

const pluginapi::CriterionPlugin& PluginCriterionProvider::plugin(const QString& id) const {
    return pluginById<pluginapi::CriterionPlugin>(m_plugins, id);
}

QVariantMap PluginCriterionProvider::validate(const QString& id, const QVariantMap& values) const {
    return pluginapi::validateParameters(plugin(id).parameters(), values, id);
}

std::unique_ptr<planning::StoppageCriterion>
PluginCriterionProvider::create(const QString& id, const QVariantMap& values) const {
    return plugin(id).create(values);
}

} // namespace geocover::host
