#include "document/reachable_viewpoints.h"

#include "robot/reachability_filter.h"

namespace geocover::document {

ReachableViewpoints::ReachableViewpoints(const robot::RobotModel& model,
                                         const robot::KinematicsSolver& solver,
                                         const robot::ReachOptions& reach,
                                         const robot::RigidTransform& panelToWorld,
                                         const geometry::TriangleMesh* worldPanel,
                                         const motion::CollisionOptions& collision)
    : m_evaluator(model, solver, reach) {
    if (worldPanel)
        m_scene = std::make_unique<motion::CollisionScene>(model, *worldPanel, collision);
    std::function<bool(const robot::JointVector&)> collisionFree;
    if (m_scene)
        collisionFree = [scene = m_scene.get()](const robot::JointVector& q) {
            return !scene->check(q, false).collision;
        };
    m_filter = robot::reachableFilter(m_evaluator, panelToWorld, std::move(collisionFree));
}

ReachableViewpoints::~ReachableViewpoints() = default;

} // namespace geocover::document
