#include "viewport/cell_object.h"

#include "viewport/materials.h"

#include <algorithm>
#include <cmath>

namespace geocover::viewport {

namespace {

// KUKA orange: the robot reads as a robot, apart from the panel's grey and the sets' colours.
const Rgb kRobotColour{0.93f, 0.45f, 0.10f};
const Rgb kBaseColour{0.25f, 0.25f, 0.28f};
constexpr int kCylinderSegments = 24;

void addQuad(TriangleBatch& batch, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
             const Rgb& colour) {
    batch.addTriangle(a, b, c, colour);
    batch.addTriangle(a, c, d, colour);
}

void addBox(TriangleBatch& batch, const planning::RigidTransform& pose, const Vec3& size,
            const Rgb& colour) {
    const Vec3 h = 0.5 * size;
    const auto corner = [&](int sx, int sy, int sz) {
        return pose.apply(Vec3(sx * h.x(), sy * h.y(), sz * h.z()));
    };
    // Counter-clockwise seen from outside, so the flat normals point out.
    addQuad(batch, corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1), colour);
    addQuad(batch, corner(-1, 1, -1), corner(1, 1, -1), corner(1, -1, -1), corner(-1, -1, -1),
            colour);
    addQuad(batch, corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(1, -1, 1), colour);
    addQuad(batch, corner(-1, -1, 1), corner(-1, 1, 1), corner(-1, 1, -1), corner(-1, -1, -1),
            colour);
    addQuad(batch, corner(-1, 1, -1), corner(-1, 1, 1), corner(1, 1, 1), corner(1, 1, -1), colour);
    addQuad(batch, corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1),
            colour);
}

void addCylinder(TriangleBatch& batch, const planning::RigidTransform& pose, double radius,
                 double length, const Rgb& colour) {
    const Vec3 axis = pose.rotation.col(2);
    const Vec3 top = pose.apply(Vec3(0, 0, 0.5 * length));
    const Vec3 bottom = pose.apply(Vec3(0, 0, -0.5 * length));
    for (int k = 0; k < kCylinderSegments; ++k) {
        const double a0 = 2.0 * M_PI * k / kCylinderSegments;
        const double a1 = 2.0 * M_PI * (k + 1) / kCylinderSegments;
        const Vec3 n0 = pose.rotation * Vec3(std::cos(a0), std::sin(a0), 0.0);
        const Vec3 n1 = pose.rotation * Vec3(std::cos(a1), std::sin(a1), 0.0);
        const Vec3 b0 = bottom + radius * n0, b1 = bottom + radius * n1;
        const Vec3 t0 = top + radius * n0, t1 = top + radius * n1;
        batch.addVertex(b0, n0, colour);
        batch.addVertex(b1, n1, colour);
        batch.addVertex(t1, n1, colour);
        batch.addVertex(b0, n0, colour);
        batch.addVertex(t1, n1, colour);
        batch.addVertex(t0, n0, colour);
        batch.addVertex(top, axis, colour);
        batch.addVertex(t0, axis, colour);
        batch.addVertex(t1, axis, colour);
        batch.addVertex(bottom, -axis, colour);
        batch.addVertex(b1, -axis, colour);
        batch.addVertex(b0, -axis, colour);
    }
}

/// A link's mesh (a URDF's STL), flat-shaded: one triangle of the batch per triangle of the mesh.
void addMesh(TriangleBatch& batch, const planning::RigidTransform& pose,
             const geometry::TriangleMesh& mesh, const Vec3& scale, const Rgb& colour) {
    const auto corner = [&](std::size_t v) {
        return pose.apply(mesh.positions[v].cwiseProduct(scale));
    };
    batch.reserve(batch.vertexCount() + 3 * mesh.triangleCount());
    for (const geometry::Triangle& t : mesh.triangles)
        batch.addTriangle(corner(std::size_t(t[0])), corner(std::size_t(t[1])),
                          corner(std::size_t(t[2])), colour);
}

geometry::Aabb boundsOf(const TriangleBatch& batch) {
    geometry::Aabb box;
    const std::vector<float>& p = batch.positions();
    for (std::size_t k = 0; k + 2 < p.size(); k += 3)
        box.add(Vec3(p[k], p[k + 1], p[k + 2]));
    return box;
}

} // namespace

