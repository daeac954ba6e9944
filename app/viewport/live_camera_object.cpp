#include "viewport/live_camera_object.h"

#include "viewport/glyphs.h"
#include "viewport/materials.h"

namespace geocover::viewport {

Rgb LiveCameraObject::colour() {
    return {0.95f, 0.97f, 1.00f};
}

Rgb LiveCameraObject::collidingColour() {
    return {1.00f, 0.15f, 0.10f};
}

LiveCameraObject::LiveCameraObject(Qt3DCore::QEntity* parent, const Materials& materials)
    : m_lines(parent, BatchEntity::Kind::Lines, materials.lines(2.5f, 9e-4f)) {}

void LiveCameraObject::show(const std::optional<ViewpointView>& view,
                            const planning::CameraModel& camera, bool colliding) {
    m_view = view;
    m_colliding = view && colliding;
    LineBatch lines;
    if (view) {
        const Rgb c = colliding ? collidingColour() : colour();
        addFrustumGlyph(lines, view->pose, camera, c);
        addFootprint(lines, *view, c);
        // The footprint's corners (computeFootprint's loop starts at the bottom-left corner and
        // has the same number of points on each side): the frustum reaches the panel.
        const std::size_t n = view->footprint.size();
        if (n >= 4 && n % 4 == 0)
            for (std::size_t corner = 0; corner < 4; ++corner)
                lines.addSegment(view->pose.position, view->footprint[corner * n / 4],
                                 c.scaled(0.6f));
    }
    m_lines.setLines(lines);
}

} // namespace geocover::viewport
