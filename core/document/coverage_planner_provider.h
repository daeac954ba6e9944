#pragma once

#include "document/coverage_plan.h"

#include <QString>
#include <QStringList>
#include <QVariantMap>

namespace geocover::document {

/// Where the document gets its coverage planners from. They are plugins (kind "coverage"),
/// which the document may not load (docs/design.md, "Layers"): the programs implement this over
/// their PluginManager (host::PluginCoveragePlannerProvider), so automatic coverage in the GUI
/// runs exactly the planners `geocover-cli auto --planner` runs, and a planner added as a folder
/// appears in both. ids() and validate() are called on the document's thread, plan() on a
/// worker thread (a planner keeps no state).
class CoveragePlannerProvider {
public:
    virtual ~CoveragePlannerProvider() = default;
    /// Every planner id that can be used, e.g. "geodesic", "optimise".
    virtual QStringList ids() const = 0;
    /// Complete, validated values for the planner (defaults filled in, types converted).
    /// Throws InputError naming the planner or the parameter and the reason.
    virtual QVariantMap validate(const QString& id, const QVariantMap& values) const = 0;
    /// Runs the planner with validated values. Throws planning::Cancelled when the request's
    /// progress asked to stop, InputError for values the planner cannot use together.
    virtual CoveragePlan plan(const QString& id, const QVariantMap& values,
                              const CoverageRequest& request) const = 0;
};

} // namespace geocover::document
