#include "document/cell_simulation.h"

#include "motion/default_settings.h"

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
    // The defaults of geocover-cli simulate without options, so both give the same figures.
    motion::SimulationSettings out = motion::defaultSimulationSettings(model);
    out.approachMm = travel.clearanceMm;
    out.approachSpeedMmS = travel.approachSpeedMmS;
    out.dwellS = travel.dwellS;
    return out;
}

} // namespace geocover::document
