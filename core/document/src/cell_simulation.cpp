#include "document/cell_simulation.h"

#include "geometry/error.h"
#include "motion/default_settings.h"
#include "robot/robot_model.h"

#include <algorithm>
#include <cmath>

namespace geocover::document {

int CellSimulation::unreachable() const {
    int n = 0;
    for (std::size_t k = 0; k < result.ladder.size(); ++k)
        n += result.chosen(k) ? 0 : 1;
    return n;
}

motion::CollisionOptions simulationCollisionOptions(const CellSimulationSettings& s, double baseZ) {
    motion::CollisionOptions out;
    out.marginMm = s.marginMm;
    out.watchMm = std::max(s.marginMm, s.watchMm);
    out.withFloor = s.withFloor;
    out.floorZ = s.floorZMm.value_or(baseZ);
    const auto& box = s.cameraBoxMm;
    out.camera.size = geometry::Vec3(box[0], box[1], box[2]);
    out.camera.center = geometry::Vec3(0, 0, -0.5 * box[2]);
    return out;
}

motion::CollisionOptions simulationCollisionOptions(const RobotCell& cell) {
    motion::CollisionOptions out = simulationCollisionOptions(cell.simulation, cell.base[2]);
    out.base = cell.baseFrame();
    out.mount = cell.mountFrame();
    return out;
}

motion::SimulationSettings simulationSettings(const robot::RobotModel& model,
                                              const CellSimulationSettings& s) {
    constexpr double kDeg = M_PI / 180.0;
    motion::SimulationSettings out = motion::defaultSimulationSettings(model);
    if (s.homeDeg) {
        for (std::size_t i = 0; i < robot::kJointCount; ++i)
            out.home[i] = (*s.homeDeg)[i] * kDeg;
        if (!robot::withinLimits(model, out.home))
            throw InputError("simulation: the home pose is outside the joint limits of " +
                             model.name);
    }
    std::optional<std::array<double, robot::kJointCount>> accel;
    if (s.accelDegS2) {
        accel.emplace();
        for (std::size_t i = 0; i < robot::kJointCount; ++i)
            (*accel)[i] = (*s.accelDegS2)[i] * kDeg;
    }
    out.limits = motion::motionLimits(model, s.speedFactor, accel);
    out.triggerS = s.triggerS;
    out.sequence.flipPenaltyS = s.flipPenaltyS;
    out.measureEveryViewpoint = s.measureEveryViewpoint;
    return out;
}

motion::SimulationSettings simulationSettings(const robot::RobotModel& model, const RobotCell& cell,
                                              const planning::MoveSettings& travel) {
    // What geocover-cli simulate takes from the project's cell, so both give the same figures.
    motion::SimulationSettings out = simulationSettings(model, cell.simulation);
    out.approachMm = travel.clearanceMm;
    out.approachSpeedMmS = travel.approachSpeedMmS;
    out.dwellS = travel.dwellS;
    return out;
}

} // namespace geocover::document
