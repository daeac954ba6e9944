#pragma once

#include "geometry/surface_point.h"
#include "viewport/cell_views.h"
#include "viewport/view_types.h"

#include <QImage>
#include <QPoint>
#include <QRect>
#include <QUuid>
#include <QWidget>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace geocover::viewport {

class Scene;
class ViewCamera;

/// The 3-D view of the workstation (Qt 3D), embedded by the main window. It draws view objects
/// a binder creates and updates from the document's signals; it owns no document data.
///
/// Navigation: left drag orbits, middle drag or shift + left drag pans, the wheel zooms at the
/// cursor. A right click on the panel picks the start point; the wheel while the right button is
/// held rotates the start direction instead of zooming; a left click on a camera selects it.
///
/// Without OpenGL (e.g. QT_QPA_PLATFORM=offscreen, no X server) a placeholder label is shown
/// and everything else, picking included, still works: picking is an Embree ray cast through
/// the view's own camera, never the GPU.
class Viewport : public QWidget {
    Q_OBJECT
public:
    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;

    /// True when keyboard input goes to the view (its 3-D window or the widget itself).
    bool hasViewFocus() const;

    /// False when no OpenGL context could be made (the placeholder is shown).
    bool hasRendering() const;
    /// Why there is no rendering (empty when there is).
    QString renderingUnavailableReason() const;

    /// The panel, shaded with both sides visible; nullptr clears it. A panel of a new size
    /// re-frames the view (iso view, fitted).
    void setPanel(std::shared_ptr<const geometry::PanelMesh> mesh);
    /// Coverage heat map: one colour per panel face, finer on the faces in `detail` (coarse CAD
    /// triangles coloured by sample); empty turns it off. A list of the wrong size is ignored
    /// (no heat map).
    void setFaceColours(const std::vector<std::array<std::uint8_t, 3>>& colours,
                        std::vector<FaceDetail> detail = {});
    /// The start point with its frame and preview geodesics; nullopt hides it.
    void setStartFrame(std::optional<StartFrameView> frame);
    /// The preview set: green frusta, cyan footprints.
    void setPreview(const SetView& set);
    void clearPreview();
    /// A saved set: yellow frusta and yellow-grey footprints (or the set's colour). Replaces
    /// the set of the same id.
    void setSavedSet(QUuid id, const SetView& set);
    void removeSavedSet(QUuid id);
    void setSavedSetVisible(QUuid id, bool visible);
    /// Redraws a saved set in `colour` (nullopt: the paper's yellow) without new footprints.
    void setSavedSetColour(QUuid id, const std::optional<QColor>& colour);
    /// The travel path through the viewpoints in visiting order; empty hides it.
    void setTravelPath(std::vector<geometry::Vec3> points);
    /// The robot cell (cell_views.h): the robot posed, reachability dots, the base map.
    void setRobot(std::optional<RobotView> robot);
    void setReachMarkers(std::vector<ReachMarker> markers, double radiusMm);
    void setBaseMap(std::optional<BaseMapView> map);
    /// The panel's placement in the world: the cell's parts, given in the world, are drawn
    /// through its inverse beside the panel (Scene::setPanelPlacement).
    void setPanelPlacement(const Eigen::Matrix4d& panelInWorld);
    /// The camera the robot carries during playback: frustum and footprint in world
    /// coordinates; nullopt hides it.
    void setLiveCamera(const std::optional<ViewpointView>& view,
                       const planning::CameraModel& camera, bool colliding);
    /// The viewpoint drawn highlighted (selection sync with the Viewpoints table).
    void setHighlightedViewpoint(std::optional<ViewpointRef> ref);
    std::optional<ViewpointRef> highlightedViewpoint() const;

    void setGridVisible(bool visible);
    void setAxesVisible(bool visible);
    void setFootprintsVisible(bool visible);
    void setCamerasVisible(bool visible);
    void setGeodesicsVisible(bool visible);
    void setHeatMapVisible(bool visible);
    /// X-ray: every camera glyph drawn through the panel, so cameras under it are seen.
    void setXray(bool on);

    /// Standard views (Z up), each fitted to the panel afterwards.
    void viewFront();  ///< looking along +Y
    void viewTop();    ///< looking down −Z, +Y up on screen
    void viewSide();   ///< looking along −X (from the right)
    void viewIso();    ///< from (+X, −Y, +Z)
    void fitToPanel(); ///< frames the panel, the cameras and the travel path
    /// Puts the camera at `eye` looking at `target` (scripts, saved views).
    void lookAt(const geometry::Vec3& eye, const geometry::Vec3& target, const geometry::Vec3& up);

    /// The closest panel hit of the ray through a widget pixel (its centre).
    std::optional<geometry::SurfacePoint> pickPanel(QPoint widgetPos) const;
    /// The camera glyph at a widget pixel (within a few pixels), over all visible sets.
    std::optional<ViewpointRef> pickViewpoint(QPoint widgetPos) const;
    /// The panel faces whose centroid lies inside a widget rectangle and is not hidden by the
    /// panel itself (a box selection of what the user sees), ascending.
    std::vector<std::int32_t> visibleFacesIn(const QRect& widgetRect) const;
    /// Stroke mode for a surface tool (the zone editor): the left button draws strokes
    /// (strokeStarted/Moved/Finished) instead of orbiting and selecting; Alt + left drag orbits.
    void setStrokeMode(bool on);
    bool strokeMode() const;
    /// The widget position of a 3-D point; nullopt behind the eye.
    std::optional<QPointF> projectToWidget(const geometry::Vec3& point) const;

    /// The real Qt 3D frame through QRenderCapture (the widget must be shown). Null without
    /// rendering, or when no frame came within the timeout.
    QImage renderToImage(int timeoutMs = 10000);

    /// The navigation camera (read access for the binder's tests and screenshot scripts).
    const ViewCamera& camera() const;
    /// The drawn view objects (read access for tests).
    const Scene& scene() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    /// Right click on the panel (paper §2.2).
    void startPointPicked(geocover::geometry::SurfacePoint point);
    /// Wheel turned while the right button is held (paper §2.3): 5° a notch, wheel up positive
    /// (counter-clockwise about the normal seen from outside).
    void startDirectionRotated(double deltaDeg);
    /// The panel point under the cursor, or nullopt off the panel (status bar).
    void cursorOnPanel(std::optional<geocover::geometry::Vec3> position);
    /// Left click on a camera glyph.
    void viewpointClicked(geocover::viewport::ViewpointRef ref);
    /// Left click on the panel where no camera glyph is (the main window's pick mode).
    void panelClicked(geocover::geometry::SurfacePoint point);
    /// Stroke mode: the left button went down (with these modifiers), moved, came up.
    void strokeStarted(QPoint at, Qt::KeyboardModifiers modifiers);
    void strokeMoved(QPoint at);
    void strokeFinished(QPoint at);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    struct Private;
    void setupRendering();
    void connectInput();
    void syncCamera();
    void setStandardView(const geometry::Vec3& direction, const geometry::Vec3& up);
    void emitCursor(std::optional<geometry::Vec3> position);
    void takeFocus();
    QImage captureFrame(qint64 timeoutMs);

    std::unique_ptr<Private> d;
};

/// Degrees the start direction turns per wheel notch.
inline constexpr double kRotationStepDeg = 5.0;

} // namespace geocover::viewport

Q_DECLARE_METATYPE(geocover::geometry::SurfacePoint)
Q_DECLARE_METATYPE(std::optional<geocover::geometry::Vec3>)
