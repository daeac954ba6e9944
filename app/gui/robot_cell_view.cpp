#include "gui/robot_cell_view.h"

#include "document/cell_reachability.h"
#include "document/document.h"
#include "document/placement.h"
#include "document/robot_provider.h"
#include "gui/live_camera.h"
#include "gui/robot_meshes.h"
#include "motion/collision_scene.h"
#include "viewport/viewport.h"
#include "widgets/viewpoints_view.h"

#include <QItemSelectionModel>
#include <algorithm>

namespace geocover::gui {

namespace {

/// The pose the robot is drawn in when no viewpoint is chosen: every joint at 0, or the
/// nearest limit when 0 is outside its range.
robot::JointVector homeJoints(const robot::RobotModel& model) {
    robot::JointVector q{};
    for (std::size_t k = 0; k < q.size(); ++k)
        q[k] = std::clamp(0.0, model.joints[k].limits.lower, model.joints[k].limits.upper);
    return q;
}

viewport::RobotPrimitive::Type primitiveType(robot::LinkShape::Type type) {
    using T = viewport::RobotPrimitive::Type;
    switch (type) {
    case robot::LinkShape::Type::Box:
        return T::Box;
    case robot::LinkShape::Type::Cylinder:
        return T::Cylinder;
    case robot::LinkShape::Type::Sphere:
        return T::Sphere;
    case robot::LinkShape::Type::Mesh:
        return T::Mesh;
    }
    return T::Box;
}

viewport::RobotView robotView(const robot::RobotModel& model, const robot::JointVector& q,
                              const planning::RigidTransform& base,
                              const std::string& redLink = {}) {
    const auto frames = robot::jointFrames(model, q);
    const bool anyVisual = std::any_of(model.shapes.begin(), model.shapes.end(),
                                       [](const robot::LinkShape& s) { return !s.collision; });
    viewport::RobotView view;
    view.base = base;
    for (const robot::LinkShape& s : model.shapes) {
        // Visual shapes when the URDF has them (collision ones are coarser); a mesh that cannot
        // be read is left out (RobotCellUi says why).
        if (s.collision == anyVisual)
            continue;
        std::shared_ptr<const geometry::TriangleMesh> mesh;
        if (s.type == robot::LinkShape::Type::Mesh && !(mesh = linkMesh(s)))
            continue;
        const planning::RigidTransform link =
            s.frame < 0 ? planning::RigidTransform{} : frames[std::size_t(s.frame)];
        viewport::RobotPrimitive p;
        p.pose = base * link * s.origin;
        p.size = s.size;
        p.radius = s.radius;
        p.length = s.length;
        p.highlighted = !redLink.empty() && s.link == redLink;
        p.type = primitiveType(s.type);
        if (mesh) {
            p.mesh = std::move(mesh);
            p.size = s.size * 1000.0; // the mesh's metres (URDF units) in mm, with its scale
        }
        view.shapes.push_back(p);
    }
    return view;
}

/// The camera frame in the world with the robot at joints q.
planning::RigidTransform cameraInWorld(const robot::RobotModel& model, const robot::JointVector& q,
                                       const document::RobotCell& cell) {
    return cell.baseFrame() * robot::forwardKinematics(model, q) * cell.mountFrame();
}

/// The robot at a playback pose with the link at fault red, and the camera body (the box the
/// simulation checks: motion::CameraBody in the camera frame, carried by the mount).
viewport::RobotView playbackView(const robot::RobotModel& model,
                                 const RobotCellView::PlaybackPose& pose,
                                 const document::RobotCell& cell) {
    const planning::RigidTransform base = cell.baseFrame();
    viewport::RobotView view = robotView(model, pose.joints, base, pose.collidingLink);
    const motion::CameraBody body;
    viewport::RobotPrimitive camera;
    camera.pose = cameraInWorld(model, pose.joints, cell);
    camera.pose.translation += camera.pose.rotation * body.center;
    camera.size = body.size;
    camera.highlighted = pose.collidingLink == "camera";
    view.shapes.push_back(camera);
    return view;
}

} // namespace

void RobotCellView::setPlaybackPose(std::optional<PlaybackPose> pose) {
    m_playback = std::move(pose);
    updateRobot();
}

RobotCellView::RobotCellView(document::Document& document, viewport::Viewport& viewport,
                             ViewpointsView& viewpoints, QObject* parent)
    : QObject(parent)
    , m_document(document)
    , m_viewport(&viewport)
    , m_viewpoints(viewpoints) {
    using document::Document;
    connect(&document, &Document::cellChanged, this, &RobotCellView::refresh);
    connect(&document, &Document::documentReset, this, &RobotCellView::refresh);
    // The dots are placed from the panel's frame, the rest is drawn through the placement.
    connect(&document, &Document::placementChanged, this, [this] {
        updatePlacement();
        updateMarkers();
        updateRobot();
    });
    connect(&document, &Document::reachabilityChanged, this, [this] {
        updateMarkers();
        updateMap();
        updateRobot();
    });
    connect(viewpoints.selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        m_playback.reset(); // a viewpoint chosen in the table: its pose again
        updateRobot();
    });
    refresh();
}

