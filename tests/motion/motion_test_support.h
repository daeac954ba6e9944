#pragma once

// Constructed robots and panels with known answers for the motion tests.
#include "geometry/mesh.h"
#include "robot/robot_model.h"

#include <string>

namespace geocover::motion::testing {

/// A "robot" whose six joints all turn about the base's z axis at the origin, so frame i is
/// Rz(q1 + … + q(i+1)). `linkShapes[i]` is inserted verbatim into link_(i+1) (URDF, metres).
inline robot::RobotModel stackedRobot(const std::array<std::string, 6>& linkShapes,
                                      double velocity = 1.0) {
    std::string xml = "<robot name=\"stacked\"><link name=\"base_link\"/>";
    for (int i = 1; i <= 6; ++i)
        xml += "<link name=\"link_" + std::to_string(i) + "\">" + linkShapes[i - 1] + "</link>";
    xml += "<link name=\"tool0\"/>";
    const std::string limit = "<limit lower=\"-3.0\" upper=\"3.0\" velocity=\"" +
                              std::to_string(velocity) + "\" effort=\"1\"/>";
    for (int i = 1; i <= 6; ++i) {
        const std::string parent = i == 1 ? "base_link" : "link_" + std::to_string(i - 1);
        xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" +
               parent + "\"/><child link=\"link_" + std::to_string(i) +
               "\"/><origin xyz=\"0 0 0\"/><axis xyz=\"0 0 1\"/>" + limit + "</joint>";
    }
    xml += "<joint name=\"j6-tool0\" type=\"fixed\"><parent link=\"link_6\"/>"
           "<child link=\"tool0\"/></joint></robot>";
    return robot::parseRobotModel(xml, "stacked.urdf");
}

/// A box collision shape (edges in metres) centred at x, y, z (metres) of its link.
inline std::string boxShape(double edge, double x = 0, double y = 0, double z = 0) {
    const std::string e = std::to_string(edge);
    return "<collision><origin xyz=\"" + std::to_string(x) + " " + std::to_string(y) + " " +
           std::to_string(z) + "\"/><geometry><box size=\"" + e + " " + e + " " + e +
           "\"/></geometry></collision>";
}

/// One big triangle in the plane n·p = offset (n = ±x, ±y or ±z), 20 m across.
inline geometry::TriangleMesh planeTriangle(int axis, double offset) {
    geometry::TriangleMesh m;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const auto& [a, b] :
         {std::pair{-10000.0, -10000.0}, {20000.0, -10000.0}, {-10000.0, 20000.0}}) {
        geometry::Vec3 p = geometry::Vec3::Zero();
        p(axis) = offset;
        p(u) = a;
        p(v) = b;
        m.positions.push_back(p);
    }
    m.triangles.push_back({0, 1, 2});
    return m;
}

} // namespace geocover::motion::testing
