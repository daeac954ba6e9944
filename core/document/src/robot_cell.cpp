#include "document/robot_cell.h"

#include "geometry/error.h"
#include "planning/coverage.h"
#include "robot/reachability.h"

#include <QFileInfo>
#include <cmath>

namespace geocover::document {

QString RobotCell::robotName() const {
    return robotId.isEmpty() ? QFileInfo(robotFile).fileName() : robotId;
}

planning::RigidTransform RobotCell::baseFrame() const {
    return frameFromXyzAbc(base);
}

planning::RigidTransform RobotCell::mountFrame() const {
    return frameFromXyzAbc(mount);
}

robot::ReachOptions RobotCell::reachOptions(const planning::CameraModel* camera) const {
    robot::ReachOptions o;
    o.base = baseFrame();
    o.mount = mountFrame();
    o.allowRoll180 = allowRoll180;
    o.limitMarginDeg = limitMarginDeg;
    o.wristSingularDeg = wristSingularDeg;
    o.minManipulability = minManipulability;
    o.tolerance = {rollToleranceDeg, tiltToleranceDeg, standoffToleranceMm};
    if (camera)
        robot::setCameraDepth(o, camera->standoffMm, planning::CoverageOptions{}.depthTolerance);
    return o;
}

bool RobotCell::sameButBase(const RobotCell& other) const {
    RobotCell a = *this;
    a.base = other.base;
    return a.sameButSimulation(other);
}

bool RobotCell::sameButSimulation(const RobotCell& other) const {
    RobotCell a = *this;
    a.simulation = other.simulation;
    return a == other;
}

planning::RigidTransform frameFromXyzAbc(const XyzAbc& v) {
    return planning::frameFromXyzAbc(geometry::Vec3(v[0], v[1], v[2]), {v[3], v[4], v[5]});
}

XyzAbc xyzAbcFromFrame(const planning::RigidTransform& frame) {
    const planning::EulerZyx e = planning::eulerZyxFromRotation(frame.rotation);
    const geometry::Vec3& t = frame.translation;
    return {t.x(), t.y(), t.z(), e.a, e.b, e.c};
}

namespace {

void requireFinite(const XyzAbc& v, const char* field) {
    for (const double x : v)
        if (!std::isfinite(x))
            throw InputError(std::string("robot cell: ") + field + ": not a finite number");
}

void requireRange(double v, double lo, double hi, const char* field) {
    if (!(v >= lo && v <= hi))
        throw InputError(std::string("robot cell: ") + field + ": " + std::to_string(v) +
                         " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

} // namespace

void validateCell(const RobotCell& cell) {
    if (cell.robotId.isEmpty() == cell.robotFile.isEmpty())
        throw InputError("robot cell: robot: give either a robot of the library or a URDF file");
    requireFinite(cell.base, "base");
    requireFinite(cell.mount, "mount");
    requireRange(cell.limitMarginDeg, 0.0, 90.0, "limit margin (degrees)");
    requireRange(cell.wristSingularDeg, 0.0, 90.0, "wrist singularity (degrees)");
    requireRange(cell.minManipulability, 0.0, 1.0, "minimum manipulability");
    requireRange(cell.rollToleranceDeg, 0.0, robot::kMaxRollToleranceDeg,
                 "roll tolerance (degrees)");
    requireRange(cell.tiltToleranceDeg, 0.0, robot::kMaxTiltToleranceDeg,
                 "tilt tolerance (degrees)");
    requireRange(cell.standoffToleranceMm, 0.0, robot::kMaxStandoffToleranceMm,
                 "stand-off tolerance (mm)");
    requireRange(cell.placementStepMm, kMinPlacementStepMm, kMaxPlacementStepMm,
                 "placement step (mm)");
    requireRange(cell.placementYawStepDeg, 1.0, 360.0, "placement yaw step (degrees)");
    requireRange(cell.placementYawMinDeg, -360.0, 360.0, "placement yaw from (degrees)");
    requireRange(cell.placementYawMaxDeg, -360.0, 720.0, "placement yaw to (degrees)");
    if (!(cell.placementYawMinDeg < cell.placementYawMaxDeg) ||
        cell.placementYawMaxDeg - cell.placementYawMinDeg > 360.0)
        throw InputError("robot cell: placement yaw range: expected from < to, at most a turn");
    requireRange(cell.placementZStepMm, 0.0, kMaxPlacementHeightMm, "placement height step (mm)");
    requireRange(cell.placementZMinMm, -kMaxPlacementHeightMm, kMaxPlacementHeightMm,
                 "placement height from (mm)");
    requireRange(cell.placementZMaxMm, -kMaxPlacementHeightMm, kMaxPlacementHeightMm,
                 "placement height to (mm)");
    if (cell.searchesHeight() && !(cell.placementZMinMm <= cell.placementZMaxMm))
        throw InputError("robot cell: placement height range: expected from <= to");
    validateSimulationSettings(cell.simulation);
}

void validateSimulationSettings(const CellSimulationSettings& s) {
    requireRange(s.marginMm, 0.0, kMaxSimulationLengthMm, "simulation margin (mm)");
    if (s.floorZMm)
        requireRange(*s.floorZMm, -kMaxSimulationLengthMm, kMaxSimulationLengthMm,
                     "simulation floor z (mm)");
    for (const double edge : s.cameraBoxMm)
        if (!(edge > 0.0 && edge <= kMaxSimulationLengthMm))
            throw InputError("robot cell: simulation camera body: expected edges in (0, " +
                             std::to_string(kMaxSimulationLengthMm) + "] mm");
    if (s.homeDeg)
        for (const double q : *s.homeDeg)
            requireRange(q, -360.0, 360.0, "simulation home pose (degrees)");
    if (!(s.speedFactor > 0.0 && s.speedFactor <= 1.0))
        throw InputError("robot cell: simulation speed: expected a fraction in (0, 1] of the "
                         "joints' speed limits, got " +
                         std::to_string(s.speedFactor));
    if (s.accelDegS2)
        for (const double a : *s.accelDegS2)
            if (!(a > 0.0 && std::isfinite(a)))
                throw InputError("robot cell: simulation acceleration: expected positive "
                                 "joint accelerations (deg/s²)");
    requireRange(s.triggerS, 0.0, 3600.0, "simulation trigger time (s)");
    requireRange(s.watchMm, 0.0, kMaxSimulationLengthMm, "simulation watch distance (mm)");
    requireRange(s.flipPenaltyS, 0.0, 1e9, "simulation flip penalty (s)");
}

} // namespace geocover::document
