#include "motion/playback.h"

#include <algorithm>

namespace geocover::motion {

namespace {

JointVector lerp(const JointVector& a, const JointVector& b, double s) {
    JointVector q;
    for (std::size_t i = 0; i < q.size(); ++i)
        q[i] = a[i] + s * (b[i] - a[i]);
    return q;
}

/// The time within a profile at which it has covered `fraction` (bisection: the fraction is
/// monotonic in time).
double timeOfFraction(const TrapezoidProfile& profile, double fraction) {
    double lo = 0.0, hi = profile.timeS;
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (profileFraction(profile, mid) < fraction ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace

PlaybackTimeline::PlaybackTimeline(const SimulationResult& result, const JointVector& home,
                                   double holdS)
    : m_home(home) {
    double t = 0.0;
    JointVector at = home;
    for (const MoveReport& report : result.moves) {
        Move move;
        move.start = t;
        move.joints = report.joints;
        for (const MoveSegment& segment : report.path) {
            move.pieces.push_back({at, segment.q, segment.profile, t});
            t += segment.profile.timeS;
            at = segment.q;
        }
        if (report.path.empty()) { // a report without pieces: one PTP-shaped jump of its time
            move.pieces.push_back({at, report.joints, {report.timeS, 0.5 * report.timeS}, t});
            t += report.timeS;
        }
        at = report.joints;
        move.arrive = t;
        if (report.collision) {
            move.link = report.collision->link;
            const auto k = static_cast<std::size_t>(report.contactSegment);
            move.contact = report.contactSegment < 0 || k >= move.pieces.size()
                               ? move.arrive
                               : move.pieces[k].start +
                                     timeOfFraction(move.pieces[k].profile, report.contactFraction);
        }
        if (report.to >= 0)
            t += holdS;
        move.end = t;
        m_moves.push_back(std::move(move));
    }
    m_duration = t;
}

std::size_t PlaybackTimeline::moveAt(double t) const {
    if (m_moves.empty())
        return 0;
    // The first move that has not ended by t.
    const auto it = std::upper_bound(m_moves.begin(), m_moves.end(), t,
                                     [](double time, const Move& m) { return time < m.end; });
    return it == m_moves.end() ? m_moves.size() - 1
                               : static_cast<std::size_t>(it - m_moves.begin());
}

PlaybackState PlaybackTimeline::stateAt(double t) const {
    PlaybackState state;
    state.joints = m_home;
    if (m_moves.empty())
        return state;
    t = std::clamp(t, 0.0, m_duration);
    const std::size_t k = moveAt(t);
    const Move& move = m_moves[k];
    state.move = static_cast<int>(k);
    if (t >= move.arrive) {
        state.joints = move.joints;
        state.dwelling = move.end > move.arrive;
    } else {
        const auto piece = std::find_if(move.pieces.rbegin(), move.pieces.rend(),
                                        [t](const Piece& p) { return p.start <= t; });
        const Piece& p = piece == move.pieces.rend() ? move.pieces.front() : *piece;
        state.joints = lerp(p.from, p.to, profileFraction(p.profile, t - p.start));
    }
    // From the first contact to the arrival; through the hold when the viewpoint itself hits.
    if (move.contact && t >= *move.contact && (t <= move.arrive || *move.contact >= move.arrive)) {
        state.colliding = true;
        state.collidingLink = move.link;
    }
    return state;
}

} // namespace geocover::motion
