// Real pixels: the viewport rendered by Qt 3D (OpenGL renderer, Mesa llvmpipe under Xvfb) and
// captured with QRenderCapture. Checks colours in regions found through the viewport's own
// projection, so it also proves that what is drawn is where picking thinks it is.
// Registered with ctest as `xvfb-run -a -s '-screen 0 1600x1000x24' test_viewport_render`;
// exits with 77 (skipped) when there is no X server with OpenGL.

#include "pixel_colours.h"
#include "planning/coverage.h"
#include "render_test_main.h"
#include "viewport/background_object.h"
#include "viewport/grid_object.h"
#include "viewport/scene.h"
#include "viewport/view_camera.h"
#include "viewport/viewport.h"
#include "viewport/widget_grab.h"
#include "viewport_fixtures.h"

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QTest>
#include <QVBoxLayout>
#include <algorithm>
#include <cstdio>
#include <functional>

using namespace geocover;
using namespace geocover::viewport;
using namespace geocover::viewport::test;

namespace {

constexpr int kWidth = 1200;
constexpr int kHeight = 800;

QString outputPath(const QString& name) {
    return QDir(QStringLiteral(GEOCOVER_RENDER_OUTPUT_DIR)).filePath(name);
}

} // namespace

class TestViewportRender : public QObject {
    Q_OBJECT
private:
    std::shared_ptr<const geometry::PanelMesh> m_panel = test::makePanel("cylinder-cutouts");
    planning::CameraModel m_camera;
    SetView m_preview;

    /// The panel, a preview, a saved set and a start frame, in the iso view.
    void populate(Viewport& view) {
        view.resize(kWidth, kHeight);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QVERIFY(view.hasRendering());
        view.setPanel(m_panel);
        m_preview = test::gridSet(*m_panel, m_camera, -330, -250, 4, 4);
        QVERIFY(m_preview.viewpoints.size() >= 12);
        view.setPreview(m_preview);
        view.setSavedSet(QUuid::createUuid(), test::gridSet(*m_panel, m_camera, 380, 280, 3, 3));
        const std::vector<planning::Node> start =
            test::gridNodes(*m_panel, m_camera, 200, -380, 1, 1);
        QCOMPARE(start.size(), std::size_t(1));
        view.setStartFrame(makeStartFrameView(*m_panel, start[0].surfacePoint, start[0].normal,
                                              start[0].tangent, 250.0));
        view.viewIso();
    }

    QImage render(Viewport& view, const QString& name) {
        const QImage image = view.renderToImage();
        if (!image.isNull())
            image.save(outputPath(name));
        return image;
    }

