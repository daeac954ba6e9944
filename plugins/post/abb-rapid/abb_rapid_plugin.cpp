#include "abb_rapid_plugin.h"

#include "geometry/error.h"
#include "post_common.h"

#include <QRegularExpression>

namespace geocover::plugins {
namespace {

using planning::TravelPath;
using planning::Waypoint;
using planning::WaypointKind;
using post::PostSettings;

constexpr int kMaxName = 32; // RAPID identifiers
constexpr int kCommentWidth = 72;
const QString kIndent = QStringLiteral("    ");

bool isRapidName(const QString& name) {
    static const QRegularExpression pattern(QStringLiteral("^[A-Za-z][A-Za-z0-9_]*$"));
    return name.size() <= kMaxName && pattern.match(name).hasMatch();
}

/// A RAPID name made from a file name: invalid characters become '_', a leading non-letter
/// gets a prefix, and it is cut to the limit.
QString rapidNameFrom(const QString& stem) {
    QString name;
    for (QChar c : stem)
        name.append((c.isLetterOrNumber() && c.unicode() < 0x80) || c == QLatin1Char('_')
                        ? c
                        : QLatin1Char('_'));
    if (name.isEmpty() || !name.front().isLetter())
        name.prepend(QLatin1Char('m'));
    return name.left(kMaxName);
}

QString comment(const QString& text, int depth = 1) {
    return kIndent.repeated(depth) + QStringLiteral("! ") +
           post::asciiOnly(text).left(kCommentWidth);
}

QString pos(const planning::Vec3& p) {
    return QStringLiteral("[%1,%2,%3]")
        .arg(post::fixed(p.x(), 3), post::fixed(p.y(), 3), post::fixed(p.z(), 3));
}

QString orient(const planning::Mat3& r) {
    const planning::Quaternion q = planning::quaternionFromRotation(r);
    return QStringLiteral("[%1,%2,%3,%4]")
        .arg(post::fixed(q.w, 8), post::fixed(q.x, 8), post::fixed(q.y, 8), post::fixed(q.z, 8));
}

QString pose(const post::XyzAbc& f) {
    return QStringLiteral("[%1,%2]").arg(pos(f.origin),
                                         orient(planning::rotationFromEulerZyx(f.angles)));
}

struct RapidOptions {
    QString zone = QStringLiteral("z10");
    QString signal;
    bool pulse = false;
    double pulseS = 0.2;
    double toolMassKg = 1.0;
    /// The cell's joints, when the program is made for a robot whose solutions were chosen.
    const std::vector<pluginapi::PostJointTarget>* joints = nullptr;
    /// The robot cell's simulated cycle time, for the header; null: unknown.
    const pluginapi::PostCycleTime* cycle = nullptr;
    /// The cell's simulated moves: written instead of the path's waypoints when given.
    const std::vector<pluginapi::PostMove>* moves = nullptr;
};

QString confdataText(const std::array<int, 4>& c) {
    return QStringLiteral("[%1,%2,%3,%4]").arg(c[0]).arg(c[1]).arg(c[2]).arg(c[3]);
}

QString jointsText(const std::array<double, 6>& deg) {
    QStringList parts;
    for (const double d : deg)
        parts << post::fixed(d, 4);
    return QLatin1Char('[') + parts.join(QLatin1Char(',')) + QLatin1Char(']');
}

class ModuleWriter {
public:
    ModuleWriter(const TravelPath& path, const PostSettings& s, const RapidOptions& o,
                 const QStringList& setNames)
        : m_path(path)
        , m_s(s)
        , m_o(o)
        , m_setNames(setNames) {}

    QByteArray module(const QString& name, const QString& proc, std::size_t begin, std::size_t end,
                      const QStringList& calls) const {
        QStringList out = moduleHead(name);
        data(out, begin, end);
        out << kIndent + QStringLiteral("PROC %1()").arg(proc);
        const QString body = kIndent + kIndent;
        out << body + QStringLiteral("ConfJ \\Off;") << body + QStringLiteral("ConfL \\Off;");
        if (m_s.triggerOutput > 0 && !m_o.pulse)
            out << body + QStringLiteral("SetDO %1, 0;").arg(m_o.signal);
        for (const QString& call : calls)
            out << body + call + QLatin1Char(';');
        moves(out, begin, end);
        out << kIndent + QStringLiteral("ENDPROC") << QStringLiteral("ENDMODULE");
        return (out.join(QLatin1Char('\n')) + QLatin1Char('\n')).toLatin1();
    }

