// The viewport offscreen (QT_QPA_PLATFORM=offscreen, no OpenGL): the placeholder is shown, every
// setter builds its view object from real data, picking works from the camera model, and the
// mouse gestures of paper §2.2–2.3 emit their signals.

#include "viewport/axes_object.h"
#include "viewport/grid_object.h"
#include "viewport/highlight_object.h"
#include "viewport/panel_object.h"
#include "viewport/scene.h"
#include "viewport/set_object.h"
#include "viewport/start_frame_object.h"
#include "viewport/travel_object.h"
#include "viewport/view_camera.h"
#include "viewport/viewport.h"
#include "viewport_fixtures.h"

#include <Eigen/Geometry>
#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <cmath>
#include <numbers>

using namespace geocover;
using namespace geocover::viewport;

namespace {

constexpr int kWidth = 1200;
constexpr int kHeight = 800;

/// Frustum glyph: 10 segments; footprint: one segment per outline point; node cross: 2.
std::size_t expectedFootprintVertices(const SetView& set) {
    std::size_t n = 0;
    for (const ViewpointView& vp : set.viewpoints)
        n += 2 * vp.footprint.size() + 4;
    return n;
}

void sendWheel(QWidget* widget, QPoint at, int delta, Qt::MouseButtons buttons) {
    QWheelEvent event(QPointF(at), QPointF(widget->mapToGlobal(at)), QPoint(), QPoint(0, delta),
                      buttons, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &event);
}

void sendMouse(QWidget* widget, QEvent::Type type, QPoint at, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QMouseEvent event(type, QPointF(at), QPointF(widget->mapToGlobal(at)), button, buttons,
                      modifiers);
    QApplication::sendEvent(widget, &event);
}

bool inBox(const geometry::Aabb& box, const Vec3& p) {
    return (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all();
}

} // namespace

class TestViewport : public QObject {
    Q_OBJECT
private:
    std::shared_ptr<const geometry::PanelMesh> m_plate = test::makePanel("flat-plate");
    std::shared_ptr<const geometry::PanelMesh> m_cylinder = test::makePanel("cylinder-cutouts");
    planning::CameraModel m_camera;

    void prepare(Viewport& view, std::shared_ptr<const geometry::PanelMesh> panel) {
        view.resize(kWidth, kHeight);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setPanel(std::move(panel));
    }

private slots:
    void placeholderWithoutOpenGl() {
        Viewport view;
        prepare(view, m_plate);
        QVERIFY(!view.hasRendering());
        QVERIFY(!view.renderingUnavailableReason().isEmpty());
        const auto* label = view.findChild<QLabel*>();
        QVERIFY(label);
        QVERIFY(label->text().contains("no OpenGL"));
        QVERIFY(view.renderToImage(100).isNull());
    }

    void panelViewObject() {
        Viewport view;
        prepare(view, m_cylinder);
        const PanelObject& panel = view.scene().panelObject();
        QCOMPARE(panel.surfaceVertexCount(), 3 * m_cylinder->faceCount());
        // The open sheet's rim and both cut-outs are feature lines: every boundary edge once.
        QCOMPARE(panel.featureLineVertexCount(), 2 * m_cylinder->topology().boundaryEdgeCount());
        view.setPanel(nullptr);
        QCOMPARE(view.scene().panelObject().surfaceVertexCount(), std::size_t(0));
    }

    void heatMap() {
        Viewport view;
        prepare(view, m_plate);
        std::vector<std::array<std::uint8_t, 3>> colours(m_plate->faceCount(), {255, 0, 0});
        view.setFaceColours(colours);
        QVERIFY(view.scene().panelObject().heatMapShown());
        view.setHeatMapVisible(false);
        QVERIFY(!view.scene().panelObject().heatMapShown());
        view.setHeatMapVisible(true);
        QVERIFY(view.scene().panelObject().heatMapShown());
        colours.pop_back();
        QTest::ignoreMessage(QtWarningMsg, QRegularExpression("heat map colours"));
        view.setFaceColours(colours);
        QVERIFY(!view.scene().panelObject().heatMapShown());
        view.setFaceColours({});
        QVERIFY(!view.scene().panelObject().heatMapShown());
    }

