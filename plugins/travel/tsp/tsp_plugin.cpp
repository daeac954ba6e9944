#include "tsp_plugin.h"

#include "travel_settings.h"

#include <limits>

namespace geocover::plugins {

pluginapi::ParameterSchema TspPlugin::parameters() const {
    const planning::TspOptions d;
    pluginapi::ParameterSchema schema{
        travel::whole("seed", static_cast<int>(d.seed), 0, std::numeric_limits<int>::max(),
                      tr("Seed of the random start points: the same seed gives the same path")),
        travel::whole("restarts", d.restarts, 1, 1000,
                      tr("Nearest-neighbour starts, each improved; the best path is kept")),
        travel::number("orientation_weight", d.orientationWeightMmPerDeg, 0.0, 10000.0, "mm/deg",
                       tr("Cost of one degree of camera turn, as distance")),
        travel::number("set_change_mm", d.setChangeCostMm, 0.0, 1e6, "mm",
                       tr("Extra cost of a link between two different sets")),
        travel::whole("max_passes", d.maxPasses, 1, 10000,
                      tr("Rounds of 2-opt and Or-opt per start at most")),
    };
    const pluginapi::ParameterSchema moves = travel::moveParameters();
    schema.insert(schema.end(), moves.begin(), moves.end());
    return schema;
}

planning::TravelPath TspPlugin::plan(const pluginapi::TravelRequest& request,
                                     const pluginapi::ParameterValues& values) const {
    const QString id = QStringLiteral("tsp");
    travel::requireStops(request, id);
    const planning::MoveSettings moves = travel::moveSettings(values, request, id);
    planning::TspOptions options;
    options.seed = static_cast<std::uint64_t>(
        values.value(QStringLiteral("seed"), static_cast<int>(options.seed)).toInt());
    options.restarts = values.value(QStringLiteral("restarts"), options.restarts).toInt();
    options.orientationWeightMmPerDeg =
        values.value(QStringLiteral("orientation_weight"), options.orientationWeightMmPerDeg)
            .toDouble();
    options.setChangeCostMm =
        values.value(QStringLiteral("set_change_mm"), options.setChangeCostMm).toDouble();
    options.maxPasses = values.value(QStringLiteral("max_passes"), options.maxPasses).toInt();
    options.clearanceMm = moves.clearanceMm;
    std::vector<planning::TravelStop> order =
        planning::tspOrder(request.stops, options, request.cancelled);
    return planning::buildTravelPath(std::move(order), moves, request.collision);
}

} // namespace geocover::plugins