    /// A widget pixel where the panel is seen with no overlay: the top of the panel away from
    /// the sets (pickPanel proves it is not hidden).
    QPointF plainPanelPixel(const Viewport& view) {
        const Vec3 top =
            m_panel->rayCaster().intersect(Vec3(0, 450, 2000), Vec3(0, 0, -1)).value().point;
        const QPointF p = *view.projectToWidget(top);
        const auto hit = view.pickPanel(p.toPoint());
        return hit && (geometry::surfacePosition(*m_panel, *hit) - top).norm() < 20.0
                   ? p
                   : QPointF(-1, -1);
    }

private slots:
    void panelGridAndPreview() {
        Viewport view;
        populate(view);
        const QImage image = render(view, QStringLiteral("viewport-render.png"));
        QVERIFY2(!image.isNull(), "no frame captured");
        QCOMPARE(image.size(), QSize(kWidth, kHeight) * view.devicePixelRatio());

        // Not a black or uniform frame.
        const std::size_t dark = count(image, [](const Colour& c) { return c.max() < 0.03; });
        QVERIFY(dark < std::size_t(image.width() * image.height() / 20));
        // The background gradient at the top.
        const Colour corner = at(image, 4, 2);
        const Rgb top = BackgroundObject::topColour();
        QCOMPARE_LE(std::abs(corner.r - top.r) + std::abs(corner.g - top.g) +
                        std::abs(corner.b - top.b),
                    0.1);

        // The panel's shaded grey.
        const QPointF panelPixel = plainPanelPixel(view);
        QVERIFY2(panelPixel.x() >= 0, "no unobstructed panel pixel");
        QVERIFY2(near(image, panelPixel, 1, isNeutralGrey), "the panel is not shaded grey");

        // The blue floor with white lines: a cell centre and a major line, off the panel.
        const double z = view.scene().gridObject().floorZ();
        const QPointF cell = *view.projectToWidget(Vec3(-850, -850, z));
        QVERIFY(!view.pickPanel(cell.toPoint()));
        QVERIFY2(isBlue(at(image, int(cell.x()), int(cell.y()))), "the floor is not blue");
        const QPointF line = *view.projectToWidget(Vec3(-500, -850, z));
        QVERIFY2(near(image, line, 2, isWhitish), "no white grid line");

        // The preview: cyan footprints and green cameras; the saved set's yellow cameras; the
        // red start-direction geodesic.
        QVERIFY(count(image, isCyan) > 500);
        QVERIFY(count(image, isGreen) > 300);
        QVERIFY(count(image, isYellow) > 300);
        QVERIFY(count(image, isRed) > 50);
        // Drawn where the camera model projects them: each preview node's cross is cyan.
        int found = 0;
        for (const ViewpointView& vp : m_preview.viewpoints)
            found += near(image, *view.projectToWidget(vp.node), 2, isCyan) ? 1 : 0;
        QVERIFY(found >= int(m_preview.viewpoints.size()) - 1);
        // And the glyph apex of each preview camera is green.
        found = 0;
        for (const ViewpointView& vp : m_preview.viewpoints)
            found += near(image, *view.projectToWidget(vp.pose.position), 2, isGreen) ? 1 : 0;
        QVERIFY(found >= int(m_preview.viewpoints.size()) - 1);
    }

    void gridToggleAndUnderside() {
        Viewport view;
        populate(view);
        view.setGridVisible(false);
        const QImage noGrid = render(view, QStringLiteral("viewport-render-nogrid.png"));
        QVERIFY(!noGrid.isNull());
        const QPointF cell =
            *view.projectToWidget(Vec3(-850, -850, view.scene().gridObject().floorZ()));
        QVERIFY2(!isBlue(at(noGrid, int(cell.x()), int(cell.y()))), "the hidden floor is drawn");

        // From below the floor: the floor hides nothing, and the open panel's underside is
        // drawn (no culling), lit and tinted warm as the side that is not inspected.
        view.setGridVisible(true);
        view.setStartFrame(std::nullopt);
        view.clearPreview();
        const Vec3 target =
            m_panel->rayCaster().intersect(Vec3(250, -300, 2000), Vec3(0, 0, -1)).value().point;
        view.lookAt(target + Vec3(300, -1500, -1500), target, Vec3::UnitZ());
        const QImage below = render(view, QStringLiteral("viewport-render-below.png"));
        QVERIFY(!below.isNull());
        const QPoint centre(kWidth / 2, kHeight / 2);
        QVERIFY(view.pickPanel(centre));
        QVERIFY(!view.scene().gridObject().isVisible()); // the grid is not drawn from below
        const Colour underside = at(below, centre.x(), centre.y());
        QVERIFY2(!isBlue(underside), "the floor hides the panel from below");
        QVERIFY2(underside.max() > 0.2, "the underside is black");
        QVERIFY2(underside.r > underside.b + 0.02, "the underside is not tinted warm");
    }

    void heatMapColoursThePanel() {
        Viewport view;
        populate(view);
        // Left half red, right half green, by face centroid.
        std::vector<std::array<std::uint8_t, 3>> colours;
        for (std::size_t f = 0; f < m_panel->faceCount(); ++f) {
            const auto& t = m_panel->triangle(std::int32_t(f));
            const double x = m_panel->position(t[0]).x() + m_panel->position(t[1]).x() +
                             m_panel->position(t[2]).x();
            colours.push_back(x < 0 ? std::array<std::uint8_t, 3>{230, 30, 30}
                                    : std::array<std::uint8_t, 3>{30, 200, 40});
        }
        view.setFaceColours(colours);
        const QImage image = render(view, QStringLiteral("viewport-render-heatmap.png"));
        QVERIFY(!image.isNull());
        auto pixelOf = [&](double x, double y) {
            const Vec3 p =
                m_panel->rayCaster().intersect(Vec3(x, y, 2000), Vec3(0, 0, -1)).value().point;
            return view.projectToWidget(p)->toPoint();
        };
        const QPoint left = pixelOf(-450, 500), right = pixelOf(450, -500);
        const Colour l = at(image, left.x(), left.y()), r = at(image, right.x(), right.y());
        QVERIFY2(l.r > l.g + 0.3 && l.r > l.b + 0.3, "the left half is not red");
        QVERIFY2(r.g > r.r + 0.3 && r.g > r.b + 0.3, "the right half is not green");
        view.setHeatMapVisible(false);
        const QImage plain = view.renderToImage();
        QVERIFY(isNeutralGrey(at(plain, left.x(), left.y())));
    }

