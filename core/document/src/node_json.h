#pragma once
// Nodes, insertion statistics and the camera as JSON: shared by the plan file and the .cppproj,
// so both spell them the same way.

#include "document/json_reader.h"
#include "planning/camera_model.h"
#include "planning/node.h"
#include "planning/node_insertion.h"

#include <QJsonObject>

namespace geocover::document::detail {

QJsonObject viewpointToJson(const planning::ViewpointPose& v);
/// i, j, position, normal, tangent, binormal, leaf, viewpoint.
QJsonObject nodeToJson(const planning::Node& n);
QJsonObject insertionStatsToJson(const planning::InsertionStats& s);
/// The camera's inputs (width_px, height_px, vfov_deg, d0_mm, pf), each checked against
/// planning::camera_limits, then the model as a whole (the hfov its aspect ratio implies).
planning::CameraModel cameraFromJson(const JsonField& f);

} // namespace geocover::document::detail
