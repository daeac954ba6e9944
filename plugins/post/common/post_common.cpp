#include "post_common.h"

#include "geometry/error.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <cmath>

namespace geocover::plugins::post {
namespace {

using Spec = pluginapi::ParameterSpec;

QString tr(const char* text) {
    return QCoreApplication::translate("PostSettings", text);
}

double valueOf(const pluginapi::ParameterValues& values, const char* key, double fallback) {
    return values.value(QString::fromLatin1(key), fallback).toDouble();
}

/// −1 means "as the travel path has it".
double orPath(const pluginapi::ParameterValues& values, const char* key, double fromPath) {
    const double v = valueOf(values, key, -1.0);
    return v < 0.0 ? fromPath : v;
}

XyzAbc frameFrom(const pluginapi::ParameterValues& values, const char* prefix) {
    const QString p = QString::fromLatin1(prefix);
    auto get = [&](const char* axis) {
        return values.value(p + QString::fromLatin1(axis), 0.0).toDouble();
    };
    XyzAbc f;
    f.origin = planning::Vec3(get("x"), get("y"), get("z"));
    f.angles = planning::EulerZyx{get("a"), get("b"), get("c")};
    return f;
}

void addFrame(pluginapi::ParameterSchema& schema, const char* prefix, const QString& what) {
    static const char* const axes[] = {"x", "y", "z", "a", "b", "c"};
    for (int k = 0; k < 6; ++k) {
        const QByteArray key = QByteArray(prefix) + axes[k];
        const bool angle = k >= 3;
        schema.push_back(number(key.constData(), 0.0, angle ? -360.0 : -1e6, angle ? 360.0 : 1e6,
                                angle ? "deg" : "mm",
                                what + (angle ? tr(": ZYX Euler angle ") : tr(": origin ")) +
                                    QString::fromLatin1(axes[k]).toUpper()));
    }
}

} // namespace

planning::RigidTransform XyzAbc::transform() const {
    return planning::frameFromXyzAbc(origin, angles);
}

pluginapi::ParameterSchema commonParameters() {
    pluginapi::ParameterSchema schema;
    addFrame(schema, "wobj_", tr("Work object (the panel's frame in the robot base)"));
    addFrame(schema, "tool_", tr("Tool (camera TCP in the flange frame)"));
    const QString fromPath = tr(" (-1: as in the travel path)");
    schema.push_back(number("speed_mm_s", -1.0, -1.0, 10000.0, "mm/s",
                            tr("Speed of links and lifts") + fromPath));
    schema.push_back(number("approach_speed_mm_s", -1.0, -1.0, 10000.0, "mm/s",
                            tr("Speed of approach and retract") + fromPath));
    schema.push_back(
        number("dwell_s", -1.0, -1.0, 3600.0, "s", tr("Time held at each viewpoint") + fromPath));
    schema.push_back(number("clearance_mm", -1.0, -1.0, 2000.0, "mm",
                            tr("Approach and retract distance along the optical axis") + fromPath));
    schema.push_back(whole("trigger_output", 1, 0, 4096,
                           tr("Digital output that triggers the camera (0: no trigger)")));
    schema.push_back(
        text("program_name", QString(), tr("Program name (empty: from the output file name)")));
    schema.push_back(whole("max_points", 0, 0, 1000000,
                           tr("Viewpoints per program; longer ones are split into numbered "
                              "sub-programs (0: never)")));
    return schema;
}

PostSettings readSettings(const pluginapi::ParameterValues& values,
                          const planning::TravelPath& path) {
    const planning::MoveSettings& m = path.settings;
    PostSettings s;
    s.workObject = frameFrom(values, "wobj_");
    s.tool = frameFrom(values, "tool_");
    s.travelSpeedMmS = orPath(values, "speed_mm_s", m.travelSpeedMmS);
    s.approachSpeedMmS = orPath(values, "approach_speed_mm_s", m.approachSpeedMmS);
    s.rotationSpeedDegS = m.rotationSpeedDegS;
    s.dwellS = orPath(values, "dwell_s", m.dwellS);
    for (const auto& [key, speed] : {std::pair{"speed_mm_s", s.travelSpeedMmS},
                                     std::pair{"approach_speed_mm_s", s.approachSpeedMmS}})
        if (!(speed > 0.0))
            throw InputError("parameter '" + std::string(key) + "' must be above 0 mm/s");
    s.triggerOutput = values.value(QStringLiteral("trigger_output")).toInt();
    s.programName = values.value(QStringLiteral("program_name")).toString().trimmed();
    s.maxViewpoints = values.value(QStringLiteral("max_points")).toInt();
    return s;
}

planning::TravelPath programPath(const pluginapi::ParameterValues& values,
                                 const planning::TravelPath& path) {
    const double clearance = valueOf(values, "clearance_mm", -1.0);
    return clearance < 0.0 ? path : planning::withClearance(path, clearance);
}

const std::vector<pluginapi::PostJointTarget>*
jointTargets(const pluginapi::PostRequest& request, const planning::TravelPath& programPath) {
    if (!request.joints || request.joints->size() != request.path.waypoints.size() ||
        programPath.waypoints.size() != request.path.waypoints.size())
        return nullptr;
    for (std::size_t k = 0; k < programPath.waypoints.size(); ++k)
        if ((programPath.waypoints[k].pose.position - request.path.waypoints[k].pose.position)
                .norm() > 1e-9)
            return nullptr; // re-cleared: the joints were solved for other points
    return request.joints;
}

const std::vector<pluginapi::PostMove>* cellMoves(const pluginapi::PostRequest& request,
                                                  const planning::TravelPath& programPath) {
    if (!request.moves || request.moves->empty() || !jointTargets(request, programPath))
        return nullptr;
    return request.moves;
}

MoveModules moveModules(const std::vector<pluginapi::PostMove>& moves, int maxViewpoints,
                        bool home) {
    using Point = pluginapi::PostMove::Point;
    MoveModules out;
    const std::size_t n = moves.size();
    const bool homeFirst = n > 0 && moves.front().point == Point::Home;
    const bool homeLast = n > 1 && moves.back().point == Point::Home;
    const std::size_t begin = homeFirst ? 1 : 0, end = homeLast ? n - 1 : n;
    int viewpoints = 0;
    for (std::size_t k = begin; k < end; ++k)
        viewpoints += moves[k].point == Point::Viewpoint ? 1 : 0;
    const bool split = maxViewpoints > 0 && viewpoints > maxViewpoints;
    if (home && homeFirst)
        out.main.push_back(0);
    if (!split)
        for (std::size_t k = begin; k < end; ++k)
            out.main.push_back(k);
    else {
        int inRange = 0;
        for (std::size_t k = begin; k < end; ++k) {
            const bool afterViewpoint = k > begin && moves[k - 1].point == Point::Viewpoint;
            if (out.subprograms.empty() || (afterViewpoint && inRange == maxViewpoints)) {
                out.subprograms.emplace_back();
                inRange = 0;
            }
            out.subprograms.back().push_back(k);
            inRange += moves[k].point == Point::Viewpoint ? 1 : 0;
        }
    }
    if (home && homeLast)
        out.main.push_back(n - 1);
    return out;
}

std::vector<int> passedOver(const planning::TravelPath& path,
                            const std::vector<pluginapi::PostMove>& moves) {
    std::vector<bool> reached(path.order.size(), false);
    for (const pluginapi::PostMove& m : moves)
        if (m.point == pluginapi::PostMove::Point::Viewpoint && m.stop >= 0 &&
            static_cast<std::size_t>(m.stop) < reached.size())
            reached[static_cast<std::size_t>(m.stop)] = true;
    std::vector<int> out;
    for (std::size_t k = 0; k < reached.size(); ++k)
        if (!reached[k])
            out.push_back(static_cast<int>(k));
    return out;
}

bool nearKukaBoundary(const std::array<double, 6>& deg) {
    for (const double d : deg)
        if (std::abs(d) < kConfigurationBoundaryDeg)
            return true;
    return false;
}

bool nearAbbBoundary(const std::array<double, 6>& deg) {
    for (const std::size_t i : {0u, 3u, 5u}) {
        const double off = deg[i] - 90.0 * std::round(deg[i] / 90.0);
        if (std::abs(off) < kConfigurationBoundaryDeg)
            return true;
    }
    return std::abs(deg[4]) < kConfigurationBoundaryDeg;
}

QString percentText(double percent) {
    return QString::number(std::round(percent * 100.0) / 100.0, 'g', 6);
}

QString fixed(double value, int decimals) {
    QString s = QString::number(value, 'f', decimals);
    bool allZero = true;
    for (QChar c : s)
        if (c.isDigit() && c != QLatin1Char('0'))
            allZero = false;
    if (allZero && s.startsWith(QLatin1Char('-')))
        s.remove(0, 1);
    return s;
}

QString asciiOnly(const QString& text, const QString& banned) {
    QString out;
    out.reserve(text.size());
    for (QChar c : text) {
        const bool printable = c.unicode() >= 0x20 && c.unicode() < 0x7f;
        out.append(printable && !banned.contains(c) ? c : QLatin1Char('_'));
    }
    return out;
}

QString viewpointLabel(const planning::TravelStop& stop, const QStringList& setNames) {
    const QString set = stop.set >= 0 && stop.set < setNames.size() && !setNames[stop.set].isEmpty()
                            ? setNames[stop.set]
                            : QStringLiteral("set %1").arg(stop.set + 1);
    return asciiOnly(
        QStringLiteral("%1 (i %2, j %3)").arg(set).arg(stop.index.i).arg(stop.index.j));
}

QString viewpointTitle(const planning::TravelPath& path, int stop, const QStringList& setNames) {
    return QStringLiteral("viewpoint %1 of %2: %3")
        .arg(stop + 1)
        .arg(path.order.size())
        .arg(viewpointLabel(path.order[static_cast<std::size_t>(stop)], setNames));
}

QString fileStem(const QString& fileName) {
    return QFileInfo(fileName).completeBaseName();
}

QString fileSuffix(const QString& fileName) {
    return QFileInfo(fileName).suffix().toLower();
}

QString subprogramName(const QString& stem, int number, int count, int maxLength) {
    const int digits = std::max(2, static_cast<int>(QString::number(count).size()));
    const QString tail = QStringLiteral("_%1").arg(number, digits, 10, QLatin1Char('0'));
    return stem.left(std::max(1, maxLength - static_cast<int>(tail.size()))) + tail;
}

std::vector<std::pair<std::size_t, std::size_t>> programRanges(const planning::TravelPath& path,
                                                               const PostSettings& settings) {
    return planning::splitWaypoints(path, static_cast<std::size_t>(settings.maxViewpoints));
}

QString pathSummary(const planning::TravelPath& path) {
    return QStringLiteral("%1 viewpoints, %2 moves, %3 mm, cycle %4 s")
        .arg(path.order.size())
        .arg(path.moves)
        .arg(fixed(path.lengthMm, 1))
        .arg(fixed(path.cycleTimeS, 1));
}

QString cycleSummary(const pluginapi::PostCycleTime* cycle) {
    if (!cycle)
        return {};
    return QStringLiteral("Robot cycle %1 s, %2 moves (simulated)")
        .arg(fixed(cycle->totalS, 2))
        .arg(cycle->moves);
}

} // namespace geocover::plugins::post
