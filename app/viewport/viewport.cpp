#include "viewport/viewport.h"

#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "viewport/frame_graph.h"
#include "viewport/gl_probe.h"
#include "viewport/input_handler.h"
#include "viewport/scene.h"
#include "viewport/view_camera.h"

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLabel>
#include <QTimer>
#include <QVBoxLayout>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>
#include <cmath>

namespace geocover::viewport {

namespace {

constexpr double kZoomPerNotch = 0.85;
constexpr double kGlyphPickRadiusPx = 8.0;
constexpr int kMaxCaptures = 6;

QVector3D toQt(const Vec3& v) {
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

Vec2 pixelCentre(QPoint p) {
    return {p.x() + 0.5, p.y() + 0.5};
}

Vec2 toVec2(QPointF p) {
    return {p.x(), p.y()};
}

/// Bounds that differ by more than 1 % of their size: a different panel, not the same one
/// re-sent (e.g. after flipping its outer side).
bool differentBounds(const geometry::Aabb& a, const geometry::Aabb& b) {
    if (a.empty() || b.empty())
        return a.empty() != b.empty();
    const double tolerance = 0.01 * std::max(a.diagonal(), b.diagonal());
    return (a.min - b.min).norm() > tolerance || (a.max - b.max).norm() > tolerance;
}

} // namespace

struct Viewport::Private {
    Scene scene;
    ViewCamera camera;
    InputHandler input;
    Qt3DExtras::Qt3DWindow* window = nullptr;
    QWidget* container = nullptr;
    QLabel* placeholder = nullptr;
    Qt3DRender::QRenderCapture* capture = nullptr;
    std::optional<Vec3> lastCursor;
    double panDepth = 0.0;
    geometry::Aabb framedBounds;
    /// The view is still as a standard view or fit left it: a resize fits again.
    bool fitted = false;
};

Viewport::Viewport(QWidget* parent)
    : QWidget(parent)
    , d(std::make_unique<Private>()) {
    qRegisterMetaType<geometry::SurfacePoint>();
    qRegisterMetaType<std::optional<geometry::Vec3>>();
    qRegisterMetaType<ViewpointRef>();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // A click in the view gives it the keyboard: its single-key shortcuts work only then.
    setFocusPolicy(Qt::StrongFocus);
    setupRendering();
    connectInput();
    d->scene.setToggles(d->scene.toggles());
    viewIso();
}

Viewport::~Viewport() = default;

void Viewport::setupRendering() {
    const GlSupport& gl = glSupport();
    if (!gl.available) {
        d->placeholder = new QLabel(tr("3-D view unavailable: no OpenGL") + QLatin1String("\n(") +
                                        gl.reason + QLatin1Char(')'),
                                    this);
        d->placeholder->setAlignment(Qt::AlignCenter);
        d->placeholder->setWordWrap(true);
        d->placeholder->setStyleSheet(QStringLiteral("background:#2b3038; color:#b8bec8;"));
        // Events reach the viewport itself, so picking and navigation still work.
        d->placeholder->setAttribute(Qt::WA_TransparentForMouseEvents);
        this->layout()->addWidget(d->placeholder);
        setMouseTracking(true);
        d->input.attach(this);
        return;
    }
    // The shaders are GLSL 1.50 for Qt 3D's OpenGL renderer (the RHI renderer needs other
    // shaders and captures upside down); the renderer is read when the window is created.
    qputenv("QT3D_RENDERER", "opengl");
    d->window = new Qt3DExtras::Qt3DWindow(nullptr, Qt3DRender::API::OpenGL);
    const FrameGraph graph =
        buildFrameGraph(d->window, d->scene.camera(), d->scene.backgroundLayer());
    d->window->setActiveFrameGraph(graph.root);
    d->window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
    d->window->setRootEntity(d->scene.root());
    d->capture = graph.capture;
    d->container = QWidget::createWindowContainer(d->window, this);
    d->container->setMinimumSize(1, 1);
    this->layout()->addWidget(d->container);
    d->input.attach(d->window);
}

void Viewport::connectInput() {
    InputHandler* in = &d->input;
    connect(in, &InputHandler::dragStarted, this, [this](QPointF at, bool panning) {
        takeFocus();
        d->panDepth = 0.0;
        d->fitted = false;
        if (!panning)
            return;
        if (const auto hit = pickPanel(at.toPoint()))
            d->panDepth = (geometry::surfacePosition(*d->scene.panel(), *hit) - d->camera.eye())
                              .dot(d->camera.forward());
    });
    connect(in, &InputHandler::orbitRequested, this, [this](QPointF delta) {
        d->camera.orbit(delta.x(), delta.y());
        syncCamera();
    });
    connect(in, &InputHandler::panRequested, this, [this](QPointF from, QPointF to) {
        d->camera.pan(toVec2(from), toVec2(to), d->panDepth);
        syncCamera();
    });
    connect(in, &InputHandler::zoomRequested, this, [this](QPointF at, double notches) {
        d->camera.setViewportSize(width(), height());
        const auto hit = pickPanel(at.toPoint());
        const Vec3 anchor = hit ? geometry::surfacePosition(*d->scene.panel(), *hit)
                                : d->camera.pointAtTargetDepth(toVec2(at));
        d->camera.zoomAbout(anchor, std::pow(kZoomPerNotch, notches));
        d->fitted = false;
        syncCamera();
    });
    connect(in, &InputHandler::rightClicked, this, [this](QPoint at) {
        takeFocus();
        if (const auto hit = pickPanel(at))
            emit startPointPicked(*hit);
    });
    connect(in, &InputHandler::rotateRequested, this,
            [this](int notches) { emit startDirectionRotated(notches * kRotationStepDeg); });
    connect(in, &InputHandler::leftClicked, this, [this](QPoint at) {
        takeFocus();
        if (const auto ref = pickViewpoint(at))
            emit viewpointClicked(*ref);
        else if (const auto hit = pickPanel(at))
            emit panelClicked(*hit);
    });
    connect(in, &InputHandler::hovered, this, [this](QPoint at) {
        const auto hit = pickPanel(at);
        emitCursor(hit ? std::optional<Vec3>(geometry::surfacePosition(*d->scene.panel(), *hit))
                       : std::nullopt);
    });
    connect(in, &InputHandler::hoverLeft, this, [this] { emitCursor(std::nullopt); });
    connect(in, &InputHandler::strokeStarted, this, [this](QPoint at, Qt::KeyboardModifiers m) {
        takeFocus();
        emit strokeStarted(at, m);
    });
    connect(in, &InputHandler::strokeMoved, this, &Viewport::strokeMoved);
    connect(in, &InputHandler::strokeFinished, this, &Viewport::strokeFinished);
}

void Viewport::takeFocus() {
    // The 3-D window takes the keyboard itself when clicked; the placeholder needs the widget.
    if (!hasViewFocus())
        setFocus(Qt::MouseFocusReason);
}

void Viewport::emitCursor(std::optional<geometry::Vec3> position) {
    if (!position && !d->lastCursor)
        return;
    d->lastCursor = position;
    emit cursorOnPanel(position);
}

bool Viewport::hasViewFocus() const {
    if (d->window && QGuiApplication::focusWindow() == d->window)
        return true;
    const QWidget* focus = QApplication::focusWidget();
    return focus && (focus == this || isAncestorOf(focus));
}

bool Viewport::hasRendering() const {
    return d->window != nullptr;
}

QString Viewport::renderingUnavailableReason() const {
    return glSupport().reason;
}

void Viewport::syncCamera() {
    d->camera.setViewportSize(width(), height());
    d->camera.setSceneBounds(d->scene.bounds());
    Qt3DRender::QCamera* camera = d->scene.camera();
    camera->setPosition(toQt(d->camera.eye()));
    camera->setViewCenter(toQt(d->camera.target()));
    camera->setUpVector(toQt(d->camera.up()));
    d->scene.setEye(d->camera.eye());
    camera->lens()->setPerspectiveProjection(
        float(d->camera.fieldOfViewDeg()), float(d->camera.aspect()), float(d->camera.nearPlane()),
        float(d->camera.farPlane()));
}

void Viewport::setPanel(std::shared_ptr<const geometry::PanelMesh> mesh) {
    const geometry::Aabb bounds = mesh ? mesh->bounds() : geometry::Aabb{};
    d->scene.setPanel(std::move(mesh));
    d->lastCursor.reset();
    if (!bounds.empty() && differentBounds(bounds, d->framedBounds)) {
        d->framedBounds = bounds;
        viewIso();
        return;
    }
    syncCamera();
}

void Viewport::setFaceColours(const std::vector<std::array<std::uint8_t, 3>>& colours,
                              std::vector<FaceDetail> detail) {
    if (!d->scene.setFaceColours(colours, std::move(detail)))
        qWarning("Viewport: %zu heat map colours for a panel of another size; ignored",
                 colours.size());
}

void Viewport::setStartFrame(std::optional<StartFrameView> frame) {
    d->scene.setStartFrame(std::move(frame));
    syncCamera();
}

void Viewport::setPreview(const SetView& set) {
    d->scene.setPreview(set);
    syncCamera();
}

void Viewport::clearPreview() {
    d->scene.clearPreview();
}

void Viewport::setSavedSet(QUuid id, const SetView& set) {
    d->scene.setSavedSet(id, set);
    syncCamera();
}

void Viewport::removeSavedSet(QUuid id) {
    d->scene.removeSavedSet(id);
}

void Viewport::setSavedSetVisible(QUuid id, bool visible) {
    d->scene.setSavedSetVisible(id, visible);
}

void Viewport::setSavedSetColour(QUuid id, const std::optional<QColor>& colour) {
    d->scene.setSavedSetColour(id, colour);
}

void Viewport::setTravelPath(std::vector<geometry::Vec3> points) {
    d->scene.setTravelPath(std::move(points));
    syncCamera();
}

void Viewport::setRobot(std::optional<RobotView> robot) {
    d->scene.setRobot(std::move(robot));
    syncCamera(); // the clipping planes take the robot in
}

void Viewport::setPanelPlacement(const Eigen::Matrix4d& panelInWorld) {
    d->scene.setPanelPlacement(panelInWorld);
    syncCamera(); // the robot's box in the scene moved
}

void Viewport::setLiveCamera(const std::optional<ViewpointView>& view,
                             const planning::CameraModel& camera, bool colliding) {
    d->scene.setLiveCamera(view, camera, colliding);
}

void Viewport::setReachMarkers(std::vector<ReachMarker> markers, double radiusMm) {
    d->scene.setReachMarkers(std::move(markers), radiusMm);
}

void Viewport::setBaseMap(std::optional<BaseMapView> map) {
    d->scene.setBaseMap(std::move(map));
    syncCamera();
}

void Viewport::setHighlightedViewpoint(std::optional<ViewpointRef> ref) {
    d->scene.setHighlight(ref);
}

std::optional<ViewpointRef> Viewport::highlightedViewpoint() const {
    return d->scene.highlight();
}

namespace {

// Turns one of the scene's view toggles on or off, leaving the others as they are.
void setToggle(Scene& scene, bool SceneToggles::*toggle, bool visible) {
    SceneToggles t = scene.toggles();
    t.*toggle = visible;
    scene.setToggles(t);
}

} // namespace

void Viewport::setGridVisible(bool visible) {
    setToggle(d->scene, &SceneToggles::grid, visible);
}
void Viewport::setAxesVisible(bool visible) {
    setToggle(d->scene, &SceneToggles::axes, visible);
}
void Viewport::setFootprintsVisible(bool visible) {
    setToggle(d->scene, &SceneToggles::footprints, visible);
}
void Viewport::setCamerasVisible(bool visible) {
    setToggle(d->scene, &SceneToggles::cameras, visible);
}
void Viewport::setXray(bool on) {
    setToggle(d->scene, &SceneToggles::xray, on);
}
void Viewport::setGeodesicsVisible(bool visible) {
    setToggle(d->scene, &SceneToggles::geodesics, visible);
}
void Viewport::setHeatMapVisible(bool visible) {
    setToggle(d->scene, &SceneToggles::heatMap, visible);
}

void Viewport::setStandardView(const Vec3& direction, const Vec3& up) {
    d->camera.setViewDirection(direction, up);
    fitToPanel();
}

void Viewport::viewFront() {
    setStandardView(Vec3::UnitY(), Vec3::UnitZ());
}

void Viewport::viewTop() {
    setStandardView(-Vec3::UnitZ(), Vec3::UnitY());
}

void Viewport::viewSide() {
    setStandardView(-Vec3::UnitX(), Vec3::UnitZ());
}

void Viewport::viewIso() {
    setStandardView(Vec3(-1.0, 1.0, -0.8), Vec3::UnitZ());
}

void Viewport::fitToPanel() {
    d->camera.setViewportSize(width(), height());
    d->camera.fit(d->scene.fitBounds());
    d->fitted = true;
    syncCamera();
}

void Viewport::lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
    d->camera.lookAt(eye, target, up);
    d->fitted = false;
    syncCamera();
}

std::optional<geometry::SurfacePoint> Viewport::pickPanel(QPoint widgetPos) const {
    const auto& mesh = d->scene.panel();
    if (!mesh)
        return std::nullopt;
    d->camera.setViewportSize(width(), height());
    const Ray ray = d->camera.rayThrough(pixelCentre(widgetPos));
    const auto hit = mesh->rayCaster().intersect(ray.origin, ray.direction);
    if (!hit)
        return std::nullopt;
    return geometry::classifySurfacePoint(*mesh, hit->face, hit->u, hit->v);
}

std::vector<std::int32_t> Viewport::visibleFacesIn(const QRect& widgetRect) const {
    std::vector<std::int32_t> faces;
    const auto& panel = d->scene.panel();
    if (!panel || widgetRect.isEmpty())
        return faces;
    d->camera.setViewportSize(width(), height());
    const geometry::TriangleMesh& mesh = panel->mesh();
    const Vec3 eye = d->camera.eye();
    const QRectF rect(widgetRect);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto& t = mesh.triangles[f];
        const Vec3 centroid =
            (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
        const auto p = d->camera.project(centroid);
        if (!p || !rect.contains(QPointF(p->x(), p->y())))
            continue;
        // Seen when the first hit on the way from the eye is this face, or no nearer than the
        // centroid (a neighbour sharing the centroid's pixel, within rounding).
        const Vec3 toCentroid = centroid - eye;
        const double distance = toCentroid.norm();
        const auto hit = panel->rayCaster().intersect(eye, toCentroid / distance);
        if (hit &&
            (hit->face == static_cast<std::int32_t>(f) || hit->distance >= distance * (1.0 - 1e-4)))
            faces.push_back(static_cast<std::int32_t>(f));
    }
    return faces;
}

void Viewport::setStrokeMode(bool on) {
    d->input.setStrokeMode(on);
}

bool Viewport::strokeMode() const {
    return d->input.strokeMode();
}

std::optional<ViewpointRef> Viewport::pickViewpoint(QPoint widgetPos) const {
    d->camera.setViewportSize(width(), height());
    return d->scene.pickViewpoint(d->camera, pixelCentre(widgetPos), kGlyphPickRadiusPx);
}

std::optional<QPointF> Viewport::projectToWidget(const geometry::Vec3& point) const {
    d->camera.setViewportSize(width(), height());
    const auto p = d->camera.project(point);
    if (!p)
        return std::nullopt;
    return QPointF(p->x(), p->y());
}

QImage Viewport::renderToImage(int timeoutMs) {
    if (!d->window || !d->capture || !isVisible())
        return {};
    syncCamera();
    QElapsedTimer clock;
    clock.start();
    while (!d->window->isExposed() && clock.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (!d->window->isExposed())
        return {};
    // The renderer needs a frame or two after a change before everything is drawn (shaders are
    // built, buffers uploaded): capture until two frames in a row agree.
    QImage previous;
    for (int attempt = 0; attempt < kMaxCaptures; ++attempt) {
        QImage frame = captureFrame(timeoutMs - clock.elapsed());
        if (frame.isNull())
            return previous;
        if (frame == previous)
            return frame;
        previous = std::move(frame);
    }
    return previous;
}

QImage Viewport::captureFrame(qint64 timeoutMs) {
    if (timeoutMs <= 0)
        return {};
    std::unique_ptr<Qt3DRender::QRenderCaptureReply> reply(d->capture->requestCapture());
    if (!reply->isComplete()) {
        QEventLoop loop;
        connect(reply.get(), &Qt3DRender::QRenderCaptureReply::completed, &loop, &QEventLoop::quit);
        QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
        loop.exec();
    }
    if (!reply->isComplete())
        return {};
    return reply->image().convertToFormat(QImage::Format_RGB32);
}

const ViewCamera& Viewport::camera() const {
    return d->camera;
}

const Scene& Viewport::scene() const {
    return d->scene;
}

QSize Viewport::sizeHint() const {
    return {900, 650};
}

QSize Viewport::minimumSizeHint() const {
    return {160, 120};
}

void Viewport::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    if (d->fitted)
        fitToPanel();
    else
        syncCamera();
}

} // namespace geocover::viewport
