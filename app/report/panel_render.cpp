#include "report/panel_render.h"

#include "geometry/panel_mesh.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace geocover::report {
namespace {

using planning::HeatClass;

bool outlined(HeatClass c) {
    return c == HeatClass::Uncovered || c == HeatClass::Uncoverable;
}

QColor heatColour(HeatClass c) {
    const auto rgb = planning::heatmapColour(c);
    return QColor(rgb[0], rgb[1], rgb[2]);
}

// Pixel positions through a ViewFrame, precomputed for the triangle loops.
class Projection {
public:
    explicit Projection(const ViewFrame& frame)
        : m_frame(frame) {}
    QPointF operator()(const geometry::Vec3& p) const { return m_frame.pixel(p); }
    double depth(const geometry::Vec3& p) const { return p.dot(m_frame.towardsViewer); }
    const geometry::Vec3& towardsViewer() const { return m_frame.towardsViewer; }

private:
    const ViewFrame& m_frame;
};

QColor shade(QColor c, const geometry::Vec3& normal, const geometry::Vec3& towardsViewer) {
    const double light = 0.45 + 0.55 * std::abs(normal.dot(towardsViewer));
    return QColor::fromRgbF(static_cast<float>(c.redF() * light),
                            static_cast<float>(c.greenF() * light),
                            static_cast<float>(c.blueF() * light));
}

// Calls edge(a, b) for each edge of face f that separates an uncovered or uncoverable patch
// from anything else.
template <class Edge>
void forOutlineEdges(const geometry::PanelMesh& mesh, const std::vector<HeatClass>& heat,
                     std::int32_t f, Edge&& edge) {
    if (!outlined(heat[static_cast<std::size_t>(f)]))
        return;
    const geometry::Triangle& t = mesh.triangle(f);
    for (int k = 0; k < 3; ++k) {
        const std::int32_t twin = mesh.topology().twin(3 * f + k);
        const std::int32_t other = twin < 0 ? -1 : geometry::MeshTopology::face(twin);
        if (other >= 0 &&
            heat[static_cast<std::size_t>(other)] == heat[static_cast<std::size_t>(f)])
            continue;
        edge(mesh.position(t[static_cast<std::size_t>(k)]),
             mesh.position(t[static_cast<std::size_t>((k + 1) % 3)]));
    }
}

void drawMark(QPainter& painter, const QPointF& at, const QString& label, double size) {
    QFont font = painter.font();
    font.setPixelSize(static_cast<int>(size));
    font.setBold(true);
    painter.setFont(font);
    const QRectF box = QFontMetricsF(font).boundingRect(label).adjusted(-5, -2, 5, 2);
    const QRectF placed = box.translated(at - box.center());
    painter.setPen(QPen(Qt::black, 2));
    painter.setBrush(Qt::white);
    painter.drawRoundedRect(placed, 4, 4);
    painter.drawText(placed, Qt::AlignCenter, label);
}

} // namespace

QPointF ViewFrame::pixel(const geometry::Vec3& p) const {
    const geometry::Vec3 d = p - centre;
    return {0.5 * size.width() + d.dot(right) * pixelsPerMm,
            0.5 * size.height() - d.dot(up) * pixelsPerMm};
}

ViewFrame frameView(const geometry::PanelMesh& mesh, const PanelView& view) {
    ViewFrame f;
    f.size = view.size;
    f.towardsViewer = view.towardsViewer.normalized();
    const geometry::Vec3& w = f.towardsViewer;
    geometry::Vec3 up = view.up - view.up.dot(w) * w;
    if (up.norm() < 1e-9) // looking along `up`: any perpendicular will do
        up = w.unitOrthogonal();
    f.up = up.normalized();
    f.right = f.up.cross(w);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
    for (const geometry::Vec3& p : mesh.mesh().positions) {
        x0 = std::min(x0, p.dot(f.right)), x1 = std::max(x1, p.dot(f.right));
        y0 = std::min(y0, p.dot(f.up)), y1 = std::max(y1, p.dot(f.up));
        z0 = std::min(z0, p.dot(w)), z1 = std::max(z1, p.dot(w));
    }
    const double margin = 0.04 * std::max(view.size.width(), view.size.height());
    f.pixelsPerMm = std::min((view.size.width() - 2 * margin) / std::max(x1 - x0, 1e-9),
                             (view.size.height() - 2 * margin) / std::max(y1 - y0, 1e-9));
    f.centre = 0.5 * (x0 + x1) * f.right + 0.5 * (y0 + y1) * f.up + 0.5 * (z0 + z1) * w;
    f.nearest = z1, f.farthest = z0;
    return f;
}

