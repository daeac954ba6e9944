#pragma once

// What the post-processor tests share: the plugins loaded from the build tree, the paths they
// are fed, and the checks of a program read back against the path it was made from.

#include "host/plugin_manager.h"
#include "planning/travel_path.h"
#include "pluginapi/post_plugin.h"
#include "program_readers.h"
#include "travel_fixtures.h"

#include <QTest>
#include <cmath>
#include <functional>
#include <numbers>

namespace geocover::testing {

inline const QString kPluginDir = QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins");
constexpr double kMmTolerance = 0.01;
constexpr double kDegTolerance = 0.01;

/// Two small sets: a flat 2 × 2 grid and a 2 × 2 patch of a cylinder beside it (tilted
/// cameras), boustrophedon order, default moves: the golden-file plan.
inline planning::TravelPath smallPath() {
    auto stops = flatGrid(0, 0, 2, 0, 2, 150.0);
    for (TravelStop s : cylinderGrid(1, 2, 2, 1000.0, 9.0, 100.0)) {
        s.pose.position += Vec(600.0, 0.0, 0.0);
        stops.push_back(s);
    }
    return planning::buildTravelPath(planning::boustrophedonOrder(stops, {}), {});
}

/// A larger plan across many orientations: a 6 × 5 cylinder patch (±37.5° of tilt) and a 3 × 3
/// flat set, linked over the safe plane.
inline planning::TravelPath largePath() {
    auto stops = cylinderGrid(0, 6, 5, 1000.0, 15.0, 120.0);
    const auto flat = flatGrid(1, 0, 3, 0, 3, 140.0, Vec(-200.0, 900.0, 40.0));
    stops.insert(stops.end(), flat.begin(), flat.end());
    planning::MoveSettings moves;
    moves.dwellS = 1.5;
    return planning::buildTravelPath(planning::boustrophedonOrder(stops, {}), moves);
}

/// Cameras around a cone, tilted 50° and stepping 40° in azimuth for two turns and a half:
/// the tool direction goes round the C axis, so C must be unwound.
inline planning::TravelPath conePath() {
    std::vector<TravelStop> order;
    for (int k = 0; k < 23; ++k) {
        const double az = k * 40.0 * std::numbers::pi / 180.0;
        const double tilt = 50.0 * std::numbers::pi / 180.0;
        const Vec n(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
        const Vec t = Vec::UnitZ().cross(n).normalized();
        TravelStop s;
        s.index = {k, 0};
        s.pose = planning::viewpointAt(400.0 * n, n, t, n.cross(t), 300.0);
        order.push_back(s);
    }
    planning::MoveSettings moves;
    moves.link = planning::LinkMode::Direct;
    return planning::buildTravelPath(order, moves);
}

inline pluginapi::PostPlugin* postPlugin(const host::PluginManager& plugins, const char* id) {
    for (const auto& [record, plugin] : plugins.instancesOf<pluginapi::PostPlugin>())
        if (record->meta.id == QLatin1String(id))
            return plugin;
    return nullptr;
}

inline std::vector<pluginapi::PostFile> generate(const host::PluginManager& plugins, const char* id,
                                                 const planning::TravelPath& path,
                                                 const QStringList& params, const QString& file,
                                                 const QStringList& setNames = {}) {
    pluginapi::PostPlugin* post = postPlugin(plugins, id);
    if (!post)
        throw std::runtime_error(std::string("post-processor not loaded: ") + id);
    const auto values =
        pluginapi::parseParameterAssignments(post->parameters(), params, QString::fromLatin1(id));
    return post->generate(pluginapi::PostRequest{path, setNames, file}, values);
}

inline const pluginapi::PostFile* fileNamed(const std::vector<pluginapi::PostFile>& files,
                                            const QString& name) {
    for (const pluginapi::PostFile& f : files)
        if (f.name == name)
            return &f;
    return nullptr;
}

/// The steps of `main` with every call replaced by the called program's steps.
inline std::vector<Step> flatten(const Program& main, const std::vector<Program>& subs,
                                 const std::function<QString(const QString&)>& calledName) {
    std::vector<Step> out;
    for (const Step& s : main.steps) {
        if (s.kind != Step::Kind::Call) {
            out.push_back(s);
            continue;
        }
        bool found = false;
        for (const Program& p : subs)
            if (p.name == calledName(s.target)) {
                out.insert(out.end(), p.steps.begin(), p.steps.end());
                found = true;
            }
        if (!found)
            throw ReadError(("call of an unknown program " + s.target).toStdString());
    }
    return out;
}

/// After the viewpoint move steps[k]: trigger (when on), dwell, trigger off, before the next
/// move.
inline void checkHoldAfter(const std::vector<Step>& steps, std::size_t k, double dwellS,
                           bool trigger, bool pulse) {
    std::vector<Step::Kind> expected;
    if (trigger)
        expected.push_back(pulse ? Step::Kind::Pulse : Step::Kind::TriggerOn);
    expected.push_back(Step::Kind::Wait);
    if (trigger && !pulse)
        expected.push_back(Step::Kind::TriggerOff);
    for (std::size_t e = 0; e < expected.size(); ++e) {
        QVERIFY2(
            k + 1 + e < steps.size() && steps[k + 1 + e].kind == expected[e],
            qPrintable(
                QString("viewpoint at line %1: trigger/dwell out of order").arg(steps[k].line)));
    }
    const Step& wait = steps[k + (trigger ? 2 : 1)];
    QVERIFY(std::abs(wait.seconds - dwellS) < 1e-9);
}

/// The position (0.01 mm) and tool frame (0.01°) of a move step against a pose.
inline void checkPose(const Step& s, const Vec& position, const Rot& frame, std::size_t w) {
    const double dp = (s.position - position).norm();
    QVERIFY2(dp <= kMmTolerance,
             qPrintable(QString("move %1 (line %2) is %3 mm off").arg(w).arg(s.line).arg(dp)));
    const double da = angleBetween(s.rotation, frame);
    QVERIFY2(
        da <= kDegTolerance,
        qPrintable(QString("move %1 (line %2) is turned %3 deg off").arg(w).arg(s.line).arg(da)));
}

/// Which of a cell's moves a program writes as joints (KRL E6AXIS, RAPID MoveAbsJ).
using JointTargetRule = std::function<bool(const pluginapi::PostMove&)>;

/// Every move of a robot cell's program against the cell's moves: the motion (`ptp`, `lin`
/// and `axis`, a joint target's PTP, name it in the program's language; `axis` empty: `ptp`), a
/// joint target's axes to 1e-4° (`asJoints`), else the pose to 0.01 mm and 0.01°; with
/// `timed`, each PTP after the first its simulated time (RAPID \T, to 1 ms); after each
/// viewpoint the trigger and dwell.
inline void checkAgainstMoves(const std::vector<Step>& steps,
                              const std::vector<pluginapi::PostMove>& moves,
                              const JointTargetRule& asJoints, const QString& ptp,
                              const QString& lin, const QString& axis, double dwellS, bool trigger,
                              bool timed = false) {
    using Point = pluginapi::PostMove::Point;
    std::size_t w = 0;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const Step& s = steps[k];
        if (s.kind != Step::Kind::Move)
            continue;
        QVERIFY2(w < moves.size(), "more moves than the cell's");
        const pluginapi::PostMove& m = moves[w];
        const bool joints = asJoints(m);
        const bool isLin = m.motion == pluginapi::PostMove::Motion::Lin;
        const QString motion = joints && !isLin && !axis.isEmpty() ? axis : (isLin ? lin : ptp);
        QVERIFY2(s.motion == motion, qPrintable(QString("move %1 (line %2) is %3, not %4")
                                                    .arg(w)
                                                    .arg(s.line)
                                                    .arg(s.motion, motion)));
        QCOMPARE(s.jointsDeg.has_value(), joints);
        if (joints) {
            for (std::size_t i = 0; i < 6; ++i)
                QVERIFY2(std::abs((*s.jointsDeg)[i] - m.joints.jointsDeg[i]) <= 1e-4,
                         qPrintable(QString("move %1 (line %2): axis %3 is %4, not %5")
                                        .arg(w)
                                        .arg(s.line)
                                        .arg(i + 1)
                                        .arg((*s.jointsDeg)[i])
                                        .arg(m.joints.jointsDeg[i])));
        } else {
            checkPose(s, m.pose.translation, m.pose.rotation, w);
        }
        if (timed)
            QVERIFY2(std::abs(s.seconds - (isLin || w == 0 ? 0.0 : m.timeS)) < 5e-4,
                     qPrintable(QString("move %1 (line %2) takes %3 s, not %4 s")
                                    .arg(w)
                                    .arg(s.line)
                                    .arg(s.seconds)
                                    .arg(m.timeS)));
        if (m.point == Point::Viewpoint)
            checkHoldAfter(steps, k, dwellS, trigger, false);
        ++w;
    }
    QCOMPARE(w, moves.size());
}

/// Every move against the path's waypoints (position to 0.01 mm, orientation to 0.01°: the
/// whole tool frame when the program carries it, the optical axis otherwise), and after each
/// viewpoint: trigger (when on), dwell, trigger off, before the next move.
inline void checkAgainstPath(const std::vector<Step>& steps, const planning::TravelPath& path,
                             bool fullFrame, double dwellS, bool trigger, bool pulse = false) {
    std::size_t w = 0;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const Step& s = steps[k];
        if (s.kind != Step::Kind::Move)
            continue;
        QVERIFY2(w < path.waypoints.size(), "more moves than waypoints");
        const planning::Waypoint& wp = path.waypoints[w];
        if (fullFrame) {
            checkPose(s, wp.pose.position, expectedToolFrame(wp.pose.axis, wp.pose.right), w);
        } else {
            const double dp = (s.position - wp.pose.position).norm();
            QVERIFY2(
                dp <= kMmTolerance,
                qPrintable(QString("move %1 (line %2) is %3 mm off").arg(w).arg(s.line).arg(dp)));
            const double da = std::atan2(s.opticalAxis.cross(wp.pose.axis).norm(),
                                         s.opticalAxis.dot(wp.pose.axis)) *
                              180.0 / std::numbers::pi;
            QVERIFY2(da <= kDegTolerance, qPrintable(QString("move %1 (line %2) is turned %3 "
                                                             "deg off")
                                                         .arg(w)
                                                         .arg(s.line)
                                                         .arg(da)));
        }
        if (wp.kind == planning::WaypointKind::Viewpoint) {
            checkHoldAfter(steps, k, dwellS, trigger, pulse);
            // The pose at the trigger is the viewpoint of the plan.
            QVERIFY((s.position - path.order[wp.stop].pose.position).norm() <= kMmTolerance);
        }
        ++w;
    }
    QCOMPARE(w, path.waypoints.size());
    std::size_t triggers = 0;
    for (const Step& s : steps)
        triggers += s.kind == (pulse ? Step::Kind::Pulse : Step::Kind::TriggerOn);
    QCOMPARE(triggers, trigger ? path.order.size() : std::size_t{0});
}

} // namespace geocover::testing
