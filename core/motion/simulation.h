#pragma once

#include "motion/ladder.h"
#include "motion/ptp_timing.h"

#include <functional>
#include <optional>
#include <span>
#include <vector>

/// A program simulated before it is run (issue 16, docs/motion.md): the joint solution of each
/// viewpoint, the moves between them with their collision checks, and the cycle time.
namespace geocover::motion {

struct SimulationSettings {
    JointVector home{};             ///< start and end pose
    JointMotionLimits limits;       ///< PTP speed and acceleration (motionLimits())
    double approachMm = 50.0;       ///< approach and retract along the optical axis; 0: none
    double approachSpeedMmS = 50.0; ///< LIN speed of approach and retract
    double linearAccelMmS2 = 500.0; ///< LIN acceleration
    double dwellS = 2.0;            ///< held at each viewpoint
    double triggerS = 0.1;          ///< camera trigger at each viewpoint
    std::vector<double> viaLiftsMm{100.0, 200.0, 400.0}; ///< via heights tried, in turn
    /// No point of the robot moves more than this between two checked samples of a move (mm);
    /// 0: the collision margin, so a move clear at every sample keeps half the margin.
    double sampleStepMm = 0.0;
    /// Measure the exact clearance at every viewpoint (several ms a pose on a big panel), or
    /// only where a shape comes within the watch distance.
    bool measureEveryViewpoint = true;
    SequenceOptions sequence;
};

/// One piece of a move as it runs: the joint-space line from the previous piece's end (or the
/// move's start) to `q`, timed by a trapezoid (retract, PTP, a via point's two PTPs, approach).
/// Playback interpolates these (docs/motion.md, "Playback").
struct MoveSegment {
    /// What the piece is, so a program can write it as the simulation ran it: a LIN along the
    /// optical axis (retract, approach) or a PTP (to the next transit pose or home, or to a via
    /// point).
    enum class Kind { Retract, Ptp, Via, Approach };

    JointVector q{}; ///< at its end
    TrapezoidProfile profile;
    Kind kind = Kind::Ptp;
};

/// "retract", "ptp", "via", "approach" (the simulation JSON's segment kinds).
const char* segmentKindName(MoveSegment::Kind kind);

/// One leg of the program: from a viewpoint (or home) to the next (or home): retract, PTP
/// (through a via point when the direct one collides), approach.
struct MoveReport {
    int from = -1; ///< viewpoint index, −1 for home
    int to = -1;
    JointVector joints{}; ///< at the end
    /// The camera frame reached at the end (world): the viewpoint as planned, turned by the
    /// rung's roll and offset by its tolerance (rungCamera); at home its forward kinematics.
    RigidTransform camera;
    /// The deviation from the planned viewpoint the end uses (Rung::offset; 0 at home).
    robot::PoseOffset offset;
    double timeS = 0.0; ///< motion only (dwell and trigger are counted per viewpoint)
    /// Exact at its end when that is a viewpoint (SimulationSettings::measureEveryViewpoint), and
    /// wherever a sample came within the scene's watch distance (farther samples are only known
    /// to keep at least that far); infinity when nothing was measured.
    double minClearanceMm = 0.0;
    std::optional<CollisionReport> collision; ///< the first contact along the move
    std::optional<double> viaLiftMm;          ///< the via point's lift, when one was needed
    bool flip = false;                        ///< the configuration changes on this move
    int samples = 0;                          ///< poses checked
    /// The pieces in order; their times add up to timeS, the last ends at `joints`.
    std::vector<MoveSegment> path;
    /// Where the first contact was found: the piece of `path` and the fraction of its joint
    /// line (the end pose's own check: the last piece at 1); −1 without a contact.
    int contactSegment = -1;
    double contactFraction = 0.0;
};

struct SimulationResult {
    std::vector<ViewpointRungs> ladder; ///< per viewpoint
    Sequence sequence;
    std::vector<MoveReport> moves;
    double cycleTimeS = 0.0; ///< moves + (dwell + trigger) per visited viewpoint
    int collisions = 0;      ///< moves with a contact
    double minClearanceMm = 0.0;
    bool cancelled = false;

    /// The chosen solution of viewpoint k, or null when it has none.
    const Rung* chosen(std::size_t k) const;
};

/// Progress 0..1; return false to cancel.
using Progress = std::function<bool(double)>;

/// Every viewpoint's rungs (parallel), the sequence over them, then each leg built and checked
/// (parallel). Viewpoints without a usable solution are passed over.
SimulationResult simulate(const robot::ReachEvaluator& evaluator,
                          const robot::KinematicsSolver& solver, const CollisionScene& scene,
                          std::span<const planning::ViewpointPose> viewpoints,
                          const SimulationSettings& settings, const Progress& progress = {});

/// The bounds used for sampling: for each joint, an upper bound on how far (mm) any point of the
/// links after it or of the camera moves per radian of that joint.
std::array<double, robot::kJointCount> sweepRadii(const robot::RobotModel& model,
                                                  const CollisionOptions& cell);

} // namespace geocover::motion