    void heatMapOfCoarseFacesIsDrawnBySample() {
        Viewport view;
        prepare(view, m_plate);
        const std::size_t faces = m_plate->faceCount();
        std::vector<std::array<std::uint8_t, 3>> colours(faces, {255, 0, 0});
        std::vector<FaceDetail> detail{{0, 4, std::vector<std::array<std::uint8_t, 3>>(16)}};
        view.setFaceColours(colours, detail);
        const PanelObject& panel = view.scene().panelObject();
        QVERIFY(panel.heatMapShown());
        QCOMPARE(panel.surfaceVertexCount(), 3 * (faces - 1 + 16)); // face 0 cut 4 × 4
        view.setHeatMapVisible(false);
        QCOMPARE(panel.surfaceVertexCount(), 3 * faces); // plain: one triangle a face again
        view.setHeatMapVisible(true);
        QCOMPARE(panel.surfaceVertexCount(), 3 * (faces - 1 + 16));
        // A detail of the wrong size is refused with the colours.
        detail[0].colours.pop_back();
        QTest::ignoreMessage(QtWarningMsg, QRegularExpression("heat map colours"));
        view.setFaceColours(colours, detail);
        QVERIFY(!panel.heatMapShown());
        QCOMPARE(panel.surfaceVertexCount(), 3 * faces);
    }

    void gridAndAxes() {
        Viewport view;
        prepare(view, m_cylinder);
        const GridObject& grid = view.scene().gridObject();
        const geometry::Aabb floor = grid.bounds();
        const geometry::Aabb panel = m_cylinder->bounds();
        // At least the paper's 2 m × 2 m, reaching past the panel, just under it.
        QVERIFY(floor.size().x() >= 2000 && floor.size().y() >= 2000);
        QVERIFY(floor.min.x() < panel.min.x() && floor.max.x() > panel.max.x());
        QVERIFY(floor.min.y() < panel.min.y() && floor.max.y() > panel.max.y());
        QVERIFY(grid.floorZ() < panel.min.z());
        QVERIFY(grid.floorZ() > panel.min.z() - 20.0);
        view.setGridVisible(false);
        QVERIFY(!view.scene().gridObject().isVisible());
        view.setAxesVisible(false);
        QVERIFY(!view.scene().axesObject().isVisible());
    }

    void startFrameOnThePlate() {
        Viewport view;
        prepare(view, m_plate);
        const geometry::SurfacePoint start = geometry::locateOnSurface(*m_plate, Vec3(0, 0, 0));
        const double length = 300.0;
        StartFrameView frame =
            makeStartFrameView(*m_plate, start, Vec3::UnitZ(), Vec3(1, 1, 0), length);
        // The tangent is the given direction in the tangent plane; b = n × t.
        QCOMPARE_LE((frame.tangent - Vec3(1, 1, 0).normalized()).norm(), 1e-12);
        QCOMPARE_LE((frame.binormal - Vec3(-1, 1, 0).normalized()).norm(), 1e-12);
        QCOMPARE(frame.tangentGeodesics.size(), std::size_t(2));
        QCOMPARE(frame.binormalGeodesics.size(), std::size_t(2));
        QCOMPARE(frame.diagonalGeodesics.size(), std::size_t(4));
        // A flat plate: straight lines of the requested length.
        const Vec3 endT = frame.tangentGeodesics[0].back();
        QCOMPARE_LE((endT - length * frame.tangent).norm(), 1e-6);
        const Vec3 endMinusB = frame.binormalGeodesics[1].back();
        QCOMPARE_LE((endMinusB + length * frame.binormal).norm(), 1e-6);
        const Vec3 endDiagonal = frame.diagonalGeodesics[0].back();
        QCOMPARE_LE((endDiagonal - length * Vec3::UnitY()).norm(), 1e-6); // (t + b)/√2 = +Y
        view.setStartFrame(frame);
        std::size_t segments = 0;
        for (const auto* lines :
             {&frame.tangentGeodesics, &frame.binormalGeodesics, &frame.diagonalGeodesics})
            for (const Polyline& line : *lines)
                segments += line.size() - 1;
        QCOMPARE(view.scene().startFrameObject().lineVertexCount(), 2 * segments);
        view.setStartFrame(std::nullopt);
        QCOMPARE(view.scene().startFrameObject().lineVertexCount(), std::size_t(0));
    }

