#include "gui/live_camera.h"

#include "document/placement.h"
#include "planning/footprint.h"

namespace geocover::gui {

viewport::ViewpointView liveCameraView(const planning::RigidTransform& cameraInWorld,
                                       const geometry::PanelMesh& mesh,
                                       const Eigen::Matrix4d& placement,
                                       const planning::CameraModel& camera) {
    planning::RigidTransform toWorld;
    toWorld.rotation = placement.topLeftCorner<3, 3>();
    toWorld.translation = placement.topRightCorner<3, 1>();
    const planning::ViewpointPose inPanel =
        planning::viewpointPoseOfToolFrame(toWorld.inverse() * cameraInWorld);
    const planning::Footprint footprint = planning::computeFootprint(mesh, inPanel, camera);

    viewport::ViewpointView view;
    view.pose = planning::viewpointPoseOfToolFrame(cameraInWorld);
    view.node = document::placePoint(placement, footprint.centre);
    view.footprint.reserve(footprint.outline.size());
    for (const geometry::Vec3& p : footprint.outline)
        view.footprint.push_back(document::placePoint(placement, p));
    view.footprintOnSurface = footprint.onSurface;
    return view;
}

} // namespace geocover::gui
