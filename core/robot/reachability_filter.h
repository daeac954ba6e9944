#pragma once

#include "planning/viewpoint_filter.h"
#include "robot/reachability.h"

#include <functional>

namespace geocover::robot {

/// The viewpoints a robot cell reaches, as a planner's filter (docs/design.md, "Reachable
/// coverage"): a panel-frame pose is carried into the world by `panelToWorld` (the panel
/// placement), evaluated (ReachEvaluator::evaluate, unseeded, so the answer does not depend on
/// the order the planner asks in) and admitted when reachable and, with `jointsAdmissible`, its
/// best joint solution passes that too (e.g. collision-free). The evaluator, and whatever
/// `jointsAdmissible` uses, must outlive the filter; both must be thread-safe.
planning::ViewpointFilter
reachableFilter(const ReachEvaluator& evaluator, const RigidTransform& panelToWorld = {},
                std::function<bool(const JointVector&)> jointsAdmissible = {});

/// A viewpoint pose carried by a rigid transform (position moved, axes turned).
planning::ViewpointPose transformedPose(const RigidTransform& t, const planning::ViewpointPose& p);

} // namespace geocover::robot