    void previewAndSavedSets() {
        Viewport view;
        prepare(view, m_plate);
        const SetView preview = test::gridSet(*m_plate, m_camera, 0, 0, 5, 3);
        QCOMPARE(preview.viewpoints.size(), std::size_t(15));
        view.setPreview(preview);
        const SetObject* object = view.scene().previewObject();
        QVERIFY(object);
        QCOMPARE(object->cameraVertexCount(), std::size_t(15 * 20));
        QCOMPARE(object->footprintVertexCount(), expectedFootprintVertices(preview));
        QVERIFY(object->footprintVertexCount() > std::size_t(15 * 4));
        QCOMPARE(object->geodesicVertexCount(), std::size_t(14 * 2));
        // The clipping planes enclose the cameras, not only the panel.
        const geometry::Aabb drawn = view.scene().bounds();
        for (const ViewpointView& vp : preview.viewpoints) {
            QVERIFY((vp.pose.position.array() >= drawn.min.array()).all());
            QVERIFY((vp.pose.position.array() <= drawn.max.array()).all());
        }
        view.clearPreview();
        QVERIFY(!view.scene().previewObject());

        const QUuid a = QUuid::createUuid();
        const QUuid b = QUuid::createUuid();
        view.setSavedSet(a, preview);
        SetView coloured = test::gridSet(*m_plate, m_camera, 300, 0, 2, 2);
        coloured.colour = QColor(200, 60, 220);
        view.setSavedSet(b, coloured);
        QCOMPARE(view.scene().savedSetCount(), std::size_t(2));
        view.setSavedSet(a, coloured); // replaces
        QCOMPARE(view.scene().savedSetCount(), std::size_t(2));
        const SetObject* setA = view.scene().set({a, 0});
        QVERIFY(setA);
        QCOMPARE(setA->size(), std::size_t(4));
        QCOMPARE_LE(std::abs(setA->style().frustum.r - 200.0f / 255.0f), 1e-6f);
        QCOMPARE(view.scene().set({b, 0})->size(), std::size_t(4));
        view.removeSavedSet(a);
        QCOMPARE(view.scene().savedSetCount(), std::size_t(1));
        QVERIFY(!view.scene().set({a, 0}));
    }

    void travelPath() {
        Viewport view;
        prepare(view, m_plate);
        std::vector<Vec3> path;
        for (const ViewpointView& vp : test::gridSet(*m_plate, m_camera, 0, 0, 4, 2).viewpoints)
            path.push_back(vp.pose.position);
        view.setTravelPath(path);
        QCOMPARE(view.scene().travelObject().lineVertexCount(), 2 * (path.size() - 1));
        view.setTravelPath({});
        QCOMPARE(view.scene().travelObject().lineVertexCount(), std::size_t(0));
    }

