#include "planning/travel_path.h"

#include "geometry/ray_caster.h"
#include "planning/robot_frames.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <cmath>
#include <limits>

namespace geocover::planning {
namespace {

Waypoint waypoint(WaypointKind kind, const ViewpointPose& orientation, const Vec3& position,
                  int stop) {
    ViewpointPose pose = orientation;
    pose.position = position;
    return Waypoint{kind, pose, stop};
}

/// Approach, viewpoint, retract of one stop (no approach/retract at zero clearance).
void appendVisit(std::vector<Waypoint>& out, const TravelStop& stop, int index, double clearance) {
    const Vec3 transit = transitPoint(stop.pose, clearance);
    if (clearance > 0.0)
        out.push_back(waypoint(WaypointKind::Approach, stop.pose, transit, index));
    out.push_back(Waypoint{WaypointKind::Viewpoint, stop.pose, index});
    if (clearance > 0.0)
        out.push_back(waypoint(WaypointKind::Retract, stop.pose, transit, index));
}

double highestTransit(const std::vector<TravelStop>& order, double clearance) {
    double z = -std::numeric_limits<double>::infinity();
    for (const TravelStop& s : order)
        z = std::max(z, transitPoint(s.pose, clearance).z());
    return z;
}

/// A linear move along the optical axis (approach or retract) rather than a link.
bool isAxial(WaypointKind from, WaypointKind to) {
    return (from == WaypointKind::Approach && to == WaypointKind::Viewpoint) ||
           (from == WaypointKind::Viewpoint && to == WaypointKind::Retract);
}

struct LinkBuilder {
    const std::vector<TravelStop>& order;
    const MoveSettings& settings;
    const SegmentCheck& check;
    double safeZ;
    TravelPath& path;

    bool blocked(const Vec3& a, const Vec3& b) const { return check && check(a, b); }

    void link(int a, int b) {
        const Vec3 from = transitPoint(order[a].pose, settings.clearanceMm);
        const Vec3 to = transitPoint(order[b].pose, settings.clearanceMm);
        const bool directBlocked = blocked(from, to);
        const bool sameSet = order[a].set == order[b].set;
        const bool lift = (settings.link == LinkMode::SafeHeight && !sameSet) ||
                          (settings.link == LinkMode::Checked && directBlocked);
        if (!lift) {
            path.blockedLinks += directBlocked ? 1 : 0;
            return;
        }
        const Vec3 up(from.x(), from.y(), safeZ);
        const Vec3 over(to.x(), to.y(), safeZ);
        path.waypoints.push_back(waypoint(WaypointKind::Lift, order[a].pose, up, a));
        path.waypoints.push_back(waypoint(WaypointKind::Lift, order[b].pose, over, b));
        ++path.liftedLinks;
        if (blocked(from, up) || blocked(up, over) || blocked(over, to))
            ++path.blockedLinks;
    }
};

} // namespace

std::vector<TravelStop> withoutRepeatedPoses(const std::vector<TravelStop>& stops) {
    // Cells as large as the tolerance: a repeat lies in the same or a neighbouring cell.
    const double cell = kSamePoseToleranceMm;
    const auto key = [cell](const Vec3& p, int dx, int dy, int dz) {
        return std::array<std::int64_t, 3>{std::int64_t(std::floor(p.x() / cell)) + dx,
                                           std::int64_t(std::floor(p.y() / cell)) + dy,
                                           std::int64_t(std::floor(p.z() / cell)) + dz};
    };
    std::map<std::array<std::int64_t, 3>, std::vector<std::size_t>> grid;
    std::vector<TravelStop> kept;
    kept.reserve(stops.size());
    for (const TravelStop& stop : stops) {
        bool repeat = false;
        for (int dx = -1; dx <= 1 && !repeat; ++dx)
            for (int dy = -1; dy <= 1 && !repeat; ++dy)
                for (int dz = -1; dz <= 1 && !repeat; ++dz) {
                    const auto it = grid.find(key(stop.pose.position, dx, dy, dz));
                    if (it == grid.end())
                        continue;
                    for (std::size_t k : it->second)
                        repeat = repeat || samePose(kept[k].pose, stop.pose);
                }
        if (repeat)
            continue;
        grid[key(stop.pose.position, 0, 0, 0)].push_back(kept.size());
        kept.push_back(stop);
    }
    return kept;
}

SegmentCheck panelSegmentCheck(const geometry::RayCaster& caster) {
    return [&caster](const Vec3& from, const Vec3& to) {
        const Vec3 d = to - from;
        const double length = d.norm();
        if (length < 1e-9)
            return false;
        return caster.occluded(from, d / length, length, 0.0);
    };
}

Vec3 transitPoint(const ViewpointPose& pose, double clearanceMm) {
    return pose.position - clearanceMm * pose.axis.normalized();
}

TravelPath buildTravelPath(std::vector<TravelStop> order, const MoveSettings& settings,
                           const SegmentCheck& check) {
    TravelPath path;
    path.order = std::move(order);
    path.settings = settings;
    path.settings.clearanceMm = std::max(0.0, settings.clearanceMm);
    path.settings.liftMm = std::max(0.0, settings.liftMm);
    const double clearance = path.settings.clearanceMm;
    LinkBuilder links{path.order, path.settings, check,
                      highestTransit(path.order, clearance) + path.settings.liftMm, path};
    for (std::size_t k = 0; k < path.order.size(); ++k) {
        const int index = static_cast<int>(k);
        if (k > 0)
            links.link(index - 1, index);
        appendVisit(path.waypoints, path.order[k], index, clearance);
    }
    measureTravelPath(path);
    return path;
}

void measureTravelPath(TravelPath& path) {
    const MoveSettings& s = path.settings;
    path.lengthMm = 0.0;
    path.cycleTimeS = 0.0;
    path.moves = path.waypoints.empty() ? 0 : path.waypoints.size() - 1;
    for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
        const Waypoint& a = path.waypoints[k];
        const Waypoint& b = path.waypoints[k + 1];
        const double length = (b.pose.position - a.pose.position).norm();
        const double turn = rotationAngleDeg(toolRotation(a.pose), toolRotation(b.pose));
        const double speed = isAxial(a.kind, b.kind) ? s.approachSpeedMmS : s.travelSpeedMmS;
        const double byLength = speed > 0.0 ? length / speed : 0.0;
        const double byTurn = s.rotationSpeedDegS > 0.0 ? turn / s.rotationSpeedDegS : 0.0;
        path.lengthMm += length;
        path.cycleTimeS += std::max(byLength, byTurn);
    }
    for (const Waypoint& w : path.waypoints)
        if (w.kind == WaypointKind::Viewpoint)
            path.cycleTimeS += s.dwellS;
}

