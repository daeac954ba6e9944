#pragma once

#include "document/coverage_planner_provider.h"

namespace geocover::pluginapi {
class CoveragePlannerPlugin;
} // namespace geocover::pluginapi

namespace geocover::host {

class PluginManager;

/// The document's coverage planners from the loaded coverage planner plugins, for the CLI and
/// the GUI alike. The PluginManager must outlive it.
class PluginCoveragePlannerProvider final : public document::CoveragePlannerProvider {
public:
    explicit PluginCoveragePlannerProvider(const PluginManager& plugins);

    QStringList ids() const override;
    QVariantMap validate(const QString& id, const QVariantMap& values) const override;
    document::CoveragePlan plan(const QString& id, const QVariantMap& values,
                                const document::CoverageRequest& request) const override;

private:
    /// Throws InputError listing the known ids (host::findPlugin).
    const pluginapi::CoveragePlannerPlugin& plugin(const QString& id) const;

    const PluginManager& m_plugins;
};

} // namespace geocover::host
