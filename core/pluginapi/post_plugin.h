#pragma once

#include "planning/robot_frames.h"
#include "planning/travel_path.h"
#include "pluginapi/parameter_schema.h"

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QStringList>
#include <array>
#include <optional>
#include <vector>

/// The interface id of PostPlugin; bump the suffix on any incompatible change.
#define GEOCOVER_POST_IID "org.geocover.PostProcessor/1"

namespace geocover::pluginapi {

/// One file of a generated program: its name (no directory; it is written beside the file the
/// user chose) and its content.
struct PostFile {
    QString name;
    QByteArray content;
};

/// The joints a robot takes at one waypoint and the configuration its controller needs to take
/// that solution for a Cartesian target (robot::armConfiguration; docs/design.md, "The robot
/// cell").
struct PostJointTarget {
    bool valid = false;                ///< false: no solution for this waypoint
    std::array<double, 6> jointsDeg{}; ///< the robot's own joint convention
    int kukaStatus = 0;                ///< KUKA E6POS S
    int kukaTurn = 0;                  ///< KUKA E6POS T
    std::array<int, 4> abbConfdata{};  ///< ABB robtarget [cf1, cf4, cf6, cfx]
};

/// The cycle time of the program as the robot cell's simulation timed it (core/motion: PTP
/// moves from the joints' speed and acceleration limits, LIN approach and retract, dwell and
/// trigger at each viewpoint), for the program header.
struct PostCycleTime {
    double totalS = 0.0; ///< home to home
    int moves = 0;       ///< legs between home and the viewpoints
};

/// One motion of a program made for a robot cell, as the cell's simulation timed and checked it
/// (core/motion, docs/motion.md "Programs for a robot"): the program starts with a PTP home,
/// then for each viewpoint the LIN retract from the one before, a PTP (through a via point when
/// the direct one collided) to the approach start, the LIN approach to the viewpoint; last the
/// retract and the PTP home.
struct PostMove {
    enum class Motion { Ptp, Lin };
    /// What the target is: home, a retract end, a via point, an approach start, a viewpoint.
    enum class Point { Home, Retract, Via, ApproachStart, Viewpoint };

    Motion motion = Motion::Ptp;
    Point point = Point::Home;
    /// The viewpoint (index into path.order) the move heads for, or leaves for a retract;
    /// −1 for home.
    int stop = -1;
    /// The camera TCP at the target in the work object's frame (the path's frame), millimetres:
    /// the forward kinematics of `joints`.
    planning::RigidTransform pose;
    PostJointTarget joints;          ///< always valid
    double timeS = 0.0;              ///< the simulated motion time of this move
    std::optional<double> viaLiftMm; ///< a via point's lift over the panel
};

/// What a post-processor turns into a program: the travel path (poses in the panel frame,
/// millimetres), the plan's set names (indexed by TravelStop::set, for comments) and the file
/// name the user chose, e.g. "inspect.src".
struct PostRequest {
    const planning::TravelPath& path;
    QStringList setNames;
    QString fileName;
    /// The robot cell's joint target of each waypoint (indexed like path.waypoints), when the
    /// program is made for a robot whose solutions were chosen (core/motion); null or shorter:
    /// none, the program carries no configuration (as before this field existed).
    const std::vector<PostJointTarget>* joints = nullptr;
    /// The simulated cycle time, when the program is made for a robot cell; null: unknown.
    const PostCycleTime* cycleTime = nullptr;
    /// The moves the robot cell's simulation timed and checked, home to home; when given (and
    /// the path is not re-cleared), a robot post-processor writes these instead of the path's
    /// waypoints, so the program is the one simulated. Null: none (G-code ignores them).
    /// Viewpoints the simulation passed over (out of reach) are not among them.
    const std::vector<PostMove>* moves = nullptr;
};

/// A robot or machine program writer (kind "post", docs/plugins.md): KUKA KRL, ABB RAPID, G-code...
/// Declares its parameters as data; the host validates the values against parameters() before
/// generate(). Writes nothing itself: the host writes the files (atomically), so a failure
/// never leaves half a program behind.
class PostPlugin {
public:
    virtual ~PostPlugin() = default;
    virtual ParameterSchema parameters() const = 0;
    /// The main file's usual extension without the dot ("src", "mod", "nc").
    virtual QString fileSuffix() const = 0;
    /// The files of the program, the main one first (named after request.fileName), numbered
    /// sub-programs after it. Throws InputError naming the parameter or file name at fault.
    virtual std::vector<PostFile> generate(const PostRequest& request,
                                           const ParameterValues& values) const = 0;
};

} // namespace geocover::pluginapi

Q_DECLARE_INTERFACE(geocover::pluginapi::PostPlugin, GEOCOVER_POST_IID)
