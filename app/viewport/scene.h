#pragma once

#include "viewport/cell_views.h"
#include "viewport/view_camera.h"
#include "viewport/view_types.h"

#include <QPointer>
#include <QUuid>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace Qt3DCore {
class QEntity;
class QTransform;
} // namespace Qt3DCore
namespace Qt3DRender {
class QCamera;
class QLayer;
} // namespace Qt3DRender

namespace geocover::viewport {

class AxesObject;
class BackgroundObject;
class CellObject;
class GridObject;
class HighlightObject;
class LiveCameraObject;
class Materials;
class PanelObject;
class SetObject;
class StartFrameObject;
class TravelObject;

/// Which global parts are shown (the View menu's toggles).
struct SceneToggles {
    bool grid = true;
    bool axes = true;
    bool footprints = true;
    bool cameras = true;
    bool geodesics = false;
    bool heatMap = true;
    bool xray = false; ///< camera glyphs drawn through the panel
};

/// Owns the Qt 3D scene graph and one view object per drawn entity. It exists with or without
/// an OpenGL context: without one the graph is simply never handed to a renderer, so every
/// setter runs the same code everywhere.
class Scene {
public:
    Scene();
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    Qt3DCore::QEntity* root() const;
    Qt3DRender::QCamera* camera() const { return m_camera; }
    Qt3DRender::QLayer* backgroundLayer() const { return m_backgroundLayer; }

    void setPanel(std::shared_ptr<const geometry::PanelMesh> mesh);
    const std::shared_ptr<const geometry::PanelMesh>& panel() const;
    bool setFaceColours(const std::vector<std::array<std::uint8_t, 3>>& colours,
                        std::vector<FaceDetail> detail = {});
    void setStartFrame(std::optional<StartFrameView> frame);
    void setPreview(const SetView& view);
    void clearPreview();
    void setSavedSet(const QUuid& id, const SetView& view);
    void removeSavedSet(const QUuid& id);
    void setSavedSetVisible(const QUuid& id, bool visible);
    /// Redraws a saved set in another colour (nullopt: the paper's yellow), footprints kept.
    void setSavedSetColour(const QUuid& id, const std::optional<QColor>& colour);
    void setTravelPath(std::vector<Vec3> points);
    void setHighlight(std::optional<ViewpointRef> ref);
    /// The robot cell: the posed robot, reachability dots, the base map (cell_object.h).
    void setRobot(std::optional<RobotView> robot);
    void setReachMarkers(std::vector<ReachMarker> markers, double radiusMm);
    void setBaseMap(std::optional<BaseMapView> map);
    /// The panel's placement in the world (document/placement.h). The scene is drawn in the
    /// panel's frame (where the mesh, the sets, the path and picking are); the cell's parts —
    /// robot, reach dots, base map, live camera — are given in the world and drawn through the
    /// placement's inverse, so a placed panel and the robot stand as they do in the cell.
    void setPanelPlacement(const Eigen::Matrix4d& panelInWorld);
    /// World coordinates to the scene's (the placement's inverse).
    const Eigen::Matrix4d& worldToScene() const { return m_worldToScene; }
    /// The camera the robot carries during playback (live_camera_object.h); nullopt hides it.
    void setLiveCamera(const std::optional<ViewpointView>& view,
                       const planning::CameraModel& camera, bool colliding);
    const std::optional<ViewpointRef>& highlight() const { return m_highlight; }

    /// Where the camera is: the floor grid is hidden when seen from below.
    void setEye(const Vec3& eye);

    void setToggles(const SceneToggles& toggles);
    const SceneToggles& toggles() const { return m_toggles; }

    /// Everything drawn (clipping planes).
    geometry::Aabb bounds() const;
    /// What "fit" frames: the panel with the preview, the visible saved sets and the travel
    /// path; without a panel everything but the floor.
    geometry::Aabb fitBounds() const;

    /// The camera glyph under a widget position (within radiusPx), over all visible sets.
    std::optional<ViewpointRef> pickViewpoint(const ViewCamera& camera, const Vec2& pixel,
                                              double radiusPx) const;
    /// The set a reference names, or nullptr.
    const SetObject* set(const ViewpointRef& ref) const;

    // Read access for tests and the binder.
    const PanelObject& panelObject() const { return *m_panel; }
    const GridObject& gridObject() const { return *m_grid; }
    const AxesObject& axesObject() const { return *m_axes; }
    const StartFrameObject& startFrameObject() const { return *m_startFrame; }
    const SetObject* previewObject() const { return m_preview.get(); }
    std::size_t savedSetCount() const { return m_saved.size(); }
    const TravelObject& travelObject() const { return *m_travel; }
    const HighlightObject& highlightObject() const { return *m_highlightObject; }
    const CellObject& cellObject() const { return *m_cell; }
    const LiveCameraObject& liveCameraObject() const { return *m_liveCamera; }

private:
    void applyToggles(SetObject& set) const;
    /// Sets, start frame and travel path.
    geometry::Aabb overlayBounds() const;
    void refreshHighlight();

    QPointer<Qt3DCore::QEntity> m_root;
    /// Parent of the world-side parts (robot cell, live camera), moved by worldToScene().
    Qt3DCore::QEntity* m_worldFrame = nullptr;
    Qt3DCore::QTransform* m_worldTransform = nullptr;
    Eigen::Matrix4d m_worldToScene = Eigen::Matrix4d::Identity();
    Qt3DRender::QCamera* m_camera = nullptr;
    Qt3DRender::QLayer* m_backgroundLayer = nullptr;
    std::unique_ptr<Materials> m_materials;
    std::unique_ptr<BackgroundObject> m_background;
    std::unique_ptr<GridObject> m_grid;
    std::unique_ptr<AxesObject> m_axes;
    std::unique_ptr<PanelObject> m_panel;
    std::unique_ptr<StartFrameObject> m_startFrame;
    std::unique_ptr<SetObject> m_preview;
    std::map<QUuid, std::unique_ptr<SetObject>> m_saved;
    std::unique_ptr<TravelObject> m_travel;
    std::unique_ptr<HighlightObject> m_highlightObject;
    std::unique_ptr<CellObject> m_cell;
    std::unique_ptr<LiveCameraObject> m_liveCamera;
    std::optional<ViewpointRef> m_highlight;
    SceneToggles m_toggles;
    bool m_eyeBelowFloor = false;
};

} // namespace geocover::viewport
