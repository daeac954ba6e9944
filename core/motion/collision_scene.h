#pragma once

#include "geometry/mesh.h"
#include "robot/robot_model.h"

#include <limits>
#include <memory>
#include <string>
#include <vector>

/// Collision checks of a robot cell (issue 16, docs/motion.md "Collision"): the robot's link
/// shapes and the camera body against the panel, the floor and each other, with FCL.
namespace geocover::motion {

using geometry::Vec3;
using robot::JointVector;
using robot::RigidTransform;

/// The camera as a box fixed in the camera frame (docs/design.md: Z = optical axis, X = image
/// right).
struct CameraBody {
    Vec3 size = Vec3(100, 100, 150); ///< edge lengths along the camera's X, Y, Z (mm)
    /// Where the box's centre sits in the camera frame: behind the lens by half its length.
    Vec3 center = Vec3(0, 0, -75);
};

/// The cell a robot moves in. Frames in mm, in the world (z up, the floor below).
struct CollisionOptions {
    RigidTransform base;  ///< base_link in the world
    RigidTransform mount; ///< the camera frame in tool0
    CameraBody camera;
    bool withCamera = true;
    /// A shape nearer than this to the panel or the floor counts as a collision (mm).
    double marginMm = 10.0;
    bool withFloor = true;
    double floorZ = 0.0; ///< world z of the floor
    bool selfCollision = true;
    /// Panel clearances are measured up to this far (mm); a robot farther from the panel
    /// reports no panel clearance.
    double measureRangeMm = 1000.0;
    /// nearPanelOrFloor() tells whether any shape is within this distance (mm, ≥ the margin).
    double watchMm = 100.0;
};

/// What a shape came too near to.
enum class Obstacle { None, Panel, Floor, Link };

/// The nearest approach or the first contact of one robot pose.
struct CollisionReport {
    bool collision = false; ///< a contact, or a shape nearer than the margin
    /// Smallest distance of any shape to the panel or the floor (mm); 0 in contact; infinity
    /// when there is nothing within the measuring range. Without measuring (check(q, false))
    /// only the floor's and a collision's are known: then it is an upper bound.
    double minClearanceMm = std::numeric_limits<double>::infinity();
    bool measured = false; ///< minClearanceMm is the exact minimum (within the range)
    std::string link;      ///< the shape at fault (a collision) or the nearest one
    Obstacle obstacle = Obstacle::None;
    std::string otherLink;     ///< for Obstacle::Link: the other link
    Vec3 where = Vec3::Zero(); ///< world point of the contact or of the nearest approach
    double depthMm = 0.0;      ///< penetration depth of a contact (0 when only within the margin)
};

/// "panel", "floor", "link" or "none".
const char* obstacleName(Obstacle obstacle);

/// The robot's shapes and the obstacles, built once: the panel's bounding-volume hierarchy
/// (OBBRSS) is built in the constructor. Immutable afterwards, so one scene may serve several
/// threads.
class CollisionScene {
public:
    /// `panel` in world coordinates (may be empty: no panel). Shapes of type Mesh are skipped
    /// (none of the shipped URDFs has one); collision shapes are used, visual ones for a model
    /// that has none.
    CollisionScene(const robot::RobotModel& model, const geometry::TriangleMesh& panel,
                   CollisionOptions options);
    ~CollisionScene();
    CollisionScene(const CollisionScene&) = delete;
    CollisionScene& operator=(const CollisionScene&) = delete;

    /// Contact of the robot at `q` with the margin: the floor, the panel (FCL collide with the
    /// shapes grown by the margin, then the real shapes for the contact point and its depth),
    /// then self-collision of non-adjacent links. With `measure`, also the exact clearance to the
    /// panel (FCL distance: several times slower on a big panel, docs/motion.md).
    CollisionReport check(const JointVector& q, bool measure = true) const;
    /// check(q, true) when some shape is within the watch distance of the panel, else the
    /// contact checks only (then nothing comes near the panel: `measured` is false).
    CollisionReport checkMeasuringNear(const JointVector& q) const;
    /// Whether any shape comes within options().watchMm of the panel or the floor (fast).
    bool nearPanelOrFloor(const JointVector& q) const;

    /// Self-collision pairs left out besides adjacent links and the wrist's links among
    /// themselves: those already touching at q = 0 (coarse shapes overlapping at a joint).
    const std::vector<std::pair<std::string, std::string>>& exemptPairs() const;
    const CollisionOptions& options() const;
    /// The number of shapes checked (robot links and the camera body).
    std::size_t shapeCount() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace geocover::motion
