#include "motion/default_settings.h"

#include "motion/ptp_timing.h"
#include "robot/arm_configuration.h"

#include <cmath>

namespace geocover::motion {

robot::JointVector defaultHome(const robot::RobotModel& model) {
    constexpr double kDeg = M_PI / 180.0;
    robot::JointVector home{};
    const std::string family = robot::controllerFamily(model);
    if (family == "kuka")
        home = {0, -90 * kDeg, 90 * kDeg, 0, 45 * kDeg, 0};
    else if (family == "abb")
        home = {0, 0, 0, 0, 30 * kDeg, 0};
    if (!robot::withinLimits(model, home))
        home = {};
    return home;
}

SimulationSettings defaultSimulationSettings(const robot::RobotModel& model) {
    SimulationSettings settings;
    settings.home = defaultHome(model);
    settings.limits = motionLimits(model);
    return settings;
}

} // namespace geocover::motion
