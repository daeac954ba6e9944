#include "motion/ladder.h"

#include "planning/robot_frames.h"
#include "robot/arm_configuration.h"

#include <cmath>
#include <limits>

namespace geocover::motion {
namespace {

constexpr double kDeg = M_PI / 180.0;

const RigidTransform kRoll180{Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix(),
                              Vec3::Zero()};

/// q and its copies with whole turns added to joints whose range exceeds a turn (the same pose,
/// a different way of winding the cables there), each within the limits shrunk by `margin`.
std::vector<JointVector> turnVariants(const robot::RobotModel& model, const JointVector& q,
                                      double margin) {
    std::vector<JointVector> out{q};
    for (std::size_t i = 0; i < robot::kJointCount; ++i) {
        const robot::JointLimits& l = model.joints[i].limits;
        if (l.upper - l.lower <= 2 * M_PI)
            continue;
        const std::size_t n = out.size();
        for (std::size_t k = 0; k < n; ++k)
            for (const double turn : {-2 * M_PI, 2 * M_PI}) {
                JointVector v = out[k];
                v[i] += turn;
                if (v[i] >= l.lower + margin && v[i] <= l.upper - margin)
                    out.push_back(v);
            }
    }
    return out;
}

} // namespace

int configurationBits(const robot::RobotModel& model, const JointVector& q) {
    const robot::ArmConfiguration c = robot::armConfiguration(model, q);
    return (c.shoulderBack ? 1 : 0) | (c.elbowDown ? 2 : 0) | (c.wristFlipped ? 4 : 0);
}

ViewpointRungs viewpointRungs(const robot::ReachEvaluator& evaluator,
                              const robot::KinematicsSolver& solver,
                              const planning::ViewpointPose& viewpoint,
                              const CollisionScene* scene) {
    const robot::ReachOptions& o = evaluator.options();
    const robot::RobotModel& model = evaluator.model();
    const RigidTransform camera = planning::toolFrame(viewpoint);
    const RigidTransform baseInverse = o.base.inverse();
    const RigidTransform mountInverse = o.mount.inverse();
    const double margin = o.limitMarginDeg * kDeg;
    ViewpointRungs out;
    bool anySolution = false, anyInLimits = false, anyUsable = false;
    std::vector<JointVector> solutions;
    for (int roll = 0; roll < (o.allowRoll180 ? 2 : 1); ++roll) {
        const RigidTransform turned = roll == 0 ? camera : camera * kRoll180;
        solutions.clear();
        solver.solve(baseInverse * (turned * mountInverse), nullptr, solutions);
        anySolution = anySolution || !solutions.empty();
        for (JointVector q : solutions) {
            if (!robot::fitToLimits(model, q, margin))
                continue;
            anyInLimits = true;
            const robot::SolutionQuality quality = evaluator.quality(q);
            if (quality.wristDeg < o.wristSingularDeg ||
                quality.manipulability < o.minManipulability)
                continue;
            anyUsable = true;
            // Whole turns do not move the arm: one collision check serves every variant.
            if (scene && scene->check(q, false).collision) {
                ++out.colliding;
                continue;
            }
            const int config = configurationBits(model, q);
            for (const JointVector& v : turnVariants(model, q, margin))
                out.rungs.push_back({v, roll == 0 ? 0.0 : 180.0, config, quality.score});
        }
    }
    out.status = anyUsable     ? robot::ReachStatus::Reachable
                 : anyInLimits ? robot::ReachStatus::Singular
                 : anySolution ? robot::ReachStatus::JointLimits
                               : robot::ReachStatus::OutOfReach;
    return out;
}

std::optional<JointVector> nearestSolution(const robot::RobotModel& model,
                                           const robot::KinematicsSolver& solver,
                                           const RigidTransform& tool0, const JointVector& seed) {
    std::vector<JointVector> solutions;
    solver.solve(tool0, &seed, solutions);
    std::optional<JointVector> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (JointVector q : solutions) {
        double d = 0.0;
        for (std::size_t i = 0; i < robot::kJointCount; ++i) {
            q[i] = seed[i] + robot::wrapAngle(q[i] - seed[i]);
            d = std::max(d, std::abs(q[i] - seed[i]));
        }
        if (robot::withinLimits(model, q) && d < bestDistance) {
            bestDistance = d;
            best = q;
        }
    }
    return best;
}

} // namespace geocover::motion
