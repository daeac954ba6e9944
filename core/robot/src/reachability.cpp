#include "robot/reachability.h"

#include "planning/robot_frames.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace geocover::robot {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kSaturationDeg = 45.0; // margins beyond this count as "plenty"

/// |det J| with the linear rows scaled by 1/reach, from the joint frames.
double scaledDeterminant(const RobotModel& model,
                         const std::array<RigidTransform, kJointCount + 1>& frames, double reach) {
    const Vec3 tip = frames[kJointCount].translation;
    Eigen::Matrix<double, 6, 6> j;
    for (std::size_t i = 0; i < kJointCount; ++i) {
        const Vec3 axis = frames[i].rotation * model.joints[i].axis;
        const auto col = static_cast<Eigen::Index>(i);
        j.block<3, 1>(0, col) = axis.cross(tip - frames[i].translation) / reach;
        j.block<3, 1>(3, col) = axis;
    }
    return std::abs(j.partialPivLu().determinant());
}

double wristAngleDeg(const RobotModel& model,
                     const std::array<RigidTransform, kJointCount + 1>& frames) {
    const Vec3 a4 = frames[3].rotation * model.joints[3].axis;
    const Vec3 a6 = frames[5].rotation * model.joints[5].axis;
    const double c = std::clamp(std::abs(a4.dot(a6)), 0.0, 1.0);
    return std::acos(c) / kDeg;
}

double factor(double deg) {
    return std::min(1.0, std::max(0.0, deg) / kSaturationDeg);
}

const RigidTransform kRoll180{Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix(),
                              Vec3::Zero()};

constexpr int kTiltDirections = 6; // around the cone, 60° apart

/// Two rings of sampled offsets, at half and at the whole tolerance: in each every combination
/// of roll {0, ±r}, tilt {none, t towards 0°, 60°, ..., 300°} and stand-off {0, ±s} but the
/// planned pose itself. Empty when the tolerance is off.
std::vector<std::vector<PoseOffset>> sampledOffsets(const ViewpointTolerance& tolerance,
                                                    double depthBandMm) {
    const double standoff = std::min(std::max(0.0, tolerance.standoffMm), depthBandMm);
    const double roll = std::max(0.0, tolerance.rollDeg);
    const double tilt = std::max(0.0, tolerance.tiltDeg);
    std::vector<std::vector<PoseOffset>> rings;
    if (!(roll > 0.0 || tilt > 0.0 || standoff > 0.0))
        return rings;
    for (const double f : {0.5, 1.0}) {
        std::vector<double> rolls{0.0}, standoffs{0.0};
        std::vector<std::pair<double, double>> tilts{{0.0, 0.0}};
        if (roll > 0.0)
            rolls.insert(rolls.end(), {-f * roll, f * roll});
        if (standoff > 0.0)
            standoffs.insert(standoffs.end(), {-f * standoff, f * standoff});
        if (tilt > 0.0)
            for (int k = 0; k < kTiltDirections; ++k)
                tilts.emplace_back(f * tilt, 360.0 * k / kTiltDirections);
        std::vector<PoseOffset>& ring = rings.emplace_back();
        for (const double r : rolls)
            for (const auto& [t, azimuth] : tilts)
                for (const double d : standoffs)
                    if (r != 0.0 || t != 0.0 || d != 0.0)
                        ring.push_back({r, t, azimuth, d});
    }
    return rings;
}

} // namespace

RigidTransform PoseOffset::frame(double pivotMm) const {
    // Roll about the axis, step back along it, then tilt about the point `pivotMm` ahead:
    // x ↦ Rt · (Rz · x − (0, 0, s + pivot)) + (0, 0, pivot).
    const double azimuth = tiltAzimuthDeg * kDeg;
    // Turning about the in-image direction perpendicular to the tilt's moves the axis towards it.
    const Vec3 tiltAxis(-std::sin(azimuth), std::cos(azimuth), 0.0);
    const Mat3 tilt = Eigen::AngleAxisd(tiltDeg * kDeg, tiltAxis).toRotationMatrix();
    const Mat3 roll = Eigen::AngleAxisd(rollDeg * kDeg, Vec3::UnitZ()).toRotationMatrix();
    RigidTransform t;
    t.rotation = tilt * roll;
    t.translation = tilt * Vec3(0, 0, -(standoffMm + pivotMm)) + Vec3(0, 0, pivotMm);
    return t;
}

void setCameraDepth(ReachOptions& options, double standoffMm, double depthTolerance) {
    options.pivotMm = standoffMm;
    options.depthBandMm = standoffMm * depthTolerance;
}

std::string_view reachStatusName(ReachStatus status) {
    switch (status) {
    case ReachStatus::Reachable:
        return "reachable";
    case ReachStatus::Singular:
        return "singular";
    case ReachStatus::JointLimits:
        return "joint_limits";
    case ReachStatus::OutOfReach:
        return "out_of_reach";
    }
    return "out_of_reach";
}

