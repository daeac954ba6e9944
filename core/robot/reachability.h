#pragma once

#include "planning/viewpoint.h"
#include "robot/kinematics_solver.h"

#include <limits>
#include <span>
#include <string_view>
#include <vector>

namespace geocover::robot {

/// Why a viewpoint is or is not reachable, from best to worst: a viewpoint is Singular when some
/// solution is within the limits but none away from singularities, JointLimits when solutions
/// exist but none within the limits, OutOfReach when there is no solution at all.
enum class ReachStatus { Reachable, Singular, JointLimits, OutOfReach };

/// "reachable", "singular", "joint_limits", "out_of_reach".
std::string_view reachStatusName(ReachStatus status);

/// A viewpoint's optional extra freedom (SPEC §10), each a ± half-range; 0 turns it off. Tried
/// only when neither the viewpoint nor its 180° roll is reachable (docs/design.md, "The robot
/// cell"), so it never changes the answer of a viewpoint that is reachable as planned.
struct ViewpointTolerance {
    double rollDeg = 0.0;    ///< about the optical axis
    double tiltDeg = 0.0;    ///< of the optical axis, turning about the point the camera looks at
    double standoffMm = 0.0; ///< along the optical axis (kept inside ReachOptions::depthBandMm)

    bool any() const { return rollDeg > 0.0 || tiltDeg > 0.0 || standoffMm > 0.0; }
    bool operator==(const ViewpointTolerance&) const = default;
};

/// The largest tolerances accepted (the cell, the CLI, the Robot dock).
inline constexpr double kMaxRollToleranceDeg = 90.0;
inline constexpr double kMaxTiltToleranceDeg = 45.0;
inline constexpr double kMaxStandoffToleranceMm = 1000.0;

/// The offset from the planned pose a solution uses (all 0: the pose as planned).
struct PoseOffset {
    double rollDeg = 0.0;        ///< about the optical axis, besides the 0°/180° choice
    double tiltDeg = 0.0;        ///< the optical axis turned by this much ...
    double tiltAzimuthDeg = 0.0; ///< ... towards this direction, from image right (X) to Y
    double standoffMm = 0.0;     ///< > 0: farther from the surface

    bool any() const { return rollDeg != 0.0 || tiltDeg != 0.0 || standoffMm != 0.0; }
    /// The offset camera frame in the planned one; tilts turn about the point `pivotMm` ahead.
    RigidTransform frame(double pivotMm) const;
};

/// The robot cell and the thresholds of docs/design.md, "The robot cell". Frames in mm; angles in
/// degrees.
struct ReachOptions {
    RigidTransform base;      ///< base_link in the world
    RigidTransform mount;     ///< the camera frame in tool0 (identity: the camera frame is tool0)
    bool allowRoll180 = true; ///< the camera may also be turned 180° about its optical axis
    double limitMarginDeg = 1.0;     ///< every joint stays this far inside its limits
    double wristSingularDeg = 5.0;   ///< joints 4 and 6 closer to parallel than this: singular
    double minManipulability = 0.02; ///< normalised manipulability below this: singular
    ViewpointTolerance tolerance;    ///< off by default
    /// The camera's stand-off d0 (mm): a tilt turns the camera about the surface point d0 ahead
    /// of it, so it still looks at the same point (0: about the camera itself).
    double pivotMm = 0.0;
    /// Half the camera's depth band (mm, d0 · the coverage depth tolerance): stand-off offsets
    /// never go beyond it, whatever tolerance.standoffMm says.
    double depthBandMm = std::numeric_limits<double>::infinity();
};

/// The camera's part of the options: tilts turn about the point `standoffMm` (d0) ahead, and
/// stand-off offsets stay within ± d0 · `depthTolerance` (planning::CoverageOptions' depth band).
void setCameraDepth(ReachOptions& options, double standoffMm, double depthTolerance);

/// How good one joint solution is. score = (min(1, limitMarginDeg/45°) + min(1, wristDeg/45°)
/// + manipulability) / 3, in [0, 1]; the best solution of a viewpoint has the highest score.
struct SolutionQuality {
    double limitMarginDeg = 0.0; ///< smallest distance of a joint to its nearer limit
    double wristDeg = 0.0;       ///< angle between the axes of joints 4 and 6, folded to 0..90°
    /// |det J| with the linear rows divided by the reach radius, over the largest such value on
    /// 512 sample poses, clamped to 1: near 0 at shoulder, elbow and wrist singularities.
    double manipulability = 0.0;
    double score = 0.0;
};

/// The answer for one viewpoint.
struct ViewpointReach {
    ReachStatus status = ReachStatus::OutOfReach;
    JointVector joints{}; ///< the best solution (when reachable), robot's own convention, rad
    double rollDeg = 0.0; ///< 0 or 180: the roll about the optical axis the solution uses
    PoseOffset offset;    ///< the freedom used beyond the roll (ReachOptions::tolerance)
    SolutionQuality quality;
    RigidTransform tool; ///< the camera frame reached (forward kinematics), world

    bool reachable() const { return status == ReachStatus::Reachable; }
};

/// Evaluates viewpoints against one robot, solver and cell. Immutable: safe to share between
/// threads (given a thread-safe solver, as all KinematicsSolvers are).
class ReachEvaluator {
public:
    ReachEvaluator(const RobotModel& model, const KinematicsSolver& solver,
                   ReachOptions options = {});

    /// The viewpoint's tool frame (docs/design.md: Z = optical axis, X = image right), turned by 0°
    /// or 180° about Z, carried to tool0 through the mount and solved; the best solution kept.
    /// When neither is reachable and options().tolerance allows, the sampled offsets are tried
    /// in two rings (half, then the whole tolerance): the best solution of the first ring that
    /// has one, its offset recorded; otherwise the status is the planned pose's.
    ViewpointReach evaluate(const planning::ViewpointPose& viewpoint,
                            const JointVector* seed = nullptr) const;
    /// The same with base_link at `base` instead of options().base (for base placement).
    ViewpointReach evaluate(const planning::ViewpointPose& viewpoint, const RigidTransform& base,
                            const JointVector* seed) const;
    /// Every viewpoint in order, each seeded with the previous reachable solution.
    std::vector<ViewpointReach>
    evaluateAll(std::span<const planning::ViewpointPose> viewpoints) const;

    /// Quality of one joint vector (no limit or singularity check).
    SolutionQuality quality(const JointVector& q) const;

    const ReachOptions& options() const { return m_options; }
    const RobotModel& model() const { return m_model; }

    /// The offsets tried beyond the planned pose, ring by ring (docs/design.md).
    const std::vector<std::vector<PoseOffset>>& offsetRings() const { return m_rings; }

private:
    struct Search;
    void search(const RigidTransform& camera, const PoseOffset& offset, const RigidTransform& base,
                const RigidTransform& baseInverse, const JointVector* seed, Search& s) const;

    const RobotModel& m_model;
    const KinematicsSolver& m_solver;
    ReachOptions m_options;
    ReachSphere m_sphere;
    RigidTransform m_mountInverse;
    double m_manipulabilityScale = 1.0;
    std::vector<std::vector<PoseOffset>> m_rings;
};

} // namespace geocover::robot
