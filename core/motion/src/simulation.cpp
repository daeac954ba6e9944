#include "motion/simulation.h"

#include "planning/robot_frames.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tbb/parallel_for.h>

namespace geocover::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// What a leg needs of each end: its joints, its camera frame and its panel normal.
struct LegEnd {
    JointVector q{};
    RigidTransform camera;
    bool viewpoint = false;
    Vec3 normal = Vec3::UnitZ(); ///< −optical axis (towards the camera) at a viewpoint
};

struct Context {
    const robot::ReachEvaluator& evaluator;
    const robot::KinematicsSolver& solver;
    const CollisionScene& scene;
    const SimulationSettings& settings;
    std::array<double, robot::kJointCount> sweep{};
    double step = 10.0;
    RigidTransform baseInverse;
    RigidTransform mountInverse;

    /// The IK solution for the camera at `camera` (world) nearest `seed`.
    std::optional<JointVector> nearestSolution(const RigidTransform& camera,
                                               const JointVector& seed) const {
        return motion::nearestSolution(evaluator.model(), solver,
                                       baseInverse * (camera * mountInverse), seed);
    }

    /// Checks the joint line a → b at steps no point moves more than `step` along; the first
    /// contact stops it. Measures the clearance exactly where the scene says "near".
    void checkLine(const JointVector& a, const JointVector& b, MoveReport& move) const {
        double travel = 0.0; // mm: a bound on any point's displacement
        for (std::size_t i = 0; i < robot::kJointCount; ++i)
            travel += std::abs(b[i] - a[i]) * sweep[i];
        const int n = std::max(1, static_cast<int>(std::ceil(travel / step)));
        for (int k = 1; k <= n; ++k) {
            const double s = static_cast<double>(k) / n;
            JointVector q;
            for (std::size_t i = 0; i < robot::kJointCount; ++i)
                q[i] = a[i] + s * (b[i] - a[i]);
            ++move.samples;
            const CollisionReport r = scene.checkMeasuringNear(q);
            if (r.measured)
                move.minClearanceMm = std::min(move.minClearanceMm, r.minClearanceMm);
            if (r.collision) {
                if (!move.collision) {
                    move.collision = r;
                    move.contactSegment = static_cast<int>(move.path.size());
                    move.contactFraction = s;
                }
                return;
            }
        }
    }

    /// The Cartesian trapezoid of a LIN, or the joints' PTP when that is slower.
    TrapezoidProfile linProfile(const RigidTransform& a, const RigidTransform& b,
                                const JointVector& qa, const JointVector& qb) const {
        const double d = (b.translation - a.translation).norm();
        const TrapezoidProfile linear =
            trapezoidProfile(d, settings.approachSpeedMmS, settings.linearAccelMmS2);
        const TrapezoidProfile joints = ptpProfile(qa, qb, settings.limits);
        return linear.timeS >= joints.timeS ? linear : joints;
    }

    /// Appends a piece to the move and counts its time.
    static void append(MoveReport& move, const JointVector& q, const TrapezoidProfile& profile,
                       MoveSegment::Kind kind = MoveSegment::Kind::Ptp) {
        move.path.push_back({q, profile, kind});
        move.timeS += profile.timeS;
    }

    /// The transit pose of an end: backed off along the optical axis at a viewpoint.
    RigidTransform transit(const LegEnd& end) const {
        RigidTransform t = end.camera;
        if (end.viewpoint)
            t.translation -= settings.approachMm * end.camera.rotation.col(2);
        return t;
    }

    MoveReport leg(const LegEnd& from, const LegEnd& to) const;
};

