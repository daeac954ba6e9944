#include "planning/robot_frames.h"

#include "geometry/error.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace geocover::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Mat3 rotX(double rad) {
    return Eigen::AngleAxisd(rad, Vec3::UnitX()).toRotationMatrix();
}
Mat3 rotY(double rad) {
    return Eigen::AngleAxisd(rad, Vec3::UnitY()).toRotationMatrix();
}
Mat3 rotZ(double rad) {
    return Eigen::AngleAxisd(rad, Vec3::UnitZ()).toRotationMatrix();
}

bool isHead(RotaryLayout layout) {
    return layout == RotaryLayout::AcHead || layout == RotaryLayout::BcHead;
}

Mat3 tiltRotation(RotaryLayout layout, double rad) {
    return (layout == RotaryLayout::AcHead || layout == RotaryLayout::AcTable) ? rotX(rad)
                                                                               : rotY(rad);
}

/// Maps (−180, 180] to itself and anything else into it.
double wrap180(double deg) {
    double w = std::remainder(deg, 360.0);
    if (w <= -180.0)
        w += 360.0;
    return w;
}

/// C (in degrees) of the solution with a positive tilt; the closed forms of
/// rotaryToolDirection() for sin θ > 0.
double cFromDirection(RotaryLayout layout, const Vec3& k) {
    switch (layout) {
    case RotaryLayout::AcHead:
        return std::atan2(k.x(), -k.y()) / kDeg;
    case RotaryLayout::BcHead:
        return std::atan2(k.y(), k.x()) / kDeg;
    case RotaryLayout::AcTable:
        return std::atan2(k.x(), k.y()) / kDeg;
    case RotaryLayout::BcTable:
        return std::atan2(k.y(), -k.x()) / kDeg;
    }
    return 0.0;
}

/// The winding of c within [−limit, limit] nearest to previous; nullopt when none is.
std::optional<double> windWithin(double c, double previous, double limit) {
    const double nearest = unwindNear(c, previous);
    if (limit <= 0.0)
        return nearest;
    std::optional<double> best;
    for (int turns = -2; turns <= 2; ++turns) {
        const double candidate = nearest + 360.0 * turns;
        if (std::abs(candidate) > limit + 1e-9)
            continue;
        if (!best || std::abs(candidate - previous) < std::abs(*best - previous))
            best = candidate;
    }
    return best;
}

} // namespace

RigidTransform RigidTransform::operator*(const RigidTransform& other) const {
    return RigidTransform{rotation * other.rotation, rotation * other.translation + translation};
}

RigidTransform RigidTransform::inverse() const {
    const Mat3 rt = rotation.transpose();
    return RigidTransform{rt, -(rt * translation)};
}

Mat3 toolRotation(const ViewpointPose& pose) {
    // Gram–Schmidt with Z first: the optical axis is what the camera must hold exactly.
    const Vec3 z = pose.axis.normalized();
    const Vec3 x = (pose.right - pose.right.dot(z) * z).normalized();
    const Vec3 y = z.cross(x);
    Mat3 r;
    r.col(0) = x;
    r.col(1) = y;
    r.col(2) = z;
    return r;
}

RigidTransform toolFrame(const ViewpointPose& pose) {
    return RigidTransform{toolRotation(pose), pose.position};
}

ViewpointPose viewpointPoseOfToolFrame(const RigidTransform& frame) {
    ViewpointPose pose;
    pose.position = frame.translation;
    pose.axis = frame.rotation.col(2);
    pose.right = frame.rotation.col(0);
    pose.up = -frame.rotation.col(1);
    return pose;
}

Mat3 rotationFromEulerZyx(const EulerZyx& e) {
    return rotZ(e.a * kDeg) * rotY(e.b * kDeg) * rotX(e.c * kDeg);
}

EulerZyx eulerZyxFromRotation(const Mat3& r) {
    const double cb = std::hypot(r(0, 0), r(1, 0));
    EulerZyx e;
    e.b = std::atan2(-r(2, 0), cb) / kDeg;
    if (cb > 1e-9) {
        e.a = std::atan2(r(1, 0), r(0, 0)) / kDeg;
        e.c = std::atan2(r(2, 1), r(2, 2)) / kDeg;
    } else {
        // Gimbal lock: only A ∓ C is determined; put it all in A.
        e.a = std::atan2(-r(0, 1), r(1, 1)) / kDeg;
        e.c = 0.0;
    }
    e.a = wrap180(e.a);
    e.c = wrap180(e.c);
    return e;
}

