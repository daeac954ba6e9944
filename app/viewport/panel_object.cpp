#include "viewport/panel_object.h"

#include "geometry/panel_mesh.h"
#include "planning/coverage.h"
#include "viewport/materials.h"

#include <cmath>
#include <numbers>

namespace geocover::viewport {

namespace {

/// Normals are averaged across edges folding less than this; sharper edges stay crisp (the rim
/// of a panel exported as a thin solid).
constexpr double kCreaseAngleDeg = 30.0;
const Rgb kFeatureColour{0.10f, 0.11f, 0.13f};

/// The normal of face f's corner at vertex v: the area-weighted mean of the normals of the faces
/// around v that lie within the crease angle of f.
Vec3 cornerNormal(const geometry::PanelMesh& mesh, std::int32_t f, std::int32_t v,
                  double cosCrease) {
    const Vec3& nf = mesh.faceNormal(f);
    Vec3 sum = Vec3::Zero();
    for (std::int32_t g : mesh.topology().vertexFaces(v)) {
        const Vec3& ng = mesh.faceNormal(g);
        if (ng.dot(nf) >= cosCrease)
            sum += mesh.faceArea(g) * ng;
    }
    return sum.norm() > 0 ? Vec3(sum.normalized()) : nf;
}

TriangleBatch surfaceBatch(const geometry::PanelMesh& mesh) {
    const double cosCrease = std::cos(kCreaseAngleDeg * std::numbers::pi / 180.0);
    const Rgb colour = PanelObject::surfaceColour();
    TriangleBatch batch;
    batch.reserve(3 * mesh.faceCount());
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto face = static_cast<std::int32_t>(f);
        for (std::int32_t v : mesh.triangle(face))
            batch.addVertex(mesh.position(v), cornerNormal(mesh, face, v, cosCrease), colour);
    }
    return batch;
}

/// Boundary, non-manifold and sharp edges: the lines a CAD view draws to show the part's shape.
LineBatch featureBatch(const geometry::PanelMesh& mesh) {
    const double sharp = kCreaseAngleDeg * std::numbers::pi / 180.0;
    const geometry::MeshTopology& topology = mesh.topology();
    LineBatch lines;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const geometry::Triangle& t = mesh.triangle(static_cast<std::int32_t>(f));
        for (int k = 0; k < 3; ++k) {
            const auto h = static_cast<std::int32_t>(3 * f + k);
            const std::int32_t twin = topology.twin(h);
            const bool draw = twin < 0 || (h < twin && mesh.foldAngle(h) > sharp);
            if (draw)
                lines.addSegment(mesh.position(t[k]), mesh.position(t[(k + 1) % 3]),
                                 kFeatureColour);
        }
    }
    return lines;
}

} // namespace

Rgb PanelObject::surfaceColour() {
    return {0.74f, 0.76f, 0.79f};
}

PanelObject::PanelObject(Qt3DCore::QEntity* parent, const Materials& materials)
    : m_surface(parent, BatchEntity::Kind::Triangles,
                materials.surface({1.0f, {0.66f, 0.50f, 0.36f}, 0.4f, false}))
    , m_features(parent, BatchEntity::Kind::Lines, materials.lines(1.4f, 4e-4f)) {}

void PanelObject::setMesh(std::shared_ptr<const geometry::PanelMesh> mesh) {
    m_mesh = std::move(mesh);
    m_faceColours.clear();
    m_detail.clear();
    m_detailDrawn = false;
    if (!m_mesh) {
        m_surface.setTriangles({});
        m_features.setLines({});
        return;
    }
    m_surface.setTriangles(surfaceBatch(*m_mesh));
    m_features.setLines(featureBatch(*m_mesh));
}

bool PanelObject::setFaceColours(const std::vector<std::array<std::uint8_t, 3>>& colours,
                                 std::vector<FaceDetail> detail) {
    bool valid = colours.empty() || (m_mesh && colours.size() == m_mesh->faceCount());
    for (const FaceDetail& d : detail)
        valid = valid && d.k >= 1 && d.face >= 0 &&
                static_cast<std::size_t>(d.face) < colours.size() &&
                d.colours.size() == static_cast<std::size_t>(d.k) * d.k;
    m_faceColours = valid ? colours : std::vector<std::array<std::uint8_t, 3>>{};
    m_detail = valid ? std::move(detail) : std::vector<FaceDetail>{};
    applyColours();
    return valid;
}

