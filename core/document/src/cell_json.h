#pragma once

#include "document/json_reader.h"
#include "document/robot_cell.h"

namespace geocover::document::detail {

/// The project's "cell" object (format 1.2, docs/file-formats.md).
QJsonObject cellToJson(const RobotCell& cell);
/// Reads and validates it; unknown fields go to cell.extras. Throws InputError naming the field.
RobotCell cellFromJson(const JsonField& field);

} // namespace geocover::document::detail
