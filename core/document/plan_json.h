#pragma once

#include "document/plan.h"

#include <QJsonObject>
#include <QString>

namespace geocover::document {

/// The plan as JSON (docs/file-formats.md): camera with ph_mm/pv_mm, sets with their start,
/// criterion and nodes (i, j, position, normal, tangent, binormal, viewpoint), and totals.
QJsonObject planToJson(const Plan& plan);

/// Reads a plan written by planToJson. Throws InputError "<source>: <field>: <reason>" for a
/// missing field, a wrong type or a non-finite number.
Plan planFromJson(const QJsonObject& json, const QString& source);

/// Reads a plan file; throws InputError naming the file for unreadable or invalid content.
Plan readPlanFile(const QString& path);
/// Writes a plan file atomically (the old file stays intact if anything fails).
void writePlanFile(const Plan& plan, const QString& path);

} // namespace geocover::document
