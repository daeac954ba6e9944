#pragma once

#include "viewport/geometry_batch.h"
#include "viewport/view_types.h"

#include <optional>

namespace Qt3DCore {
class QEntity;
}

namespace geocover::viewport {

class Materials;

/// The camera where the robot carries it during playback: its frustum glyph, rays from the
/// camera to the footprint's corners, and the footprint on the panel, in white (red while the
/// robot collides), so the view shows what the camera sees between viewpoints as well as at
/// them.
class LiveCameraObject {
public:
    LiveCameraObject(Qt3DCore::QEntity* parent, const Materials& materials);

    /// nullopt hides it. `view.footprint` may be empty (the camera looks past the panel).
    void show(const std::optional<ViewpointView>& view, const planning::CameraModel& camera,
              bool colliding);
    bool isShown() const { return m_lines.vertexCount() > 0; }
    /// What is drawn (tests): the view given to show(), if shown.
    const std::optional<ViewpointView>& shown() const { return m_view; }
    bool isColliding() const { return m_colliding; }

    static Rgb colour();
    static Rgb collidingColour();

private:
    BatchEntity m_lines;
    std::optional<ViewpointView> m_view;
    bool m_colliding = false;
};

} // namespace geocover::viewport
