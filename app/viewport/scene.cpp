#include "viewport/scene.h"

#include "geometry/panel_mesh.h"
#include "viewport/axes_object.h"
#include "viewport/background_object.h"
#include "viewport/cell_object.h"
#include "viewport/grid_object.h"
#include "viewport/highlight_object.h"
#include "viewport/live_camera_object.h"
#include "viewport/materials.h"
#include "viewport/panel_object.h"
#include "viewport/set_object.h"
#include "viewport/start_frame_object.h"
#include "viewport/travel_object.h"

#include <QMatrix4x4>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QLayer>
#include <algorithm>

namespace geocover::viewport {

namespace {

void addBox(geometry::Aabb& box, const geometry::Aabb& other) {
    if (!other.empty()) {
        box.add(other.min);
        box.add(other.max);
    }
}

/// The box round `box`'s eight corners moved by `m`.
geometry::Aabb transformedBox(const geometry::Aabb& box, const Eigen::Matrix4d& m) {
    geometry::Aabb out;
    if (box.empty())
        return out;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p((corner & 1) ? box.max.x() : box.min.x(),
                     (corner & 2) ? box.max.y() : box.min.y(),
                     (corner & 4) ? box.max.z() : box.min.z());
        out.add(m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>());
    }
    return out;
}

} // namespace

Scene::Scene()
    : m_root(new Qt3DCore::QEntity) {
    m_camera = new Qt3DRender::QCamera(m_root);
    m_backgroundLayer = new Qt3DRender::QLayer(m_root);
    m_materials = std::make_unique<Materials>(m_root);
    m_background = std::make_unique<BackgroundObject>(m_root, *m_materials, m_backgroundLayer);
    m_grid = std::make_unique<GridObject>(m_root, *m_materials);
    m_axes = std::make_unique<AxesObject>(m_root, *m_materials);
    m_panel = std::make_unique<PanelObject>(m_root, *m_materials);
    m_travel = std::make_unique<TravelObject>(m_root, *m_materials);
    m_startFrame = std::make_unique<StartFrameObject>(m_root, *m_materials);
    m_highlightObject = std::make_unique<HighlightObject>(m_root, *m_materials);
    m_worldFrame = new Qt3DCore::QEntity(m_root);
    m_worldTransform = new Qt3DCore::QTransform(m_worldFrame);
    m_worldFrame->addComponent(m_worldTransform);
    m_cell = std::make_unique<CellObject>(m_worldFrame, *m_materials);
    m_liveCamera = std::make_unique<LiveCameraObject>(m_worldFrame, *m_materials);
}

Scene::~Scene() {
    // View objects first (they delete their entities), then the root with what is left.
    m_liveCamera.reset();
    m_cell.reset();
    m_highlightObject.reset();
    m_saved.clear();
    m_preview.reset();
    m_startFrame.reset();
    m_travel.reset();
    m_panel.reset();
    m_axes.reset();
    m_grid.reset();
    m_background.reset();
    m_materials.reset();
    delete m_root.data();
}

Qt3DCore::QEntity* Scene::root() const {
    return m_root;
}

void Scene::setPanel(std::shared_ptr<const geometry::PanelMesh> mesh) {
    m_panel->setMesh(std::move(mesh));
    m_grid->setPanelBounds(m_panel->mesh() ? m_panel->mesh()->bounds() : geometry::Aabb{});
    const double size = m_panel->mesh() ? m_panel->mesh()->bounds().diagonal() : 1000.0;
    m_axes->setLength(std::clamp(0.3 * size, 100.0, 600.0));
}

const std::shared_ptr<const geometry::PanelMesh>& Scene::panel() const {
    return m_panel->mesh();
}

bool Scene::setFaceColours(const std::vector<std::array<std::uint8_t, 3>>& colours,
                           std::vector<FaceDetail> detail) {
    return m_panel->setFaceColours(colours, std::move(detail));
}

void Scene::setStartFrame(std::optional<StartFrameView> frame) {
    m_startFrame->setFrame(std::move(frame));
}

void Scene::setPreview(const SetView& view) {
    if (!m_preview)
        m_preview = std::make_unique<SetObject>(m_root, *m_materials);
    m_preview->setData(view, previewStyle());
    applyToggles(*m_preview);
    refreshHighlight();
}

void Scene::clearPreview() {
    m_preview.reset();
    refreshHighlight();
}

void Scene::setSavedSet(const QUuid& id, const SetView& view) {
    auto& slot = m_saved[id];
    if (!slot) {
        slot = std::make_unique<SetObject>(m_root, *m_materials);
        applyToggles(*slot);
    }
    slot->setData(view, savedStyle(view.colour));
    refreshHighlight();
}

void Scene::setSavedSetColour(const QUuid& id, const std::optional<QColor>& colour) {
    const auto it = m_saved.find(id);
    if (it == m_saved.end())
        return;
    SetView view = it->second->data(); // the footprints as they are: only the style changes
    view.colour = colour;
    it->second->setData(std::move(view), savedStyle(colour));
    refreshHighlight();
}

void Scene::removeSavedSet(const QUuid& id) {
    m_saved.erase(id);
    refreshHighlight();
}