void addPrimitive(TriangleBatch& batch, const RobotPrimitive& shape, const Rgb& colour) {
    switch (shape.type) {
    case RobotPrimitive::Type::Box:
        addBox(batch, shape.pose, shape.size, colour);
        break;
    case RobotPrimitive::Type::Cylinder:
        addCylinder(batch, shape.pose, shape.radius, shape.length, colour);
        break;
    case RobotPrimitive::Type::Sphere:
        batch.addSphere(shape.pose.translation, shape.radius, colour);
        break;
    case RobotPrimitive::Type::Mesh:
        if (shape.mesh)
            addMesh(batch, shape.pose, *shape.mesh, shape.size, colour);
        break;
    }
}

CellObject::CellObject(Qt3DCore::QEntity* parent, const Materials& materials)
    : m_robot(parent, BatchEntity::Kind::Triangles, materials.surface())
    , m_markers(parent, BatchEntity::Kind::Triangles, materials.surface({0.6f}))
    , m_map(parent, BatchEntity::Kind::Triangles, materials.surface({0.0f, {}, 0.0f, true})) {}

void CellObject::setRobot(std::optional<RobotView> robot) {
    TriangleBatch batch;
    if (robot) {
        const Rgb colliding = Rgb::fromQColor(unreachableColour());
        for (const RobotPrimitive& shape : robot->shapes)
            addPrimitive(batch, shape, shape.highlighted ? colliding : kRobotColour);
        // A flat plate under the base: where the robot stands, even for a robot without shapes.
        planning::RigidTransform plate = robot->base;
        plate.translation += robot->base.rotation * Vec3(0, 0, -5.0);
        addBox(batch, plate, Vec3(400.0, 400.0, 10.0), kBaseColour);
    }
    m_robotShown = robot.has_value();
    m_robotBounds = boundsOf(batch);
    m_robot.setTriangles(batch);
}

void CellObject::setReachMarkers(std::vector<ReachMarker> markers, double radiusMm) {
    TriangleBatch batch;
    const Rgb yes = Rgb::fromQColor(reachableColour());
    const Rgb no = Rgb::fromQColor(unreachableColour());
    batch.reserve(markers.size() * 8 * 4 * 6);
    for (const ReachMarker& m : markers)
        batch.addSphere(m.position, radiusMm, m.reachable ? yes : no, 8);
    m_markerBounds = boundsOf(batch);
    m_markers.setTriangles(batch);
    m_markerData = std::move(markers);
}

void CellObject::setBaseMap(std::optional<BaseMapView> map) {
    TriangleBatch batch;
    if (map) {
        // Slightly above the floor grid so it is not hidden by it; squares a little smaller
        // than their cells, so the grid of the search stays readable. Each at its best base
        // height: a search over pedestal heights shows them as steps.
        const double h = 0.45 * map->step;
        for (const BaseMapView::Cell& c : map->cells) {
            const double z = c.z + 1.0;
            const Rgb colour = Rgb::fromQColor(baseMapColour(c.fraction));
            addQuad(batch, Vec3(c.x - h, c.y - h, z), Vec3(c.x + h, c.y - h, z),
                    Vec3(c.x + h, c.y + h, z), Vec3(c.x - h, c.y + h, z), colour);
        }
    }
    m_mapBounds = boundsOf(batch);
    m_map.setTriangles(batch);
}

geometry::Aabb CellObject::bounds() const {
    geometry::Aabb box;
    for (const geometry::Aabb* b : {&m_robotBounds, &m_markerBounds, &m_mapBounds})
        if (!b->empty()) {
            box.add(b->min);
            box.add(b->max);
        }
    return box;
}

QColor reachableColour() {
    return QColor(40, 200, 70);
}

QColor unreachableColour() {
    return QColor(225, 40, 40);
}

QColor baseMapColour(double fraction) {
    const double t = std::clamp(fraction, 0.0, 1.0);
    // Red → yellow → green, like the coverage heat map's bad-to-good.
    const double r = t < 0.5 ? 1.0 : 2.0 * (1.0 - t);
    const double g = t < 0.5 ? 2.0 * t : 1.0;
    return QColor::fromRgbF(float(0.15 + 0.8 * r), float(0.15 + 0.7 * g), 0.15f);
}

} // namespace geocover::viewport
