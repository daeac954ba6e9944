#pragma once

// Plain data the viewport draws. A binder in the app fills these from the document; the viewport
// keeps only what it needs to draw and never sees the document itself (FreeCAD App/Gui split).

#include "geometry/geodesic_trace.h"
#include "geometry/mesh.h"
#include "geometry/surface_point.h"
#include "planning/camera_model.h"
#include "planning/viewpoint.h"

#include <QColor>
#include <QMetaType>
#include <QUuid>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}
namespace geocover::planning {
struct CoverageResult;
struct Node;
struct Footprint;
} // namespace geocover::planning

namespace geocover::viewport {

/// A face coloured finer than per triangle: cut k × k like the coverage samples
/// (planning::subTriangle), one colour per sub-triangle.
struct FaceDetail {
    std::int32_t face = -1;
    std::int32_t k = 1;
    std::vector<std::array<std::uint8_t, 3>> colours; ///< k² entries
};

using geometry::Vec3;
using Polyline = std::vector<Vec3>;

/// The start point with its frame and the geodesic preview lines of paper §2.2.
struct StartFrameView {
    Vec3 position = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ();
    Vec3 tangent = Vec3::UnitX();
    Vec3 binormal = Vec3::UnitY();
    double axisLengthMm = 80.0;              ///< length of the drawn normal arrow
    std::vector<Polyline> tangentGeodesics;  ///< along ±t: red
    std::vector<Polyline> binormalGeodesics; ///< along ±b: green
    std::vector<Polyline> diagonalGeodesics; ///< along the diagonals: yellow
};

/// One viewpoint of a set: the node on the panel, the camera pose looking at it, the footprint
/// outline and the geodesic that reached the node.
struct ViewpointView {
    Vec3 node = Vec3::Zero();
    planning::ViewpointPose pose;
    Polyline footprint;                   ///< closed loop, first point not repeated; may be empty
    std::vector<bool> footprintOnSurface; ///< per footprint point; empty = all on the surface
    Polyline geodesic;                    ///< from the parent node; may be empty
};

/// A set of viewpoints: the preview or a saved set.
struct SetView {
    std::vector<ViewpointView> viewpoints;
    planning::CameraModel camera; ///< fields of view and stand-off shape the frustum glyphs
    std::optional<QColor> colour; ///< saved sets: frusta in this colour (default yellow)
};

/// The coverage heat map as the viewport draws it: a colour a face by its class, and the faces
/// with several samples (long CAD triangles) by sample.
struct HeatMapView {
    std::vector<std::array<std::uint8_t, 3>> colours;
    std::vector<FaceDetail> detail;
};
HeatMapView makeHeatMapView(const planning::CoverageResult& coverage);

/// Names one viewpoint in the viewport: a saved set's id (null for the preview) and an index.
struct ViewpointRef {
    QUuid set; ///< null: the preview set
    int index = -1;

    bool isPreview() const { return set.isNull(); }
    bool operator==(const ViewpointRef&) const = default;
};

/// The view of one node (footprint optional).
ViewpointView makeViewpointView(const planning::Node& node,
                                const planning::Footprint* footprint = nullptr);

/// The view of a list of nodes; `footprints` is empty or parallel to `nodes`.
SetView makeSetView(const std::vector<planning::Node>& nodes,
                    const std::vector<planning::Footprint>& footprints,
                    const planning::CameraModel& camera);

/// Traces the eight geodesic preview lines (±t, ±b and the four diagonals) of length
/// `lengthMm` from `start` with the given frame (`normal` oriented to the inspected side,
/// `tangent` in the tangent plane): what the caller hands to Viewport::setStartFrame().
StartFrameView makeStartFrameView(const geometry::PanelMesh& mesh,
                                  const geometry::SurfacePoint& start, const Vec3& normal,
                                  const Vec3& tangent, double lengthMm,
                                  const geometry::TraceOptions& options = {});

} // namespace geocover::viewport

Q_DECLARE_METATYPE(geocover::viewport::ViewpointRef)
