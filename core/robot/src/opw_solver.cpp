// Closed-form inverse kinematics for ortho-parallel arms with a spherical wrist, after
// Brandstötter, Angerer and Hofbaur (ARW 2014), and the derivation of its parameters from a URDF.
#include "robot/opw_solver.h"

#include "geometry/error.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

namespace geocover::robot {
namespace {

constexpr double kGeometryTolerance = 1e-6; // mm for points, unitless for directions

Mat3 rotZ(double a) {
    return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}
Mat3 rotY(double a) {
    return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix();
}

[[noreturn]] void notOpw(const RobotModel& model, const std::string& why) {
    throw InputError(model.source + ": '" + model.name +
                     "' is not an ortho-parallel arm with a spherical wrist (" + why +
                     "): use the numeric solver");
}

bool parallel(const Vec3& a, const Vec3& b) {
    return a.cross(b).norm() < kGeometryTolerance;
}

/// The point nearest to both lines p + s·u and q + t·v, and their distance; nullopt if parallel.
bool lineIntersection(const Vec3& p, const Vec3& u, const Vec3& q, const Vec3& v, Vec3& point,
                      double& gap) {
    const Vec3 w = p - q;
    const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(w), e = v.dot(w);
    const double den = a * c - b * b;
    if (std::abs(den) < 1e-12)
        return false;
    const double s = (b * e - c * d) / den;
    const double t = (a * e - b * d) / den;
    const Vec3 x = p + s * u;
    const Vec3 y = q + t * v;
    point = 0.5 * (x + y);
    gap = (x - y).norm();
    return true;
}

double distanceToLine(const Vec3& x, const Vec3& p, const Vec3& u) {
    return (x - p).cross(u).norm();
}

/// The paper's θ from the robot's q and back.
double toOpw(const OpwParameters& p, std::size_t i, double q) {
    return p.signs[i] * q - p.offsets[i];
}
double fromOpw(const OpwParameters& p, std::size_t i, double theta) {
    return wrapAngle((theta + p.offsets[i]) * p.signs[i]);
}

/// Deterministic joint vectors spread over ±π for the self-check.
JointVector sampleJoints(unsigned& state) {
    JointVector q;
    for (double& v : q) {
        state = state * 1664525u + 1013904223u;
        v = (static_cast<double>(state >> 8) / static_cast<double>(1u << 24) - 0.5) * 2.0 * M_PI;
    }
    return q;
}

} // namespace

RigidTransform opwForward(const OpwParameters& p, const JointVector& joints) {
    double t[kJointCount];
    for (std::size_t i = 0; i < kJointCount; ++i)
        t[i] = toOpw(p, i, joints[i]);
    const double psi3 = std::atan2(p.a2, p.c3);
    const double k = std::hypot(p.a2, p.c3);
    const double cx1 = p.c2 * std::sin(t[1]) + k * std::sin(t[1] + t[2] + psi3) + p.a1;
    const double cy1 = p.b;
    const double cz1 = p.c2 * std::cos(t[1]) + k * std::cos(t[1] + t[2] + psi3);
    const Vec3 c(cx1 * std::cos(t[0]) - cy1 * std::sin(t[0]),
                 cx1 * std::sin(t[0]) + cy1 * std::cos(t[0]), cz1 + p.c1);
    const Mat3 r0c = rotZ(t[0]) * rotY(t[1] + t[2]);
    const Mat3 rce = rotZ(t[3]) * rotY(t[4]) * rotZ(t[5]);
    RigidTransform out;
    out.rotation = r0c * rce;
    out.translation = c + p.c4 * out.rotation.col(2);
    return out;
}

OpwParameters deriveOpwParameters(const RobotModel& model) {
    const auto frames = jointFrames(model, JointVector{});
    Vec3 axis[kJointCount], point[kJointCount];
    for (std::size_t i = 0; i < kJointCount; ++i) {
        axis[i] = frames[i].rotation * model.joints[i].axis;
        point[i] = frames[i].translation;
    }
    const Vec3 z = Vec3::UnitZ();
    OpwParameters p;
    if (!parallel(axis[0], z))
        notOpw(model, "joint 1 is not along base_link's Z");
    if (point[0].head<2>().norm() > kGeometryTolerance)
        notOpw(model, "joint 1 does not pass through base_link's origin");
    p.signs[0] = axis[0].z() > 0 ? 1.0 : -1.0;
    if (std::abs(axis[1].z()) > kGeometryTolerance)
        notOpw(model, "joint 2 is not perpendicular to joint 1");
    if (!parallel(axis[1], axis[2]))
        notOpw(model, "joints 2 and 3 are not parallel");

    // The spherical wrist: joints 4, 5 and 6 meet in one point.
    Vec3 wrist;
    double gap = 0.0;
    if (!lineIntersection(point[3], axis[3], point[4], axis[4], wrist, gap) ||
        gap > kGeometryTolerance)
        notOpw(model, "joints 4 and 5 do not intersect");
    if (distanceToLine(wrist, point[5], axis[5]) > kGeometryTolerance)
        notOpw(model, "joint 6 does not pass through the wrist centre");

    // The arm plane: y' along joint 2 (its sign chosen so that the shoulder offset a1 or, for
    // a1 = 0, the wrist lies on +x'), x' = y' × z.
    Vec3 yArm = axis[1].normalized();
    Vec3 xArm = yArm.cross(z);
    const double reachSide = std::abs((point[1] - point[0]).dot(xArm)) > kGeometryTolerance
                                 ? (point[1] - point[0]).dot(xArm)
                                 : wrist.dot(xArm);
    if (reachSide < 0) {
        yArm = -yArm;
        xArm = -xArm;
    }
    const double theta1 = std::atan2(xArm.y(), xArm.x());
    p.offsets[0] = -theta1;
    p.signs[1] = axis[1].dot(yArm) > 0 ? 1.0 : -1.0;
    p.signs[2] = axis[2].dot(yArm) > 0 ? 1.0 : -1.0;
    auto planar = [&](const Vec3& v) { return Eigen::Vector2d(v.dot(xArm), v.dot(z)); };

    p.a1 = point[1].dot(xArm);
    p.c1 = point[1].z();
    const Eigen::Vector2d upper = planar(point[2] - point[1]);
    p.c2 = upper.norm();
    const double theta2 = std::atan2(upper.x(), upper.y());
    p.offsets[1] = -theta2;

    if (std::abs(axis[3].dot(yArm)) > kGeometryTolerance)
        notOpw(model, "joint 4 is not perpendicular to joint 3");
    Vec3 forearm = axis[3].normalized();
    if (forearm.dot(wrist - point[2]) < 0)
        forearm = -forearm;
    const Eigen::Vector2d f = planar(forearm);
    const double theta23 = std::atan2(f.x(), f.y());
    p.offsets[2] = -(theta23 - theta2);
    const Eigen::Vector2d v = planar(wrist - point[2]);
    p.a2 = v.x() * std::cos(theta23) - v.y() * std::sin(theta23);
    p.c3 = v.x() * std::sin(theta23) + v.y() * std::cos(theta23);
    p.b = wrist.dot(yArm);
    p.signs[3] = axis[3].dot(forearm) > 0 ? 1.0 : -1.0;

    // Wrist: θ4 turns joint 5's axis from y' (the sign of joint 5 chosen for the smaller offset),
    // θ5 tilts tool Z off the forearm, θ6 turns tool X about it.
    const Mat3 r0c = rotZ(theta1) * rotY(theta23);
    const Vec3 a5 = r0c.transpose() * axis[4];
    if (std::abs(a5.z()) > kGeometryTolerance)
        notOpw(model, "joint 5 is not perpendicular to joint 4");
    double theta4 = std::atan2(-a5.x(), a5.y());
    p.signs[4] = 1.0;
    if (std::abs(theta4) > M_PI / 2) {
        theta4 = wrapAngle(theta4 + M_PI);
        p.signs[4] = -1.0;
    }
    p.offsets[3] = -theta4;
    const RigidTransform& tool = frames[kJointCount];
    const Vec3 toolZ = tool.rotation.col(2);
    if (!parallel(axis[5], toolZ))
        notOpw(model, "tool0's Z is not along joint 6");
    const Mat3 g = r0c * rotZ(theta4);
    const Vec3 zG = g.transpose() * toolZ;
    const double theta5 = std::atan2(zG.x(), zG.z());
    p.offsets[4] = -theta5;
    p.signs[5] = axis[5].dot(toolZ) > 0 ? 1.0 : -1.0;
    const Vec3 flange = tool.translation - wrist;
    p.c4 = flange.dot(toolZ);
    if ((flange - p.c4 * toolZ).norm() > kGeometryTolerance)
        notOpw(model, "tool0 is not on joint 6's axis");
    const Mat3 n = (g * rotY(theta5)).transpose() * tool.rotation;
    p.offsets[5] = -std::atan2(n(1, 0), n(0, 0));

    unsigned state = 12345u;
    for (int k = 0; k < 64; ++k) {
        const JointVector q = sampleJoints(state);
        const RigidTransform a = forwardKinematics(model, q);
        const RigidTransform b = opwForward(p, q);
        const double dp = (a.translation - b.translation).norm();
        const double dr = (a.rotation - b.rotation).cwiseAbs().maxCoeff();
        if (dp > 1e-6 || dr > 1e-9) {
            std::ostringstream why;
            why << "its closed form differs from the URDF by " << dp << " mm";
            notOpw(model, why.str());
        }
    }
    return p;
}

void OpwSolver::solve(const RigidTransform& tool0InBase, const JointVector*,
                      std::vector<JointVector>& solutions) const {
    const OpwParameters& p = m_p;
    const Mat3& r = tool0InBase.rotation;
    const Vec3 c = tool0InBase.translation - p.c4 * r.col(2);

    const double nx1 = std::sqrt(std::max(0.0, c.x() * c.x() + c.y() * c.y() - p.b * p.b)) - p.a1;
    const double phi = std::atan2(c.y(), c.x());
    const double beta = std::atan2(p.b, nx1 + p.a1);
    const double theta1[2] = {phi - beta, phi + beta - M_PI};

    const double dz = c.z() - p.c1;
    const double kappa2 = p.a2 * p.a2 + p.c3 * p.c3;
    const double psi3 = std::atan2(p.a2, p.c3);
    const double c2sq = p.c2 * p.c2;
    const double kappaTerm = 2.0 * p.c2 * std::sqrt(kappa2);
    // Front (shoulder over the wrist) and back solutions: distance s from joint 2 to the wrist
    // centre in the arm plane, horizontal distance nx.
    const double nx[2] = {nx1, nx1 + 2.0 * p.a1};
    for (int shoulder = 0; shoulder < 2; ++shoulder) {
        const double s2 = nx[shoulder] * nx[shoulder] + dz * dz;
        const double s = std::sqrt(s2);
        const double cosUpper = (s2 + c2sq - kappa2) / (2.0 * s * p.c2);
        const double cosElbow = (s2 - c2sq - kappa2) / kappaTerm;
        if (!(std::abs(cosUpper) <= 1.0 + 1e-12) || !(std::abs(cosElbow) <= 1.0 + 1e-12))
            continue; // out of reach (or NaN at s = 0)
        const double upper = std::acos(std::clamp(cosUpper, -1.0, 1.0));
        const double elbow = std::acos(std::clamp(cosElbow, -1.0, 1.0));
        const double toWrist = std::atan2(nx[shoulder], dz);
        const double t1 = theta1[shoulder];
        const double s1 = std::sin(t1), c1 = std::cos(t1);
        for (int e = 0; e < 2; ++e) {
            const double sign = e == 0 ? 1.0 : -1.0;
            const double t2 = shoulder == 0 ? -sign * upper + toWrist : -sign * upper - toWrist;
            const double t3 = sign * elbow - psi3;
            const double s23 = std::sin(t2 + t3), c23 = std::cos(t2 + t3);
            Mat3 r0c;
            r0c << c1 * c23, -s1, c1 * s23, s1 * c23, c1, s1 * s23, -s23, 0.0, c23;
            const Mat3 rce = r0c.transpose() * r;
            const double s5 = std::hypot(rce(0, 2), rce(1, 2));
            double t4, t5, t6;
            if (s5 > 1e-12) {
                t4 = std::atan2(rce(1, 2), rce(0, 2));
                t5 = std::atan2(s5, rce(2, 2));
                t6 = std::atan2(rce(2, 1), -rce(2, 0));
            } else if (rce(2, 2) > 0) { // θ5 = 0: only θ4 + θ6 is defined
                t4 = 0.0;
                t5 = 0.0;
                t6 = std::atan2(rce(1, 0), rce(0, 0));
            } else { // θ5 = π: only θ6 − θ4 is defined
                t4 = 0.0;
                t5 = M_PI;
                t6 = std::atan2(rce(1, 0), rce(1, 1));
            }
            const double wrists[2][3] = {{t4, t5, t6}, {t4 + M_PI, -t5, t6 + M_PI}};
            for (const auto& w : wrists) {
                const double theta[kJointCount] = {t1, t2, t3, w[0], w[1], w[2]};
                JointVector q;
                for (std::size_t i = 0; i < kJointCount; ++i)
                    q[i] = fromOpw(p, i, theta[i]);
                solutions.push_back(q);
            }
        }
    }
}

} // namespace geocover::robot
