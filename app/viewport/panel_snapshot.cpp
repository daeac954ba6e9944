#include "viewport/panel_snapshot.h"

#include "geometry/panel_mesh.h"
#include "viewport/frame_graph.h"
#include "viewport/gl_probe.h"
#include "viewport/materials.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QGuiApplication>
#include <QScreen>
#include <QTimer>
#include <Qt3DCore/QEntity>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QBlendEquation>
#include <Qt3DRender/QBlendEquationArguments>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraLens>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QRenderStateSet>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QViewport>
#include <algorithm>

namespace geocover::viewport {

namespace {

constexpr int kMaxCaptures = 8;
const Rgb kLineColour{0.0f, 0.0f, 0.0f};

QVector3D toQt(const Vec3& v) {
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

Rgb rgbOf(const std::array<std::uint8_t, 3>& c) {
    return {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f};
}

} // namespace

QPoint snapshotWindowPosition(const std::vector<QRect>& screens, QSize size) {
    for (std::size_t i = 0; i < screens.size(); ++i) {
        const QRect window(screens[i].bottomRight(), size);
        bool hidden = true;
        for (std::size_t j = 0; j < screens.size() && hidden; ++j)
            hidden = j == i || !window.intersects(screens[j]);
        if (hidden)
            return window.topLeft();
    }
    return screens.empty() ? QPoint(0, 0) : screens.front().bottomRight();
}

namespace {

/// The picture's scene in a window of its own: it is rendered straight into the window's
/// frame buffer, so the viewport, the projection and the lines' screen-space width all come
/// from one size, the picture's (a texture target of another size than its window squashed the
/// picture and broke the lines).
class SnapshotWindow {
public:
    explicit SnapshotWindow(const PanelSnapshot& s) {
        // The viewport's shaders are for Qt 3D's OpenGL renderer (viewport.cpp).
        qputenv("QT3D_RENDERER", "opengl");
        m_window = std::make_unique<Qt3DExtras::Qt3DWindow>(nullptr, Qt3DRender::API::OpenGL);
        m_window->setFlags(Qt::Tool | Qt::FramelessWindowHint | Qt::WindowDoesNotAcceptFocus |
                           Qt::WindowTransparentForInput);
        m_window->setTitle(QStringLiteral("GeoCover report picture"));
        m_window->resize(s.size);
        if (const QScreen* primary = QGuiApplication::primaryScreen()) {
            std::vector<QRect> screens{primary->geometry()};
            for (const QScreen* other : primary->virtualSiblings())
                if (other != primary)
                    screens.push_back(other->geometry());
            m_window->setPosition(snapshotWindowPosition(screens, s.size));
        }
        m_window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::Always);

        m_root = new Qt3DCore::QEntity;
        auto* camera = new Qt3DRender::QCamera(m_root);
        frameCamera(*camera, s);
        m_window->setActiveFrameGraph(frameGraph(s, camera));

        m_materials = std::make_unique<Materials>(m_root);
        // Lit as the viewport lights the panel, no back-side tint: the heat-map colours are
        // the report's on either side.
        m_surface = std::make_unique<BatchEntity>(m_root, BatchEntity::Kind::Triangles,
                                                  m_materials->surface({1.0f, {}, 0.0f, false}));
        m_surface->setTriangles(surface(s));
        m_lines = std::make_unique<BatchEntity>(m_root, BatchEntity::Kind::Lines,
                                                m_materials->lines(s.lineWidthPx, 2e-3f));
        LineBatch lines;
        for (const auto& [a, b] : s.lines)
            lines.addSegment(a, b, kLineColour);
        m_lines->setLines(lines);
        m_window->setRootEntity(m_root); // the window owns the entities from here on
        m_window->show();
    }

    ~SnapshotWindow() {
        m_lines.reset(); // view objects before the entities they draw into
        m_surface.reset();
        m_materials.reset();
        m_window.reset(); // stops rendering and deletes the root with everything under it
    }

    bool exposed(qint64 timeoutMs) const {
        QElapsedTimer clock;
        clock.start();
        while (!m_window->isExposed() && clock.elapsed() < timeoutMs)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        return m_window->isExposed();
    }
    Qt3DRender::QRenderCapture* capture() const { return m_capture; }

private:
    static TriangleBatch surface(const PanelSnapshot& s) {
        const geometry::PanelMesh& mesh = *s.mesh;
        TriangleBatch batch;
        batch.reserve(3 * mesh.faceCount());
        for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
            const geometry::Triangle& t = mesh.triangle(static_cast<std::int32_t>(f));
            batch.addTriangle(mesh.position(t[0]), mesh.position(t[1]), mesh.position(t[2]),
                              rgbOf(s.faceColours[f]));
        }
        return batch;
    }