MoveReport Context::leg(const LegEnd& from, const LegEnd& to) const {
    MoveReport move;
    move.joints = to.q;
    move.minClearanceMm = kInf;
    JointVector start = from.q, end = to.q;
    const RigidTransform fromTransit = transit(from), toTransit = transit(to);
    if (from.viewpoint && settings.approachMm > 0)
        if (const auto q = nearestSolution(fromTransit, from.q)) {
            checkLine(from.q, *q, move);
            append(move, *q, linProfile(from.camera, fromTransit, from.q, *q),
                   MoveSegment::Kind::Retract);
            start = *q;
        }
    if (to.viewpoint && settings.approachMm > 0)
        if (const auto q = nearestSolution(toTransit, to.q))
            end = *q;
    // The PTP, direct if it is clear, else through the first via point that is.
    MoveReport direct = move;
    checkLine(start, end, direct);
    if (!direct.collision || move.collision) {
        move = direct;
        append(move, end, ptpProfile(start, end, settings.limits));
    } else {
        const Vec3 sum = from.normal + to.normal;
        const Vec3 up = sum.norm() > 1e-6 ? Vec3(sum.normalized()) : from.normal;
        bool routed = false;
        for (const double lift : settings.viaLiftsMm) {
            RigidTransform via = fromTransit;
            via.translation = 0.5 * (fromTransit.translation + toTransit.translation) + lift * up;
            const auto qv = nearestSolution(via, start);
            if (!qv)
                continue;
            MoveReport tried = move;
            checkLine(start, *qv, tried);
            append(tried, *qv, ptpProfile(start, *qv, settings.limits), MoveSegment::Kind::Via);
            if (!tried.collision)
                checkLine(*qv, end, tried);
            if (tried.collision)
                continue;
            move = tried;
            append(move, end, ptpProfile(*qv, end, settings.limits));
            move.viaLiftMm = lift;
            routed = true;
            break;
        }
        if (!routed) {
            move = direct;
            append(move, end, ptpProfile(start, end, settings.limits));
        }
    }
    if (to.viewpoint && settings.approachMm > 0 && end != to.q) {
        checkLine(end, to.q, move);
        append(move, to.q, linProfile(toTransit, to.camera, end, to.q),
               MoveSegment::Kind::Approach);
    }
    // The end pose itself: a viewpoint measured exactly (unless asked not to), home when near.
    const CollisionReport last = to.viewpoint && settings.measureEveryViewpoint
                                     ? scene.check(to.q, true)
                                     : scene.checkMeasuringNear(to.q);
    if (last.measured)
        move.minClearanceMm = std::min(move.minClearanceMm, last.minClearanceMm);
    if (last.collision && !move.collision) {
        move.collision = last;
        move.contactSegment = static_cast<int>(move.path.size()) - 1;
        move.contactFraction = 1.0;
    }
    if (move.collision && move.collision->obstacle != Obstacle::Link)
        move.minClearanceMm = std::min(move.minClearanceMm, move.collision->minClearanceMm);
    return move;
}

} // namespace

const char* segmentKindName(MoveSegment::Kind kind) {
    switch (kind) {
    case MoveSegment::Kind::Retract:
        return "retract";
    case MoveSegment::Kind::Via:
        return "via";
    case MoveSegment::Kind::Approach:
        return "approach";
    case MoveSegment::Kind::Ptp:
        break;
    }
    return "ptp";
}

const Rung* SimulationResult::chosen(std::size_t k) const {
    if (k >= sequence.choice.size() || sequence.choice[k] < 0)
        return nullptr;
    return &ladder[k].rungs[static_cast<std::size_t>(sequence.choice[k])];
}

std::array<double, robot::kJointCount> sweepRadii(const robot::RobotModel& model,
                                                  const CollisionOptions& cell) {
    // Every point moved by joint i lies within the chain's lengths after it (the triangle
    // inequality), plus how far a shape or the camera reaches out of its frame.
    const double camera =
        cell.mount.translation.norm() + cell.camera.center.norm() + 0.5 * cell.camera.size.norm();
    std::array<double, robot::kJointCount> out{};
    for (std::size_t i = 0; i < robot::kJointCount; ++i) {
        double chain = model.tool0.translation.norm();
        for (std::size_t j = i + 1; j < robot::kJointCount; ++j)
            chain += model.joints[j].origin.translation.norm();
        double reach = chain + camera;
        for (const robot::LinkShape& s : model.shapes) {
            if (s.frame < static_cast<int>(i))
                continue;
            double frameOffset = 0.0; // the shape's frame from joint i's origin, along the chain
            for (std::size_t j = i + 1; j <= static_cast<std::size_t>(s.frame); ++j)
                frameOffset += model.joints[j].origin.translation.norm();
            const double extent =
                s.origin.translation.norm() +
                std::max(0.5 * s.size.norm(), std::hypot(s.radius, 0.5 * s.length));
            reach = std::max(reach, frameOffset + extent);
        }
        out[i] = reach;
    }
    return out;
}

