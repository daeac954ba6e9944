#pragma once

// Constructed robots and panels with known answers for the motion tests.
#include "geometry/mesh.h"
#include "motion/simulation.h"
#include "planning/viewpoint.h"
#include "robot/opw_solver.h"
#include "robot/reachability.h"
#include "robot/robot_model.h"

#include <cmath>
#include <span>
#include <string>
#include <vector>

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

/// A camera at `at` looking straight down (−z), its right along +y.
inline planning::ViewpointPose lookingDown(const Vec3& at) {
    planning::ViewpointPose v;
    v.position = at;
    v.axis = Vec3(0, 0, -1);
    v.right = Vec3(0, 1, 0);
    v.up = Vec3(-1, 0, 0);
    return v;
}

/// A wall in the plane y = 0 over x 700..1300, z 0..800 (two triangles).
inline geometry::TriangleMesh fin() {
    geometry::TriangleMesh m;
    m.positions = {Vec3(700, 0, 0), Vec3(1300, 0, 0), Vec3(1300, 0, 800), Vec3(700, 0, 800)};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

/// Two viewpoints 600 mm up either side of fin(), 300 mm off it: the direct move between them
/// hits the fin.
inline std::vector<planning::ViewpointPose> acrossTheFin() {
    return {lookingDown(Vec3(1000, -300, 600)), lookingDown(Vec3(1000, 300, 600))};
}

/// A KR 16-2 at the origin with the camera 150 mm out along tool0's z and the floor 50 mm below
/// the base; not copyable (the solver and the evaluator point into it).
struct Kr16Cell {
    robot::RobotModel model =
        robot::loadRobotModel(std::string(GEOCOVER_ROBOTS_DIR) + "/kuka-kr16-2.urdf");
    robot::OpwSolver solver{model};
    robot::ReachOptions reach = mounted();
    robot::ReachEvaluator evaluator{model, solver, reach};
    CollisionOptions collision = collisionOptions(reach);

    Kr16Cell() = default;
    Kr16Cell(const Kr16Cell&) = delete;
    Kr16Cell& operator=(const Kr16Cell&) = delete;

    /// Home A2 −90°, A3 90°, A5 45° and the model's speed limits; the rest the defaults.
    SimulationSettings settings() const {
        SimulationSettings s;
        s.home = {0, -M_PI / 2, M_PI / 2, 0, M_PI / 4, 0};
        s.limits = motionLimits(model);
        return s;
    }

    SimulationResult simulate(const CollisionScene& scene,
                              std::span<const planning::ViewpointPose> viewpoints,
                              const SimulationSettings& settings) const {
        return motion::simulate(evaluator, solver, scene, viewpoints, settings);
    }

private:
    static robot::ReachOptions mounted() {
        robot::ReachOptions r;
        r.mount.translation = Vec3(0, 0, 150);
        return r;
    }
    static CollisionOptions collisionOptions(const robot::ReachOptions& reach) {
        CollisionOptions c;
        c.mount = reach.mount;
        c.floorZ = -50.0;
        return c;
    }
};

} // namespace geocover::motion::testing
