// Travel planning (paper §6 and beyond): boustrophedon order, set linking, TSP, and the safe
// moves, against layouts whose answers are known exactly.

#include "geometry/mesh.h"
#include "geometry/ray_caster.h"
#include "planning/cancel.h"
#include "planning/travel_path.h"
#include "travel_fixtures.h"

#include <QTest>
#include <algorithm>
#include <limits>
#include <numeric>

using namespace geocover;
using namespace geocover::planning;
using geocover::testing::flatGrid;
using geocover::testing::flatStop;

namespace {

std::vector<std::pair<int, int>> indices(const std::vector<TravelStop>& order) {
    std::vector<std::pair<int, int>> out;
    for (const TravelStop& s : order)
        out.emplace_back(s.index.i, s.index.j);
    return out;
}

/// True when `order` holds each stop of `stops` exactly once (same set and index).
bool isPermutation(const std::vector<TravelStop>& order, const std::vector<TravelStop>& stops) {
    auto key = [](const TravelStop& s) { return std::tuple(s.set, s.index.i, s.index.j); };
    std::vector<std::tuple<int, int, int>> a, b;
    for (const TravelStop& s : order)
        a.push_back(key(s));
    for (const TravelStop& s : stops)
        b.push_back(key(s));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    return a == b;
}

double setLinkLength(const std::vector<TravelStop>& order, double clearance) {
    double sum = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k)
        if (order[k].set != order[k - 1].set)
            sum += (transitPoint(order[k].pose, clearance) -
                    transitPoint(order[k - 1].pose, clearance))
                       .norm();
    return sum;
}

double pathLength(const std::vector<TravelStop>& order) {
    double sum = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k)
        sum += (order[k].pose.position - order[k - 1].pose.position).norm();
    return sum;
}

/// A camera at `at` whose optical axis is tilted by `tiltDeg` about X from straight down.
TravelStop tiltedStop(int i, const Vec3& at, double tiltDeg) {
    const double a = tiltDeg * std::numbers::pi / 180.0;
    const Vec3 n(0.0, std::sin(a), std::cos(a));
    TravelStop s;
    s.index = {i, 0};
    s.pose = ViewpointPose{at, -n, Vec3::UnitX(), n.cross(Vec3::UnitX())};
    return s;
}