void Scene::setSavedSetVisible(const QUuid& id, bool visible) {
    const auto it = m_saved.find(id);
    if (it != m_saved.end())
        it->second->setVisible(visible);
    refreshHighlight();
}

void Scene::setTravelPath(std::vector<Vec3> points) {
    m_travel->setPath(std::move(points));
}

void Scene::setHighlight(std::optional<ViewpointRef> ref) {
    m_highlight = ref;
    refreshHighlight();
}

void Scene::refreshHighlight() {
    const SetObject* owner = m_highlight ? set(*m_highlight) : nullptr;
    const bool valid = owner && owner->isVisible() && m_highlight->index >= 0 &&
                       std::size_t(m_highlight->index) < owner->size();
    if (!valid) {
        m_highlightObject->show(nullptr, {});
        return;
    }
    m_highlightObject->show(&owner->data().viewpoints[std::size_t(m_highlight->index)],
                            owner->data().camera);
}

void Scene::setEye(const Vec3& eye) {
    const bool below = eye.z() < m_grid->floorZ();
    if (below == m_eyeBelowFloor)
        return;
    m_eyeBelowFloor = below;
    m_grid->setVisible(m_toggles.grid && !m_eyeBelowFloor);
}

void Scene::setToggles(const SceneToggles& toggles) {
    m_toggles = toggles;
    m_grid->setVisible(toggles.grid && !m_eyeBelowFloor);
    m_axes->setVisible(toggles.axes);
    m_panel->setHeatMapVisible(toggles.heatMap);
    if (m_preview)
        applyToggles(*m_preview);
    for (auto& [id, set] : m_saved)
        applyToggles(*set);
}

void Scene::applyToggles(SetObject& set) const {
    set.setPartsVisible(m_toggles.cameras, m_toggles.footprints, m_toggles.geodesics);
    set.setXray(m_toggles.xray);
}

geometry::Aabb Scene::overlayBounds() const {
    geometry::Aabb box;
    if (m_preview)
        addBox(box, m_preview->bounds());
    for (const auto& [id, set] : m_saved)
        addBox(box, set->bounds());
    addBox(box, m_startFrame->bounds());
    addBox(box, m_travel->bounds());
    return box;
}

geometry::Aabb Scene::bounds() const {
    geometry::Aabb box = overlayBounds();
    if (m_panel->mesh())
        addBox(box, m_panel->mesh()->bounds());
    addBox(box, m_grid->bounds());
    addBox(box, m_axes->bounds());
    addBox(box, transformedBox(m_cell->bounds(), m_worldToScene));
    return box;
}

void Scene::setPanelPlacement(const Eigen::Matrix4d& panelInWorld) {
    m_worldToScene = panelInWorld.inverse();
    // Qt 3D's matrices are float: exact for the rotations and the mm offsets of a cell.
    QMatrix4x4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            m(r, c) = float(m_worldToScene(r, c));
    m_worldTransform->setMatrix(m);
}

void Scene::setRobot(std::optional<RobotView> robot) {
    m_cell->setRobot(std::move(robot));
}

void Scene::setLiveCamera(const std::optional<ViewpointView>& view,
                          const planning::CameraModel& camera, bool colliding) {
    m_liveCamera->show(view, camera, colliding);
}

void Scene::setReachMarkers(std::vector<ReachMarker> markers, double radiusMm) {
    m_cell->setReachMarkers(std::move(markers), radiusMm);
}

void Scene::setBaseMap(std::optional<BaseMapView> map) {
    // Never under the floor grid (a base searched below it would hide its map there).
    if (map)
        map->z = std::max(map->z, m_grid->floorZ());
    m_cell->setBaseMap(std::move(map));
}

geometry::Aabb Scene::fitBounds() const {
    geometry::Aabb box;
    if (m_panel->mesh()) {
        addBox(box, m_panel->mesh()->bounds());
        // The cameras and the path too: a grid wrapped round a leading edge stands well outside
        // the panel's box, and a fit that cuts cameras off hides what will be exported.
        if (m_preview)
            addBox(box, m_preview->bounds());
        for (const auto& [id, set] : m_saved)
            if (set->isVisible())
                addBox(box, set->bounds());
        addBox(box, m_travel->bounds());
        return box;
    }
    box = overlayBounds();
    if (box.empty())
        addBox(box, m_grid->bounds());
    return box;
}

std::optional<ViewpointRef> Scene::pickViewpoint(const ViewCamera& camera, const Vec2& pixel,
                                                 double radiusPx) const {
    std::optional<ViewpointRef> best;
    std::optional<GlyphHit> bestHit;
    auto consider = [&](const SetObject& set, const QUuid& id) {
        const std::optional<GlyphHit> hit = set.pickGlyph(camera, pixel, radiusPx);
        if (hit && (!bestHit || hit->distancePx < bestHit->distancePx)) {
            bestHit = hit;
            best = ViewpointRef{id, hit->index};
        }
    };
    if (m_preview)
        consider(*m_preview, QUuid());
    for (const auto& [id, set] : m_saved)
        consider(*set, id);
    return best;
}

const SetObject* Scene::set(const ViewpointRef& ref) const {
    if (ref.isPreview())
        return m_preview.get();
    const auto it = m_saved.find(ref.set);
    return it == m_saved.end() ? nullptr : it->second.get();
}

} // namespace geocover::viewport
