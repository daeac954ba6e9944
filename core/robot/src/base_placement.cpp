#include "robot/base_placement.h"

#include "planning/cancel.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <tbb/parallel_for.h>

namespace geocover::robot {
namespace {

RigidTransform uprightBase(double x, double y, double z, double yawDeg) {
    RigidTransform t;
    t.rotation = Eigen::AngleAxisd(yawDeg * M_PI / 180.0, Vec3::UnitZ()).toRotationMatrix();
    t.translation = Vec3(x, y, z);
    return t;
}

double normalisedYaw(double deg) {
    deg = std::fmod(deg, 360.0);
    return deg < 0 ? deg + 360.0 : deg;
}

} // namespace

bool PlacementCandidate::betterThan(const PlacementCandidate& other) const {
    if (reachable != other.reachable)
        return reachable > other.reachable;
    return meanScore > other.meanScore;
}

PlacementCandidate evaluatePlacement(const ReachEvaluator& evaluator,
                                     std::span<const planning::ViewpointPose> viewpoints, double x,
                                     double y, double yawDeg, double z) {
    const RigidTransform base = uprightBase(x, y, z, yawDeg);
    PlacementCandidate c{x, y, normalisedYaw(yawDeg), 0, 0.0, z};
    double sum = 0.0;
    for (const planning::ViewpointPose& v : viewpoints) {
        const ViewpointReach r = evaluator.evaluate(v, base, nullptr);
        if (r.reachable()) {
            ++c.reachable;
            sum += r.quality.score;
        }
    }
    c.meanScore = c.reachable > 0 ? sum / c.reachable : 0.0;
    return c;
}

PlacementResult placeBase(const ReachEvaluator& evaluator,
                          std::span<const planning::ViewpointPose> viewpoints,
                          const PlacementOptions& options) {
    PlacementOptions o = options;
    if (!(o.xMin < o.xMax) || !(o.yMin < o.yMax)) {
        const double reach = reachSphere(evaluator.model()).radius;
        Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
        for (const planning::ViewpointPose& v : viewpoints) {
            lo = lo.cwiseMin(v.position);
            hi = hi.cwiseMax(v.position);
        }
        if (viewpoints.empty())
            lo = hi = Vec3::Zero();
        o.xMin = lo.x() - reach;
        o.xMax = hi.x() + reach;
        o.yMin = lo.y() - reach;
        o.yMax = hi.y() + reach;
    }
    const double step = std::max(o.step, 1.0);
    const bool searchZ = o.zStep > 0.0;
    if (searchZ && !(o.zMin <= o.zMax))
        throw std::invalid_argument("placement: the base height range needs zMin <= zMax");
    const int nz =
        searchZ ? static_cast<int>(std::floor((o.zMax - o.zMin) / o.zStep + 1e-9)) + 1 : 1;
    const auto zAt = [&](int iz) { return searchZ ? o.zMin + iz * o.zStep : o.z; };
    const double yawStep = std::clamp(o.yawStepDeg, 1.0, 360.0);
    const int nx = static_cast<int>(std::floor((o.xMax - o.xMin) / step)) + 1;
    const int ny = static_cast<int>(std::floor((o.yMax - o.yMin) / step)) + 1;
    const double yawSpan = o.yawMaxDeg - o.yawMinDeg;
    const bool fullTurn = !(yawSpan < 360.0 - 1e-9);
    const int nyaw =
        fullTurn ? std::max(1, static_cast<int>(std::round(360.0 / yawStep)))
                 : static_cast<int>(std::floor(std::max(0.0, yawSpan) / yawStep + 1e-9)) + 1;
    // Of the yaws equal to `deg` up to turns, the one in [yawMin, yawMin + 360°); false when
    // that is beyond yawMax (the refinement does not step out of the range).
    const auto inYawRange = [&](double deg, double& out) {
        out = deg;
        if (fullTurn)
            return true;
        out = o.yawMinDeg + normalisedYaw(deg - o.yawMinDeg);
        return out <= o.yawMaxDeg + 1e-9;
    };

    PlacementResult result;
    result.map.resize(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) *
                      static_cast<std::size_t>(nyaw) * static_cast<std::size_t>(nz));
    const auto stop = [&o] { return o.cancelled && o.cancelled(); };
    const int total = static_cast<int>(result.map.size());
    std::atomic<int> done{0};
    tbb::parallel_for(std::size_t{0}, result.map.size(), [&](std::size_t k) {
        if (stop())
            return;
        // k = ((ix · ny + iy) · nyaw + iw) · nz + iz
        const auto iz = static_cast<int>(k % static_cast<std::size_t>(nz));
        const std::size_t xyw = k / static_cast<std::size_t>(nz);
        const auto ix = static_cast<int>(xyw / static_cast<std::size_t>(ny * nyaw));
        const auto iy =
            static_cast<int>((xyw / static_cast<std::size_t>(nyaw)) % static_cast<std::size_t>(ny));
        const auto iw = static_cast<int>(xyw % static_cast<std::size_t>(nyaw));
        result.map[k] = evaluatePlacement(evaluator, viewpoints, o.xMin + ix * step,
                                          o.yMin + iy * step, o.yawMinDeg + iw * yawStep, zAt(iz));
        const int n = ++done;
        if (o.progress && (n % 16 == 0 || n == total))
            o.progress(n, total);
    });
    if (stop())
        throw planning::Cancelled();
    result.evaluated = static_cast<int>(result.map.size());

