#pragma once

// The robots of the source tree's library for a Document (document::RobotProvider), solved by
// OPW directly: the tests that run the Document's simulation need no plugins for it.
#include "document/robot_provider.h"
#include "robot/opw_solver.h"
#include "robot/robot_library.h"

#include <memory>
#include <string>
#include <vector>

namespace geocover::testing {

/// The KR 16-2 of GEOCOVER_ROBOTS_DIR (or the cell's own robot file).
class LibraryRobots final : public document::RobotProvider {
public:
    QStringList robotIds() const override { return {QStringLiteral("kuka-kr16-2")}; }
    document::CellRobot load(const document::RobotCell& cell) const override {
        const std::vector<std::string> dirs{GEOCOVER_ROBOTS_DIR};
        const std::string path = cell.robotFile.isEmpty()
                                     ? robot::findRobot(cell.robotId.toStdString(), dirs)
                                     : cell.robotFile.toStdString();
        auto model = std::make_shared<const robot::RobotModel>(robot::loadRobotModel(path));
        document::CellRobot out;
        out.solver = std::make_shared<const robot::OpwSolver>(*model);
        out.solverId = QStringLiteral("opw");
        out.model = std::move(model);
        return out;
    }
};

} // namespace geocover::testing
