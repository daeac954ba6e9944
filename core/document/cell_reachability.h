#pragma once

#include "document/project_data.h"
#include "document/robot_provider.h"
#include "robot/base_placement.h"
#include "robot/reachability.h"

#include <array>
#include <map>
#include <memory>
#include <vector>

/// What the Document's robot jobs find (derived, not saved): which saved viewpoints the cell's
/// robot reaches, and the floor map of a base placement search.
namespace geocover::document {

/// The reach of every saved viewpoint for one cell, set by set in node order.
struct CellReachability {
    RobotCell cell;  ///< what it was computed for
    CellRobot robot; ///< the model (for drawing and configurations) and solver used
    struct SetReach {
        std::shared_ptr<const SetNodes> nodes; ///< the nodes it was computed for
        std::vector<robot::ViewpointReach> viewpoints;
    };
    std::map<SetId, SetReach> sets;
    /// Viewpoints by robot::ReachStatus (reachable, singular, joint limits, out of reach).
    std::array<int, 4> counts{};

    int total() const { return counts[0] + counts[1] + counts[2] + counts[3]; }
    int reachable() const { return counts[0]; }
    /// The answer for node `node` of set `set`; null when not computed.
    const robot::ViewpointReach* find(SetId set, std::size_t node) const;
};

/// The base placement search's floor map: per floor cell the best yaw's share of reachable
/// viewpoints, for the viewport's coloured grid.
struct BaseMap {
    struct Cell {
        double x = 0.0, y = 0.0; ///< cell centre, world mm
        double yawDeg = 0.0;     ///< the best yaw there
        double z = 0.0;          ///< the best base height there (mm; the searched z when fixed)
        double fraction = 0.0;   ///< reachable viewpoints / all, in [0, 1]
        double meanScore = 0.0;
    };
    std::vector<Cell> cells;
    double step = 0.0; ///< cell size (mm)
    double z = 0.0;    ///< floor height the base was searched at (mm)
    int viewpoints = 0;
    robot::PlacementCandidate best;
    int evaluated = 0; ///< candidates evaluated in all
};

/// The grid candidates of a search reduced to one cell per (x, y): the best yaw and height.
BaseMap baseMapFromPlacement(const robot::PlacementResult& placed, double step, double z,
                             int viewpoints);

} // namespace geocover::document
