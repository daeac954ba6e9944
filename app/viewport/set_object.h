#pragma once

#include "viewport/geometry_batch.h"
#include "viewport/view_camera.h"
#include "viewport/view_types.h"

#include <optional>

namespace Qt3DCore {
class QEntity;
}
namespace Qt3DRender {
class QMaterial;
}

namespace geocover::viewport {

class Materials;

/// Colours of one set's parts.
struct SetStyle {
    Rgb frustum;
    Rgb footprint;
    Rgb geodesic;
};

/// Paper §2.4: green cameras, cyan footprints.
SetStyle previewStyle();
/// Paper §2.5: yellow cameras, yellow-grey footprints; or derived from the set's own colour.
SetStyle savedStyle(const std::optional<QColor>& colour);

/// A glyph hit by a screen position: the viewpoint's index and the distance in pixels.
struct GlyphHit {
    int index = -1;
    double distancePx = 0.0;
    double depth = 0.0;
};

/// The view object of one set of viewpoints (the preview or a saved set): frustum glyphs,
/// footprint outlines with node crosses, and the geodesics that reached the nodes.
class SetObject {
public:
    SetObject(Qt3DCore::QEntity* parent, const Materials& materials);

    void setData(SetView view, const SetStyle& style);
    const SetView& data() const { return m_view; }
    const SetStyle& style() const { return m_style; }
    std::size_t size() const { return m_view.viewpoints.size(); }

    void setVisible(bool visible);
    bool isVisible() const { return m_visible; }
    /// The global view toggles.
    void setPartsVisible(bool cameras, bool footprints, bool geodesics);
    /// X-ray: the camera glyphs drawn through the panel (View → X-ray Cameras).
    void setXray(bool on);
    bool isXray() const { return m_xray; }

    geometry::Aabb bounds() const { return m_bounds; }
    /// The glyph closest to `pixel` within `radiusPx` (on screen, from the glyph's apex to its
    /// image centre), when cameras are shown.
    std::optional<GlyphHit> pickGlyph(const ViewCamera& camera, const Vec2& pixel,
                                      double radiusPx) const;

    std::size_t cameraVertexCount() const { return m_cameras.vertexCount(); }
    std::size_t footprintVertexCount() const { return m_footprints.vertexCount(); }
    std::size_t geodesicVertexCount() const { return m_geodesics.vertexCount(); }

private:
    void updateVisibility();

    SetView m_view;
    SetStyle m_style;
    geometry::Aabb m_bounds;
    bool m_visible = true;
    bool m_camerasShown = true;
    bool m_footprintsShown = true;
    bool m_geodesicsShown = false;
    bool m_xray = false;
    const Materials& m_materials;
    Qt3DRender::QMaterial* m_cameraMaterial; ///< owned by m_cameras' entity
    BatchEntity m_cameras;
    BatchEntity m_footprints;
    BatchEntity m_geodesics;
};

/// Distance from p to the segment ab in the plane.
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);

} // namespace geocover::viewport