void RobotCellView::refresh() {
    loadModel();
    updatePlacement();
    updateMarkers();
    updateMap();
    updateRobot();
}

void RobotCellView::loadModel() {
    m_model.reset();
    const auto& cell = m_document.cell();
    const document::RobotProvider* provider = m_document.robotProvider();
    if (!cell || !provider)
        return;
    try {
        m_model = provider->load(*cell).model;
    } catch (const std::exception&) {
        // The dock says what is wrong when the user checks; the view just draws no robot.
    }
}

void RobotCellView::updatePlacement() {
    if (m_viewport)
        m_viewport->setPanelPlacement(m_document.placement());
}

void RobotCellView::updateRobot() {
    if (!m_viewport)
        return;
    const auto reach = m_document.reachability();
    const auto& cell = m_document.cell();
    std::shared_ptr<const robot::RobotModel> model = reach ? reach->robot.model : m_model;
    if (!cell || !model) {
        m_drawnJoints.reset();
        m_viewport->setRobot(std::nullopt);
        updateLiveCamera(std::nullopt);
        return;
    }
    if (m_playback) {
        m_drawnJoints = m_playback->joints;
        m_drawnRedLink = m_playback->collidingLink;
        m_viewport->setRobot(playbackView(*model, *m_playback, *cell));
        updateLiveCamera(cameraInWorld(*model, m_playback->joints, *cell));
        return;
    }
    updateLiveCamera(std::nullopt);
    m_drawnRedLink.clear();
    robot::JointVector q = homeJoints(*model);
    if (const std::optional<ViewpointKey> key = m_viewpoints.selectedViewpoint(); key && reach)
        if (const robot::ViewpointReach* r = reach->find(key->set, std::size_t(key->index));
            r && r->reachable())
            q = r->joints;
    m_drawnJoints = q;
    m_viewport->setRobot(robotView(*model, q, cell->baseFrame()));
}

void RobotCellView::updateLiveCamera(const std::optional<planning::RigidTransform>& camera) {
    const auto& mesh = m_document.panelMesh();
    if (!camera || !mesh) {
        m_liveCamera.reset();
        m_viewport->setLiveCamera(std::nullopt, {}, false);
        return;
    }
    m_liveCamera = liveCameraView(*camera, *mesh, m_document.placement(), m_document.camera());
    m_viewport->setLiveCamera(m_liveCamera, m_document.camera(), !m_drawnRedLink.empty());
}

void RobotCellView::updateMarkers() {
    if (!m_viewport)
        return;
    const auto reach = m_document.reachability();
    std::vector<viewport::ReachMarker> markers;
    if (reach)
        for (const auto& [id, set] : reach->sets)
            for (std::size_t k = 0; k < set.viewpoints.size(); ++k)
                markers.push_back({document::placePoint(m_document.placement(),
                                                        set.nodes->nodes[k].viewpoint.position),
                                   set.viewpoints[k].reachable()});
    // A dot a little larger than the frustum glyph's apex, at any stand-off.
    const double radius = std::max(4.0, 0.04 * m_document.camera().standoffMm);
    m_viewport->setReachMarkers(std::move(markers), radius);
}

void RobotCellView::updateMap() {
    if (!m_viewport)
        return;
    const auto map = m_document.baseMap();
    if (!map) {
        m_viewport->setBaseMap(std::nullopt);
        return;
    }
    viewport::BaseMapView view;
    view.step = map->step;
    view.z = map->z;
    for (const document::BaseMap::Cell& c : map->cells)
        view.cells.push_back({c.x, c.y, c.fraction, c.z});
    m_viewport->setBaseMap(std::move(view));
}

} // namespace geocover::gui
