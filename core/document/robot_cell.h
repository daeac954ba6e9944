#pragma once

#include "planning/camera_model.h"
#include "planning/robot_frames.h"

#include <QJsonObject>
#include <QString>
#include <array>
#include <optional>

namespace geocover::robot {
struct ReachOptions;
}

/// The robot cell of a project (docs/design.md, "The robot cell"): which robot, which solver, where
/// its base stands and how the camera is mounted, and how much freedom a viewpoint leaves the
/// robot. Plain data, saved in the .cppproj's "cell" object (format 1.2); the Document changes it
/// as one undo step.
namespace geocover::document {

/// x, y, z (mm), A, B, C (degrees) with R = Rz(A)·Ry(B)·Rx(C), KUKA's convention.
using XyzAbc = std::array<double, 6>;

/// The placement search's grid step accepted (mm).
inline constexpr double kMinPlacementStepMm = 10.0;
inline constexpr double kMaxPlacementStepMm = 10000.0;
/// The base heights the placement search accepts (mm, either sign) and their largest step.
inline constexpr double kMaxPlacementHeightMm = 10000.0;
/// The largest margin, floor height, camera edge and watch distance a simulation accepts (mm).
inline constexpr double kMaxSimulationLengthMm = 10000.0;

/// How the cell's program is simulated: the collision margin and bodies, the home pose, the
/// joints' speed and the per-viewpoint times (geocover-cli simulate's options, docs/motion.md).
/// The workstation's simulation uses them; `simulate` and `export --robot` on the project too,
/// unless an option is given. The defaults are the CLI's.
struct CellSimulationSettings {
    double marginMm = 10.0; ///< clearance every shape keeps from the panel and the floor
    bool withFloor = true;
    std::optional<double> floorZMm; ///< world z of the floor; none: the base's z
    std::array<double, 3> cameraBoxMm{100.0, 100.0, 150.0}; ///< along the camera's X, Y, Z
    std::optional<std::array<double, 6>> homeDeg;           ///< none: the family's home
    double speedFactor = 1.0; ///< fraction of the joints' speed limits, (0, 1]
    /// Joint accelerations (deg/s²); none: each joint reaches full speed in 0.5 s.
    std::optional<std::array<double, 6>> accelDegS2;
    double triggerS = 0.1;     ///< camera trigger at each viewpoint
    double watchMm = 100.0;    ///< clearances below this are measured exactly
    double flipPenaltyS = 1e4; ///< cost of a configuration change in the sequencing
    bool measureEveryViewpoint = true;

    bool operator==(const CellSimulationSettings&) const = default;
};

struct RobotCell {
    /// A robot of the robot library (file name without ".urdf"); empty when robotFile is given.
    QString robotId;
    /// A user's URDF file instead of a library robot; empty when robotId is given.
    QString robotFile;
    /// Kinematics solver plugin; empty: automatic (opw where it applies, else kdl).
    QString solverId;
    XyzAbc base{};  ///< base_link in the world
    XyzAbc mount{}; ///< the camera frame in tool0 (zero: the camera frame is tool0)
    /// The viewpoint's freedom and the thresholds of "reachable" (robot::ReachOptions).
    bool allowRoll180 = true;
    double limitMarginDeg = 1.0;
    double wristSingularDeg = 5.0;
    double minManipulability = 0.02;
    /// Freedom tried when a viewpoint is not reachable as planned (robot::ViewpointTolerance):
    /// roll ± about the optical axis, tilt ± of it, stand-off ± along it; 0 = off.
    double rollToleranceDeg = 0.0;
    double tiltToleranceDeg = 0.0;
    double standoffToleranceMm = 0.0;
    /// Place Robot Automatically (robot::PlacementOptions): the floor grid's step and the yaws
    /// tried, from yawMinDeg to yawMaxDeg (a full turn by default) in yawStepDeg; the base's z is
    /// the pedestal height it searches at, unless placementZStepMm > 0: then the base heights
    /// from placementZMinMm to placementZMaxMm in that step are searched too.
    double placementStepMm = 200.0;
    double placementYawMinDeg = 0.0;
    double placementYawMaxDeg = 360.0;
    double placementYawStepDeg = 30.0;
    double placementZMinMm = 0.0;
    double placementZMaxMm = 0.0;
    double placementZStepMm = 0.0; ///< 0: the base's own z only
    bool searchesHeight() const { return placementZStepMm > 0.0; }
    CellSimulationSettings simulation;
    QJsonObject extras; ///< unknown fields of a newer file, written back

    bool operator==(const RobotCell&) const = default;

    /// The robot as the user would name it: the id, or the file's name.
    QString robotName() const;
    planning::RigidTransform baseFrame() const;
    planning::RigidTransform mountFrame() const;
    /// Everything the reach evaluator needs but the robot and solver; with `camera`, its d0 is
    /// the tilt pivot and bounds the stand-off to the depth band (robot::setCameraDepth).
    robot::ReachOptions reachOptions(const planning::CameraModel* camera = nullptr) const;
    /// Equal but for the base pose and the simulation settings (a placement map stays valid
    /// across such a change).
    bool sameButBase(const RobotCell& other) const;
    /// Equal but for the simulation settings: what the robot reaches and where its base may go
    /// are the same (reachability and the placement map stay valid).
    bool sameButSimulation(const RobotCell& other) const;
};

/// The frame of six numbers, and back (angles by planning::eulerZyxFromRotation).
planning::RigidTransform frameFromXyzAbc(const XyzAbc& v);
XyzAbc xyzAbcFromFrame(const planning::RigidTransform& frame);

/// Throws InputError naming the field (robot, base, mount, thresholds) when the cell cannot be
/// used: no robot or both id and file, a non-finite number, a threshold, tolerance or placement
/// search value out of its range.
void validateCell(const RobotCell& cell);
/// Throws InputError naming the first value out of range (the home pose is checked against the
/// robot's limits when it is simulated).
void validateSimulationSettings(const CellSimulationSettings& settings);

} // namespace geocover::document
