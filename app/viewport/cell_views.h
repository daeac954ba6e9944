#pragma once

// Plain data of the robot cell the viewport draws (filled by the app from the Document's cell
// and its robot jobs; the viewport never sees robot models or the Document).

#include "geometry/mesh.h"
#include "planning/robot_frames.h"

#include <QColor>
#include <memory>
#include <vector>

namespace geocover::viewport {

/// One link shape of the robot, posed in the world.
struct RobotPrimitive {
    enum class Type { Box, Cylinder, Sphere, Mesh };
    Type type = Type::Box;
    /// Mesh: the triangles in the shape's frame (mm), each corner scaled by `size` first.
    std::shared_ptr<const geometry::TriangleMesh> mesh;
    planning::RigidTransform pose;                ///< the shape's frame in the world (mm)
    geometry::Vec3 size = geometry::Vec3::Zero(); ///< box edge lengths
    double radius = 0.0;                          ///< cylinder, sphere
    double length = 0.0;                          ///< cylinder, along its local Z
    bool highlighted = false; ///< drawn red: the link at fault in a collision (playback)
};

/// The robot as drawn: its shapes at one joint vector, and the base frame.
struct RobotView {
    std::vector<RobotPrimitive> shapes;
    planning::RigidTransform base; ///< base_link in the world, for a small base marker
};

/// A viewpoint's reachability: a dot at the camera position, green when reachable, red when not.
struct ReachMarker {
    geometry::Vec3 position = geometry::Vec3::Zero();
    bool reachable = false;
};

/// The base placement map: one square a floor cell, coloured by its reachable fraction.
struct BaseMapView {
    struct Cell {
        double x = 0.0, y = 0.0; ///< centre (mm)
        double fraction = 0.0;   ///< 0..1
        double z = 0.0;          ///< drawn at this height: the best base height there (mm)
    };
    std::vector<Cell> cells;
    double step = 200.0; ///< cell size (mm)
    double z = 0.0;      ///< floor height searched at when the height was fixed (mm)
};

/// The colours reachability is shown in (also the table's): reachable green, unreachable red.
QColor reachableColour();
QColor unreachableColour();
/// The base map's colour for a reachable fraction: red (0) through yellow to green (1).
QColor baseMapColour(double fraction);

} // namespace geocover::viewport