PanelPicture panelPicture(std::shared_ptr<const geometry::PanelMesh> mesh,
                          const std::vector<HeatClass>& heat, const PanelView& view) {
    PanelPicture picture;
    picture.frame = frameView(*mesh, view);
    picture.faceColours.reserve(heat.size());
    for (const HeatClass c : heat)
        picture.faceColours.push_back(planning::heatmapColour(c));
    for (std::size_t f = 0; f < mesh->faceCount(); ++f)
        forOutlineEdges(*mesh, heat, static_cast<std::int32_t>(f),
                        [&](const geometry::Vec3& a, const geometry::Vec3& b) {
                            picture.outline.emplace_back(a, b);
                        });
    picture.mesh = std::move(mesh);
    return picture;
}

void drawMarks(QImage& image, const geometry::PanelMesh& mesh, const std::vector<RegionMark>& marks,
               const ViewFrame& frame, double side) {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    for (const RegionMark& mark : marks) {
        if (mark.seedFace < 0 || static_cast<std::size_t>(mark.seedFace) >= mesh.faceCount())
            continue;
        if (side * mesh.faceNormal(mark.seedFace).dot(frame.towardsViewer) <= 0.0)
            continue; // the region faces away in this view
        const geometry::Triangle& t = mesh.triangle(mark.seedFace);
        const geometry::Vec3 centre =
            (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
        drawMark(painter, frame.pixel(centre), mark.label, frame.size.height() / 40.0);
    }
}

geometry::Vec3 meanZoneNormal(const geometry::PanelMesh& mesh, const std::vector<HeatClass>& heat,
                              double side) {
    geometry::Vec3 sum = geometry::Vec3::Zero();
    for (std::size_t f = 0; f < mesh.faceCount(); ++f)
        if (heat[f] != HeatClass::OutsideZone)
            sum += mesh.faceArea(static_cast<std::int32_t>(f)) *
                   mesh.faceNormal(static_cast<std::int32_t>(f));
    sum *= side;
    return sum.norm() > 1e-12 ? geometry::Vec3(sum.normalized()) : geometry::Vec3::UnitZ();
}

QImage renderPanel(const geometry::PanelMesh& mesh, const std::vector<HeatClass>& heat,
                   const std::vector<RegionMark>& marks, const PanelView& view, double side) {
    QImage image(view.size, QImage::Format_RGB32);
    image.fill(Qt::white);
    const ViewFrame frame = frameView(mesh, view);
    const Projection project(frame);
    std::vector<std::int32_t> order(mesh.faceCount());
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> depth(mesh.faceCount());
    for (std::int32_t f : order) {
        const geometry::Triangle& t = mesh.triangle(f);
        depth[static_cast<std::size_t>(f)] =
            project.depth((mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0);
    }
    // Farthest first; ties by face index so the picture is the same on every run.
    std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
        return depth[static_cast<std::size_t>(a)] < depth[static_cast<std::size_t>(b)];
    });
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, false); // no seams between triangles
    const QPen outline(Qt::black, std::max(2.0, view.size.width() / 600.0));
    for (std::int32_t f : order) {
        QColor colour = heatColour(heat[static_cast<std::size_t>(f)]);
        if (view.shaded)
            colour = shade(colour, mesh.faceNormal(f), project.towardsViewer());
        const geometry::Triangle& t = mesh.triangle(f);
        const QPointF corners[3] = {project(mesh.position(t[0])), project(mesh.position(t[1])),
                                    project(mesh.position(t[2]))};
        painter.setPen(QPen(colour, 1.0));
        painter.setBrush(colour);
        painter.drawPolygon(corners, 3);
        painter.setPen(outline);
        forOutlineEdges(mesh, heat, f, [&](const geometry::Vec3& a, const geometry::Vec3& b) {
            painter.drawLine(project(a), project(b));
        });
    }
    painter.end();
    drawMarks(image, mesh, marks, frame, side);
    return image;
}

} // namespace geocover::report
