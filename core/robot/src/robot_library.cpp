#include "robot/robot_library.h"

#include "geometry/error.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace geocover::robot {

namespace fs = std::filesystem;

std::vector<std::string> defaultRobotDirs(const std::string& appDir) {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("GEOCOVER_ROBOT_PATH")) {
        std::istringstream in(env);
        for (std::string part; std::getline(in, part, ':');)
            if (!part.empty())
                candidates.push_back(part);
    }
    if (!appDir.empty())
        candidates.push_back((fs::path(appDir) / ".." / "share" / "geocover" / "robots").string());
    candidates.push_back(GEOCOVER_ROBOTS_INSTALL_DIR);
    candidates.push_back(GEOCOVER_ROBOTS_SOURCE_DIR);
    std::vector<std::string> dirs;
    for (const std::string& c : candidates) {
        std::error_code ec;
        if (!fs::is_directory(c, ec))
            continue;
        const std::string canonical = fs::weakly_canonical(c, ec).string();
        if (std::find(dirs.begin(), dirs.end(), canonical) == dirs.end())
            dirs.push_back(canonical);
    }
    return dirs;
}

std::vector<RobotEntry> listRobots(const std::vector<std::string>& dirs) {
    std::vector<RobotEntry> robots;
    for (const std::string& dir : dirs) {
        std::error_code ec;
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(dir, ec))
            if (entry.path().extension() == ".urdf")
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            const std::string id = f.stem().string();
            const bool known = std::any_of(robots.begin(), robots.end(),
                                           [&](const RobotEntry& r) { return r.id == id; });
            if (!known)
                robots.push_back({id, f.string()});
        }
    }
    std::sort(robots.begin(), robots.end(),
              [](const RobotEntry& a, const RobotEntry& b) { return a.id < b.id; });
    return robots;
}

std::string findRobot(const std::string& id, const std::vector<std::string>& dirs) {
    const std::vector<RobotEntry> robots = listRobots(dirs);
    std::string known;
    for (const RobotEntry& r : robots) {
        if (r.id == id)
            return r.path;
        known += (known.empty() ? "" : ", ") + r.id;
    }
    throw InputError("unknown robot '" + id + "' (known: " + (known.empty() ? "none" : known) +
                     ")");
}

} // namespace geocover::robot
