#pragma once

#include "motion/collision_scene.h"
#include "motion/ptp_timing.h"
#include "robot/reachability.h"

#include <optional>
#include <span>
#include <vector>

/// The ladder of joint solutions over a viewpoint order and the shortest path through it
/// (docs/motion.md "Sequencing").
namespace geocover::motion {

/// One usable joint solution of a viewpoint: within the limits (with the margin), away from
/// singularities by the reach thresholds, and collision-free.
struct Rung {
    JointVector q{};
    double rollDeg = 0.0; ///< 0 or 180 about the optical axis
    int config = 0;       ///< shoulder back (1) | elbow down (2) | wrist flipped (4)
    double score = 0.0;   ///< robot::SolutionQuality::score
    /// The viewpoint tolerance used (robot::ReachOptions::tolerance; all 0: the pose as planned).
    robot::PoseOffset offset;
    /// How much of the tolerance the offset uses: |roll|/δroll + tilt/δtilt + |stand-off|/δs
    /// (0 as planned, 0.5 for one freedom at half its tolerance); SequenceOptions weighs it.
    double deviation = 0.0;
};

/// Every rung of one viewpoint, and why there is none.
struct ViewpointRungs {
    std::vector<Rung> rungs;
    robot::ReachStatus status = robot::ReachStatus::OutOfReach; ///< the reach answer
    int colliding = 0; ///< solutions dropped because they collide
};

/// All solutions of the viewpoint (both rolls when the options allow it), each joint also turned
/// by ±360° where its range allows (a different turn, the same pose), kept when usable; `scene`
/// may be null (no collision check). `solver` must be the evaluator's. When the planned pose
/// gives no rung (none usable, or all colliding) and the evaluator's tolerance allows, its
/// offset rings are tried as reach tries them (robot::ReachEvaluator::offsetRings: half, then
/// the whole tolerance): the rungs of the first ring that has any, at most
/// kMaxToleranceSolutions solutions (the least deviation first, then the best score).
ViewpointRungs viewpointRungs(const robot::ReachEvaluator& evaluator,
                              const robot::KinematicsSolver& solver,
                              const planning::ViewpointPose& viewpoint,
                              const CollisionScene* scene);

/// The most solutions a viewpoint keeps from its offset ring (before whole-turn variants): the
/// sequencer's work grows with the square of a layer's rungs.
inline constexpr std::size_t kMaxToleranceSolutions = 16;

/// The camera frame (world) a rung reaches: the viewpoint's tool frame, offset by the rung's
/// tolerance (tilts about the point `pivotMm` ahead, robot::ReachOptions::pivotMm) and turned by
/// its roll.
RigidTransform rungCamera(const planning::ViewpointPose& viewpoint, const Rung& rung,
                          double pivotMm);

/// `pose` (a waypoint of the viewpoint's stop: the viewpoint itself, its approach or retract)
/// carried along with the viewpoint when its rung uses an offset: the rigid motion taking the
/// planned camera frame to the offset one, applied to the pose (the roll is not included).
planning::ViewpointPose offsetWaypoint(const planning::ViewpointPose& pose,
                                       const planning::ViewpointPose& viewpoint,
                                       const robot::PoseOffset& offset, double pivotMm);

/// The configuration bits of a joint vector (Rung::config).
int configurationBits(const robot::RobotModel& model, const JointVector& q);

/// The IK solution for tool0 at `tool0` (robot base frame) nearest `seed` within the limits,
/// each joint turned by whole turns towards the seed: the same configuration, no unwinding. The
/// simulation solves its approach, retract and via points by it, and a program's points next to
/// a chosen solution; nullopt when no solution is within the limits.
std::optional<JointVector> nearestSolution(const robot::RobotModel& model,
                                           const robot::KinematicsSolver& solver,
                                           const RigidTransform& tool0, const JointVector& seed);

struct SequenceOptions {
    /// Added to a move's cost for each change of configuration: large, so that a flip-free
    /// path wins whenever one exists, then the fewest flips (seconds).
    double flipPenaltyS = 1.0e4;
    /// Added per viewpoint as (1 − score) · this: of two paths about as fast, the one through
    /// better solutions (limit margin, wrist angle, manipulability) wins (seconds).
    double qualityWeightS = 0.5;
    /// Added per viewpoint as Rung::deviation · this: of the tolerance's poses, the sequencer
    /// prefers those nearer the plan (seconds).
    double deviationWeightS = 1.0;
};

/// The chosen rung of every viewpoint.
struct Sequence {
    std::vector<int> choice;          ///< rung index per viewpoint; −1 for one without rungs
    std::vector<std::size_t> flipsAt; ///< viewpoints entered with a change of configuration
    double moveTimeS = 0.0;           ///< PTP time of home → … → home along the choice
};

/// The shortest path home → one rung per viewpoint (in order; viewpoints without rungs are
/// passed over) → home, the cost of a step its synchronised PTP time, plus the flip penalty when
/// the configuration changes (not counted for the moves from and to home), plus the rung's
/// quality and deviation terms. Dynamic programming
/// over the ladder: O(Σ kᵢ·kᵢ₊₁).
Sequence sequenceLadder(std::span<const ViewpointRungs> ladder, const JointVector& home,
                        const JointMotionLimits& limits, const SequenceOptions& options = {});

} // namespace geocover::motion
