#pragma once

// A plate and plans over it, written to files, for the tests that drive `simulate` and
// `export --robot` end to end: both need the same panel beside the same kind of plan.
#include "document/plan_json.h"
#include "planning/viewpoint.h"

#include <QByteArray>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <vector>

namespace geocover::testing {

/// A node looking down at (x, y, 0) from `standOff` above.
inline planning::Node plateNode(double x, double y, int i, double standOff = 300.0) {
    planning::Node n;
    n.index = {i, 0};
    n.position = geometry::Vec3(x, y, 0);
    n.viewpoint = planning::viewpointAt(n.position, geometry::Vec3::UnitZ(),
                                        geometry::Vec3::UnitX(), geometry::Vec3::UnitY(), standOff);
    return n;
}

/// A 600 × 600 mm plate at z = 0 around x = 1000, as ASCII STL; false when it cannot be written.
inline bool writePlate(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    f.write("solid plate\n"
            "facet normal 0 0 1\nouter loop\nvertex 700 -300 0\nvertex 1300 -300 0\n"
            "vertex 1300 300 0\nendloop\nendfacet\n"
            "facet normal 0 0 1\nouter loop\nvertex 700 -300 0\nvertex 1300 300 0\n"
            "vertex 700 300 0\nendloop\nendfacet\nendsolid plate\n");
    return true;
}

/// The same plate as a mesh (what importing plate.stl gives).
inline geometry::TriangleMesh plateMesh() {
    geometry::TriangleMesh m;
    m.positions = {geometry::Vec3(700, -300, 0), geometry::Vec3(1300, -300, 0),
                   geometry::Vec3(1300, 300, 0), geometry::Vec3(700, 300, 0)};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

/// A plan of one set "s" of `nodes` over plate.stl (beside `file`), written to `file`.
inline void writePlatePlan(const std::vector<planning::Node>& nodes, const QString& file) {
    document::Plan plan;
    document::ViewpointSet set;
    set.name = "s";
    set.nodes = nodes;
    plan.sets = {set};
    plan.meshFile = "plate.stl";
    document::writePlanFile(plan, file);
}

inline QByteArray readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline QJsonObject readJson(const QString& path) {
    return QJsonDocument::fromJson(readFile(path)).object();
}

} // namespace geocover::testing