/// Two triangles standing as a wall x = x0, y in [-1000, 1000], z in [z0, z1].
geometry::TriangleMesh wall(double x0, double z0, double z1) {
    geometry::TriangleMesh m;
    m.positions = {{x0, -1000, z0}, {x0, 1000, z0}, {x0, 1000, z1}, {x0, -1000, z1}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

} // namespace

class TestTravelPlanning : public QObject {
    Q_OBJECT

private slots:
    void boustrophedonRunsUpThenDown() {
        const auto order = boustrophedonSet(flatGrid(0, 0, 3, 0, 3, 100.0));
        const std::vector<std::pair<int, int>> expected{{2, 0}, {2, 1}, {2, 2}, {1, 2}, {1, 1},
                                                        {1, 0}, {0, 0}, {0, 1}, {0, 2}};
        QCOMPARE(indices(order), expected);
    }

    void boustrophedonPassesOverCutOuts() {
        // Paper Figure 33: a hole in the grid is passed over, not treated as an obstacle; a
        // column the hole empties entirely is skipped and the direction still alternates.
        const std::set<std::pair<int, int>> holes{{1, 1}, {1, 2}, {2, 1}, {2, 2},
                                                  {3, 0}, {3, 1}, {3, 2}, {3, 3}};
        const auto order = boustrophedonSet(flatGrid(0, -1, 5, 0, 4, 100.0, Vec3::Zero(), holes));
        const std::vector<std::pair<int, int>> expected{{2, 0},  {2, 3},  {1, 3},  {1, 0},
                                                        {0, 0},  {0, 1},  {0, 2},  {0, 3},
                                                        {-1, 3}, {-1, 2}, {-1, 1}, {-1, 0}};
        QCOMPARE(indices(order), expected);
    }

    void setsLinkedEndToStartInPlanOrder() {
        auto a = flatGrid(0, 0, 2, 0, 2, 100.0);
        const auto b = flatGrid(1, 0, 2, 0, 2, 100.0, Vec3(1000, 0, 0));
        a.insert(a.end(), b.begin(), b.end());
        BoustrophedonOptions options;
        options.optimizeSetOrder = false;
        const auto order = boustrophedonOrder(a, options);
        QCOMPARE(order.size(), std::size_t{8});
        for (int k = 0; k < 8; ++k)
            QCOMPARE(order[k].set, k < 4 ? 0 : 1);
        QCOMPARE(indices(order).front(), std::pair(1, 0));
        QCOMPARE(indices(order)[4], std::pair(1, 0)); // the second set from its own start
    }

    void setOrderAndEndsShortenTheLinks() {
        // Four 2×3 sets scattered along X; the optimum over every order and entry end, found
        // by brute force here, must equal what the planner picks.
        std::vector<TravelStop> stops;
        const double xs[4] = {0.0, 2400.0, 800.0, 1600.0};
        for (int s = 0; s < 4; ++s) {
            const auto g = flatGrid(s, 0, 2, 0, 3, 100.0, Vec3(xs[s], (s % 2) * 150.0, 0));
            stops.insert(stops.end(), g.begin(), g.end());
        }
        BoustrophedonOptions options;
        const auto order = boustrophedonOrder(stops, options);
        QVERIFY(isPermutation(order, stops));

        std::vector<std::vector<TravelStop>> runs;
        for (int s = 0; s < 4; ++s) {
            std::vector<TravelStop> g;
            for (const TravelStop& t : stops)
                if (t.set == s)
                    g.push_back(t);
            runs.push_back(boustrophedonSet(g));
        }
        std::vector<int> perm{0, 1, 2, 3};
        double best = std::numeric_limits<double>::infinity();
        do {
            for (int ends = 0; ends < 16; ++ends) {
                std::vector<TravelStop> chain;
                for (int k = 0; k < 4; ++k) {
                    const auto& run = runs[perm[k]];
                    if (ends & (1 << k))
                        chain.insert(chain.end(), run.rbegin(), run.rend());
                    else
                        chain.insert(chain.end(), run.begin(), run.end());
                }
                best = std::min(best, setLinkLength(chain, options.clearanceMm));
            }
        } while (std::next_permutation(perm.begin(), perm.end()));
        QVERIFY(std::abs(setLinkLength(order, options.clearanceMm) - best) < 1e-9);
        options.optimizeSetOrder = false;
        QVERIFY(setLinkLength(boustrophedonOrder(stops, options), 50.0) > best + 100.0);
    }

    void repeatedPosesAreVisitedOnce() {
        // Issue 14: a second save of the same preview put every pose into the plan twice; the
        // planners must visit each pose once, whichever set it came from.
        std::vector<TravelStop> stops = flatGrid(0, 0, 4, 0, 3, 100.0);
        std::vector<TravelStop> again = flatGrid(1, 0, 4, 0, 3, 100.0);
        again[5].pose.position.x() += 0.004; // within the tolerance: the same pose
        stops.insert(stops.end(), again.begin(), again.end());
        stops.push_back(flatStop(2, 9, 9, Vec3(1000.0, 1000.0, 0.0))); // a new one
        const std::vector<TravelStop> unique = planning::withoutRepeatedPoses(stops);
        QCOMPARE(unique.size(), std::size_t(13));
        QCOMPARE(unique.front().set, 0);  // the first of each pose is kept
        QCOMPARE(unique.back().set, 2);
        TravelStop turned = stops.front(); // same place, looking elsewhere: another pose
        turned.pose.axis = Vec3(0, 1, -1).normalized();
        QCOMPARE(planning::withoutRepeatedPoses({stops.front(), turned}).size(), std::size_t(2));
        for (const auto& order : {tspOrder(stops, TspOptions{}),
                                  boustrophedonOrder(stops, BoustrophedonOptions{})}) {
            QCOMPARE(order.size(), std::size_t(13));
            for (std::size_t a = 0; a < order.size(); ++a)
                for (std::size_t b = a + 1; b < order.size(); ++b)
                    QVERIFY(!planning::samePose(order[a].pose, order[b].pose));
        }
    }

    void tspFindsTheLineOrder() {
        // Collinear stops in scrambled order: the only optimal open path runs end to end.
        std::vector<TravelStop> stops;
        for (int k = 0; k < 50; ++k) {
            const int x = (k * 37) % 50;
            stops.push_back(flatStop(0, x, 0, Vec3(x * 20.0, 0, 0)));
        }
        const auto order = tspOrder(stops, TspOptions{});
        QVERIFY(isPermutation(order, stops));
        QVERIFY(std::abs(pathLength(order) - 49 * 20.0) < 1e-6);
    }

    void tspFindsTheConvexOrder() {
        // Points in convex position: any crossing is removed by 2-opt, and the optimal open path
        // is the polygon less one edge.
        const int n = 60;
        std::vector<TravelStop> stops;
        for (int k = 0; k < n; ++k) {
            const int slot = (k * 23) % n;
            const double a = 2.0 * std::numbers::pi * slot / n;
            stops.push_back(flatStop(0, slot, 0, Vec3(1000 * std::cos(a), 1000 * std::sin(a), 0)));
        }
        const double chord = 2000.0 * std::sin(std::numbers::pi / n);
        const auto order = tspOrder(stops, TspOptions{});
        QVERIFY(isPermutation(order, stops));
        QVERIFY2(std::abs(pathLength(order) - (n - 1) * chord) < 1e-6,
                 qPrintable(QString::number(pathLength(order))));
    }

    void tspNearTheOptimumOnAGrid() {
        // 12 × 12 grid, 100 mm apart: an optimal open path is 143 steps long.
        const auto stops = flatGrid(0, 0, 12, 0, 12, 100.0);
        std::vector<TravelStop> scrambled;
        for (std::size_t k = 0; k < stops.size(); ++k)
            scrambled.push_back(stops[(k * 97) % stops.size()]);
        const auto order = tspOrder(scrambled, TspOptions{});
        QVERIFY(isPermutation(order, stops));
        QVERIFY2(pathLength(order) <= 1.05 * 143 * 100.0,
                 qPrintable(QString::number(pathLength(order))));
    }

    void tspWeighsOrientationChanges() {
        // Alternating tilts along a line: by distance alone the path follows the line (9 tilt
        // changes); with a heavy turning cost it takes one orientation, then the other.
        std::vector<TravelStop> stops;
        for (int k = 0; k < 10; ++k)
            stops.push_back(tiltedStop(k, Vec3(k * 100.0, 0, 0), k % 2 ? 40.0 : 0.0));
        auto changes = [](const std::vector<TravelStop>& order) {
            int count = 0;
            for (std::size_t k = 1; k < order.size(); ++k)
                count += (order[k].index.i % 2) != (order[k - 1].index.i % 2);
            return count;
        };
        TspOptions byDistance;
        byDistance.clearanceMm = 0.0; // the cameras themselves stand on the line
        byDistance.orientationWeightMmPerDeg = 0.0;
        QCOMPARE(changes(tspOrder(stops, byDistance)), 9);
        TspOptions byTurns = byDistance;
        byTurns.orientationWeightMmPerDeg = 50.0;
        const auto order = tspOrder(stops, byTurns);
        QCOMPARE(changes(order), 1);
        QVERIFY(tspOrderCost(order, byTurns) < tspOrderCost(stops, byTurns));
    }

    void tspIsDeterministicForASeed() {
        std::vector<TravelStop> stops;
        for (int k = 0; k < 300; ++k) {
            const double x = std::fmod(k * 7919.0, 1013.0);
            const double y = std::fmod(k * 104729.0, 997.0);
            stops.push_back(flatStop(k % 3, k, 0, Vec3(x, y, 0)));
        }
        TspOptions options;
        options.seed = 42;
        const auto first = tspOrder(stops, options);
        const auto second = tspOrder(stops, options);
        QCOMPARE(indices(first), indices(second));
        QVERIFY(isPermutation(first, stops));
    }

    void tspCancels() {
        const auto stops = flatGrid(0, 0, 10, 0, 10, 100.0);
        bool threw = false;
        try {
            tspOrder(stops, TspOptions{}, [] { return true; });
        } catch (const Cancelled&) {
            threw = true;
        }
        QVERIFY(threw);
    }

    void movesApproachAndRetractAlongTheAxis() {
        MoveSettings s;
        s.clearanceMm = 50.0;
        s.travelSpeedMmS = 250.0;
        s.approachSpeedMmS = 50.0;
        s.dwellS = 2.0;
        const auto path = buildTravelPath(
            {flatStop(0, 0, 0, Vec3::Zero()), flatStop(0, 1, 0, Vec3(100, 0, 0))}, s);
        QCOMPARE(path.waypoints.size(), std::size_t{6});
        const WaypointKind kinds[] = {WaypointKind::Approach,  WaypointKind::Viewpoint,
                                      WaypointKind::Retract,   WaypointKind::Approach,
                                      WaypointKind::Viewpoint, WaypointKind::Retract};
        for (int k = 0; k < 6; ++k)
            QCOMPARE(path.waypoints[k].kind, kinds[k]);
        // Back along the optical axis (−n): 50 mm further from the panel.
        QVERIFY((path.waypoints[0].pose.position - Vec3(0, 0, 350)).norm() < 1e-12);
        QVERIFY((path.waypoints[1].pose.position - Vec3(0, 0, 300)).norm() < 1e-12);
        QCOMPARE(path.moves, std::size_t{5});
        QVERIFY(std::abs(path.lengthMm - (4 * 50.0 + 100.0)) < 1e-9);
        QVERIFY(std::abs(path.cycleTimeS - (4 * 50.0 / 50.0 + 100.0 / 250.0 + 2 * 2.0)) < 1e-9);
    }

    void rotationLimitsTheCycleTime() {
        MoveSettings s;
        s.clearanceMm = 0.0;
        s.rotationSpeedDegS = 10.0;
        s.dwellS = 0.0;
        // 10 mm apart but turned by 30°: 3 s at 10°/s, not 0.04 s at 250 mm/s.
        const auto path = buildTravelPath(
            {tiltedStop(0, Vec3::Zero(), 0.0), tiltedStop(1, Vec3(10, 0, 0), 30.0)}, s);
        QCOMPARE(path.waypoints.size(), std::size_t{2});
        QVERIFY(std::abs(path.cycleTimeS - 3.0) < 1e-9);
    }

    void linksBetweenSetsGoOverTheSafePlane() {
        MoveSettings s;
        s.clearanceMm = 50.0;
        s.liftMm = 100.0;
        s.link = LinkMode::SafeHeight;
        const auto path =
            buildTravelPath({flatStop(0, 0, 0, Vec3::Zero()), flatStop(0, 1, 0, Vec3(100, 0, 0)),
                             flatStop(1, 0, 0, Vec3(600, 0, 20))},
                            s);
        // The safe plane is 100 above the highest transit point (20 + 300 + 50).
        QCOMPARE(path.liftedLinks, std::size_t{1});
        std::vector<Vec3> lifts;
        for (const Waypoint& w : path.waypoints)
            if (w.kind == WaypointKind::Lift)
                lifts.push_back(w.pose.position);
        QCOMPARE(lifts.size(), std::size_t{2});
        QVERIFY((lifts[0] - Vec3(100, 0, 470)).norm() < 1e-9);
        QVERIFY((lifts[1] - Vec3(600, 0, 470)).norm() < 1e-9);
        const double expected = 6 * 50.0 + 100.0 + (470.0 - 350.0) + 500.0 + (470.0 - 370.0);
        QVERIFY(std::abs(path.lengthMm - expected) < 1e-9);
    }

    void checkedLinksLiftOnlyWhereThePanelIsInTheWay() {
        // A wall at x = 250 reaching to z = 400: the first link (x 0 → 100) is clear, the
        // second (100 → 600) crosses it and goes over the safe plane at 450, above the wall.
        const geometry::TriangleMesh mesh = wall(250.0, 0.0, 400.0);
        const geometry::RayCaster caster(mesh);
        MoveSettings s;
        s.link = LinkMode::Checked;
        s.liftMm = 100.0;
        const std::vector<TravelStop> order{flatStop(0, 0, 0, Vec3::Zero()),
                                            flatStop(0, 1, 0, Vec3(100, 0, 0)),
                                            flatStop(0, 2, 0, Vec3(600, 0, 0))};
        const auto path = buildTravelPath(order, s, panelSegmentCheck(caster));
        QCOMPARE(path.liftedLinks, std::size_t{1});
        QCOMPARE(path.blockedLinks, std::size_t{0});
        QCOMPARE(path.waypoints[3].kind, WaypointKind::Approach); // first link straight
        QCOMPARE(path.waypoints[6].kind, WaypointKind::Lift);
        QVERIFY(std::abs(path.waypoints[6].pose.position.z() - 450.0) < 1e-9);

        // A wall above the safe plane cannot be passed: reported, not hidden.
        const geometry::TriangleMesh high = wall(250.0, 0.0, 2000.0);
        const geometry::RayCaster highCaster(high);
        QCOMPARE(buildTravelPath(order, s, panelSegmentCheck(highCaster)).blockedLinks,
                 std::size_t{1});
        s.link = LinkMode::Direct;
        const auto direct = buildTravelPath(order, s, panelSegmentCheck(caster));
        QCOMPARE(direct.liftedLinks, std::size_t{0});
        QCOMPARE(direct.blockedLinks, std::size_t{1});
    }

    void clearanceCanBeChangedAfterPlanning() {
        MoveSettings s;
        s.clearanceMm = 50.0;
        const std::vector<TravelStop> order{flatStop(0, 0, 0, Vec3::Zero()),
                                            flatStop(1, 0, 0, Vec3(500, 0, 0))};
        const auto path = buildTravelPath(order, s);
        const auto closer = withClearance(path, 20.0);
        QCOMPARE(closer.waypoints.size(), path.waypoints.size());
        QVERIFY((closer.waypoints[0].pose.position - Vec3(0, 0, 320)).norm() < 1e-12);
        QVERIFY(std::abs(closer.waypoints[3].pose.position.z() - 450.0) < 1e-12); // lift kept
        const auto further = withClearance(path, 80.0);
        QVERIFY(std::abs(further.waypoints[3].pose.position.z() - 480.0) < 1e-12); // raised
        const auto none = withClearance(path, 0.0);
        QCOMPARE(none.waypoints.size(), std::size_t{4}); // viewpoint, lift, lift, viewpoint
        QVERIFY(std::abs(none.lengthMm - (150.0 + 500.0 + 150.0)) < 1e-9);
    }

    void longProgramsSplitBetweenVisits() {
        std::vector<TravelStop> order;
        for (int k = 0; k < 7; ++k)
            order.push_back(flatStop(k / 4, k, 0, Vec3(k * 100.0, 0, 0)));
        for (double clearance : {0.0, 50.0}) {
            MoveSettings s;
            s.clearanceMm = clearance;
            const auto path = buildTravelPath(order, s);
            const auto ranges = splitWaypoints(path, 3);
            QCOMPARE(ranges.size(), std::size_t{3});
            std::size_t expectBegin = 0;
            const int expectedCounts[] = {3, 3, 1};
            for (std::size_t r = 0; r < ranges.size(); ++r) {
                QCOMPARE(ranges[r].first, expectBegin);
                int viewpoints = 0;
                for (std::size_t k = ranges[r].first; k < ranges[r].second; ++k)
                    viewpoints += path.waypoints[k].kind == WaypointKind::Viewpoint;
                QCOMPARE(viewpoints, expectedCounts[r]);
                const WaypointKind first = path.waypoints[ranges[r].first].kind;
                QCOMPARE(first, clearance > 0 ? WaypointKind::Approach : WaypointKind::Viewpoint);
                expectBegin = ranges[r].second;
            }
            QCOMPARE(expectBegin, path.waypoints.size());
            QCOMPARE(splitWaypoints(path, 0).size(), std::size_t{1});
            QCOMPARE(splitWaypoints(path, 7).size(), std::size_t{1});
        }
    }

    void namesRoundTrip() {
        for (WaypointKind k : {WaypointKind::Approach, WaypointKind::Viewpoint,
                               WaypointKind::Retract, WaypointKind::Lift}) {
            WaypointKind back = WaypointKind::Viewpoint;
            QVERIFY(waypointKindFromName(waypointKindName(k), back));
            QCOMPARE(back, k);
        }
        LinkMode mode = LinkMode::Direct;
        QVERIFY(linkModeFromName("safe-height", mode));
        QCOMPARE(mode, LinkMode::SafeHeight);
        QVERIFY(!linkModeFromName("teleport", mode));
    }
};

QTEST_GUILESS_MAIN(TestTravelPlanning)
#include "test_travel_planning.moc"
