#pragma once

#include "document/coverage_plan.h"
#include "pluginapi/parameter_schema.h"

#include <QObject>

/// The interface id of CoveragePlannerPlugin; bump the suffix on any incompatible change.
/// /2: CoverageRequest::admissible and CoveragePlan::admissible (a /1 plugin would read a
/// request of another layout and ignore the restriction).
#define GEOCOVER_COVERAGE_PLANNER_IID "org.geocover.CoveragePlanner/2"

namespace geocover::pluginapi {

/// A coverage planner's request and answer (document/coverage_plan.h: the Document runs
/// planners too, through the programs' CoveragePlannerProvider, and sits below this API).
using CoverageRequest = document::CoverageRequest;
using CoveragePlanSet = document::CoveragePlanSet;
using CoveragePlan = document::CoveragePlan;

/// A coverage planner (kind "coverage", docs/plugins.md): plans viewpoints until the target
/// share of the coverable zone is seen. Declares its parameters as data; the host validates the
/// values against parameters() before plan(). A plugin using this header links
/// geocover::planning. Must be usable from a worker thread: plan() is const and keeps no state.
class CoveragePlannerPlugin {
public:
    virtual ~CoveragePlannerPlugin() = default;
    virtual ParameterSchema parameters() const = 0;
    /// Throws planning::Cancelled when progress asked to stop, InputError for values it cannot
    /// use together.
    virtual CoveragePlan plan(const CoverageRequest& request,
                              const ParameterValues& values) const = 0;
};

} // namespace geocover::pluginapi

Q_DECLARE_INTERFACE(geocover::pluginapi::CoveragePlannerPlugin, GEOCOVER_COVERAGE_PLANNER_IID)