TravelPath withClearance(const TravelPath& path, double clearanceMm) {
    TravelPath out;
    out.order = path.order;
    out.settings = path.settings;
    out.settings.clearanceMm = std::max(0.0, clearanceMm);
    out.liftedLinks = path.liftedLinks;
    out.blockedLinks = path.blockedLinks;
    const double raise = std::max(0.0, highestTransit(path.order, out.settings.clearanceMm) -
                                           highestTransit(path.order, path.settings.clearanceMm));
    for (const Waypoint& w : path.waypoints) {
        const bool known = w.stop >= 0 && w.stop < static_cast<int>(out.order.size());
        if (w.kind == WaypointKind::Viewpoint && known) {
            appendVisit(out.waypoints, out.order[w.stop], w.stop, out.settings.clearanceMm);
        } else if (w.kind == WaypointKind::Lift) {
            Waypoint lift = w;
            if (known) {
                const Vec3 t = transitPoint(out.order[w.stop].pose, out.settings.clearanceMm);
                lift.pose.position = Vec3(t.x(), t.y(), w.pose.position.z() + raise);
            }
            out.waypoints.push_back(lift);
        }
    }
    measureTravelPath(out);
    return out;
}

std::vector<std::pair<std::size_t, std::size_t>> splitWaypoints(const TravelPath& path,
                                                                std::size_t maxStops) {
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    const std::size_t n = path.waypoints.size();
    std::size_t begin = 0;
    std::size_t viewpoints = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const Waypoint& w = path.waypoints[k];
        // A visit starts at its approach, or at the viewpoint itself without one.
        const bool visitStart = w.kind == WaypointKind::Approach ||
                                (w.kind == WaypointKind::Viewpoint &&
                                 (k == 0 || path.waypoints[k - 1].kind != WaypointKind::Approach));
        if (visitStart && maxStops > 0 && viewpoints == maxStops) {
            ranges.emplace_back(begin, k);
            begin = k;
            viewpoints = 0;
        }
        if (w.kind == WaypointKind::Viewpoint)
            ++viewpoints;
    }
    if (begin < n || ranges.empty())
        ranges.emplace_back(begin, n);
    return ranges;
}

const char* waypointKindName(WaypointKind kind) {
    switch (kind) {
    case WaypointKind::Approach:
        return "approach";
    case WaypointKind::Viewpoint:
        return "viewpoint";
    case WaypointKind::Retract:
        return "retract";
    case WaypointKind::Lift:
        return "lift";
    }
    return "viewpoint";
}

bool waypointKindFromName(const std::string& name, WaypointKind& kind) {
    for (WaypointKind k : {WaypointKind::Approach, WaypointKind::Viewpoint, WaypointKind::Retract,
                           WaypointKind::Lift}) {
        if (name == waypointKindName(k)) {
            kind = k;
            return true;
        }
    }
    return false;
}

const char* linkModeName(LinkMode mode) {
    switch (mode) {
    case LinkMode::Direct:
        return "direct";
    case LinkMode::SafeHeight:
        return "safe-height";
    case LinkMode::Checked:
        return "checked";
    }
    return "direct";
}

bool linkModeFromName(const std::string& name, LinkMode& mode) {
    for (LinkMode m : {LinkMode::Direct, LinkMode::SafeHeight, LinkMode::Checked}) {
        if (name == linkModeName(m)) {
            mode = m;
            return true;
        }
    }
    return false;
}

} // namespace geocover::planning
