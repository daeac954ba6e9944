#pragma once

#include "planning/coverage.h"

#include <QImage>
#include <QSize>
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

/// Renders the heat map of the panel in software (QPainter over the projected triangles in
/// painter's order, farthest first), so reports need neither OpenGL nor a display. The
/// boundaries of uncovered and uncoverable patches are outlined and `marks` numbered.
/// `side` is +1 when the inspected side is the one the face normals point to, −1 otherwise.
QImage renderPanel(const geometry::PanelMesh& mesh, const std::vector<planning::HeatClass>& heat,
                   const std::vector<RegionMark>& marks, const PanelView& view, double side);

/// The inspected side's area-weighted mean normal over the zone (the plan view looks along it).
geometry::Vec3 meanZoneNormal(const geometry::PanelMesh& mesh,
                              const std::vector<planning::HeatClass>& heat, double side);

} // namespace geocover::report
