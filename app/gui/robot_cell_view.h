#pragma once

#include "planning/robot_frames.h"
#include "viewport/view_types.h"
#include "widgets/viewpoints_model.h"

#include <QObject>
#include <QPointer>
#include <memory>
#include <optional>
#include <string>

namespace geocover::document {
class Document;
}
namespace geocover::robot {
struct RobotModel;
}
namespace geocover::viewport {
class Viewport;
}

namespace geocover::gui {

class ViewpointsView;

/// Draws the Document's robot cell in the viewport (FreeCAD's Gui side of the cell): the robot
/// from its link shapes, posed at the best solution of the viewpoint selected in the table (at
/// home otherwise), the viewpoints as green (reachable) and red dots, and the base placement
/// map on the floor. Follows the document's cell, reachability and placement signals.
class RobotCellView : public QObject {
    Q_OBJECT

public:
    RobotCellView(document::Document& document, viewport::Viewport& viewport,
                  ViewpointsView& viewpoints, QObject* parent = nullptr);

    /// Everything again (after the robots folder changed, for example).
    void refresh();
    /// The joint vector the robot is drawn at (radians); empty when no robot is drawn.
    std::optional<std::array<double, 6>> drawnJoints() const { return m_drawnJoints; }

    /// Playback (the Travel dock's timeline): the robot at these joints, the link at fault red
    /// and the camera body drawn, instead of the selected viewpoint's pose; nullopt (or a new
    /// selection in the table) goes back to that.
    struct PlaybackPose {
        std::array<double, 6> joints{};
        std::string collidingLink; ///< empty: none
    };
    void setPlaybackPose(std::optional<PlaybackPose> pose);
    const std::optional<PlaybackPose>& playbackPose() const { return m_playback; }
    /// The links drawn red (tests).
    const std::string& drawnCollidingLink() const { return m_drawnRedLink; }
    /// The camera drawn where the robot carries it during playback (frustum and footprint in
    /// the world); nullopt outside playback.
    const std::optional<viewport::ViewpointView>& drawnLiveCamera() const { return m_liveCamera; }

private:
    void loadModel(); ///< the cell's robot, for drawing before any check
    /// The viewport draws the cell (given in the world) beside the panel through the placement.
    void updatePlacement();
    void updateRobot();
    void updateMarkers();
    void updateMap();
    void updateLiveCamera(const std::optional<planning::RigidTransform>& camera);

    document::Document& m_document;
    QPointer<viewport::Viewport> m_viewport;
    ViewpointsView& m_viewpoints;
    std::shared_ptr<const robot::RobotModel> m_model;
    std::optional<std::array<double, 6>> m_drawnJoints;
    std::optional<PlaybackPose> m_playback;
    std::string m_drawnRedLink;
    std::optional<viewport::ViewpointView> m_liveCamera;
};

} // namespace geocover::gui
