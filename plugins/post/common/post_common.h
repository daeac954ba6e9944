#pragma once

#include "planning/robot_frames.h"
#include "planning/travel_path.h"
#include "pluginapi/parameter_schema.h"
#include "pluginapi/post_plugin.h"

#include <QString>
#include <QStringList>
#include <array>
#include <utility>
#include <vector>

namespace geocover::plugins::post {

/// A frame given as controllers take it: x, y, z in mm and ZYX Euler a, b, c in degrees.
struct XyzAbc {
    planning::Vec3 origin = planning::Vec3::Zero();
    planning::EulerZyx angles;
    planning::RigidTransform transform() const;
};

/// The settings every post-processor shares (docs/algorithms.md, "Post-processors"), resolved
/// against the path: a speed, dwell or clearance left at −1 takes the travel path's.
struct PostSettings {
    XyzAbc workObject;         ///< the panel's frame in the robot base / machine
    XyzAbc tool;               ///< camera TCP in the flange frame
    double travelSpeedMmS = 0; ///< links and lifts
    double approachSpeedMmS = 0;
    double rotationSpeedDegS = 0;
    double dwellS = 0;
    int triggerOutput = 0; ///< 0: no trigger
    QString programName;   ///< empty: from the output file name
    int maxViewpoints = 0; ///< per (sub-)program; 0: never split
};

using pluginapi::param::choice;
using pluginapi::param::flag;
using pluginapi::param::number;
using pluginapi::param::text;
using pluginapi::param::whole;

/// wobj_x..wobj_c, tool_x..tool_c, speed_mm_s, approach_speed_mm_s, dwell_s, clearance_mm,
/// trigger_output, program_name, max_points.
pluginapi::ParameterSchema commonParameters();
/// The common values, validated, with −1 replaced by the path's settings.
PostSettings readSettings(const pluginapi::ParameterValues& values,
                          const planning::TravelPath& path);
/// The path the program runs: the travel path, re-cleared when clearance_mm was given.
planning::TravelPath programPath(const pluginapi::ParameterValues& values,
                                 const planning::TravelPath& path);

/// The request's joint targets when they belong to `programPath` (one a waypoint of the path
/// the request came with, not re-cleared by clearance_mm); null otherwise.
const std::vector<pluginapi::PostJointTarget>*
jointTargets(const pluginapi::PostRequest& request, const planning::TravelPath& programPath);

/// The request's simulated moves when they belong to `programPath` (as jointTargets: the path
/// not re-cleared); null otherwise, and the program writes the path's waypoints.
const std::vector<pluginapi::PostMove>* cellMoves(const pluginapi::PostRequest& request,
                                                  const planning::TravelPath& programPath);

/// The modules of a program of simulated moves: `main` the indices into the moves it runs
/// itself, `calls` after its first one (the start home) the sub-programs, each a run of moves;
/// with one module, `main` is every move and there are no sub-programs. A sub-program holds at
/// most maxViewpoints viewpoints (0: never split) and ends after a viewpoint (the last one after
/// the final retract). Without `home` the home moves are left out.
struct MoveModules {
    std::vector<std::size_t> main;
    std::vector<std::vector<std::size_t>> subprograms;
};
MoveModules moveModules(const std::vector<pluginapi::PostMove>& moves, int maxViewpoints,
                        bool home);

/// The viewpoints of path.order that no move reaches ("the simulation passed them over"), in
/// order: a program of simulated moves names them in its header.
std::vector<int> passedOver(const planning::TravelPath& path,
                            const std::vector<pluginapi::PostMove>& moves);

/// A PTP target whose joint lies within this of a configuration boundary (degrees) is written
/// as joints: the Cartesian target, rounded to 1e-3 mm and 1e-4°, could read back on the far
/// side (about 1e-4° of joint motion), where the controller would take the other branch.
inline constexpr double kConfigurationBoundaryDeg = 0.01;
/// True when an axis of `deg` is within kConfigurationBoundaryDeg of 0°, where its KUKA T bit
/// (and for A5 the S bit) changes.
bool nearKukaBoundary(const std::array<double, 6>& deg);
/// True when axis 1, 4 or 6 is within kConfigurationBoundaryDeg of a multiple of 90° (ABB cf1,
/// cf4, cf6) or axis 5 of 0° (cfx's wrist bit).
bool nearAbbBoundary(const std::array<double, 6>& deg);
/// "50", "37.5": a percentage as KRL reads it (BAS takes a REAL).
QString percentText(double percent);

/// Fixed-point text that never reads "-0.000".
QString fixed(double value, int decimals);
/// "set 2 (i -1, j 3)", with the plan's set name when known; printable ASCII only.
QString viewpointLabel(const planning::TravelStop& stop, const QStringList& setNames);
/// "viewpoint 3 of 40: upper skin (i 2, j 1)", the comment before a viewpoint's move.
QString viewpointTitle(const planning::TravelPath& path, int stop, const QStringList& setNames);
/// Keeps printable ASCII, replaces anything else (and the characters in `banned`) with '_'.
QString asciiOnly(const QString& text, const QString& banned = {});
/// The file name without its last extension, and that extension (lower case, no dot).
QString fileStem(const QString& fileName);
QString fileSuffix(const QString& fileName);
/// "<stem>_01" ... with at least two digits; the stem is shortened so the whole fits maxLength.
QString subprogramName(const QString& stem, int number, int count, int maxLength);

/// Waypoint ranges, one per (sub-)program.
std::vector<std::pair<std::size_t, std::size_t>> programRanges(const planning::TravelPath& path,
                                                               const PostSettings& settings);

/// A one-line summary for a program header: viewpoints, length, cycle time, planner settings.
QString pathSummary(const planning::TravelPath& path);
/// "Robot cycle 37.42 s, 4 moves (simulated)" for the header of a program made for a robot
/// cell; empty when the request carries no cycle time.
QString cycleSummary(const pluginapi::PostCycleTime* cycle);

} // namespace geocover::plugins::post
