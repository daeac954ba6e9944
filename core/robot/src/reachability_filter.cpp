#include "robot/reachability_filter.h"

namespace geocover::robot {

planning::ViewpointPose transformedPose(const RigidTransform& t, const planning::ViewpointPose& p) {
    planning::ViewpointPose out;
    out.position = t.apply(p.position);
    out.axis = t.rotation * p.axis;
    out.right = t.rotation * p.right;
    out.up = t.rotation * p.up;
    return out;
}

planning::ViewpointFilter
reachableFilter(const ReachEvaluator& evaluator, const RigidTransform& panelToWorld,
                std::function<bool(const JointVector&)> jointsAdmissible) {
    return [&evaluator, panelToWorld,
            joints = std::move(jointsAdmissible)](const planning::ViewpointPose& pose) {
        const ViewpointReach reach = evaluator.evaluate(transformedPose(panelToWorld, pose));
        return reach.reachable() && (!joints || joints(reach.joints));
    };
}

} // namespace geocover::robot
