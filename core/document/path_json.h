#pragma once

#include "document/plan.h"
#include "planning/travel_path.h"

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QVariantMap>
#include <optional>
#include <vector>

namespace geocover::document {

/// A travel plan as `geocover-cli travel` writes it (docs/file-formats.md): the planner that made
/// it and its values, where the viewpoints came from, and the path.
struct TravelResult {
    QString planner;        ///< plugin id
    QVariantMap parameters; ///< the planner's validated values
    QString planFile;       ///< the plan it was made from (may be empty)
    QString meshFile;       ///< the plan's mesh (may be empty)
    QStringList setNames;   ///< indexed by TravelStop::set
    planning::TravelPath path;
    /// A project's path: the panel placement (panel → world) it was planned under, so a later
    /// change of it is seen (travel_staleness.h); none for a path planned from a plan file.
    std::optional<Eigen::Matrix4d> placement;
};

/// Every node of every set as a stop to visit, set by set (TravelStop::set = index of the set).
std::vector<planning::TravelStop> travelStops(const Plan& plan);
QStringList setNames(const Plan& plan);

/// {format "geocover-path", version, planner, parameters, plan, mesh, sets, settings,
/// order [{set, set_name, i, j, viewpoint}], waypoints [{kind, stop, position, axis, right,
/// up}], viewpoints, moves, length_mm, cycle_time_s, lifted_links, blocked_links}, and a
/// project's `placement` (16 numbers, row by row) when it has one.
QJsonObject travelToJson(const TravelResult& result);

/// Reads what travelToJson wrote; length, moves and cycle time are recomputed from the waypoints.
/// Throws InputError "<source>: <field>: <reason>" for a missing field, a wrong type, a
/// non-finite number, a non-unit axis or waypoints that do not visit the order in turn.
TravelResult travelFromJson(const QJsonObject& json, const QString& source);

/// True for a JSON object in the travel result format (as opposed to a plan).
bool isTravelJson(const QJsonObject& json);

/// Reads a JSON file holding an object; throws InputError naming the file otherwise.
QJsonObject readJsonObjectFile(const QString& path);

TravelResult readTravelFile(const QString& path);
/// Writes atomically (the old file stays intact if anything fails).
void writeTravelFile(const TravelResult& result, const QString& path);

} // namespace geocover::document