Quaternion quaternionFromRotation(const Mat3& r) {
    Eigen::Quaterniond q(r);
    q.normalize();
    if (q.w() < 0.0)
        q.coeffs() = -q.coeffs();
    return Quaternion{q.w(), q.x(), q.y(), q.z()};
}

Mat3 rotationFromQuaternion(const Quaternion& q) {
    const Eigen::Quaterniond e(q.w, q.x, q.y, q.z);
    if (!(e.norm() > 1e-12))
        throw InputError("quaternion [0, 0, 0, 0] is not a rotation");
    return e.normalized().toRotationMatrix();
}

RigidTransform frameFromXyzAbc(const Vec3& origin, const EulerZyx& angles) {
    return RigidTransform{rotationFromEulerZyx(angles), origin};
}

double rotationAngleDeg(const Mat3& a, const Mat3& b) {
    // atan2 on the relative quaternion keeps its precision near 0, where acos of the trace does
    // not (0.01° is what the post-processor tests resolve).
    const Eigen::Quaterniond rel = Eigen::Quaterniond(a).conjugate() * Eigen::Quaterniond(b);
    return 2.0 * std::atan2(rel.vec().norm(), std::abs(rel.w())) / kDeg;
}

double angleBetweenDeg(const Vec3& a, const Vec3& b) {
    if (a.norm() == 0.0 || b.norm() == 0.0)
        return 0.0;
    return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}

Vec3 rotaryToolDirection(RotaryLayout layout, const RotaryAngles& angles) {
    const Mat3 tilt = tiltRotation(layout, angles.tiltDeg * kDeg);
    const Mat3 c = rotZ(angles.cDeg * kDeg);
    if (isHead(layout))
        return c * tilt * Vec3::UnitZ();
    return (tilt * c).transpose() * Vec3::UnitZ();
}

Vec3 rotaryMachinePosition(RotaryLayout layout, const RotaryAngles& angles, const Vec3& p) {
    if (isHead(layout))
        return p;
    return tiltRotation(layout, angles.tiltDeg * kDeg) * rotZ(angles.cDeg * kDeg) * p;
}

double unwindNear(double cDeg, double previousDeg) {
    return previousDeg + wrap180(cDeg - previousDeg);
}

std::optional<RotaryAngles> solveRotary(RotaryLayout layout, const Vec3& k,
                                        const RotaryAngles& previous, const RotaryLimits& limits) {
    const Vec3 dir = k.normalized();
    const double tilt = std::acos(std::clamp(dir.z(), -1.0, 1.0)) / kDeg;
    const bool pole = std::sin(tilt * kDeg) < 1e-9;
    const double c = pole ? previous.cDeg : cFromDirection(layout, dir);
    const RotaryAngles raw[2] = {{tilt, c}, {-tilt, c + 180.0}};

    std::optional<RotaryAngles> best;
    for (const RotaryAngles& candidate : raw) {
        if (candidate.tiltDeg < limits.tiltMinDeg - 1e-9 ||
            candidate.tiltDeg > limits.tiltMaxDeg + 1e-9)
            continue;
        const std::optional<double> wound =
            windWithin(candidate.cDeg, previous.cDeg, limits.cLimitDeg);
        if (!wound)
            continue;
        const RotaryAngles option{candidate.tiltDeg, *wound};
        if (!best) {
            best = option;
            continue;
        }
        const double dc = std::abs(option.cDeg - previous.cDeg);
        const double bestDc = std::abs(best->cDeg - previous.cDeg);
        const double dt = std::abs(option.tiltDeg - previous.tiltDeg);
        const double bestDt = std::abs(best->tiltDeg - previous.tiltDeg);
        if (dc < bestDc - 1e-9 || (std::abs(dc - bestDc) <= 1e-9 && dt < bestDt))
            best = option;
    }
    return best;
}

} // namespace geocover::planning
