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

} // namespace geocover::motion