    void coarseTrianglesShowTheirSamples() {
        // Issue 14: a plate of two long triangles seen by one camera near its middle. Coloured
        // by triangle, each would be one colour; by sample, the footprint is green inside the
        // same triangle whose far corner stays red (uncovered).
        geometry::TriangleMesh mesh;
        mesh.positions = {{-1000, -600, 0}, {1000, -600, 0}, {1000, 600, 0}, {-1000, 600, 0}};
        mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
        geometry::cleanupMesh(mesh);
        const auto plate = std::make_shared<const geometry::PanelMesh>(std::move(mesh));
        const Vec3 centre(-300, 150, 0); // in the second triangle
        const std::vector<planning::ViewpointPose> poses{planning::viewpointAt(
            centre, Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY(), m_camera.standoffMm)};
        const planning::CoverageResult coverage =
            planning::evaluateCoverage(*plate, poses, m_camera);
        QCOMPARE(coverage.sampleHeat.size(), std::size_t(2));
        Viewport view;
        view.resize(kWidth, kHeight);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setPanel(plate);
        HeatMapView heat = makeHeatMapView(coverage);
        view.setFaceColours(heat.colours, std::move(heat.detail));
        view.viewTop();
        const QImage image = render(view, QStringLiteral("viewport-render-coarse-heatmap.png"));
        QVERIFY(!image.isNull());
        const QPoint seen = view.projectToWidget(centre)->toPoint();
        const QPoint farCorner = view.projectToWidget(Vec3(-900, 500, 0))->toPoint();
        const Colour s = at(image, seen.x(), seen.y()), f = at(image, farCorner.x(), farCorner.y());
        QVERIFY2(s.g > s.r + 0.2 && s.g > s.b + 0.2, "the footprint is not green");
        QVERIFY2(f.r > f.g + 0.3 && f.r > f.b + 0.3,
                 "the unseen corner of the same face is not red");
    }

    void travelPathAndHighlightFromTheTop() {
        Viewport view;
        view.resize(kWidth, kHeight);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const auto plate = test::makePanel("flat-plate");
        view.setPanel(plate);
        const QUuid id = QUuid::createUuid();
        const SetView set = test::gridSet(*plate, m_camera, 0, 0, 5, 5);
        view.setSavedSet(id, set);
        view.setHighlightedViewpoint(ViewpointRef{id, 12});
        view.setCamerasVisible(false);
        view.viewTop();
        const QImage highlighted = view.renderToImage();
        QVERIFY(!highlighted.isNull());
        QVERIFY(count(highlighted, isMagenta) > 100);
        // The highlighted footprint is drawn magenta where the camera model puts it.
        int onOutline = 0;
        for (const Vec3& p : set.viewpoints[12].footprint)
            onOutline += near(highlighted, *view.projectToWidget(p), 2, isMagenta) ? 1 : 0;
        QCOMPARE(onOutline, int(set.viewpoints[12].footprint.size()));

        std::vector<Vec3> path;
        for (const ViewpointView& vp : set.viewpoints)
            path.push_back(vp.node);
        view.setTravelPath(path);
        const QImage image = render(view, QStringLiteral("viewport-render-travel.png"));
        QVERIFY(!image.isNull());
        QVERIFY(count(image, isOrange) > 300);
        // Each leg has an arrow head at its middle: orange beside the line, 5 mm off it, where
        // the 2.5-pixel line alone (about 1.2 mm a pixel here) would not reach.
        int heads = 0;
        for (std::size_t k = 1; k < path.size(); ++k) {
            const Vec3 side = (path[k] - path[k - 1]).cross(Vec3::UnitZ()).normalized();
            const Vec3 besideMiddle = 0.5 * (path[k] + path[k - 1]) + 5.0 * side;
            heads += isShadedOrange(at(image, int(view.projectToWidget(besideMiddle)->x()),
                                       int(view.projectToWidget(besideMiddle)->y())))
                         ? 1
                         : 0;
        }
        QCOMPARE(heads, int(path.size() - 1));
        // Hidden cameras: no yellow frusta, but the yellow-grey footprints stay.
        QVERIFY(count(image, isYellow) < 50);
    }

