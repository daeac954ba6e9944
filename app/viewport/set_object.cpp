#include "viewport/set_object.h"

#include "viewport/glyphs.h"
#include "viewport/materials.h"

#include <algorithm>

namespace geocover::viewport {

SetStyle previewStyle() {
    return {{0.20f, 0.95f, 0.30f}, {0.00f, 0.86f, 0.95f}, {0.10f, 0.55f, 0.20f}};
}

SetStyle savedStyle(const std::optional<QColor>& colour) {
    if (!colour || !colour->isValid())
        return {{1.00f, 0.86f, 0.10f}, {0.68f, 0.62f, 0.30f}, {0.55f, 0.50f, 0.20f}};
    const Rgb c = Rgb::fromQColor(*colour);
    const Rgb grey{0.55f, 0.55f, 0.55f};
    return {c, c.mixed(grey, 0.35f), c.scaled(0.6f)};
}

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

SetObject::SetObject(Qt3DCore::QEntity* parent, const Materials& materials)
    : m_materials(materials)
    , m_cameraMaterial(materials.lines(1.6f, 2e-4f))
    , m_cameras(parent, BatchEntity::Kind::Lines, m_cameraMaterial)
    , m_footprints(parent, BatchEntity::Kind::Lines, materials.lines(2.2f, 6e-4f))
    , m_geodesics(parent, BatchEntity::Kind::Lines, materials.lines(1.5f, 5e-4f)) {
    updateVisibility();
}

void SetObject::setData(SetView view, const SetStyle& style) {
    m_view = std::move(view);
    m_style = style;
    LineBatch cameras, footprints, geodesics;
    const double crossSize = 0.08 * m_view.camera.footprintWidthMm();
    m_bounds = {};
    for (const ViewpointView& vp : m_view.viewpoints) {
        addFrustumGlyph(cameras, vp.pose, m_view.camera, style.frustum);
        addFootprint(footprints, vp, style.footprint);
        addNodeCross(footprints, vp, crossSize, style.footprint);
        geodesics.addPolyline(vp.geodesic, style.geodesic);
        m_bounds.add(vp.node);
        m_bounds.add(vp.pose.position);
    }
    m_cameras.setLines(cameras);
    m_footprints.setLines(footprints);
    m_geodesics.setLines(geodesics);
}

void SetObject::setVisible(bool visible) {
    m_visible = visible;
    updateVisibility();
}

void SetObject::setPartsVisible(bool cameras, bool footprints, bool geodesics) {
    m_camerasShown = cameras;
    m_footprintsShown = footprints;
    m_geodesicsShown = geodesics;
    updateVisibility();
}

void SetObject::setXray(bool on) {
    if (on == m_xray)
        return;
    m_xray = on;
    m_materials.setXray(m_cameraMaterial, on);
}

void SetObject::updateVisibility() {
    m_cameras.setVisible(m_visible && m_camerasShown);
    m_footprints.setVisible(m_visible && m_footprintsShown);
    m_geodesics.setVisible(m_visible && m_geodesicsShown);
}

std::optional<GlyphHit> SetObject::pickGlyph(const ViewCamera& camera, const Vec2& pixel,
                                             double radiusPx) const {
    if (!m_visible || !m_camerasShown)
        return std::nullopt;
    std::optional<GlyphHit> best;
    for (std::size_t k = 0; k < m_view.viewpoints.size(); ++k) {
        const GlyphFrame g = glyphFrame(m_view.viewpoints[k].pose, m_view.camera);
        const auto apex = camera.project(g.apex);
        const auto centre = camera.project(g.centre);
        if (!apex || !centre)
            continue;
        const double d = distanceToSegment(pixel, apex->head<2>(), centre->head<2>());
        if (d > radiusPx)
            continue;
        const double depth = std::min(apex->z(), centre->z());
        // Nearest on screen; among (almost) equally near glyphs the one in front.
        if (!best || d < best->distancePx - 0.5 ||
            (d < best->distancePx + 0.5 && depth < best->depth))
            best = GlyphHit{int(k), d, depth};
    }
    return best;
}

} // namespace geocover::viewport
