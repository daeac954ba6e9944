#include "motion/ladder.h"

#include "planning/robot_frames.h"
#include "robot/arm_configuration.h"
#include "robot/reachability_filter.h"

#include <algorithm>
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

RigidTransform rungCamera(const planning::ViewpointPose& viewpoint, const Rung& rung,
                          double pivotMm) {
    RigidTransform camera = planning::toolFrame(viewpoint);
    if (rung.offset.any())
        camera = camera * rung.offset.frame(pivotMm);
    return rung.rollDeg != 0.0 ? camera * kRoll180 : camera;
}

planning::ViewpointPose offsetWaypoint(const planning::ViewpointPose& pose,
                                       const planning::ViewpointPose& viewpoint,
                                       const robot::PoseOffset& offset, double pivotMm) {
    if (!offset.any())
        return pose;
    const RigidTransform planned = planning::toolFrame(viewpoint);
    return robot::transformedPose(planned * offset.frame(pivotMm) * planned.inverse(), pose);
}

namespace {

/// One usable solution before the collision check.
struct Candidate {
    JointVector q{};
    double rollDeg = 0.0;
    robot::PoseOffset offset;
    double deviation = 0.0;
    double score = 0.0;
};

/// How much of the tolerance an offset uses (Rung::deviation).
double deviationOf(const robot::PoseOffset& o, const robot::ReachOptions& options) {
    const robot::ViewpointTolerance& t = options.tolerance;
    const double standoff = std::min(t.standoffMm, options.depthBandMm);
    double d = 0.0;
    if (t.rollDeg > 0.0)
        d += std::abs(o.rollDeg) / t.rollDeg;
    if (t.tiltDeg > 0.0)
        d += std::abs(o.tiltDeg) / t.tiltDeg;
    if (standoff > 0.0)
        d += std::abs(o.standoffMm) / standoff;
    return d;
}

/// What the solutions of one viewpoint came to, for its status.
struct Found {
    bool anySolution = false, anyInLimits = false, anyUsable = false;

    robot::ReachStatus status() const {
        return anyUsable     ? robot::ReachStatus::Reachable
               : anyInLimits ? robot::ReachStatus::Singular
               : anySolution ? robot::ReachStatus::JointLimits
                             : robot::ReachStatus::OutOfReach;
    }
};

/// The usable solutions of the camera at `camera` (world) and of its 180° roll.
void usableSolutions(const robot::ReachEvaluator& evaluator, const robot::KinematicsSolver& solver,
                     const RigidTransform& camera, const robot::PoseOffset& offset,
                     std::vector<Candidate>& out, Found& found) {
    const robot::ReachOptions& o = evaluator.options();
    const robot::RobotModel& model = evaluator.model();
    const RigidTransform baseInverse = o.base.inverse();
    const RigidTransform mountInverse = o.mount.inverse();
    const double margin = o.limitMarginDeg * kDeg;
    const double deviation = offset.any() ? deviationOf(offset, o) : 0.0;
    std::vector<JointVector> solutions;
    for (int roll = 0; roll < (o.allowRoll180 ? 2 : 1); ++roll) {
        const RigidTransform turned = roll == 0 ? camera : camera * kRoll180;
        solutions.clear();
        solver.solve(baseInverse * (turned * mountInverse), nullptr, solutions);
        found.anySolution = found.anySolution || !solutions.empty();
        for (JointVector q : solutions) {
            if (!robot::fitToLimits(model, q, margin))
                continue;
            found.anyInLimits = true;
            const robot::SolutionQuality quality = evaluator.quality(q);
            if (quality.wristDeg < o.wristSingularDeg ||
                quality.manipulability < o.minManipulability)
                continue;
            found.anyUsable = true;
            out.push_back({q, roll == 0 ? 0.0 : 180.0, offset, deviation, quality.score});
        }
    }
}

/// Appends the collision-free candidates (at most `most`) with their whole-turn variants.
void addRungs(const robot::ReachEvaluator& evaluator, std::span<const Candidate> candidates,
              const CollisionScene* scene, std::size_t most, ViewpointRungs& out) {
    const robot::RobotModel& model = evaluator.model();
    const double margin = evaluator.options().limitMarginDeg * kDeg;
    std::size_t kept = 0;
    for (const Candidate& c : candidates) {
        if (kept >= most)
            break;
        // Whole turns do not move the arm: one collision check serves every variant.
        if (scene && scene->check(c.q, false).collision) {
            ++out.colliding;
            continue;
        }
        ++kept;
        const int config = configurationBits(model, c.q);
        for (const JointVector& v : turnVariants(model, c.q, margin))
            out.rungs.push_back({v, c.rollDeg, config, c.score, c.offset, c.deviation});
    }
}

} // namespace

ViewpointRungs viewpointRungs(const robot::ReachEvaluator& evaluator,
                              const robot::KinematicsSolver& solver,
                              const planning::ViewpointPose& viewpoint,
                              const CollisionScene* scene) {
    const RigidTransform camera = planning::toolFrame(viewpoint);
    ViewpointRungs out;
    Found planned;
    std::vector<Candidate> candidates;
    usableSolutions(evaluator, solver, camera, {}, candidates, planned);
    addRungs(evaluator, candidates, scene, candidates.size(), out);
    out.status = planned.status();
    if (!out.rungs.empty())
        return out;
    // Planned, no rung: the tolerance's offsets, ring by ring, as reach tries them.
    const double pivot = evaluator.options().pivotMm;
    for (const std::vector<robot::PoseOffset>& ring : evaluator.offsetRings()) {
        candidates.clear();
        Found offset;
        for (const robot::PoseOffset& o : ring)
            usableSolutions(evaluator, solver, camera * o.frame(pivot), o, candidates, offset);
        std::stable_sort(
            candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
                return a.deviation != b.deviation ? a.deviation < b.deviation : a.score > b.score;
            });
        addRungs(evaluator, candidates, scene, kMaxToleranceSolutions, out);
        if (offset.anyUsable)
            out.status = robot::ReachStatus::Reachable;
        if (!out.rungs.empty())
            break;
    }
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
