#pragma once

#include "robot/reachability.h"

#include <functional>
#include <span>
#include <vector>

namespace geocover::robot {

/// Where to search for the robot base on the floor. The base stays upright (only yaw turns it)
/// at height z, or on a pedestal of a height in [zMin, zMax] in `zStep` increments when zStep
/// > 0; x and y span [min, max] in `step` increments, yaw [yawMinDeg, yawMaxDeg] in
/// `yawStepDeg` (a full turn by default; the refinement stays in the ranges too).
struct PlacementOptions {
    /// Region in world mm; when xMin ≥ xMax the region is the viewpoints' bounding box grown by
    /// the robot's reach radius.
    double xMin = 0.0, xMax = 0.0, yMin = 0.0, yMax = 0.0;
    double z = 0.0; ///< base height (mm) when no height range is searched
    /// The base heights searched (mm, world z of base_link): zMin, zMin + zStep, ... ≤ zMax,
    /// refined like x and y; zStep 0 (the default) keeps the base at z.
    double zMin = 0.0, zMax = 0.0, zStep = 0.0;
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
    double z = 0.0;         ///< base height (mm)

    /// More reachable viewpoints first, then the higher mean score.
    bool betterThan(const PlacementCandidate& other) const;
};

struct PlacementResult {
    PlacementCandidate best;
    RigidTransform base;                 ///< the best pose as base_link in the world
    std::vector<PlacementCandidate> map; ///< every grid candidate (for a floor map)
    int evaluated = 0;                   ///< candidates evaluated, grid and refinement
};

/// A coarse grid over (x, y, yaw and, when searched, z), then a pattern search (±step/2,
/// ±yaw/2, ±zStep/2, halving) around the best cells. The evaluator's options give everything
/// but the base. Parallel over candidates. Throws std::invalid_argument for a height range
/// with zMin > zMax.
PlacementResult placeBase(const ReachEvaluator& evaluator,
                          std::span<const planning::ViewpointPose> viewpoints,
                          const PlacementOptions& options = {});

/// How well one base pose does (sequential).
PlacementCandidate evaluatePlacement(const ReachEvaluator& evaluator,
                                     std::span<const planning::ViewpointPose> viewpoints, double x,
                                     double y, double yawDeg, double z);

} // namespace geocover::robot
