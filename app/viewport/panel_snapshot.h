#pragma once

#include "geometry/mesh.h"

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QRect>
#include <QSize>
#include <QString>
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::viewport {

/// One still picture of a panel for a document (the inspection plan report's oblique views):
/// the panel coloured per face with the viewport's surface shader and lighting, dark lines over
/// it, nothing else of the scene. Orthographic: a point p lands on pixel
/// (w/2 + (p − centre)·right·s, h/2 − (p − centre)·up·s), right = up × towardsViewer.
struct PanelSnapshot {
    std::shared_ptr<const geometry::PanelMesh> mesh;
    std::vector<std::array<std::uint8_t, 3>> faceColours;         ///< one a face
    std::vector<std::pair<geometry::Vec3, geometry::Vec3>> lines; ///< dark, over the surface
    geometry::Vec3 centre = geometry::Vec3::Zero();
    geometry::Vec3 towardsViewer = geometry::Vec3::UnitZ(); ///< unit
    geometry::Vec3 up = geometry::Vec3::UnitY();            ///< unit, ⟂ towardsViewer
    double pixelsPerMm = 1.0;
    double depthMm = 1.0; ///< the panel's extent along towardsViewer either side of centre
    QSize size{1600, 1100};
    float lineWidthPx = 3.0f;
    QColor background = Qt::white;
};

/// Where a window of `size` goes so that only its top-left pixel shows: at the bottom-right
/// corner of one of `screens` (their geometries, the primary first), the first whose corner
/// leaves the rest of the window where no screen is (beside a screen to the right or below, the
/// picture being drawn would show there). The primary's corner when none does.
QPoint snapshotWindowPosition(const std::vector<QRect>& screens, QSize size);

/// Renders `snapshot` with Qt 3D on the GUI thread: a frameless window of exactly the picture's
/// size, placed so that all but its top-left pixel lies beyond a screen's bottom-right corner
/// (the window must be exposed to get frames; the back buffer holds the whole picture), read
/// back with QRenderCapture, then closed. Runs an event loop until the frame is there.
/// A null image, with `error` saying why, where Qt 3D cannot render (viewport/gl_probe.h), when
/// no frame of the picture's size settled within `timeoutMs`, or for an empty snapshot.
QImage renderPanelSnapshot(const PanelSnapshot& snapshot, int timeoutMs, QString* error = nullptr);

} // namespace geocover::viewport
