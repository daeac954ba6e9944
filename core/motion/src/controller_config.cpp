#include "motion/controller_config.h"

#include "robot/arm_configuration.h"

#include <cmath>
#include <functional>
#include <vector>

namespace geocover::motion {
namespace {

/// A joint this near a sign or quadrant boundary matches either side: a program writes its
/// targets rounded (KRL 1e-3 mm and 1e-4°), so a solution at A4 = 0 may read back as −1e-6 rad.
constexpr double kBoundaryRad = 1e-4;

/// Joint i as q + 2πk within the limits and `keep`; nullopt when none or several are.
std::optional<double> turnedInto(const robot::JointLimits& limits, double q,
                                 const std::function<bool(double)>& keep) {
    std::optional<double> found;
    for (int k = -2; k <= 2; ++k) {
        const double v = q + 2 * M_PI * k;
        if (v < limits.lower - 1e-9 || v > limits.upper + 1e-9 || !keep(v))
            continue;
        if (found)
            return std::nullopt;
        found = v;
    }
    return found;
}

/// The solutions of the pose with every joint turned as `keep(i, value)` asks, for which
/// `matches` holds; the first such.
std::optional<robot::JointVector>
decode(const robot::RobotModel& model, const robot::KinematicsSolver& solver,
       const robot::RigidTransform& pose, const std::function<bool(std::size_t, double)>& keep,
       const std::function<bool(const robot::JointVector&)>& matches) {
    std::vector<robot::JointVector> solutions;
    solver.solve(pose, nullptr, solutions);
    for (const robot::JointVector& s : solutions) {
        robot::JointVector q;
        bool ok = true;
        for (std::size_t i = 0; i < robot::kJointCount && ok; ++i) {
            const auto v = turnedInto(model.joints[i].limits, robot::wrapAngle(s[i]),
                                      [&](double x) { return keep(i, x); });
            ok = v.has_value();
            if (ok)
                q[i] = *v;
        }
        if (ok && matches(q))
            return q;
    }
    return std::nullopt;
}

} // namespace

std::optional<robot::JointVector> decodeKukaStatusTurn(const robot::RobotModel& model,
                                                       const robot::KinematicsSolver& solver,
                                                       const robot::RigidTransform& tool0InBase,
                                                       int status, int turn) {
    return decode(
        model, solver, tool0InBase,
        [turn](std::size_t i, double v) {
            return std::abs(v) < kBoundaryRad || ((turn >> i) & 1) == (v < 0 ? 1 : 0);
        },
        [&](const robot::JointVector& q) {
            return robot::armConfiguration(model, q).kukaStatus == status;
        });
}

std::optional<robot::JointVector> decodeAbbConfdata(const robot::RobotModel& model,
                                                    const robot::KinematicsSolver& solver,
                                                    const robot::RigidTransform& tool0InBase,
                                                    const std::array<int, 4>& confdata) {
    const auto inQuadrant = [](double rad, int cf) {
        const auto quadrant = [](double r) {
            return static_cast<int>(std::floor(r * 180.0 / M_PI / 90.0));
        };
        return quadrant(rad - kBoundaryRad) == cf || quadrant(rad + kBoundaryRad) == cf;
    };
    return decode(
        model, solver, tool0InBase,
        [&](std::size_t i, double v) {
            if (i == 0)
                return inQuadrant(v, confdata[0]);
            if (i == 3)
                return inQuadrant(v, confdata[1]);
            if (i == 5)
                return inQuadrant(v, confdata[2]);
            return true;
        },
        [&](const robot::JointVector& q) {
            return robot::armConfiguration(model, q).abbConfdata[3] == confdata[3];
        });
}

} // namespace geocover::motion
