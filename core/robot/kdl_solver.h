#pragma once

#include "robot/kinematics_solver.h"

#include <memory>

namespace geocover::robot {

struct KdlOptions {
    /// Starts tried after the caller's seed: deterministic, spread over the joint ranges.
    int restarts = 6;
    int maxIterations = 100;
    /// A result is a solution only if its forward kinematics (GeoCover's, not KDL's) lies this
    /// close to the pose.
    double positionToleranceMm = 1e-6;
    double rotationTolerance = 1e-9; ///< max |ΔR| element
};

/// Numeric inverse kinematics for any six-axis chain: orocos KDL's Levenberg–Marquardt solver
/// (ChainIkSolverPos_LMA) from several starts, duplicates removed.
class KdlSolver final : public KinematicsSolver {
public:
    explicit KdlSolver(const RobotModel& model, KdlOptions options = {});
    ~KdlSolver() override;

    void solve(const RigidTransform& tool0InBase, const JointVector* seed,
               std::vector<JointVector>& solutions) const override;
    std::string id() const override { return "kdl"; }

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// The model as a KDL chain, for KDL's own forward kinematics: the independent reference the
/// tests compare forwardKinematics with.
class KdlChain {
public:
    explicit KdlChain(const RobotModel& model);
    ~KdlChain();
    KdlChain(const KdlChain&) = delete;
    KdlChain& operator=(const KdlChain&) = delete;

    /// tool0 in base_link (mm) by KDL::ChainFkSolverPos_recursive.
    RigidTransform forward(const JointVector& q) const;

private:
    friend class KdlSolver;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace geocover::robot
