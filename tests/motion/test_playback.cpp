// Playback (core/motion/playback.h): the pose at time t follows the synchronised trapezoid the
// cycle time is computed with (start, end of the ramp, mid-move, end), holds at viewpoints, and
// a whole KR 16 program over a fin plays through every move's pieces to its end joints, with
// the contact of the blocked move at the time its fraction of the joint line gives.

#include "motion/playback.h"
#include "motion_test_support.h"

#include <QTest>

using namespace geocover;
using namespace geocover::motion;
using namespace geocover::motion::testing;

namespace {

JointMotionLimits unitLimits() {
    JointMotionLimits l;
    l.velocity.fill(1.0);     // rad/s
    l.acceleration.fill(2.0); // rad/s²: full speed after 0.5 s
    return l;
}

/// One PTP move from `from` to `to` (with the profile ptpProfile gives), then home again.
SimulationResult twoMoves(const JointVector& from, const JointVector& to,
                          const JointMotionLimits& limits) {
    SimulationResult r;
    MoveReport there;
    there.from = -1;
    there.to = 0;
    there.joints = to;
    there.path.push_back({to, ptpProfile(from, to, limits)});
    there.timeS = there.path.back().profile.timeS;
    MoveReport back = there;
    back.from = 0;
    back.to = -1;
    back.joints = from;
    back.path = {{from, ptpProfile(to, from, limits)}};
    r.moves = {there, back};
    return r;
}

} // namespace

class TestPlayback : public QObject {
    Q_OBJECT

private slots:
    void trapezoidAtStartRampMidAndEnd() {
        // Joint 1 moves 1 rad (reaches 1 rad/s after 0.5 s: T = 1/1 + 1/2 = 1.5 s); joint 2
        // moves 0.5 rad, slowed to the same profile shape.
        const JointMotionLimits limits = unitLimits();
        const JointVector home{}, to{1.0, 0.5, 0, 0, 0, 0};
        const PlaybackTimeline timeline(twoMoves(home, to, limits), home, 2.0);
        QCOMPARE_LE(std::abs(timeline.moveEnd(0) - 1.5), 1e-12);
        QCOMPARE_LE(std::abs(timeline.duration() - (1.5 + 2.0 + 1.5)), 1e-12);
        QCOMPARE(timeline.jointsAt(0.0)[0], 0.0);
        // End of the ramp: a·t²/2 = 2 · 0.25 / 2 = 0.25 rad.
        QCOMPARE_LE(std::abs(timeline.jointsAt(0.5)[0] - 0.25), 1e-12);
        QCOMPARE_LE(std::abs(timeline.jointsAt(0.5)[1] - 0.125), 1e-12);
        // Mid-move: half way (symmetric profile); at full speed 1 rad/s in between.
        QCOMPARE_LE(std::abs(timeline.jointsAt(0.75)[0] - 0.5), 1e-12);
        QCOMPARE_LE(std::abs(timeline.jointsAt(1.0)[0] - 0.75), 1e-12);
        // Decelerating: 1 − a·(T − t)²/2.
        QCOMPARE_LE(std::abs(timeline.jointsAt(1.25)[0] - (1.0 - 0.0625)), 1e-12);
        QCOMPARE(timeline.jointsAt(1.5)[0], 1.0);
        // Held at the viewpoint through dwell and trigger, then back.
        const PlaybackState held = timeline.stateAt(2.5);
        QVERIFY(held.dwelling);
        QCOMPARE(held.move, 0);
        QCOMPARE(held.joints[0], 1.0);
        QCOMPARE(timeline.moveAt(3.6), std::size_t(1));
        QCOMPARE_LE(std::abs(timeline.jointsAt(3.5 + 0.75)[0] - 0.5), 1e-12);
        QCOMPARE(timeline.jointsAt(99.0)[0], 0.0);
    }

