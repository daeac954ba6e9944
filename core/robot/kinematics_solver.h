#pragma once

#include "robot/robot_model.h"

#include <memory>
#include <string>
#include <vector>

namespace geocover::robot {

/// Inverse kinematics of one robot: every joint vector that puts tool0 at a pose.
/// Implementations are immutable after construction, so one solver may serve several threads.
class KinematicsSolver {
public:
    virtual ~KinematicsSolver() = default;

    /// Appends to `solutions` every solution found for tool0 at `tool0InBase` (base_link, mm):
    /// angles in the robot's own convention, each wrapped to (−π, π], not checked against the
    /// joint limits (see fitToLimits). `seed`, if given, is tried first by numeric solvers.
    /// Appends nothing when the pose is out of reach.
    virtual void solve(const RigidTransform& tool0InBase, const JointVector* seed,
                       std::vector<JointVector>& solutions) const = 0;

    /// The solver's id ("opw", "kdl").
    virtual std::string id() const = 0;
};

/// Convenience: the solutions of one pose as a new vector.
inline std::vector<JointVector> solveIk(const KinematicsSolver& solver, const RigidTransform& pose,
                                        const JointVector* seed = nullptr) {
    std::vector<JointVector> solutions;
    solver.solve(pose, seed, solutions);
    return solutions;
}

} // namespace geocover::robot