    static void frameCamera(Qt3DRender::QCamera& camera, const PanelSnapshot& s) {
        const double halfW = 0.5 * s.size.width() / s.pixelsPerMm;
        const double halfH = 0.5 * s.size.height() / s.pixelsPerMm;
        // As far off as a fitted viewport camera: the headlight falls on the panel as there.
        const double distance = s.depthMm + 3.0 * std::max(halfW, halfH);
        const double margin = 0.05 * s.depthMm + 1.0;
        camera.lens()->setOrthographicProjection(float(-halfW), float(halfW), float(-halfH),
                                                 float(halfH), float(distance - s.depthMm - margin),
                                                 float(distance + s.depthMm + margin));
        camera.setPosition(toQt(s.centre + distance * s.towardsViewer));
        camera.setViewCenter(toQt(s.centre));
        camera.setUpVector(toQt(s.up));
    }

    // RenderSurfaceSelector → Viewport → CameraSelector → {clear; surfaces; lines → capture}.
    Qt3DRender::QFrameGraphNode* frameGraph(const PanelSnapshot& s, Qt3DRender::QCamera* camera) {
        using namespace Qt3DRender;
        auto* selector = new QRenderSurfaceSelector;
        selector->setSurface(m_window.get());
        auto* viewport = new QViewport(selector);
        viewport->setNormalizedRect(QRectF(0, 0, 1, 1));
        auto* cameraSelector = new QCameraSelector(viewport);
        cameraSelector->setCamera(camera);
        auto* clear = new QClearBuffers(cameraSelector);
        clear->setBuffers(QClearBuffers::ColorDepthBuffer);
        clear->setClearColor(s.background);
        new QNoDraw(clear);
        scenePassBranch(cameraSelector, kSurfacePass); // no background layer here
        auto* lines = scenePassBranch(cameraSelector, kLinePass);
        auto* blend = new QBlendEquationArguments;
        blend->setSourceRgb(QBlendEquationArguments::SourceAlpha);
        blend->setDestinationRgb(QBlendEquationArguments::OneMinusSourceAlpha);
        blend->setSourceAlpha(QBlendEquationArguments::One);
        blend->setDestinationAlpha(QBlendEquationArguments::OneMinusSourceAlpha);
        auto* equation = new QBlendEquation;
        equation->setBlendFunction(QBlendEquation::Add);
        lines->addRenderState(blend);
        lines->addRenderState(equation);
        m_capture = new QRenderCapture(lines); // the last branch: the whole picture
        return selector;
    }

    std::unique_ptr<Qt3DExtras::Qt3DWindow> m_window;
    Qt3DCore::QEntity* m_root = nullptr;
    std::unique_ptr<Materials> m_materials;
    std::unique_ptr<BatchEntity> m_surface;
    std::unique_ptr<BatchEntity> m_lines;
    Qt3DRender::QRenderCapture* m_capture = nullptr;
};

QImage captureOnce(Qt3DRender::QRenderCapture& capture, qint64 timeoutMs) {
    if (timeoutMs <= 0)
        return {};
    std::unique_ptr<Qt3DRender::QRenderCaptureReply> reply(capture.requestCapture());
    if (!reply->isComplete()) {
        QEventLoop loop;
        QObject::connect(reply.get(), &Qt3DRender::QRenderCaptureReply::completed, &loop,
                         &QEventLoop::quit);
        QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
        loop.exec();
    }
    return reply->isComplete() ? reply->image().convertToFormat(QImage::Format_RGB32) : QImage();
}

void say(QString* error, const QString& why) {
    if (error)
        *error = why;
}

} // namespace

QImage renderPanelSnapshot(const PanelSnapshot& snapshot, int timeoutMs, QString* error) {
    if (!glSupport().available) {
        say(error, glSupport().reason);
        return {};
    }
    if (!snapshot.mesh || snapshot.size.isEmpty() || !(snapshot.pixelsPerMm > 0.0) ||
        snapshot.faceColours.size() != snapshot.mesh->faceCount()) {
        say(error, QStringLiteral("nothing to render"));
        return {};
    }
    QElapsedTimer clock;
    clock.start();
    SnapshotWindow window(snapshot);
    if (!window.exposed(timeoutMs)) {
        say(error, QStringLiteral("the Qt 3D window was not shown within %1 ms").arg(timeoutMs));
        return {};
    }
    // Buffers and shaders reach the renderer over a frame or two: capture until two frames of
    // the picture's size in a row agree (as Viewport::renderToImage does).
    QImage previous;
    for (int attempt = 0; attempt < kMaxCaptures; ++attempt) {
        QImage frame = captureOnce(*window.capture(), timeoutMs - clock.elapsed());
        if (frame.isNull())
            break;
        if (frame.size() != snapshot.size) {
            say(error, QStringLiteral("the Qt 3D frame is %1 × %2 pixels, not %3 × %4")
                           .arg(frame.width())
                           .arg(frame.height())
                           .arg(snapshot.size.width())
                           .arg(snapshot.size.height()));
            return {};
        }
        if (frame == previous)
            return frame;
        previous = std::move(frame);
    }
    say(error, QStringLiteral("no settled Qt 3D frame within %1 ms").arg(timeoutMs));
    return {};
}

} // namespace geocover::viewport