    /// A module of the cell's simulated moves `indices` (into m_o.moves), the procedures `calls`
    /// after the start home: MoveJ and MoveL as the simulation ran them, robtargets with the
    /// chosen confdata (ConfJ and ConfL on, so the controller keeps to it), home a MoveAbsJ.
    QByteArray cellModule(const QString& name, const QString& proc,
                          const std::vector<std::size_t>& indices, const QStringList& calls) const {
        using Point = pluginapi::PostMove::Point;
        const std::vector<pluginapi::PostMove>& moves = *m_o.moves;
        QStringList out = moduleHead(name);
        if (proc == QLatin1String("main"))
            for (const int stop : post::passedOver(m_path, moves))
                out << comment(QStringLiteral("viewpoint %1 of %2 passed over: no usable "
                                              "solution (%3)")
                                   .arg(stop + 1)
                                   .arg(m_path.order.size())
                                   .arg(post::viewpointLabel(m_path.order[stop], m_setNames)));
        frames(out);
        QStringList body;
        const QString in = kIndent + kIndent;
        bool called = calls.isEmpty();
        const auto writeCalls = [&] {
            for (const QString& call : calls)
                body << in + call + QLatin1Char(';');
            called = true;
        };
        int number = 0;
        for (const std::size_t k : indices) {
            if (!called && k != 0)
                writeCalls();
            const pluginapi::PostMove& move = moves[k];
            const QString target = QString::number(++number);
            const bool lin = move.motion == pluginapi::PostMove::Motion::Lin;
            // Joints for home and for a PTP target at a quadrant boundary (a LIN keeps the
            // configuration it starts in).
            const bool absJ =
                move.point == Point::Home || (!lin && post::nearAbbBoundary(move.joints.jointsDeg));
            if (absJ)
                out << kIndent + QStringLiteral("LOCAL CONST jointtarget j%1 := [%2,"
                                                "[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];")
                                     .arg(target, jointsText(move.joints.jointsDeg));
            else
                out << kIndent + QStringLiteral("LOCAL CONST robtarget p%1 := [%2,%3,%4,"
                                                "[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];")
                                     .arg(target, pos(move.pose.translation),
                                          orient(move.pose.rotation),
                                          confdataText(move.joints.abbConfdata));
            const bool stop = move.point == Point::Viewpoint ||
                              move.point == Point::ApproachStart || move.point == Point::Home;
            if (move.point == Point::Viewpoint)
                body << comment(post::viewpointTitle(m_path, move.stop, m_setNames), 2);
            else if (move.point == Point::Via)
                body << comment(QStringLiteral("via point %1 mm over the panel")
                                    .arg(post::fixed(move.viaLiftMm.value_or(0.0), 0)),
                                2);
            else if (move.point == Point::Home)
                body << comment(QStringLiteral("home"), 2);
            // A PTP in the time the simulation gave it (\T), so the header's cycle time is the
            // program's; the first move home, from wherever the robot is, at vTravel.
            QString speed = lin ? QStringLiteral("vApproach") : QStringLiteral("vTravel");
            if (!lin && move.timeS > 0.0)
                speed += QStringLiteral(" \\T:=") + post::fixed(move.timeS, 3);
            body << in + QStringLiteral("%1 %2%3, %4, %5, tCamera \\WObj:=wPanel;")
                             .arg(absJ ? QStringLiteral("MoveAbsJ")
                                       : (lin ? QStringLiteral("MoveL") : QStringLiteral("MoveJ")),
                                  absJ ? QStringLiteral("j") : QStringLiteral("p"), target, speed,
                                  stop ? QStringLiteral("fine") : m_o.zone);
            if (move.point == Point::Viewpoint) {
                QStringList held;
                dwell(held);
                body << held;
            }
        }
        if (!called)
            writeCalls();
        out << kIndent + QStringLiteral("PROC %1()").arg(proc);
        out << in + QStringLiteral("ConfJ \\On;") << in + QStringLiteral("ConfL \\On;");
        if (m_s.triggerOutput > 0 && !m_o.pulse)
            out << in + QStringLiteral("SetDO %1, 0;").arg(m_o.signal);
        out << body;
        out << kIndent + QStringLiteral("ENDPROC") << QStringLiteral("ENDMODULE");
        return (out.join(QLatin1Char('\n')) + QLatin1Char('\n')).toLatin1();
    }

private:
    /// The module's opening, the same for a waypoint and a simulated-move module: MODULE, the
    /// path's summary, the cycle time when known and how poses are given.
    QStringList moduleHead(const QString& name) const {
        QStringList out{QStringLiteral("MODULE %1").arg(name)};
        out << comment(QStringLiteral("GeoCover inspection: ") + post::pathSummary(m_path));
        if (m_o.cycle)
            out << comment(post::cycleSummary(m_o.cycle));
        out << comment(QStringLiteral("Poses in wPanel; orientations as quaternions q1..q4, "
                                      "scalar first"));
        return out;
    }

