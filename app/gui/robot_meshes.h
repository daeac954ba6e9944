#pragma once

#include "geometry/mesh.h"

#include <QStringList>
#include <memory>

namespace geocover::robot {
struct LinkShape;
struct RobotModel;
} // namespace geocover::robot

/// The meshes of a URDF's links (STL, read by GeoCover's own reader in core/io) for drawing the
/// robot: each file read once and kept while it is unchanged on disk.
namespace geocover::gui {

/// The triangles of a mesh link shape as the file stores them (the URDF's metres); null when the
/// file is missing or not a readable STL, `problem` (if given) then saying why in one line.
std::shared_ptr<const geometry::TriangleMesh> linkMesh(const robot::LinkShape& shape,
                                                       QString* problem = nullptr);

/// One line for every mesh of the model's drawn shapes that cannot be drawn, naming the robot,
/// the link and the file looked for; empty when every mesh can.
QStringList meshProblems(const robot::RobotModel& model);

} // namespace geocover::gui
