#include "kuka_krl_plugin.h"

#include "geometry/error.h"
#include "post_common.h"

#include <QRegularExpression>

namespace geocover::plugins {
namespace {

using planning::TravelPath;
using planning::Waypoint;
using planning::WaypointKind;
using post::PostSettings;

constexpr int kMaxName = 24;      // KRL identifiers and module names
constexpr int kCommentWidth = 72; // keeps every line far below the editor's line limit

const char* const kKeywords[] = {
    "AND",    "ANIN",     "ANOUT",     "AXIS",    "BOOL",      "BRAKE",    "CASE",   "CHAR",
    "CIRC",   "CONST",    "CONTINUE",  "DECL",    "DEF",       "DEFAULT",  "DEFDAT", "DEFFCT",
    "DELAY",  "DISTANCE", "DO",        "E6AXIS",  "E6POS",     "ELSE",     "END",    "ENDDAT",
    "ENDFCT", "ENDFOR",   "ENDIF",     "ENDLOOP", "ENDSWITCH", "ENDWHILE", "ENUM",   "EXIT",
    "EXOR",   "FOR",      "FRAME",     "GLOBAL",  "GOTO",      "HALT",     "IF",     "IMPORT",
    "IN",     "INT",      "INTERRUPT", "IS",      "LIN",       "LOOP",     "NOT",    "OFF",
    "ON",     "OR",       "POS",       "PRIO",    "PTP",       "PUBLIC",   "PULSE",  "REAL",
    "REPEAT", "RESUME",   "RETURN",    "SEC",     "SIGNAL",    "STRUC",    "SWITCH", "THEN",
    "TO",     "TRIGGER",  "UNTIL",     "WAIT",    "WHEN",      "WHILE"};

QString whyNotKrlName(const QString& name) {
    static const QRegularExpression pattern(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
    if (name.isEmpty())
        return QStringLiteral("it is empty");
    if (name.size() > kMaxName)
        return QStringLiteral("it has %1 characters, KRL allows %2").arg(name.size()).arg(kMaxName);
    if (!pattern.match(name).hasMatch())
        return QStringLiteral("KRL names are letters, digits and '_', not starting with a digit");
    for (const char* keyword : kKeywords)
        if (name.compare(QLatin1String(keyword), Qt::CaseInsensitive) == 0)
            return QStringLiteral("it is a KRL keyword");
    return {};
}

QString comment(const QString& text) {
    return QStringLiteral("; ") + post::asciiOnly(text).left(kCommentWidth);
}

/// A long comment over as many lines as it needs, broken after a comma (a number keeps its
/// unit: a summary cut at the width read "cycle 563.3" without " s"); a part longer than the
/// width alone is still cut.
QStringList commentLines(const QString& text) {
    QStringList lines;
    QString line;
    const QStringList parts = post::asciiOnly(text).split(QStringLiteral(", "));
    for (qsizetype k = 0; k < parts.size(); ++k) {
        const QString part = parts[k] + (k + 1 < parts.size() ? QStringLiteral(",") : QString());
        if (!line.isEmpty() && line.size() + 1 + part.size() > kCommentWidth) {
            lines << comment(line);
            line.clear();
        }
        line += (line.isEmpty() ? QString() : QStringLiteral(" ")) + part;
    }
    lines << comment(line);
    return lines;
}

QString frameText(const planning::Vec3& p, const planning::EulerZyx& e) {
    return QStringLiteral("X %1,Y %2,Z %3,A %4,B %5,C %6")
        .arg(post::fixed(p.x(), 3), post::fixed(p.y(), 3), post::fixed(p.z(), 3),
             post::fixed(e.a, 4), post::fixed(e.b, 4), post::fixed(e.c, 4));
}

QString velocity(double mmPerS) {
    return QStringLiteral("$VEL.CP=") + post::fixed(mmPerS / 1000.0, 4);
}

struct KrlOptions {
    bool home = true;
    /// BAS #VEL_PTP; with the cell's moves the simulated speed (host::cellFrameValues).
    double ptpVelocityPercent = 20;
    /// With the cell's joints: E6AXIS joint targets instead of E6POS with S and T.
    bool axisTargets = false;
    const std::vector<pluginapi::PostJointTarget>* joints = nullptr;
    /// The robot cell's simulated cycle time, for the header; null: unknown.
    const pluginapi::PostCycleTime* cycle = nullptr;
    /// The cell's simulated moves: written instead of the path's waypoints when given.
    const std::vector<pluginapi::PostMove>* moves = nullptr;
};

/// "A1 …,A2 …,…,A6 …" (degrees).
QString axisText(const std::array<double, 6>& deg) {
    QStringList parts;
    for (std::size_t i = 0; i < deg.size(); ++i)
        parts << QStringLiteral("A%1 %2").arg(i + 1).arg(post::fixed(deg[i], 4));
    return parts.join(QLatin1Char(','));
}

/// One KRL module (a .src with its .dat) and what goes into both.
struct Module {
    QString name;
    QStringList src;
    QStringList dat;
};

class ProgramWriter {
public:
    ProgramWriter(const TravelPath& path, const PostSettings& s, const KrlOptions& o,
                  const QStringList& setNames)
        : m_path(path)
        , m_s(s)
        , m_o(o)
        , m_setNames(setNames) {}

    Module module(const QString& name, bool isMain, std::size_t begin, std::size_t end,
                  const QStringList& calls) const {
        Module m = moduleHead(name, isMain);
        if (isMain && m_o.home)
            m.src << QStringLiteral("PTP XHOME");
        for (const QString& call : calls)
            m.src << QStringLiteral("%1( )").arg(call);
        moves(m, begin, end);
        if (isMain && m_o.home)
            m.src << QStringLiteral("PTP XHOME");
        m.src << QStringLiteral("END");

        datHeader(m);
        for (std::size_t k = begin; k < end; ++k) {
            const Waypoint& w = m_path.waypoints[k];
            const planning::EulerZyx e =
                planning::eulerZyxFromRotation(planning::toolRotation(w.pose));
            const pluginapi::PostJointTarget* joint = jointTarget(k);
            if (joint && m_o.axisTargets)
                m.dat << QStringLiteral("DECL E6AXIS XP%1={%2}")
                             .arg(k - begin + 1)
                             .arg(axisText(joint->jointsDeg));
            else if (joint) // S and T make the controller take the chosen solution
                m.dat << QStringLiteral("DECL E6POS XP%1={%2,S %3,T %4}")
                             .arg(k - begin + 1)
                             .arg(frameText(w.pose.position, e))
                             .arg(joint->kukaStatus)
                             .arg(joint->kukaTurn);
            else
                m.dat << QStringLiteral("DECL E6POS XP%1={%2}")
                             .arg(k - begin + 1)
                             .arg(frameText(w.pose.position, e));
        }
        m.dat << QStringLiteral("ENDDAT");
        return m;
    }

    /// A module of the cell's simulated moves `indices` (into m_o.moves), the sub-programs
    /// `calls` after the start home: PTP and LIN as the simulation ran them, each target with
    /// its joints (E6POS with S and T, or E6AXIS; home always E6AXIS).
    Module cellModule(const QString& name, bool isMain, const std::vector<std::size_t>& indices,
                      const QStringList& calls) const {
        using Point = pluginapi::PostMove::Point;
        const std::vector<pluginapi::PostMove>& moves = *m_o.moves;
        Module m = moduleHead(name, isMain);
        if (isMain)
            for (const int stop : post::passedOver(m_path, moves))
                m.src << comment(QStringLiteral("viewpoint %1 of %2 passed over: no usable "
                                                "solution (%3)")
                                     .arg(stop + 1)
                                     .arg(m_path.order.size())
                                     .arg(post::viewpointLabel(m_path.order[stop], m_setNames)));
        datHeader(m);
        bool called = calls.isEmpty();
        const auto writeCalls = [&] {
            for (const QString& call : calls)
                m.src << QStringLiteral("%1( )").arg(call);
            called = true;
        };
        double speed = m_s.travelSpeedMmS;
        int number = 0;
        for (const std::size_t k : indices) {
            if (!called && k != 0)
                writeCalls();
            const pluginapi::PostMove& move = moves[k];
            const QString target = QStringLiteral("XP%1").arg(++number);
            const bool lin = move.motion == pluginapi::PostMove::Motion::Lin;
            // Joints for home, on request, and for a PTP target at a sign boundary (a LIN keeps
            // the configuration it starts in).
            if (move.point == Point::Home || m_o.axisTargets ||
                (!lin && post::nearKukaBoundary(move.joints.jointsDeg))) {
                m.dat << QStringLiteral("DECL E6AXIS %1={%2}")
                             .arg(target, axisText(move.joints.jointsDeg));
            } else {
                const planning::EulerZyx e = planning::eulerZyxFromRotation(move.pose.rotation);
                m.dat << QStringLiteral("DECL E6POS %1={%2,S %3,T %4}")
                             .arg(target, frameText(move.pose.translation, e))
                             .arg(move.joints.kukaStatus)
                             .arg(move.joints.kukaTurn);
            }
            if (lin && speed != m_s.approachSpeedMmS) {
                m.src << velocity(m_s.approachSpeedMmS);
                speed = m_s.approachSpeedMmS;
            }
            if (move.point == Point::Viewpoint)
                m.src << comment(post::viewpointTitle(m_path, move.stop, m_setNames));
            else if (move.point == Point::Via)
                m.src << comment(QStringLiteral("via point %1 mm over the panel")
                                     .arg(post::fixed(move.viaLiftMm.value_or(0.0), 0)));
            else if (move.point == Point::Home)
                m.src << comment(QStringLiteral("home"));
            m.src << QStringLiteral("%1 %2").arg(
                lin ? QStringLiteral("LIN") : QStringLiteral("PTP"), target);
            if (move.point == Point::Viewpoint)
                dwell(m.src);
        }
        if (!called)
            writeCalls();
        m.src << QStringLiteral("END");
        m.dat << QStringLiteral("ENDDAT");
        return m;
    }

private:
    /// The .src's opening, the same for a waypoint and a simulated-move module: access, DEF,
    /// the main program's init fold, then the frames, speeds and trigger reset.
    Module moduleHead(const QString& name, bool isMain) const {
        Module m;
        m.name = name;
        m.src << QStringLiteral("&ACCESS RVP") << QStringLiteral("&REL 1")
              << QStringLiteral("DEF %1( )").arg(name);
        if (isMain)
            initFold(m.src);
        setup(m.src);
        return m;
    }

    /// The .dat's opening: access, DEFDAT and the frames.
    void datHeader(Module& m) const {
        m.dat << QStringLiteral("&ACCESS RVP") << QStringLiteral("&REL 1")
              << QStringLiteral("DEFDAT %1").arg(m.name)
              << comment(QStringLiteral("GeoCover poses: X Y Z mm in $BASE, A B C ZYX Euler deg"))
              << QStringLiteral("DECL FRAME WOBJ={%1}")
                     .arg(frameText(m_s.workObject.origin, m_s.workObject.angles))
              << QStringLiteral("DECL FRAME TCP={%1}")
                     .arg(frameText(m_s.tool.origin, m_s.tool.angles));
    }

    const pluginapi::PostJointTarget* jointTarget(std::size_t k) const {
        if (!m_o.joints || k >= m_o.joints->size() || !(*m_o.joints)[k].valid)
            return nullptr;
        return &(*m_o.joints)[k];
    }

    static void initFold(QStringList& src) {
        src << QStringLiteral(";FOLD INI") << QStringLiteral(";FOLD BASISTECH INI")
            << QStringLiteral("GLOBAL INTERRUPT DECL 3 WHEN $STOPMESS==TRUE DO IR_STOPM ( )")
            << QStringLiteral("INTERRUPT ON 3") << QStringLiteral("BAS (#INITMOV,0 )")
            << QStringLiteral(";ENDFOLD (BASISTECH INI)") << QStringLiteral(";ENDFOLD (INI)");
    }

    void setup(QStringList& src) const {
        src << commentLines(QStringLiteral("GeoCover inspection: ") + post::pathSummary(m_path));
        if (m_o.cycle)
            src << comment(post::cycleSummary(m_o.cycle));
        src << QStringLiteral("$BASE=WOBJ") << QStringLiteral("$TOOL=TCP")
            << QStringLiteral("BAS (#VEL_PTP,%1 )").arg(post::percentText(m_o.ptpVelocityPercent));
        // The simulated moves: the acceleration the simulation assumed at that speed (the
        // speed's share squared: the same profile, slower; docs/motion.md).
        if (m_o.moves)
            src << QStringLiteral("BAS (#ACC_PTP,%1 )")
                       .arg(post::percentText(m_o.ptpVelocityPercent * m_o.ptpVelocityPercent /
                                              100.0));
        src << velocity(m_s.travelSpeedMmS);
        if (m_s.rotationSpeedDegS > 0.0)
            src << QStringLiteral("$VEL.ORI1=") + post::fixed(m_s.rotationSpeedDegS, 1)
                << QStringLiteral("$VEL.ORI2=") + post::fixed(m_s.rotationSpeedDegS, 1);
        if (m_s.triggerOutput > 0)
            src << QStringLiteral("$OUT[%1]=FALSE").arg(m_s.triggerOutput);
    }

    void moves(Module& m, std::size_t begin, std::size_t end) const {
        double speed = m_s.travelSpeedMmS;
        for (std::size_t k = begin; k < end; ++k) {
            const Waypoint& w = m_path.waypoints[k];
            const WaypointKind before = k > 0 ? m_path.waypoints[k - 1].kind : WaypointKind::Lift;
            const bool axial =
                (before == WaypointKind::Approach && w.kind == WaypointKind::Viewpoint) ||
                (before == WaypointKind::Viewpoint && w.kind == WaypointKind::Retract);
            const double wanted = axial ? m_s.approachSpeedMmS : m_s.travelSpeedMmS;
            if (wanted != speed) {
                m.src << velocity(wanted);
                speed = wanted;
            }
            if (w.kind == WaypointKind::Viewpoint)
                m.src << comment(post::viewpointTitle(m_path, w.stop, m_setNames));
            else if (w.kind == WaypointKind::Lift && before != WaypointKind::Lift)
                m.src << comment(QStringLiteral("link over the safe plane"));
            // The very first motion of the program must be a PTP (block coincidence).
            m.src << QStringLiteral("%1 XP%2")
                         .arg(k == 0 ? QStringLiteral("PTP") : QStringLiteral("LIN"))
                         .arg(k - begin + 1);
            if (w.kind == WaypointKind::Viewpoint)
                dwell(m.src);
        }
    }

    void dwell(QStringList& src) const {
        if (m_s.triggerOutput > 0)
            src << QStringLiteral("$OUT[%1]=TRUE").arg(m_s.triggerOutput);
        src << QStringLiteral("WAIT SEC %1").arg(post::fixed(m_s.dwellS, 3));
        if (m_s.triggerOutput > 0)
            src << QStringLiteral("$OUT[%1]=FALSE").arg(m_s.triggerOutput);
    }

    const TravelPath& m_path;
    const PostSettings& m_s;
    const KrlOptions& m_o;
    const QStringList& m_setNames;
};

QByteArray joined(const QStringList& lines) {
    return (lines.join(QStringLiteral("\r\n")) + QStringLiteral("\r\n")).toLatin1();
}

void addModule(std::vector<pluginapi::PostFile>& files, const Module& m) {
    files.push_back({m.name + QStringLiteral(".src"), joined(m.src)});
    files.push_back({m.name + QStringLiteral(".dat"), joined(m.dat)});
}

QString moduleName(const pluginapi::PostRequest& request, const PostSettings& s) {
    const QString suffix = post::fileSuffix(request.fileName);
    if (!suffix.isEmpty() && suffix != QLatin1String("src") && suffix != QLatin1String("dat"))
        throw InputError(("kuka-krl writes NAME.src and NAME.dat: '" + request.fileName +
                          "' is not a .src file name")
                             .toStdString());
    const QString name = post::fileStem(request.fileName);
    const QString why = whyNotKrlName(name);
    if (!why.isEmpty())
        throw InputError(("'" + request.fileName +
                          "': the KRL program is named after its file, "
                          "and '" +
                          name + "' is not a KRL name (" + why + ")")
                             .toStdString());
    if (!s.programName.isEmpty() && s.programName.compare(name, Qt::CaseInsensitive) != 0)
        throw InputError(("parameter 'program_name' = '" + s.programName +
                          "' for kuka-krl must "
                          "match the file name '" +
                          request.fileName + "' (KRL requires it)")
                             .toStdString());
    return name;
}

} // namespace

pluginapi::ParameterSchema KukaKrlPlugin::parameters() const {
    pluginapi::ParameterSchema schema = post::commonParameters();
    schema.push_back(post::flag("home", true, tr("PTP XHOME at the start and the end")));
    schema.push_back(
        post::whole("ptp_velocity", 20, 1, 100, tr("PTP velocity, percent of the axis maximum")));
    schema.push_back(post::flag("axis_targets", false,
                                tr("E6AXIS joint targets instead of E6POS with S and T (needs "
                                   "the robot cell's joints)")));
    return schema;
}

std::vector<pluginapi::PostFile>
KukaKrlPlugin::generate(const pluginapi::PostRequest& request,
                        const pluginapi::ParameterValues& values) const {
    const TravelPath path = post::programPath(values, request.path);
    const PostSettings settings = post::readSettings(values, path);
    const QString name = moduleName(request, settings);
    KrlOptions options;
    options.home = values.value(QStringLiteral("home")).toBool();
    options.ptpVelocityPercent = values.value(QStringLiteral("ptp_velocity")).toDouble();
    options.axisTargets = values.value(QStringLiteral("axis_targets")).toBool();
    options.joints = post::jointTargets(request, path);
    options.cycle = request.cycleTime;
    options.moves = post::cellMoves(request, path);
    if (options.axisTargets && !options.joints)
        throw InputError("parameter 'axis_targets' = true needs the robot's joints: export with "
                         "--robot (the cell's solutions), or leave it false");

    const ProgramWriter writer(path, settings, options, request.setNames);
    std::vector<pluginapi::PostFile> files;
    if (options.moves) {
        const post::MoveModules modules =
            post::moveModules(*options.moves, settings.maxViewpoints, options.home);
        const int count = static_cast<int>(modules.subprograms.size());
        QStringList calls;
        for (int r = 0; r < count; ++r)
            calls << post::subprogramName(name, r + 1, count, kMaxName);
        addModule(files, writer.cellModule(name, true, modules.main, calls));
        for (int r = 0; r < count; ++r)
            addModule(files,
                      writer.cellModule(calls[r], false,
                                        modules.subprograms[static_cast<std::size_t>(r)], {}));
        return files;
    }
    const auto ranges = post::programRanges(path, settings);
    if (ranges.size() == 1) {
        addModule(files, writer.module(name, true, ranges[0].first, ranges[0].second, {}));
        return files;
    }
    QStringList calls;
    for (std::size_t r = 0; r < ranges.size(); ++r)
        calls << post::subprogramName(name, static_cast<int>(r + 1),
                                      static_cast<int>(ranges.size()), kMaxName);
    addModule(files, writer.module(name, true, 0, 0, calls));
    for (std::size_t r = 0; r < ranges.size(); ++r)
        addModule(files, writer.module(calls[static_cast<qsizetype>(r)], false, ranges[r].first,
                                       ranges[r].second, {}));
    return files;
}

} // namespace geocover::plugins
