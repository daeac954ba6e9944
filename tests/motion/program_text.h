#pragma once

// Reading back the programs the post-processors write (KRL .src/.dat, RAPID .mod) for the tests
// that check them against `simulate`: numbers, frames, poses, the lines naming a target.
#include "planning/robot_frames.h"
#include "robot/robot_model.h"

#include <QByteArray>
#include <QJsonArray>
#include <QMap>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <cmath>
#include <utility>
#include <vector>

namespace geocover::testing::program {

/// Every number in `text`, in order.
inline std::vector<double> numbers(const QString& text) {
    static const QRegularExpression number(QStringLiteral("-?\\d+(\\.\\d+)?(E[+-]?\\d+)?"));
    std::vector<double> out;
    for (auto it = number.globalMatch(text); it.hasNext();)
        out.push_back(it.next().captured(0).toDouble());
    return out;
}

/// KRL "X …,Y …,Z …,A …,B …,C …" (the first six numbers).
inline planning::RigidTransform krlFrame(const std::vector<double>& v) {
    return planning::frameFromXyzAbc(geometry::Vec3(v[0], v[1], v[2]), {v[3], v[4], v[5]});
}

/// RAPID [[x,y,z],[q1,q2,q3,q4]] from numbers[at ...], quaternion scalar first.
inline planning::RigidTransform rapidPose(const std::vector<double>& v, std::size_t at) {
    planning::RigidTransform t;
    t.translation = geometry::Vec3(v[at], v[at + 1], v[at + 2]);
    t.rotation = Eigen::Quaterniond(v[at + 3], v[at + 4], v[at + 5], v[at + 6])
                     .normalized()
                     .toRotationMatrix();
    return t;
}

/// The line of `lines` starting (after blanks) with `prefix`.
inline QString lineStarting(const QStringList& lines, const QString& prefix) {
    for (const QString& l : lines)
        if (l.trimmed().startsWith(prefix))
            return l.trimmed();
    return {};
}

/// For each "viewpoint k of n" comment the name of the target moved to next, by k (1-based).
inline QMap<int, QString> viewpointTargets(const QStringList& lines,
                                           const QRegularExpression& move) {
    static const QRegularExpression comment(QStringLiteral("viewpoint (\\d+) of \\d+"));
    QMap<int, QString> out;
    int pending = 0;
    for (const QString& l : lines) {
        if (const auto c = comment.match(l); c.hasMatch()) {
            pending = c.captured(1).toInt();
        } else if (const auto m = move.match(l); m.hasMatch() && pending > 0) {
            out.insert(pending, m.captured(1));
            pending = 0;
        }
    }
    return out;
}

inline double largestJointDifferenceDeg(const robot::JointVector& q, const QJsonArray& deg) {
    double d = 0.0;
    for (std::size_t i = 0; i < robot::kJointCount; ++i)
        d = std::max(d, std::abs(q[i] * 180.0 / M_PI - deg[static_cast<int>(i)].toDouble()));
    return d;
}

/// "Robot cycle 37.42 s, 4 moves (simulated)" of a program header.
inline std::pair<double, int> headerCycle(const QByteArray& program) {
    static const QRegularExpression cycle(
        QStringLiteral("Robot cycle ([0-9.]+) s, (\\d+) moves \\(simulated\\)"));
    const auto m = cycle.match(QString::fromLatin1(program));
    return m.hasMatch() ? std::pair{m.captured(1).toDouble(), m.captured(2).toInt()}
                        : std::pair{-1.0, -1};
}

} // namespace geocover::testing::program
