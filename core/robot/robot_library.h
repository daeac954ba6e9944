#pragma once

#include <string>
#include <vector>

namespace geocover::robot {

/// A robot file found in a robots folder; its id is the file name without ".urdf".
struct RobotEntry {
    std::string id;
    std::string path;
};

/// The folders searched for robot files, in order: $GEOCOVER_ROBOT_PATH (':'-separated),
/// <appDir>/../share/geocover/robots, the installed data folder, and the source tree's
/// resources/robots (so a build runs without installing). Missing folders are left out.
std::vector<std::string> defaultRobotDirs(const std::string& appDir);

/// Every *.urdf in the folders, sorted by id; the first file of an id wins.
std::vector<RobotEntry> listRobots(const std::vector<std::string>& dirs);

/// The file of robot `id`; throws InputError naming the known ids when there is none.
std::string findRobot(const std::string& id, const std::vector<std::string>& dirs);

} // namespace geocover::robot