    void cellIsDrawnThroughThePanelPlacement() {
        // A robot link given in the world, 2 m up; the panel placed turned 90° about Z and moved:
        // the scene (the panel's frame) draws the link where the placement's inverse puts it.
        Viewport view;
        prepare(view, m_plate);
        RobotView robot;
        RobotPrimitive link;
        link.size = Vec3(100, 100, 100);
        link.pose.translation = Vec3(0, 0, 2000);
        robot.shapes.push_back(link);
        view.setRobot(robot);
        const Scene& scene = view.scene();
        QVERIFY(inBox(scene.bounds(), Vec3(0, 0, 2000)));

        Eigen::Matrix4d placement = Eigen::Matrix4d::Identity();
        placement.topLeftCorner<3, 3>() =
            Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
        placement.topRightCorner<3, 1>() = Vec3(500, 0, 1000);
        view.setPanelPlacement(placement);
        QVERIFY((scene.worldToScene() * placement - Eigen::Matrix4d::Identity()).norm() < 1e-12);
        // World (0, 0, 2000) is (0, 500, 1000) in the panel's frame.
        const Vec3 drawn(0, 500, 1000);
        QVERIFY(inBox(scene.bounds(), drawn));
        QVERIFY(!inBox(scene.bounds(), Vec3(0, 0, 2000)));
        // The Qt 3D transform over the cell's entities is that same matrix.
        bool found = false;
        for (const auto* t : scene.root()->findChildren<Qt3DCore::QTransform*>()) {
            const QVector3D p = t->matrix().map(QVector3D(0, 0, 2000));
            found = found || (Vec3(p.x(), p.y(), p.z()) - drawn).norm() < 1e-3;
        }
        QVERIFY(found);
        view.setPanelPlacement(Eigen::Matrix4d::Identity());
        QVERIFY(inBox(scene.bounds(), Vec3(0, 0, 2000)));
    }

    void pickCentreOfThePlateFromTheTop() {
        Viewport view;
        prepare(view, m_plate);
        view.viewTop();
        view.fitToPanel();
        const auto hit = view.pickPanel(QPoint(kWidth / 2, kHeight / 2));
        QVERIFY(hit.has_value());
        const Vec3 p = geometry::surfacePosition(*m_plate, *hit);
        // The pixel's centre is half a pixel right of and below the view axis.
        const double mmPerPx =
            2.0 * view.camera().eye().z() * std::tan(15.0 * std::numbers::pi / 180) / kHeight;
        QCOMPARE_LE(std::abs(p.x() - 0.5 * mmPerPx), 1e-6);
        QCOMPARE_LE(std::abs(p.y() + 0.5 * mmPerPx), 1e-6);
        QCOMPARE_LE(std::abs(p.z()), 1e-9);
        // 200 px to the right: 200 pixel widths along +X.
        const auto right = view.pickPanel(QPoint(kWidth / 2 + 200, kHeight / 2));
        QVERIFY(right.has_value());
        QCOMPARE_LE(std::abs(geometry::surfacePosition(*m_plate, *right).x() - 200.5 * mmPerPx),
                    1e-6);
        // The corner of the view is beside the plate.
        QVERIFY(!view.pickPanel(QPoint(2, 2)).has_value());
    }

    void pickTheHemispherePoleFromTheTop() {
        Viewport view;
        const auto hemisphere = test::makePanel("hemisphere");
        prepare(view, hemisphere);
        view.viewTop();
        const Vec3 c = hemisphere->bounds().center();
        const auto hit = view.pickPanel(QPoint(kWidth / 2, kHeight / 2));
        QVERIFY(hit.has_value());
        const Vec3 p = geometry::surfacePosition(*hemisphere, *hit);
        QCOMPARE_LE(std::abs(p.z() - hemisphere->bounds().max.z()), 0.5);
        QCOMPARE_LE(Vec2(p.x() - c.x(), p.y() - c.y()).norm(), 2.0);
    }