TriangleBatch PanelObject::detailBatch() const {
    const geometry::PanelMesh& mesh = *m_mesh;
    std::vector<const FaceDetail*> detailOf(mesh.faceCount(), nullptr);
    double cells = 0.0;
    for (const FaceDetail& d : m_detail) {
        detailOf[static_cast<std::size_t>(d.face)] = &d;
        cells += double(d.k) * d.k;
    }
    // Within the budget every detailed face is cut as finely as it was sampled; beyond it, all
    // are cut coarser by the same factor, each cell coloured by the sample at its centre.
    const double scale = cells > kDetailBudget ? std::sqrt(kDetailBudget / cells) : 1.0;
    const double cosCrease = std::cos(kCreaseAngleDeg * std::numbers::pi / 180.0);
    const auto rgb = [](const std::array<std::uint8_t, 3>& c) {
        return Rgb{c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f};
    };
    TriangleBatch batch;
    batch.reserve(
        3 * (mesh.faceCount() + static_cast<std::size_t>(std::min(cells, double(kDetailBudget)))));
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto face = static_cast<std::int32_t>(f);
        const geometry::Triangle& t = mesh.triangle(face);
        std::array<Vec3, 3> n;
        for (int c = 0; c < 3; ++c)
            n[c] = cornerNormal(mesh, face, t[c], cosCrease);
        const FaceDetail* d = detailOf[f];
        if (!d) {
            for (int c = 0; c < 3; ++c)
                batch.addVertex(mesh.position(t[c]), n[c], rgb(m_faceColours[f]));
            continue;
        }
        const Vec3& a = mesh.position(t[0]);
        const Vec3 e1 = mesh.position(t[1]) - a, e2 = mesh.position(t[2]) - a;
        const auto k =
            std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil(d->k * scale)));
        for (std::int32_t i = 0; i < k * k; ++i) {
            const auto corners = planning::subTriangle(k, i);
            const double s = (corners[0][0] + corners[1][0] + corners[2][0]) / 3.0;
            const double u = (corners[0][1] + corners[1][1] + corners[2][1]) / 3.0;
            const Rgb colour =
                rgb(d->colours[static_cast<std::size_t>(planning::subTriangleAt(d->k, s, u))]);
            for (const auto& w : corners) {
                const Vec3 normal = (1.0 - w[0] - w[1]) * n[0] + w[0] * n[1] + w[1] * n[2];
                batch.addVertex(
                    a + w[0] * e1 + w[1] * e2,
                    normal.norm() > 0 ? Vec3(normal.normalized()) : mesh.faceNormal(face), colour);
            }
        }
    }
    return batch;
}

void PanelObject::setHeatMapVisible(bool visible) {
    if (visible == m_heatMapVisible)
        return;
    m_heatMapVisible = visible;
    applyColours();
}

bool PanelObject::heatMapShown() const {
    return m_heatMapVisible && !m_faceColours.empty();
}

void PanelObject::applyColours() {
    if (!m_mesh)
        return;
    if (heatMapShown() && !m_detail.empty()) {
        m_surface.setTriangles(detailBatch());
        m_detailDrawn = true;
        return;
    }
    if (m_detailDrawn) { // back to one triangle a face
        m_surface.setTriangles(surfaceBatch(*m_mesh));
        m_detailDrawn = false;
    }
    const std::size_t faces = m_mesh->faceCount();
    std::vector<float> colours;
    colours.reserve(9 * faces);
    const Rgb plain = surfaceColour();
    for (std::size_t f = 0; f < faces; ++f) {
        Rgb c = plain;
        if (heatMapShown()) {
            const auto& fc = m_faceColours[f];
            c = {fc[0] / 255.0f, fc[1] / 255.0f, fc[2] / 255.0f};
        }
        for (int k = 0; k < 3; ++k)
            colours.insert(colours.end(), {c.r, c.g, c.b});
    }
    m_surface.setColours(colours);
}

} // namespace geocover::viewport
