#pragma once

#include "pluginapi/coverage_planner_plugin.h"

#include <QObject>

namespace geocover::plugins {

/// The optimising coverage planner (planning::optimiseCoverage): weighted set cover over grid
/// and normal candidates, seeded with the geodesic plan, with the LP relaxation's lower bound.
class OptimiseCoveragePlugin : public QObject, public pluginapi::CoveragePlannerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID GEOCOVER_COVERAGE_PLANNER_IID FILE "optimise.json")
    Q_INTERFACES(geocover::pluginapi::CoveragePlannerPlugin)

public:
    pluginapi::ParameterSchema parameters() const override;
    pluginapi::CoveragePlan plan(const pluginapi::CoverageRequest& request,
                                 const pluginapi::ParameterValues& values) const override;
};

} // namespace geocover::plugins
