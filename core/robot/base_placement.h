#pragma once

#include "robot/reachability.h"

#include <functional>
#include <span>
#include <vector>

namespace geocover::robot {

/// Where to search for the robot base on the floor. The base stays upright (only yaw turns it)
/// at height z; x and y span [min, max] in `step` increments, yaw [yawMinDeg, yawMaxDeg] in
/// `yawStepDeg` (a full turn by default; the refinement stays in the range too).
struct PlacementOptions {
    /// Region in world mm; when xMin ≥ xMax the region is the viewpoints' bounding box grown by
    /// the robot's reach radius.
    double xMin = 0.0, xMax = 0.0, yMin = 0.0, yMax = 0.0;
    double z = 0.0;      ///< base height (mm)
    double step = 200.0; ///< grid spacing (mm)
    double yawStepDeg = 30.0;
    double yawMinDeg = 0.0, yawMaxDeg = 360.0; ///< a span of 360° or more: the full turn
    int refineCandidates = 4;                  ///< the best grid cells refined further
    int refineRounds = 5;                      ///< halvings of the pattern-search step
    /// Polled from the search's threads; true stops it with planning::Cancelled.
    std::function<bool()> cancelled;
    /// Called now and then from the search's threads: grid candidates done, grid size.
    std::function<void(int done, int total)> progress;
};

/// One base pose and how well it does.
struct PlacementCandidate {
    double x = 0.0, y = 0.0, yawDeg = 0.0;
    int reachable = 0;
    double meanScore = 0.0; ///< mean score of the reachable viewpoints

    /// More reachable viewpoints first, then the higher mean score.
    bool betterThan(const PlacementCandidate& other) const;
};

struct PlacementResult {
    PlacementCandidate best;
    RigidTransform base;                 ///< the best pose as base_link in the world
    std::vector<PlacementCandidate> map; ///< every grid candidate (for a floor map)
    int evaluated = 0;                   ///< candidates evaluated, grid and refinement
};

/// A coarse grid over (x, y, yaw), then a pattern search (±step/2, ±yaw/2, halving) around the
/// best cells. The evaluator's options give everything but the base. Parallel over candidates.
PlacementResult placeBase(const ReachEvaluator& evaluator,
                          std::span<const planning::ViewpointPose> viewpoints,
                          const PlacementOptions& options = {});

/// How well one base pose does (sequential).
PlacementCandidate evaluatePlacement(const ReachEvaluator& evaluator,
                                     std::span<const planning::ViewpointPose> viewpoints, double x,
                                     double y, double yawDeg, double z);

} // namespace geocover::robot
