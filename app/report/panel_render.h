#pragma once

#include "planning/coverage.h"

#include <QImage>
#include <QPointF>
#include <QSize>
#include <array>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::report {

/// A numbered mark on a picture: a region's label on its seed face (the region's face closest
/// to its centroid: on the region even when the centroid of a ring-shaped one is not).
struct RegionMark {
    QString label;         ///< "U1", "X2", … as the region table names it
    std::int32_t seedFace; ///< shown only when this face looks towards the viewer
};

struct PanelView {
    geometry::Vec3 towardsViewer = geometry::Vec3::UnitZ(); ///< orthographic view direction
    geometry::Vec3 up = geometry::Vec3::UnitY();            ///< image up (projected)
    bool shaded = true; ///< false: the heat-map colours exactly (the plan view, measurable)
    QSize size{1600, 1100};
};

/// How a view frames the panel: an orthographic projection fitted to it with a margin. Every
/// renderer draws through the same frame, so the labels land on the same pixels whoever drew.
struct ViewFrame {
    geometry::Vec3 right, up, towardsViewer; ///< the image's axes in panel coordinates (unit)
    geometry::Vec3 centre;                   ///< the panel point at the image's centre
    double pixelsPerMm = 1.0;
    double nearest = 0.0, farthest = 0.0; ///< the panel's extent along towardsViewer (mm)
    QSize size;

    /// The image position of a panel point (pixels, y down).
    QPointF pixel(const geometry::Vec3& p) const;
};

ViewFrame frameView(const geometry::PanelMesh& mesh, const PanelView& view);

/// One picture a renderer other than the software one is asked for (ReportContext): the panel
/// coloured per face, the outline segments drawn over it, seen through `frame`. The labels are
/// not its business: the report draws them on whatever picture comes back.
struct PanelPicture {
    std::shared_ptr<const geometry::PanelMesh> mesh;
    std::vector<std::array<std::uint8_t, 3>> faceColours; ///< the heat-map colour of each face
    std::vector<std::pair<geometry::Vec3, geometry::Vec3>> outline;
    ViewFrame frame;
};

/// Draws a picture, or returns a null image (or one of another size) when it cannot: the
/// software renderer draws that picture instead. Called on the report's worker thread.
using PanelRenderer = std::function<QImage(const PanelPicture&)>;

/// The picture for another renderer: heat-map colours and the patches' outlines.
PanelPicture panelPicture(std::shared_ptr<const geometry::PanelMesh> mesh,
                          const std::vector<planning::HeatClass>& heat, const PanelView& view);

/// Renders the heat map of the panel in software (QPainter over the projected triangles in
/// painter's order, farthest first), so reports need neither OpenGL nor a display. The
/// boundaries of uncovered and uncoverable patches are outlined and `marks` numbered.
/// `side` is +1 when the inspected side is the one the face normals point to, −1 otherwise.
QImage renderPanel(const geometry::PanelMesh& mesh, const std::vector<planning::HeatClass>& heat,
                   const std::vector<RegionMark>& marks, const PanelView& view, double side);

/// Draws the labels `marks` onto a picture of `frame` (as renderPanel does on its own).
void drawMarks(QImage& image, const geometry::PanelMesh& mesh, const std::vector<RegionMark>& marks,
               const ViewFrame& frame, double side);

/// The inspected side's area-weighted mean normal over the zone (the plan view looks along it).
geometry::Vec3 meanZoneNormal(const geometry::PanelMesh& mesh,
                              const std::vector<planning::HeatClass>& heat, double side);

} // namespace geocover::report
