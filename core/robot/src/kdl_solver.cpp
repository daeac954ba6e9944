#include "robot/kdl_solver.h"

#include <Eigen/LU>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

namespace geocover::robot {
namespace {

// KDL works in metres here: its LMA weights and tolerances are tuned for metres and radians.
constexpr double kMPerMm = 1e-3;

KDL::Frame toKdl(const RigidTransform& t) {
    const Mat3& r = t.rotation;
    return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                    r(2, 1), r(2, 2)),
                      KDL::Vector(t.translation.x() * kMPerMm, t.translation.y() * kMPerMm,
                                  t.translation.z() * kMPerMm));
}

RigidTransform fromKdl(const KDL::Frame& f) {
    RigidTransform t;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            t.rotation(i, j) = f.M(static_cast<unsigned>(i), static_cast<unsigned>(j));
    t.translation = Vec3(f.p.x(), f.p.y(), f.p.z()) / kMPerMm;
    return t;
}

/// One KDL segment per joint as kdl_parser builds them: the joint turns about its axis through
/// its origin, expressed in the parent frame, then the origin transform follows.
KDL::Chain buildChain(const RobotModel& model) {
    KDL::Chain chain;
    for (const RobotJoint& joint : model.joints) {
        const KDL::Frame origin = toKdl(joint.origin);
        const KDL::Vector axis =
            origin.M * KDL::Vector(joint.axis.x(), joint.axis.y(), joint.axis.z());
        chain.addSegment(KDL::Segment(
            joint.name, KDL::Joint(joint.name, origin.p, axis, KDL::Joint::RotAxis), origin));
    }
    chain.addSegment(KDL::Segment("tool0", KDL::Joint(KDL::Joint::Fixed), toKdl(model.tool0)));
    return chain;
}

/// The i-th point of the 6-dimensional Halton sequence in [0, 1)^6.
JointVector halton(int index) {
    static constexpr int kPrimes[kJointCount] = {2, 3, 5, 7, 11, 13};
    JointVector u;
    for (std::size_t d = 0; d < kJointCount; ++d) {
        double f = 1.0, r = 0.0;
        for (int i = index; i > 0; i /= kPrimes[d]) {
            f /= kPrimes[d];
            r += f * (i % kPrimes[d]);
        }
        u[d] = r;
    }
    return u;
}

/// A few Newton steps with GeoCover's own Jacobian: KDL measures the rotation error through an
/// arccosine, so LMA stalls near 1e-8 rad; the skew-symmetric part of ΔR stays exact there.
void polish(const RobotModel& model, const RigidTransform& goal, JointVector& q) {
    for (int iteration = 0; iteration < 4; ++iteration) {
        const RigidTransform at = forwardKinematics(model, q);
        const Mat3 dr = goal.rotation * at.rotation.transpose();
        Eigen::Matrix<double, 6, 1> error;
        error.head<3>() = goal.translation - at.translation;
        error.tail<3>() = 0.5 * Vec3(dr(2, 1) - dr(1, 2), dr(0, 2) - dr(2, 0), dr(1, 0) - dr(0, 1));
        if (error.head<3>().norm() < 1e-9 && error.tail<3>().norm() < 1e-13)
            return;
        const Eigen::Matrix<double, 6, 1> step = jacobian(model, q).partialPivLu().solve(error);
        if (!step.allFinite())
            return;
        for (std::size_t i = 0; i < kJointCount; ++i)
            q[i] += step(static_cast<Eigen::Index>(i));
    }
}

bool sameSolution(const JointVector& a, const JointVector& b) {
    for (std::size_t i = 0; i < kJointCount; ++i)
        if (std::abs(wrapAngle(a[i] - b[i])) > 1e-6)
            return false;
    return true;
}

} // namespace

struct KdlChain::Impl {
    KDL::Chain chain;
};

KdlChain::KdlChain(const RobotModel& model)
    : m_impl(std::make_unique<Impl>()) {
    m_impl->chain = buildChain(model);
}

KdlChain::~KdlChain() = default;

RigidTransform KdlChain::forward(const JointVector& q) const {
    KDL::ChainFkSolverPos_recursive fk(m_impl->chain);
    KDL::JntArray joints(kJointCount);
    for (unsigned i = 0; i < kJointCount; ++i)
        joints(i) = q[i];
    KDL::Frame out;
    fk.JntToCart(joints, out);
    return fromKdl(out);
}

struct KdlSolver::Impl {
    RobotModel model;
    KdlOptions options;
    KDL::Chain chain;
    std::vector<JointVector> starts;
};

KdlSolver::KdlSolver(const RobotModel& model, KdlOptions options)
    : m_impl(std::make_unique<Impl>()) {
    m_impl->model = model;
    m_impl->options = options;
    m_impl->chain = buildChain(model);
    // Starts spread over each joint's range, folded into one turn (IK results are wrapped).
    for (int k = 0; k < options.restarts; ++k) {
        const JointVector u = halton(k + 1);
        JointVector q;
        for (std::size_t i = 0; i < kJointCount; ++i) {
            const JointLimits& l = model.joints[i].limits;
            const double lo = std::max(l.lower, -M_PI), hi = std::min(l.upper, M_PI);
            q[i] = lo + u[i] * (hi - lo);
        }
        m_impl->starts.push_back(q);
    }
}

KdlSolver::~KdlSolver() = default;

void KdlSolver::solve(const RigidTransform& tool0InBase, const JointVector* seed,
                      std::vector<JointVector>& solutions) const {
    const Impl& d = *m_impl;
    // The LMA solver keeps scratch state: one per call keeps solve() const and thread-safe.
    Eigen::Matrix<double, 6, 1> weights;
    weights << 1, 1, 1, 0.5, 0.5, 0.5;
    KDL::ChainIkSolverPos_LMA lma(d.chain, weights, 1e-10, d.options.maxIterations, 1e-15);
    const KDL::Frame goal = toKdl(tool0InBase);
    const std::size_t first = solutions.size();
    KDL::JntArray init(kJointCount), out(kJointCount);
    auto attempt = [&](const JointVector& start) {
        for (unsigned i = 0; i < kJointCount; ++i)
            init(i) = start[i];
        lma.CartToJnt(init, goal, out);
        JointVector q;
        for (unsigned i = 0; i < kJointCount; ++i)
            q[i] = out(i);
        polish(d.model, tool0InBase, q);
        for (double& v : q)
            v = wrapAngle(v);
        const RigidTransform reached = forwardKinematics(d.model, q);
        if ((reached.translation - tool0InBase.translation).norm() >
                d.options.positionToleranceMm ||
            (reached.rotation - tool0InBase.rotation).cwiseAbs().maxCoeff() >
                d.options.rotationTolerance)
            return;
        for (std::size_t k = first; k < solutions.size(); ++k)
            if (sameSolution(solutions[k], q))
                return;
        solutions.push_back(q);
    };
    if (seed)
        attempt(*seed);
    for (const JointVector& start : d.starts)
        attempt(start);
}

} // namespace geocover::robot