    void triangularProfileAtMidTime() {
        // 0.1 rad never reaches full speed: T = 2·√(d/a); half the distance at T/2 and
        // a·(T/4)²/2 = d/8 at T/4.
        const JointMotionLimits limits = unitLimits();
        const JointVector home{}, to{0.1, 0, 0, 0, 0, 0};
        const PlaybackTimeline timeline(twoMoves(home, to, limits), home, 0.0);
        const double T = 2.0 * std::sqrt(0.1 / 2.0);
        QCOMPARE_LE(std::abs(timeline.moveEnd(0) - T), 1e-12);
        QCOMPARE_LE(std::abs(timeline.jointsAt(0.5 * T)[0] - 0.05), 1e-12);
        QCOMPARE_LE(std::abs(timeline.jointsAt(0.25 * T)[0] - 0.1 / 8.0), 1e-12);
    }

    void programOverAFinPlaysToEveryMovesEnd() {
        const Kr16Cell kr16;
        const CollisionScene scene(kr16.model, fin(), kr16.collision);
        const std::vector<planning::ViewpointPose> viewpoints = acrossTheFin();
        SimulationSettings settings = kr16.settings();
        const double hold = settings.dwellS + settings.triggerS;
        const SimulationResult r = kr16.simulate(scene, viewpoints, settings);
        QCOMPARE(r.moves.size(), std::size_t(3));
        const PlaybackTimeline timeline(r, settings.home, hold);
        QCOMPARE_LE(std::abs(timeline.duration() - r.cycleTimeS), 1e-9);
        QCOMPARE(timeline.jointsAt(0.0), settings.home);
        // The via move has retract, two PTPs and approach: four pieces adding up to its time.
        QCOMPARE(r.moves[1].path.size(), std::size_t(4));
        for (std::size_t k = 0; k < r.moves.size(); ++k) {
            double sum = 0.0;
            for (const MoveSegment& s : r.moves[k].path)
                sum += s.profile.timeS;
            QCOMPARE_LE(std::abs(sum - r.moves[k].timeS), 1e-12);
            const JointVector end = timeline.jointsAt(timeline.moveEnd(k));
            for (std::size_t i = 0; i < end.size(); ++i)
                QCOMPARE_LE(std::abs(end[i] - r.moves[k].joints[i]), 1e-12);
            QVERIFY(!timeline.contactTime(k));
        }
        // Without via points the fin is hit part-way through the PTP (piece 1, after the
        // retract): playback marks the move colliding from that moment, with the link.
        settings.viaLiftsMm.clear();
        const SimulationResult blocked = kr16.simulate(scene, viewpoints, settings);
        const MoveReport& hit = blocked.moves[1];
        QVERIFY(hit.collision.has_value());
        QCOMPARE(hit.contactSegment, 1);
        QVERIFY(hit.contactFraction > 0.0 && hit.contactFraction < 1.0);
        const PlaybackTimeline b(blocked, settings.home, hold);
        const std::optional<double> contact = b.contactTime(1);
        QVERIFY(contact.has_value());
        QVERIFY(*contact > b.moveStart(1) && *contact < b.moveEnd(1));
        // The pose there lies on the PTP's joint line at the contact's fraction.
        const JointVector from = hit.path[0].q, to = hit.path[1].q;
        const JointVector at = b.jointsAt(*contact);
        for (std::size_t i = 0; i < at.size(); ++i)
            QCOMPARE_LE(std::abs(at[i] - (from[i] + hit.contactFraction * (to[i] - from[i]))),
                        1e-6);
        QVERIFY(!b.stateAt(*contact - 1e-3).colliding);
        const PlaybackState state = b.stateAt(*contact + 1e-3);
        QVERIFY(state.colliding);
        QCOMPARE(state.collidingLink, hit.collision->link);
        QVERIFY(!b.stateAt(b.moveStart(2) + 1e-3).colliding);
    }
};

QTEST_GUILESS_MAIN(TestPlayback)
#include "test_playback.moc"
