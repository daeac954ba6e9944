#pragma once

#include "robot/kinematics_solver.h"

namespace geocover::robot {

/// The parameters of an ortho-parallel arm with a spherical wrist (Brandstötter, Angerer,
/// Hofbaur, "An analytical solution of the inverse kinematics problem of industrial serial
/// manipulators with an ortho-parallel basis and a spherical wrist", ARW 2014), in mm and rad.
/// The robot's joint q_i and the paper's θ_i relate as θ_i = sign_i · q_i − offset_i.
struct OpwParameters {
    double a1 = 0.0, a2 = 0.0, b = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0, c4 = 0.0;
    JointVector offsets{};
    JointVector signs{1, 1, 1, 1, 1, 1};
};

/// Derives the parameters from the model's geometry at its zero pose: joint 1 along ±Z of
/// base_link through its origin, joints 2 and 3 parallel and perpendicular to it, joints 4–6
/// meeting in one point, tool0 on joint 6's axis with Z along it. Checked afterwards by
/// comparing opwForward with forwardKinematics on sample joint vectors. Throws InputError naming
/// the model and the first condition that fails.
OpwParameters deriveOpwParameters(const RobotModel& model);

/// The paper's forward kinematics (tool0 in base_link) at the robot's joint values.
RigidTransform opwForward(const OpwParameters& p, const JointVector& q);

/// Closed-form inverse kinematics: up to 8 solutions (2 shoulder × 2 elbow × 2 wrist). At a wrist
/// singularity (θ5 = 0 or π) joint 4 is set to 0 and joint 6 takes the whole turn.
class OpwSolver final : public KinematicsSolver {
public:
    explicit OpwSolver(const OpwParameters& parameters)
        : m_p(parameters) {}
    /// Derives the parameters (throws InputError when the model is not ortho-parallel).
    explicit OpwSolver(const RobotModel& model)
        : m_p(deriveOpwParameters(model)) {}

    void solve(const RigidTransform& tool0InBase, const JointVector* seed,
               std::vector<JointVector>& solutions) const override;
    std::string id() const override { return "opw"; }
    const OpwParameters& parameters() const { return m_p; }

private:
    OpwParameters m_p;
};

} // namespace geocover::robot