    /// The tool, the work object and the speeds.
    void frames(QStringList& out) const {
        const post::XyzAbc& t = m_s.tool;
        const QString ori =
            post::fixed(m_s.rotationSpeedDegS > 0.0 ? m_s.rotationSpeedDegS : 500.0, 1);
        out << kIndent + QStringLiteral("LOCAL PERS tooldata tCamera := [TRUE,%1,[%2,%3,"
                                        "[1,0,0,0],0,0,0]];")
                             .arg(pose(t), post::fixed(m_o.toolMassKg, 3), pos(t.origin / 2.0))
            << kIndent + QStringLiteral("LOCAL PERS wobjdata wPanel := [FALSE,TRUE,\"\",%1,"
                                        "[[0,0,0],[1,0,0,0]]];")
                             .arg(pose(m_s.workObject))
            << kIndent + QStringLiteral("LOCAL CONST speeddata vTravel := [%1,%2,5000,1000];")
                             .arg(post::fixed(m_s.travelSpeedMmS, 1), ori)
            << kIndent + QStringLiteral("LOCAL CONST speeddata vApproach := [%1,%2,5000,1000];")
                             .arg(post::fixed(m_s.approachSpeedMmS, 1), ori);
    }

    void data(QStringList& out, std::size_t begin, std::size_t end) const {
        frames(out);
        for (std::size_t k = begin; k < end; ++k) {
            const Waypoint& w = m_path.waypoints[k];
            out << kIndent + QStringLiteral("LOCAL CONST robtarget p%1 := [%2,%3,%4,"
                                            "[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];")
                                 .arg(k - begin + 1)
                                 .arg(pos(w.pose.position), orient(planning::toolRotation(w.pose)),
                                      confdata(k));
        }
    }

    /// [cf1,cf4,cf6,cfx] of the chosen solution, so the controller takes it; [0,0,0,0] without.
    QString confdata(std::size_t k) const {
        if (!m_o.joints || k >= m_o.joints->size() || !(*m_o.joints)[k].valid)
            return QStringLiteral("[0,0,0,0]");
        return confdataText((*m_o.joints)[k].abbConfdata);
    }

    void moves(QStringList& out, std::size_t begin, std::size_t end) const {
        const QString body = kIndent + kIndent;
        for (std::size_t k = begin; k < end; ++k) {
            const Waypoint& w = m_path.waypoints[k];
            const WaypointKind before = k > 0 ? m_path.waypoints[k - 1].kind : WaypointKind::Lift;
            const bool axial =
                (before == WaypointKind::Approach && w.kind == WaypointKind::Viewpoint) ||
                (before == WaypointKind::Viewpoint && w.kind == WaypointKind::Retract);
            const bool stop = w.kind == WaypointKind::Viewpoint || w.kind == WaypointKind::Approach;
            if (w.kind == WaypointKind::Viewpoint)
                out << comment(post::viewpointTitle(m_path, w.stop, m_setNames), 2);
            out << body + QStringLiteral("%1 p%2, %3, %4, tCamera \\WObj:=wPanel;")
                              .arg(k == 0 ? QStringLiteral("MoveJ") : QStringLiteral("MoveL"))
                              .arg(k - begin + 1)
                              .arg(axial ? QStringLiteral("vApproach") : QStringLiteral("vTravel"),
                                   stop ? QStringLiteral("fine") : m_o.zone);
            if (w.kind == WaypointKind::Viewpoint)
                dwell(out);
        }
    }

    void dwell(QStringList& out) const {
        const QString body = kIndent + kIndent;
        if (m_s.triggerOutput > 0 && m_o.pulse)
            out << body + QStringLiteral("PulseDO \\PLength:=%1, %2;")
                              .arg(post::fixed(m_o.pulseS, 3), m_o.signal);
        else if (m_s.triggerOutput > 0)
            out << body + QStringLiteral("SetDO %1, 1;").arg(m_o.signal);
        out << body + QStringLiteral("WaitTime \\InPos, %1;").arg(post::fixed(m_s.dwellS, 3));
        if (m_s.triggerOutput > 0 && !m_o.pulse)
            out << body + QStringLiteral("SetDO %1, 0;").arg(m_o.signal);
    }

