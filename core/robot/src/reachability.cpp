#include "robot/reachability.h"

#include "planning/robot_frames.h"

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

} // namespace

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

ViewpointReach ReachEvaluator::evaluate(const planning::ViewpointPose& viewpoint,
                                        const RigidTransform& base, const JointVector* seed) const {
    const RigidTransform camera = planning::toolFrame(viewpoint);
    const RigidTransform baseInverse = base.inverse();
    const double margin = m_options.limitMarginDeg * kDeg;
    bool anySolution = false;
    bool anyInLimits = false;
    bool found = false;
    ViewpointReach best;
    thread_local std::vector<JointVector> solutions;
    const int rolls = m_options.allowRoll180 ? 2 : 1;
    for (int roll = 0; roll < rolls; ++roll) {
        const RigidTransform turned = roll == 0 ? camera : camera * kRoll180;
        const RigidTransform tool0 = baseInverse * (turned * m_mountInverse);
        if ((tool0.translation - m_sphere.center).norm() > m_sphere.radius)
            continue; // no joint vector gets there: skip the solver
        solutions.clear();
        m_solver.solve(tool0, seed, solutions);
        anySolution = anySolution || !solutions.empty();
        for (JointVector q : solutions) {
            if (!fitToLimits(m_model, q, margin))
                continue;
            anyInLimits = true;
            // Each factor is at most 1: skip the forward kinematics and the determinant of a
            // solution that cannot beat the best one found.
            const double limit = limitMargin(m_model, q) / kDeg;
            if (found && (factor(limit) + 2.0) / 3.0 <= best.quality.score)
                continue;
            const auto frames = jointFrames(m_model, q);
            const double wrist = wristAngleDeg(m_model, frames);
            if (wrist < m_options.wristSingularDeg)
                continue;
            const double partial = factor(limit) + factor(wrist);
            if (found && (partial + 1.0) / 3.0 <= best.quality.score)
                continue;
            const double manip = std::min(1.0, scaledDeterminant(m_model, frames, m_sphere.radius) /
                                                   m_manipulabilityScale);
            if (manip < m_options.minManipulability)
                continue;
            const double score = (partial + manip) / 3.0;
            if (!found || score > best.quality.score) {
                found = true;
                best.joints = q;
                best.rollDeg = roll == 0 ? 0.0 : 180.0;
                best.quality = {limit, wrist, manip, score};
                best.tool = base * frames[kJointCount] * m_options.mount;
            }
        }
    }
    best.status = found         ? ReachStatus::Reachable
                  : anyInLimits ? ReachStatus::Singular
                  : anySolution ? ReachStatus::JointLimits
                                : ReachStatus::OutOfReach;
    return best;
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