    void rightClickPicksTheStartPoint() {
        Viewport view;
        prepare(view, m_plate);
        view.viewTop();
        QSignalSpy picked(&view, &Viewport::startPointPicked);
        const QPoint centre(kWidth / 2, kHeight / 2);
        QTest::mouseClick(&view, Qt::RightButton, {}, centre);
        QCOMPARE(picked.count(), 1);
        const auto point = picked.at(0).at(0).value<geometry::SurfacePoint>();
        QVERIFY(point.valid());
        QCOMPARE_LE(geometry::surfacePosition(*m_plate, point).norm(), 2.0);
        // Off the panel: nothing.
        QTest::mouseClick(&view, Qt::RightButton, {}, QPoint(2, 2));
        QCOMPARE(picked.count(), 1);
        // A right drag is not a click.
        sendMouse(&view, QEvent::MouseButtonPress, centre, Qt::RightButton, Qt::RightButton);
        sendMouse(&view, QEvent::MouseMove, centre + QPoint(30, 0), Qt::NoButton, Qt::RightButton);
        sendMouse(&view, QEvent::MouseButtonRelease, centre + QPoint(30, 0), Qt::RightButton,
                  Qt::NoButton);
        QCOMPARE(picked.count(), 1);
    }

    void wheelWithRightButtonRotatesInsteadOfZooming() {
        Viewport view;
        prepare(view, m_plate);
        view.viewTop();
        QSignalSpy rotated(&view, &Viewport::startDirectionRotated);
        QSignalSpy picked(&view, &Viewport::startPointPicked);
        const QPoint centre(kWidth / 2, kHeight / 2);
        const double distance = view.camera().distance();
        sendMouse(&view, QEvent::MouseButtonPress, centre, Qt::RightButton, Qt::RightButton);
        sendWheel(&view, centre, 2 * 120, Qt::RightButton);
        sendWheel(&view, centre, 60, Qt::RightButton); // half a notch: nothing yet
        sendWheel(&view, centre, -180, Qt::RightButton);
        sendMouse(&view, QEvent::MouseButtonRelease, centre, Qt::RightButton, Qt::NoButton);
        QCOMPARE(rotated.count(), 2);
        QCOMPARE(rotated.at(0).at(0).toDouble(), 2 * kRotationStepDeg);
        QCOMPARE(rotated.at(1).at(0).toDouble(), -kRotationStepDeg);
        QCOMPARE(view.camera().distance(), distance); // no zoom
        QCOMPARE(picked.count(), 0);                  // rotating is not picking
    }

    void wheelZoomsAtTheCursor() {
        Viewport view;
        prepare(view, m_cylinder);
        const QPoint cursor(kWidth / 2 + 150, kHeight / 2 - 60);
        const auto before = view.pickPanel(cursor);
        QVERIFY(before.has_value());
        const Vec3 anchor = geometry::surfacePosition(*m_cylinder, *before);
        const double distance = view.camera().distance();
        sendWheel(&view, cursor, 120, Qt::NoButton);
        QVERIFY(view.camera().distance() < 0.9 * distance);
        const auto projected = view.projectToWidget(anchor);
        QVERIFY(projected.has_value());
        QCOMPARE_LE(
            std::hypot(projected->x() - (cursor.x() + 0.5), projected->y() - (cursor.y() + 0.5)),
            1e-6);
    }

