#pragma once

#include "geometry/mesh.h"
#include "motion/collision_scene.h"
#include "planning/viewpoint_filter.h"
#include "robot/reachability.h"

#include <memory>

namespace geocover::document {

/// The robot cell as a coverage planner's filter (docs/design.md, "Reachable coverage"): a
/// panel-frame viewpoint is admissible when the robot reaches it (robot::reachableFilter: IK
/// within the limits and away from singularities, with the cell's tolerances) and, with a panel,
/// is collision-free there (motion::CollisionScene's yes/no check with the margin, 14 µs a pose:
/// cheap beside the IK, see docs/design.md). Builds the collision scene once (the panel's
/// bounding volumes); immutable afterwards, so the filter may be called from many threads. The
/// model and solver must outlive it. Used by the Document's automatic coverage and the CLI.
class ReachableViewpoints {
public:
    /// `panelToWorld`: the panel placement. `worldPanel`: the placed panel for the collision
    /// check (null: reach only).
    ReachableViewpoints(const robot::RobotModel& model, const robot::KinematicsSolver& solver,
                        const robot::ReachOptions& reach, const robot::RigidTransform& panelToWorld,
                        const geometry::TriangleMesh* worldPanel,
                        const motion::CollisionOptions& collision);
    ~ReachableViewpoints();
    ReachableViewpoints(const ReachableViewpoints&) = delete;
    ReachableViewpoints& operator=(const ReachableViewpoints&) = delete;

    /// Valid while this object lives.
    const planning::ViewpointFilter& filter() const { return m_filter; }
    bool checksCollisions() const { return m_scene != nullptr; }

private:
    robot::ReachEvaluator m_evaluator;
    std::unique_ptr<motion::CollisionScene> m_scene;
    planning::ViewpointFilter m_filter;
};

} // namespace geocover::document
