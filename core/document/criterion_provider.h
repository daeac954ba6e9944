#pragma once

#include "planning/stoppage_criterion.h"

#include <QString>
#include <QStringList>
#include <QVariantMap>
#include <memory>

namespace geocover::document {

/// Where the document gets its stoppage criteria from. The document sits below the plugin API
/// (docs/design.md, "Layers": geometry ← planning ← document ← pluginapi), so the programs
/// implement this over their PluginManager and hand it in; tests may implement it with anything.
/// ids() and validate() must be safe to call from any thread (a project may be read in the
/// background with readProjectFile); create() is called on the document's thread.
class CriterionProvider {
public:
    virtual ~CriterionProvider() = default;
    /// Every criterion id that can be used, e.g. "direct", "indirect".
    virtual QStringList ids() const = 0;
    /// Complete, validated values for the criterion (defaults filled in, types converted).
    /// Throws InputError naming the criterion or the parameter and the reason.
    virtual QVariantMap validate(const QString& id, const QVariantMap& values) const = 0;
    /// A criterion for one planning run, from validated values. Throws InputError.
    virtual std::unique_ptr<planning::StoppageCriterion>
    create(const QString& id, const QVariantMap& values) const = 0;
};

} // namespace geocover::document