    void leftDragOrbitsAndLeftClickSelectsACamera() {
        Viewport view;
        prepare(view, m_plate);
        view.viewIso();
        const SetView preview = test::gridSet(*m_plate, m_camera, 0, 0, 3, 3);
        view.setPreview(preview);
        const QUuid saved = QUuid::createUuid();
        view.setSavedSet(saved, test::gridSet(*m_plate, m_camera, 0, 250, 2, 1));
        QSignalSpy clicked(&view, &Viewport::viewpointClicked);

        // Click on the glyph of preview viewpoint 4 (half-way down its axis).
        const ViewpointView& vp = preview.viewpoints[4];
        const Vec3 onAxis = vp.pose.position + 0.15 * m_camera.standoffMm * vp.pose.axis;
        const QPointF at = *view.projectToWidget(onAxis);
        QTest::mouseClick(&view, Qt::LeftButton, {}, at.toPoint());
        QCOMPARE(clicked.count(), 1);
        const auto ref = clicked.at(0).at(0).value<ViewpointRef>();
        QVERIFY(ref.isPreview());
        QCOMPARE(ref.index, 4);
        // The saved set's glyph.
        const ViewpointView& sv = view.scene().set({saved, 1})->data().viewpoints[1];
        QTest::mouseClick(&view, Qt::LeftButton, {},
                          view.projectToWidget(sv.pose.position)->toPoint());
        QCOMPARE(clicked.count(), 2);
        QCOMPARE(clicked.at(1).at(0).value<ViewpointRef>(), (ViewpointRef{saved, 1}));
        // Hidden cameras cannot be clicked.
        view.setCamerasVisible(false);
        QTest::mouseClick(&view, Qt::LeftButton, {}, at.toPoint());
        QCOMPARE(clicked.count(), 2);
        view.setCamerasVisible(true);
        view.setSavedSetVisible(saved, false);
        QVERIFY(!view.pickViewpoint(view.projectToWidget(sv.pose.position)->toPoint()) ||
                view.pickViewpoint(view.projectToWidget(sv.pose.position)->toPoint())->isPreview());

        // A drag orbits and does not click.
        const Vec3 eye = view.camera().eye();
        const double distance = view.camera().distance();
        const QPoint start(100, 100);
        sendMouse(&view, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
        for (int k = 1; k <= 5; ++k)
            sendMouse(&view, QEvent::MouseMove, start + QPoint(20 * k, 0), Qt::NoButton,
                      Qt::LeftButton);
        sendMouse(&view, QEvent::MouseButtonRelease, start + QPoint(100, 0), Qt::LeftButton,
                  Qt::NoButton);
        QCOMPARE(clicked.count(), 2);
        QVERIFY((view.camera().eye() - eye).norm() > 10.0);
        QCOMPARE_LE(std::abs(view.camera().distance() - distance), 1e-6);
        // Shift + drag pans: the target moves, the direction does not.
        const Vec3 forward = view.camera().forward();
        const Vec3 target = view.camera().target();
        sendMouse(&view, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton,
                  Qt::ShiftModifier);
        sendMouse(&view, QEvent::MouseMove, start + QPoint(0, 80), Qt::NoButton, Qt::LeftButton,
                  Qt::ShiftModifier);
        sendMouse(&view, QEvent::MouseButtonRelease, start + QPoint(0, 80), Qt::LeftButton,
                  Qt::NoButton, Qt::ShiftModifier);
        QCOMPARE_LE((view.camera().forward() - forward).norm(), 1e-12);
        QVERIFY((view.camera().target() - target).norm() > 10.0);
    }

    void highlightFollowsItsSet() {
        Viewport view;
        prepare(view, m_plate);
        const QUuid id = QUuid::createUuid();
        view.setSavedSet(id, test::gridSet(*m_plate, m_camera, 0, 0, 3, 2));
        view.setHighlightedViewpoint(ViewpointRef{id, 5});
        QVERIFY(view.scene().highlightObject().isShown());
        QCOMPARE(view.highlightedViewpoint(), (std::optional<ViewpointRef>{ViewpointRef{id, 5}}));
        view.setSavedSetVisible(id, false);
        QVERIFY(!view.scene().highlightObject().isShown());
        view.setSavedSetVisible(id, true);
        QVERIFY(view.scene().highlightObject().isShown());
        view.setHighlightedViewpoint(ViewpointRef{id, 6}); // out of range
        QVERIFY(!view.scene().highlightObject().isShown());
        view.setHighlightedViewpoint(ViewpointRef{id, 0});
        view.removeSavedSet(id);
        QVERIFY(!view.scene().highlightObject().isShown());
        view.setHighlightedViewpoint(std::nullopt);
        QVERIFY(!view.scene().highlightObject().isShown());
    }

    void cursorOnPanel() {
        Viewport view;
        prepare(view, m_plate);
        view.viewTop();
        QSignalSpy cursor(&view, &Viewport::cursorOnPanel);
        sendMouse(&view, QEvent::MouseMove, QPoint(kWidth / 2, kHeight / 2), Qt::NoButton,
                  Qt::NoButton);
        QCOMPARE(cursor.count(), 1);
        const auto p = cursor.at(0).at(0).value<std::optional<Vec3>>();
        QVERIFY(p.has_value());
        QCOMPARE_LE(p->norm(), 2.0);
        sendMouse(&view, QEvent::MouseMove, QPoint(2, 2), Qt::NoButton, Qt::NoButton);
        QCOMPARE(cursor.count(), 2);
        QVERIFY(!cursor.at(1).at(0).value<std::optional<Vec3>>().has_value());
        sendMouse(&view, QEvent::MouseMove, QPoint(3, 3), Qt::NoButton, Qt::NoButton);
        QCOMPARE(cursor.count(), 2); // still off the panel: not repeated
    }

    void fitFramesCamerasAndPathToo() {
        // Issue 14: Fit to Panel cut off cameras standing outside the panel's box.
        Viewport view;
        prepare(view, m_plate);
        SetView set = test::gridSet(*m_plate, m_camera, 0, 0, 3, 3);
        for (ViewpointView& vp : set.viewpoints)
            vp.pose.position.x() += 900.0; // cameras far beside the plate
        const QUuid id = QUuid::createUuid();
        view.setSavedSet(id, set);
        view.setTravelPath({Vec3(-1200, 0, 400), Vec3(0, 0, 400)});
        view.fitToPanel();
        std::vector<Vec3> points{Vec3(-1200, 0, 400)};
        for (const ViewpointView& vp : set.viewpoints)
            points.push_back(vp.pose.position);
        for (const Vec3& p : points) {
            const auto at = view.projectToWidget(p);
            QVERIFY(at.has_value());
            QVERIFY2(at->x() >= 0 && at->x() <= kWidth && at->y() >= 0 && at->y() <= kHeight,
                     qPrintable(QString("%1, %2").arg(at->x()).arg(at->y())));
        }
        const geometry::Aabb fit = view.scene().fitBounds();
        QVERIFY(fit.max.x() >= 900.0 && fit.min.x() <= -1200.0);
        view.setSavedSetVisible(id, false); // hidden sets are not framed
        QVERIFY(view.scene().fitBounds().max.x() < fit.max.x());

        // X-ray is a view toggle that reaches every set, also one added later.
        view.setXray(true);
        QVERIFY(view.scene().set({id, 0})->isXray());
        const QUuid later = QUuid::createUuid();
        view.setSavedSet(later, set);
        QVERIFY(view.scene().set({later, 0})->isXray());
        view.setXray(false);
        QVERIFY(!view.scene().set({later, 0})->isXray());
    }

    void standardViewsKeepThePanelInView() {
        Viewport view;
        prepare(view, m_cylinder);
        for (auto viewFn :
             {&Viewport::viewFront, &Viewport::viewTop, &Viewport::viewSide, &Viewport::viewIso}) {
            (view.*viewFn)();
            const geometry::Aabb box = m_cylinder->bounds();
            for (int k = 0; k < 8; ++k) {
                const Vec3 corner((k & 1) ? box.max.x() : box.min.x(),
                                  (k & 2) ? box.max.y() : box.min.y(),
                                  (k & 4) ? box.max.z() : box.min.z());
                const auto p = view.projectToWidget(corner);
                QVERIFY(p.has_value());
                QVERIFY(p->x() >= 0 && p->x() <= kWidth && p->y() >= 0 && p->y() <= kHeight);
            }
        }
    }
};

QTEST_MAIN(TestViewport)
#include "test_viewport.moc"