SimulationResult simulate(const robot::ReachEvaluator& evaluator,
                          const robot::KinematicsSolver& solver, const CollisionScene& scene,
                          std::span<const planning::ViewpointPose> viewpoints,
                          const SimulationSettings& settings, const Progress& progress) {
    SimulationResult result;
    const std::size_t n = viewpoints.size();
    result.ladder.resize(n);
    // Blocks of work between progress reports: the ladder, then the legs.
    constexpr std::size_t kBlock = 64;
    const double total = 2.0 * static_cast<double>(n) + 1.0;
    const auto report = [&](double done) {
        if (progress && !progress(done / total))
            result.cancelled = true;
        return !result.cancelled;
    };
    for (std::size_t b = 0; b < n; b += kBlock) {
        tbb::parallel_for(b, std::min(n, b + kBlock), [&](std::size_t k) {
            result.ladder[k] = viewpointRungs(evaluator, solver, viewpoints[k], &scene);
        });
        if (!report(static_cast<double>(std::min(n, b + kBlock))))
            return result;
    }
    result.sequence =
        sequenceLadder(result.ladder, settings.home, settings.limits, settings.sequence);

    Context context{evaluator, solver, scene, settings, {}, 10.0, {}, {}};
    context.sweep = sweepRadii(evaluator.model(), scene.options());
    context.step =
        settings.sampleStepMm > 0 ? settings.sampleStepMm : std::max(1.0, scene.options().marginMm);
    context.baseInverse = evaluator.options().base.inverse();
    context.mountInverse = evaluator.options().mount.inverse();

    // The ends of the legs: home, the visited viewpoints in order, home.
    std::vector<LegEnd> ends;
    std::vector<int> index;
    const RigidTransform homeCamera = evaluator.options().base *
                                      robot::forwardKinematics(evaluator.model(), settings.home) *
                                      evaluator.options().mount;
    ends.push_back({settings.home, homeCamera, false, Vec3::UnitZ()});
    index.push_back(-1);
    for (std::size_t k = 0; k < n; ++k)
        if (const Rung* r = result.chosen(k)) {
            // The pose the rung reaches, tolerance included: approach and retract follow it.
            const RigidTransform camera =
                rungCamera(viewpoints[k], *r, evaluator.options().pivotMm);
            const Vec3 normal = r->offset.any() ? Vec3(-camera.rotation.col(2))
                                                : Vec3(-viewpoints[k].axis.normalized());
            ends.push_back({r->q, camera, true, normal});
            index.push_back(static_cast<int>(k));
        }
    ends.push_back(ends.front());
    index.push_back(-1);

    const std::size_t legs = ends.size() - 1;
    result.moves.resize(legs);
    for (std::size_t b = 0; b < legs; b += kBlock) {
        tbb::parallel_for(b, std::min(legs, b + kBlock), [&](std::size_t k) {
            result.moves[k] = context.leg(ends[k], ends[k + 1]);
            result.moves[k].from = index[k];
            result.moves[k].to = index[k + 1];
            result.moves[k].camera = ends[k + 1].camera;
            if (index[k + 1] >= 0)
                result.moves[k].offset =
                    result.chosen(static_cast<std::size_t>(index[k + 1]))->offset;
        });
        if (!report(static_cast<double>(n + std::min(legs, b + kBlock))))
            return result;
    }
    result.minClearanceMm = kInf;
    for (MoveReport& m : result.moves) {
        result.cycleTimeS += m.timeS;
        result.collisions += m.collision ? 1 : 0;
        result.minClearanceMm = std::min(result.minClearanceMm, m.minClearanceMm);
        m.flip =
            m.to >= 0 && std::find(result.sequence.flipsAt.begin(), result.sequence.flipsAt.end(),
                                   static_cast<std::size_t>(m.to)) != result.sequence.flipsAt.end();
    }
    result.cycleTimeS +=
        static_cast<double>(ends.size() - 2) * (settings.dwellS + settings.triggerS);
    report(total);
    return result;
}

} // namespace geocover::motion