    // Pattern search from the best few grid cells, each on its own thread.
    std::vector<PlacementCandidate> starts = result.map;
    const auto keep = std::min<std::size_t>(
        starts.size(), static_cast<std::size_t>(std::max(1, o.refineCandidates)));
    std::partial_sort(starts.begin(), starts.begin() + static_cast<std::ptrdiff_t>(keep),
                      starts.end(), [](const auto& a, const auto& b) { return a.betterThan(b); });
    starts.resize(keep);
    std::vector<int> counts(keep, 0);
    tbb::parallel_for(std::size_t{0}, keep, [&](std::size_t s) {
        PlacementCandidate current = starts[s];
        double d = step / 2.0, w = yawStep / 2.0, h = searchZ ? o.zStep / 2.0 : 0.0;
        for (int round = 0; round < o.refineRounds && !stop();
             ++round, d /= 2.0, w /= 2.0, h /= 2.0) {
            for (bool moved = true; moved;) {
                moved = false;
                const double moves[8][4] = {{d, 0, 0, 0},  {-d, 0, 0, 0}, {0, d, 0, 0},
                                            {0, -d, 0, 0}, {0, 0, w, 0},  {0, 0, -w, 0},
                                            {0, 0, 0, h},  {0, 0, 0, -h}};
                for (const auto& m : moves) {
                    double yaw = 0.0;
                    const double z = current.z + m[3];
                    if ((m[3] != 0.0 && (!searchZ || z < o.zMin || z > o.zMax)) ||
                        !inYawRange(current.yawDeg + m[2], yaw))
                        continue;
                    const PlacementCandidate c = evaluatePlacement(
                        evaluator, viewpoints, current.x + m[0], current.y + m[1], yaw, z);
                    ++counts[s];
                    if (c.betterThan(current)) {
                        current = c;
                        moved = true;
                    }
                }
            }
        }
        starts[s] = current;
    });
    if (stop())
        throw planning::Cancelled();
    result.best = starts.empty() ? PlacementCandidate{} : starts.front();
    for (std::size_t s = 0; s < keep; ++s) {
        if (starts[s].betterThan(result.best))
            result.best = starts[s];
        result.evaluated += counts[s];
    }
    result.base = uprightBase(result.best.x, result.best.y, result.best.z, result.best.yawDeg);
    return result;
}

} // namespace geocover::robot