ReachEvaluator::ReachEvaluator(const RobotModel& model, const KinematicsSolver& solver,
                               ReachOptions options)
    : m_model(model)
    , m_solver(solver)
    , m_options(options)
    , m_sphere(reachSphere(model))
    , m_mountInverse(options.mount.inverse()) {
    // The normalising manipulability: the largest over deterministic in-limit samples.
    double best = 0.0;
    unsigned state = 2024u;
    for (int k = 0; k < 512; ++k) {
        JointVector q;
        for (std::size_t i = 0; i < kJointCount; ++i) {
            state = state * 1664525u + 1013904223u;
            const double u = static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
            const JointLimits& l = model.joints[i].limits;
            q[i] = l.lower + u * (l.upper - l.lower);
        }
        best = std::max(best, scaledDeterminant(model, jointFrames(model, q), m_sphere.radius));
    }
    m_manipulabilityScale = best > 0 ? best : 1.0;
    m_rings = sampledOffsets(m_options.tolerance, m_options.depthBandMm);
}

SolutionQuality ReachEvaluator::quality(const JointVector& q) const {
    const auto frames = jointFrames(m_model, q);
    SolutionQuality s;
    s.limitMarginDeg = limitMargin(m_model, q) / kDeg;
    s.wristDeg = wristAngleDeg(m_model, frames);
    s.manipulability =
        std::min(1.0, scaledDeterminant(m_model, frames, m_sphere.radius) / m_manipulabilityScale);
    s.score = (factor(s.limitMarginDeg) + factor(s.wristDeg) + s.manipulability) / 3.0;
    return s;
}

ViewpointReach ReachEvaluator::evaluate(const planning::ViewpointPose& viewpoint,
                                        const JointVector* seed) const {
    return evaluate(viewpoint, m_options.base, seed);
}

/// What one evaluation has found so far.
struct ReachEvaluator::Search {
    bool anySolution = false;
    bool anyInLimits = false;
    bool found = false;
    ViewpointReach best;
    ReachStatus status() const {
        return found         ? ReachStatus::Reachable
               : anyInLimits ? ReachStatus::Singular
               : anySolution ? ReachStatus::JointLimits
                             : ReachStatus::OutOfReach;
    }
};

void ReachEvaluator::search(const RigidTransform& camera, const PoseOffset& offset,
                            const RigidTransform& base, const RigidTransform& baseInverse,
                            const JointVector* seed, Search& s) const {
    const double margin = m_options.limitMarginDeg * kDeg;
    ViewpointReach& best = s.best;
    thread_local std::vector<JointVector> solutions;
    const int rolls = m_options.allowRoll180 ? 2 : 1;
    for (int roll = 0; roll < rolls; ++roll) {
        const RigidTransform turned = roll == 0 ? camera : camera * kRoll180;
        const RigidTransform tool0 = baseInverse * (turned * m_mountInverse);
        if ((tool0.translation - m_sphere.center).norm() > m_sphere.radius)
            continue; // no joint vector gets there: skip the solver
        solutions.clear();
        m_solver.solve(tool0, seed, solutions);
        s.anySolution = s.anySolution || !solutions.empty();
        for (JointVector q : solutions) {
            if (!fitToLimits(m_model, q, margin))
                continue;
            s.anyInLimits = true;
            // Each factor is at most 1: skip the forward kinematics and the determinant of a
            // solution that cannot beat the best one found.
            const double limit = limitMargin(m_model, q) / kDeg;
            if (s.found && (factor(limit) + 2.0) / 3.0 <= best.quality.score)
                continue;
            const auto frames = jointFrames(m_model, q);
            const double wrist = wristAngleDeg(m_model, frames);
            if (wrist < m_options.wristSingularDeg)
                continue;
            const double partial = factor(limit) + factor(wrist);
            if (s.found && (partial + 1.0) / 3.0 <= best.quality.score)
                continue;
            const double manip = std::min(1.0, scaledDeterminant(m_model, frames, m_sphere.radius) /
                                                   m_manipulabilityScale);
            if (manip < m_options.minManipulability)
                continue;
            const double score = (partial + manip) / 3.0;
            if (!s.found || score > best.quality.score) {
                s.found = true;
                best.joints = q;
                best.rollDeg = roll == 0 ? 0.0 : 180.0;
                best.offset = offset;
                best.quality = {limit, wrist, manip, score};
                best.tool = base * frames[kJointCount] * m_options.mount;
            }
        }
    }
}

ViewpointReach ReachEvaluator::evaluate(const planning::ViewpointPose& viewpoint,
                                        const RigidTransform& base, const JointVector* seed) const {
    const RigidTransform camera = planning::toolFrame(viewpoint);
    const RigidTransform baseInverse = base.inverse();
    Search planned;
    search(camera, PoseOffset{}, base, baseInverse, seed, planned);
    // The fast path: reachable as planned (or no freedom to try).
    if (planned.found || m_rings.empty()) {
        planned.best.status = planned.status();
        return planned.best;
    }
    for (const std::vector<PoseOffset>& ring : m_rings) {
        Search offset;
        for (const PoseOffset& o : ring)
            search(camera * o.frame(m_options.pivotMm), o, base, baseInverse, seed, offset);
        if (offset.found) {
            offset.best.status = ReachStatus::Reachable;
            return offset.best;
        }
    }
    planned.best.status = planned.status();
    return planned.best;
}

std::vector<ViewpointReach>
ReachEvaluator::evaluateAll(std::span<const planning::ViewpointPose> viewpoints) const {
    std::vector<ViewpointReach> out;
    out.reserve(viewpoints.size());
    const JointVector* seed = nullptr;
    for (const planning::ViewpointPose& v : viewpoints) {
        out.push_back(evaluate(v, seed));
        if (out.back().reachable())
            seed = &out.back().joints;
    }
    return out;
}

} // namespace geocover::robot
