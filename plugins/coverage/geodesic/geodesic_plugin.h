#pragma once

#include "pluginapi/coverage_planner_plugin.h"

#include <QObject>

namespace geocover::plugins {

/// The geodesic coverage planner (planning::completeCoverage): grids grown by the stoppage
/// criterion from automatic starts at the spacing that needs fewest viewpoints, then gap filling
/// and pruning; `fill` = false stops after the grids (the paper's method).
class GeodesicCoveragePlugin : public QObject, public pluginapi::CoveragePlannerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID GEOCOVER_COVERAGE_PLANNER_IID FILE "geodesic.json")
    Q_INTERFACES(geocover::pluginapi::CoveragePlannerPlugin)

public:
    pluginapi::ParameterSchema parameters() const override;
    pluginapi::CoveragePlan plan(const pluginapi::CoverageRequest& request,
                                 const pluginapi::ParameterValues& values) const override;
};

} // namespace geocover::plugins
