#include "motion/ptp_timing.h"

#include <algorithm>
#include <cmath>

namespace geocover::motion {

JointMotionLimits
motionLimits(const robot::RobotModel& model, double speedFactor,
             const std::optional<std::array<double, robot::kJointCount>>& acceleration) {
    const double f = std::clamp(speedFactor, 1e-3, 1.0);
    JointMotionLimits out;
    for (std::size_t i = 0; i < robot::kJointCount; ++i) {
        const robot::JointLimits& l = model.joints[i].limits;
        const double v = l.velocity > 0 ? l.velocity : 1.0;
        double a = v / kDefaultRampS;
        if (acceleration && (*acceleration)[i] > 0)
            a = (*acceleration)[i];
        else if (l.acceleration && *l.acceleration > 0)
            a = *l.acceleration;
        out.velocity[i] = v * f;
        out.acceleration[i] = a * f * f;
    }
    return out;
}

double trapezoidTime(double distance, double vmax, double amax) {
    const double d = std::abs(distance);
    if (d == 0.0)
        return 0.0;
    if (d >= vmax * vmax / amax)
        return d / vmax + vmax / amax;
    return 2.0 * std::sqrt(d / amax);
}

double ptpTime(const robot::JointVector& a, const robot::JointVector& b,
               const JointMotionLimits& limits) {
    double t = 0.0;
    for (std::size_t i = 0; i < robot::kJointCount; ++i)
        t = std::max(t, trapezoidTime(b[i] - a[i], limits.velocity[i], limits.acceleration[i]));
    return t;
}

TrapezoidProfile trapezoidProfile(double distance, double vmax, double amax) {
    const double d = std::abs(distance);
    if (d == 0.0)
        return {};
    if (d >= vmax * vmax / amax)
        return {d / vmax + vmax / amax, vmax / amax};
    const double t = 2.0 * std::sqrt(d / amax);
    return {t, 0.5 * t};
}

TrapezoidProfile ptpProfile(const robot::JointVector& a, const robot::JointVector& b,
                            const JointMotionLimits& limits) {
    TrapezoidProfile slowest;
    for (std::size_t i = 0; i < robot::kJointCount; ++i) {
        const TrapezoidProfile p =
            trapezoidProfile(b[i] - a[i], limits.velocity[i], limits.acceleration[i]);
        if (p.timeS > slowest.timeS)
            slowest = p;
    }
    return slowest;
}

double profileFraction(const TrapezoidProfile& profile, double t) {
    const double T = profile.timeS;
    if (!(T > 0.0) || t >= T)
        return 1.0;
    if (t <= 0.0)
        return 0.0;
    const double r = std::clamp(profile.rampS, 0.0, 0.5 * T);
    if (r <= 0.0)
        return t / T; // constant speed
    // Peak speed (fraction per second): the area under the profile is 1.
    const double peak = 1.0 / (T - r);
    if (t < r)
        return 0.5 * peak * t * t / r;
    if (t > T - r) {
        const double left = T - t;
        return 1.0 - 0.5 * peak * left * left / r;
    }
    return peak * (t - 0.5 * r);
}

} // namespace geocover::motion
