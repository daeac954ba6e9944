#pragma once

#include "motion/simulation.h"

#include <optional>
#include <string>
#include <vector>

/// The simulated program as a function of time, for playback (docs/motion.md, "Playback"): the
/// moves one after the other from home, each piece of a move interpolated along its joint line
/// with the trapezoid its time was computed with, and the dwell and trigger held at every
/// viewpoint. Pure and cheap: the GUI asks it for the pose at each frame.
namespace geocover::motion {

/// What the program does at one moment.
struct PlaybackState {
    JointVector joints{};
    int move = -1;             ///< index into SimulationResult::moves; −1 before the first
    bool dwelling = false;     ///< held at the move's viewpoint (dwell and trigger)
    bool colliding = false;    ///< at or after the move's first contact, within that move
    std::string collidingLink; ///< the link at fault then
};

class PlaybackTimeline {
public:
    PlaybackTimeline() = default;
    /// `home` is where the program starts (SimulationSettings::home); `holdS` the time held at
    /// each viewpoint (dwell + trigger), as SimulationResult::cycleTimeS counts it.
    PlaybackTimeline(const SimulationResult& result, const JointVector& home, double holdS);

    /// The whole program: equals result.cycleTimeS.
    double duration() const { return m_duration; }
    std::size_t moveCount() const { return m_moves.size(); }
    /// When move k starts and when it arrives (before its viewpoint's hold).
    double moveStart(std::size_t k) const { return m_moves.at(k).start; }
    double moveEnd(std::size_t k) const { return m_moves.at(k).arrive; }
    /// The time of move k's first contact; nullopt when it has none.
    std::optional<double> contactTime(std::size_t k) const { return m_moves.at(k).contact; }
    /// The move running (or being held after) at time t, clamped to [0, duration].
    std::size_t moveAt(double t) const;

    /// The pose and what happens at time t (clamped to [0, duration]).
    PlaybackState stateAt(double t) const;
    JointVector jointsAt(double t) const { return stateAt(t).joints; }

private:
    struct Piece {
        JointVector from{}, to{};
        TrapezoidProfile profile;
        double start = 0.0;
    };
    struct Move {
        double start = 0.0, arrive = 0.0, end = 0.0; ///< end: after the hold
        std::vector<Piece> pieces;
        JointVector joints{};
        std::optional<double> contact;
        std::string link;
    };
    std::vector<Move> m_moves;
    JointVector m_home{};
    double m_duration = 0.0;
};

} // namespace geocover::motion
