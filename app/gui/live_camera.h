#pragma once

#include "planning/camera_model.h"
#include "planning/robot_frames.h"
#include "viewport/view_types.h"

#include <Eigen/Core>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::gui {

/// The camera the robot carries, as the viewport draws it during playback: its pose in the
/// world and its footprint on the panel (traced in the panel's own frame, where the mesh is,
/// then placed back in the world by `placement`). The node is where the optical axis meets the
/// panel, or the point at the stand-off along it when the axis misses.
viewport::ViewpointView liveCameraView(const planning::RigidTransform& cameraInWorld,
                                       const geometry::PanelMesh& mesh,
                                       const Eigen::Matrix4d& placement,
                                       const planning::CameraModel& camera);

} // namespace geocover::gui
