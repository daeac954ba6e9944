#pragma once

#include "planning/node.h"
#include "planning/viewpoint.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace geocover::geometry {
class RayCaster;
}

namespace geocover::planning {

/// One viewpoint to visit: the set it belongs to (an index into the plan's sets), its grid
/// index in that set, and the camera pose.
struct TravelStop {
    int set = 0;
    GridIndex index;
    ViewpointPose pose;
};

/// How the path goes from one viewpoint to the next (docs/algorithms.md, "Travel planning").
enum class LinkMode {
    Direct,     ///< straight, always
    SafeHeight, ///< straight inside a set; between sets up to the safe plane, across, down
    Checked,    ///< straight unless the panel is in the way (ray queries), then lifted
};

/// The motion settings a planner builds its moves with, and the cycle time is measured with.
struct MoveSettings {
    double clearanceMm = 50.0; ///< approach/retract distance back along the optical axis
    LinkMode link = LinkMode::SafeHeight;
    double liftMm = 100.0;           ///< safe plane: this far above the highest transit point
    double travelSpeedMmS = 250.0;   ///< links and lifts
    double approachSpeedMmS = 50.0;  ///< approach and retract along the optical axis
    double rotationSpeedDegS = 60.0; ///< orientation change a move may make per second
    double dwellS = 2.0;             ///< held at each viewpoint (thermography: seconds)
};

enum class WaypointKind {
    Approach,  ///< clearance back along the optical axis from a viewpoint, before it
    Viewpoint, ///< the camera pose itself: dwell and trigger here
    Retract,   ///< the approach point again, after the viewpoint
    Lift,      ///< on the safe plane, on a link between stops
};

/// A pose the tool passes through. `stop` indexes TravelPath::order: the stop it serves, for a
/// lift the stop whose transit point it stands above (and whose orientation it holds).
struct Waypoint {
    WaypointKind kind = WaypointKind::Viewpoint;
    ViewpointPose pose;
    int stop = -1;
};

/// True when the straight move from → to would hit the panel.
using SegmentCheck = std::function<bool(const Vec3& from, const Vec3& to)>;

/// A SegmentCheck casting a ray along the segment (the caster must outlive the check).
SegmentCheck panelSegmentCheck(const geometry::RayCaster& caster);

/// A planned path: the stops in visiting order, the waypoints that visit them and what it costs.
struct TravelPath {
    std::vector<TravelStop> order;
    std::vector<Waypoint> waypoints;
    MoveSettings settings;
    double lengthMm = 0.0;        ///< along the waypoints, from the first
    double cycleTimeS = 0.0;      ///< moves (speed- or rotation-limited) plus dwells
    std::size_t moves = 0;        ///< straight moves between consecutive waypoints
    std::size_t liftedLinks = 0;  ///< links routed over the safe plane
    std::size_t blockedLinks = 0; ///< links that still cross the panel (known only with a check)
};

/// Where a stop is entered and left: clearance back along the optical axis.
Vec3 transitPoint(const ViewpointPose& pose, double clearanceMm);

/// The waypoints visiting `order`: approach, viewpoint and retract for each stop (approach and
/// retract dropped when the clearance is 0) and links as settings.link says. With a check,
/// Direct and SafeHeight links are only counted when they cross the panel, Checked links are
/// lifted then. Metrics are filled in.
TravelPath buildTravelPath(std::vector<TravelStop> order, const MoveSettings& settings,
                           const SegmentCheck& check = {});

/// Recomputes length, moves and cycle time from the waypoints and settings.
void measureTravelPath(TravelPath& path);

/// The same visits with approach and retract at another clearance (0 drops them). Lifts keep
/// their place, raised if the new transit points would reach above the safe plane.
TravelPath withClearance(const TravelPath& path, double clearanceMm);

/// Waypoint ranges [begin, end) for programs of at most maxStops viewpoints each (0: one range).
/// A cut falls only between one stop's retract and the next stop's approach.
std::vector<std::pair<std::size_t, std::size_t>> splitWaypoints(const TravelPath& path,
                                                                std::size_t maxStops);

/// "approach", "viewpoint", "retract", "lift" — and back (false for an unknown name).
const char* waypointKindName(WaypointKind kind);
bool waypointKindFromName(const std::string& name, WaypointKind& kind);
/// "direct", "safe-height", "checked" — and back.
const char* linkModeName(LinkMode mode);
bool linkModeFromName(const std::string& name, LinkMode& mode);

/// The stops in their order without repeats: a stop at the pose of an earlier one (samePose)
/// is left out, so no planner visits one pose twice.
std::vector<TravelStop> withoutRepeatedPoses(const std::vector<TravelStop>& stops);

// --- planners ---------------------------------------------------------------------------------

/// Paper §6 for one set: columns from the right-most i leftwards, the first run up (j rising),
/// the next down, alternating; cells without a node (cut-outs) are simply passed over.
std::vector<TravelStop> boustrophedonSet(std::vector<TravelStop> stops);

struct BoustrophedonOptions {
    /// Choose the order of the sets and which end of each to enter so the links between sets
    /// are shortest (exact up to 12 sets, greedy beyond); false: plan order, each from its start.
    bool optimizeSetOrder = true;
    double clearanceMm = 50.0; ///< links are measured between transit points
};

/// Every set by boustrophedonSet(), sets linked end to start; repeated poses visited once.
std::vector<TravelStop> boustrophedonOrder(const std::vector<TravelStop>& stops,
                                           const BoustrophedonOptions& options);

struct TspOptions {
    std::uint64_t seed = 1;
    int restarts = 4;                       ///< nearest-neighbour starts; the best tour is kept
    double orientationWeightMmPerDeg = 1.0; ///< cost of turning the camera, as distance
    double setChangeCostMm = 0.0;           ///< added to a link between different sets
    double clearanceMm = 50.0;              ///< links are measured between transit points
    int maxPasses = 50;                     ///< rounds of 2-opt + Or-opt per start
};

/// The cost TSP minimises for moving between two stops (symmetric).
double tspLinkCost(const TravelStop& a, const TravelStop& b, const TspOptions& options);
/// Sum of tspLinkCost along an order (open path).
double tspOrderCost(const std::vector<TravelStop>& order, const TspOptions& options);

/// An open path over all stops: nearest neighbour from `restarts` starts (the first stop, then
/// seeded random ones), each improved by 2-opt and Or-opt (segments of 1–3) on candidate lists
/// until neither improves; deterministic for a seed; repeated poses visited once. `cancelled`, polled between rounds,
/// throws Cancelled.
std::vector<TravelStop> tspOrder(const std::vector<TravelStop>& stops, const TspOptions& options,
                                 const std::function<bool()>& cancelled = {});

} // namespace geocover::planning