    const TravelPath& m_path;
    const PostSettings& m_s;
    const RapidOptions& m_o;
    const QStringList& m_setNames;
};

// `values` are validated by the host (every key present): the defaults live in parameters() only.
RapidOptions readOptions(const pluginapi::ParameterValues& values, const PostSettings& s) {
    RapidOptions o;
    o.zone = values.value(QStringLiteral("zone")).toString();
    o.pulse = values.value(QStringLiteral("trigger_mode")).toString() == QLatin1String("pulse");
    o.pulseS = values.value(QStringLiteral("pulse_s")).toDouble();
    o.toolMassKg = values.value(QStringLiteral("tool_mass_kg")).toDouble();
    o.signal = values.value(QStringLiteral("trigger_signal")).toString().trimmed();
    if (o.signal.isEmpty())
        o.signal = QStringLiteral("doTrigger%1").arg(s.triggerOutput);
    if (!isRapidName(o.signal))
        throw InputError(("parameter 'trigger_signal' = '" + o.signal +
                          "' for abb-rapid is not a "
                          "RAPID name (a letter, then letters, digits or '_', at most 32)")
                             .toStdString());
    return o;
}

QString moduleName(const pluginapi::PostRequest& request, const PostSettings& s) {
    if (s.programName.isEmpty())
        return rapidNameFrom(post::fileStem(request.fileName));
    if (!isRapidName(s.programName))
        throw InputError(("parameter 'program_name' = '" + s.programName +
                          "' for abb-rapid is "
                          "not a RAPID name (a letter, then letters, digits or '_', at most 32)")
                             .toStdString());
    return s.programName;
}

} // namespace

pluginapi::ParameterSchema AbbRapidPlugin::parameters() const {
    pluginapi::ParameterSchema schema = post::commonParameters();
    schema.push_back(
        post::choice("zone",
                     {QStringLiteral("z10"), QStringLiteral("fine"), QStringLiteral("z1"),
                      QStringLiteral("z5"), QStringLiteral("z20"), QStringLiteral("z50")},
                     tr("Zone of retract and link points (viewpoints and approach "
                        "points are always fine)")));
    schema.push_back(post::choice("trigger_mode", {QStringLiteral("hold"), QStringLiteral("pulse")},
                                  tr("Trigger held for the dwell (SetDO) or pulsed (PulseDO)")));
    schema.push_back(post::number("pulse_s", 0.2, 0.001, 2000.0, "s",
                                  tr("Trigger pulse length (trigger_mode = pulse)")));
    schema.push_back(post::text("trigger_signal", QString(),
                                tr("Trigger signal name (empty: doTrigger<trigger_output>)")));
    schema.push_back(post::number("tool_mass_kg", 1.0, 0.001, 1000.0, "kg",
                                  tr("Camera mass for the tool load")));
    return schema;
}

std::vector<pluginapi::PostFile>
AbbRapidPlugin::generate(const pluginapi::PostRequest& request,
                         const pluginapi::ParameterValues& values) const {
    const TravelPath path = post::programPath(values, request.path);
    const PostSettings settings = post::readSettings(values, path);
    RapidOptions options = readOptions(values, settings);
    options.joints = post::jointTargets(request, path);
    options.cycle = request.cycleTime;
    options.moves = post::cellMoves(request, path);
    const QString name = moduleName(request, settings);
    const QString suffix = post::fileSuffix(request.fileName);
    const QString ext = suffix.isEmpty() ? QStringLiteral("mod") : suffix;
    const QString stem = post::fileStem(request.fileName);

    const ModuleWriter writer(path, settings, options, request.setNames);
    std::vector<pluginapi::PostFile> files;
    if (options.moves) {
        const post::MoveModules parts =
            post::moveModules(*options.moves, settings.maxViewpoints, true);
        const int count = static_cast<int>(parts.subprograms.size());
        QStringList modules, procs;
        for (int r = 0; r < count; ++r) {
            modules << post::subprogramName(name, r + 1, count, kMaxName - 4);
            procs << QStringLiteral("run_") + modules.back();
        }
        files.push_back({stem + QLatin1Char('.') + ext,
                         writer.cellModule(name, QStringLiteral("main"), parts.main, procs)});
        for (int r = 0; r < count; ++r)
            files.push_back(
                {post::subprogramName(stem, r + 1, count, 255) + QLatin1Char('.') + ext,
                 writer.cellModule(modules[r], procs[r],
                                   parts.subprograms[static_cast<std::size_t>(r)], {})});
        return files;
    }
    const auto ranges = post::programRanges(path, settings);
    if (ranges.size() == 1) {
        files.push_back(
            {stem + QLatin1Char('.') + ext,
             writer.module(name, QStringLiteral("main"), ranges[0].first, ranges[0].second, {})});
        return files;
    }
    const int count = static_cast<int>(ranges.size());
    QStringList modules, procs;
    for (int r = 0; r < count; ++r) {
        modules << post::subprogramName(name, r + 1, count, kMaxName - 4);
        procs << QStringLiteral("run_") + modules.back();
    }
    files.push_back(
        {stem + QLatin1Char('.') + ext, writer.module(name, QStringLiteral("main"), 0, 0, procs)});
    for (int r = 0; r < count; ++r)
        files.push_back(
            {post::subprogramName(stem, r + 1, count, 255) + QLatin1Char('.') + ext,
             writer.module(modules[r], procs[r], ranges[r].first, ranges[r].second, {})});
    return files;
}

} // namespace geocover::plugins
