#include "document/cell_simulation.h"

#include "robot/arm_configuration.h"

#include <cmath>

namespace geocover::document {

int CellSimulation::unreachable() const {
    int n = 0;
    for (std::size_t k = 0; k < result.ladder.size(); ++k)
        n += result.chosen(k) ? 0 : 1;
    return n;
}

motion::CollisionOptions simulationCollisionOptions(const RobotCell& cell) {
    motion::CollisionOptions out;
    out.base = cell.baseFrame();
    out.mount = cell.mountFrame();
    out.floorZ = out.base.translation.z();
    return out; // margin, watch distance and camera body: CollisionOptions' defaults
}

motion::SimulationSettings simulationSettings(const robot::RobotModel& model,
                                              const planning::MoveSettings& travel) {
    constexpr double kDeg = M_PI / 180.0;
    motion::SimulationSettings out;
    // The same home as geocover-cli simulate without --home, so both give the same figures.
    const std::string family = robot::controllerFamily(model);
    if (family == "kuka")
        out.home = {0, -90 * kDeg, 90 * kDeg, 0, 45 * kDeg, 0};
    else if (family == "abb")
        out.home = {0, 0, 0, 0, 30 * kDeg, 0};
    if (!robot::withinLimits(model, out.home))
        out.home = {};
    out.limits = motion::motionLimits(model);
    out.approachMm = travel.clearanceMm;
    out.dwellS = travel.dwellS;
    return out;
}

} // namespace geocover::document