    void xrayShowsCamerasUnderThePanel() {
        // Issue 14: cameras on the far side of a panel are hidden by it; X-ray draws them
        // through. Seen from below, the saved set's cameras stand behind the plate.
        Viewport view;
        view.resize(kWidth, kHeight);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const auto plate = test::makePanel("flat-plate");
        view.setPanel(plate);
        view.setSavedSet(QUuid::createUuid(), test::gridSet(*plate, m_camera, 0, 0, 3, 3));
        view.setFootprintsVisible(false);
        view.lookAt(Vec3(0, -200, -2500), Vec3(0, 0, 0), Vec3(0, 1, 0));
        const QImage hidden = render(view, QStringLiteral("viewport-render-xray-off.png"));
        QVERIFY(!hidden.isNull());
        QVERIFY2(count(hidden, isNeutralGrey) > 20000, "the plate is not in view");
        const std::size_t before = count(hidden, isYellow);
        view.setXray(true);
        QVERIFY(view.scene().savedSetCount() == 1);
        const QImage xray = render(view, QStringLiteral("viewport-render-xray-on.png"));
        QVERIFY(!xray.isNull());
        const std::size_t after = count(xray, isYellow);
        std::fprintf(stderr, "yellow pixels: %zu hidden, %zu with X-ray\n", before, after);
        QVERIFY2(before < 50, "cameras behind the plate are drawn without X-ray");
        QVERIFY2(after > 300, "X-ray does not show the cameras behind the plate");
    }

    void hiddenViewportHasNoFrame() {
        // Built and destroyed without ever being shown: no frame, no crash.
        Viewport view;
        QVERIFY(view.hasRendering());
        view.setPanel(m_panel);
        view.setPreview(test::gridSet(*m_panel, m_camera, 0, -300, 2, 2));
        QVERIFY(view.renderToImage(500).isNull());
        QVERIFY(view.pickPanel(QPoint(view.width() / 2, view.height() / 2)).has_value());
    }

    void windowGrabIncludesTheViewport() {
        // A window with a header above the viewport, grabbed as --screenshot does.
        QWidget window;
        auto* layout = new QVBoxLayout(&window);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->setSpacing(0);
        auto* header = new QLabel(QStringLiteral("header"));
        header->setFixedHeight(50);
        header->setStyleSheet(QStringLiteral("background: rgb(200, 30, 30);"));
        auto* view = new Viewport;
        layout->addWidget(header);
        layout->addWidget(view);
        window.resize(kWidth, kHeight + 50);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(view->size(), QSize(kWidth, kHeight));
        view->setPanel(m_panel);
        const QImage image = grabWithViewports(&window);
        QVERIFY(!image.isNull());
        image.save(outputPath(QStringLiteral("viewport-render-window.png")));
        const double dpr = window.devicePixelRatioF();
        const Colour top = at(image, int(600 * dpr), int(8 * dpr)); // the header, beside its text
        QVERIFY(top.r > 0.7 && top.g < 0.2);
        const QPointF cell =
            *view->projectToWidget(Vec3(-850, -850, view->scene().gridObject().floorZ()));
        const Colour floor = at(image, int(cell.x() * dpr), int((cell.y() + 50) * dpr));
        QVERIFY2(isBlue(floor), "the viewport's frame is missing from the window grab");
    }
};

int main(int argc, char** argv) {
    return geocover::viewport::test::renderTestMain<TestViewportRender>(argc, argv);
}

#include "test_viewport_render.moc"
