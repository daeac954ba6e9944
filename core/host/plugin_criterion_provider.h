#pragma once

#include "document/criterion_provider.h"

namespace geocover::pluginapi {
class CriterionPlugin;
} // namespace geocover::pluginapi

namespace geocover::host {

class PluginManager;

/// The document's criteria from the loaded criterion plugins (the document may not link the
/// plugin API), for the CLI and the GUI alike. The PluginManager must outlive it.
class PluginCriterionProvider final : public document::CriterionProvider {
public:
    explicit PluginCriterionProvider(const PluginManager& plugins);

    QStringList ids() const override;
    QVariantMap validate(const QString& id, const QVariantMap& values) const override;
    std::unique_ptr<planning::StoppageCriterion> create(const QString& id,
                                                        const QVariantMap& values) const override;

private:
    /// Throws InputError listing the known ids (host::findPlugin).
    const pluginapi::CriterionPlugin& plugin(const QString& id) const;

    const PluginManager& m_plugins;
};

} // namespace geocover::host
