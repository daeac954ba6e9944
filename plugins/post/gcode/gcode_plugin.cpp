#include "gcode_plugin.h"

#include "geometry/error.h"
#include "post_common.h"

#include <QFileInfo>

namespace geocover::plugins {
namespace {

using planning::RotaryLayout;
using planning::TravelPath;
using planning::Waypoint;
using planning::WaypointKind;
using post::PostSettings;

constexpr int kCommentWidth = 72;
// 0.0001°: on a table a part 2 m from the rotary centre then moves by under 0.004 mm.
constexpr int kAngleDecimals = 4;

struct Layout {
    const char* name;
    RotaryLayout layout;
    char tilt;
};

constexpr Layout kLayouts[] = {{"ac-head", RotaryLayout::AcHead, 'A'},
                               {"bc-head", RotaryLayout::BcHead, 'B'},
                               {"ac-table", RotaryLayout::AcTable, 'A'},
                               {"bc-table", RotaryLayout::BcTable, 'B'}};

struct GcodeOptions {
    /// The robot cell's simulated cycle time, for the header; null: unknown.
    const pluginapi::PostCycleTime* cycle = nullptr;
    Layout layout = kLayouts[0];
    planning::RotaryLimits limits;
    double pivotMm = 0.0;
    int triggerOn = 64;
    int triggerOff = 65;
    QString dwellFormat;
    bool rapidLinks = false;
    int programNumber = 1000;
};

/// A comment: parentheses cannot nest, so they (and ';') are replaced.
QString comment(const QString& text) {
    return QLatin1Char('(') + post::asciiOnly(text, QStringLiteral("();")).left(kCommentWidth) +
           QLatin1Char(')');
}

QString label(const planning::TravelStop& stop, const QStringList& setNames) {
    const QString set = stop.set >= 0 && stop.set < setNames.size() && !setNames[stop.set].isEmpty()
                            ? setNames[stop.set]
                            : QStringLiteral("set %1").arg(stop.set + 1);
    return QStringLiteral("%1 I%2 J%3").arg(set).arg(stop.index.i).arg(stop.index.j);
}

bool isHead(RotaryLayout l) {
    return l == RotaryLayout::AcHead || l == RotaryLayout::BcHead;
}

class Writer {
public:
    Writer(const TravelPath& path, const PostSettings& s, const GcodeOptions& o,
           const QStringList& setNames)
        : m_path(path)
        , m_s(s)
        , m_o(o)
        , m_setNames(setNames) {}

    /// The lines of every waypoint, in order; angles are solved along the whole path so C is
    /// unwound across sub-program boundaries too.
    std::vector<QStringList> motions() const {
        std::vector<QStringList> out;
        const planning::RigidTransform wobj = m_s.workObject.transform();
        planning::RotaryAngles previous;
        double feed = -1.0;
        for (std::size_t k = 0; k < m_path.waypoints.size(); ++k) {
            const Waypoint& w = m_path.waypoints[k];
            const planning::Vec3 p = wobj.apply(w.pose.position);
            const planning::Vec3 tool = wobj.rotation * (-w.pose.axis.normalized());
            const auto angles =
                planning::solveRotary(m_o.layout.layout, tool, previous, m_o.limits);
            if (!angles)
                throw InputError(QStringLiteral("gcode: %1 %2 needs a tilt outside [%3, %4] deg "
                                                "on %5 (parameters tilt_min_deg, tilt_max_deg, "
                                                "c_limit_deg)")
                                     .arg(QString::fromLatin1(planning::waypointKindName(w.kind)),
                                          label(m_path.order[w.stop], m_setNames),
                                          post::fixed(m_o.limits.tiltMinDeg, 1),
                                          post::fixed(m_o.limits.tiltMaxDeg, 1),
                                          QString::fromLatin1(m_o.layout.name))
                                     .toStdString());
            previous = *angles;
            const planning::Vec3 axisInMachine =
                isHead(m_o.layout.layout) ? tool : planning::Vec3::UnitZ();
            const planning::Vec3 m =
                planning::rotaryMachinePosition(m_o.layout.layout, *angles, p) +
                m_o.pivotMm * axisInMachine;
            QStringList lines;
            if (w.kind == WaypointKind::Viewpoint)
                lines << comment(QStringLiteral("viewpoint %1 of %2: %3")
                                     .arg(w.stop + 1)
                                     .arg(m_path.order.size())
                                     .arg(label(m_path.order[w.stop], m_setNames)));
            lines << move(k, m, *angles, feed);
            if (w.kind == WaypointKind::Viewpoint)
                dwell(lines);
            out.push_back(lines);
        }
        return out;
    }

    QStringList header(int number, const QString& name) const {
        QStringList lines{
            QStringLiteral("%"), QStringLiteral("O%1 %2").arg(number).arg(comment(name)),
            comment(QStringLiteral("GeoCover inspection: ") + post::pathSummary(m_path))};
        if (m_o.cycle)
            lines << comment(post::cycleSummary(m_o.cycle));
        return lines +
               QStringList{comment(QStringLiteral("rotary %1, X Y Z: %2")
                                       .arg(QString::fromLatin1(m_o.layout.name),
                                            m_o.pivotMm > 0.0
                                                ? QStringLiteral("pivot %1 mm behind the camera")
                                                      .arg(post::fixed(m_o.pivotMm, 3))
                                                : QStringLiteral("camera, TCP control on"))),
                           QStringLiteral("G21 G90 G94 G17")};
    }

private:
    QString move(std::size_t k, const planning::Vec3& m, const planning::RotaryAngles& a,
                 double& feed) const {
        const WaypointKind before = k > 0 ? m_path.waypoints[k - 1].kind : WaypointKind::Lift;
        const WaypointKind kind = m_path.waypoints[k].kind;
        const bool axial = (before == WaypointKind::Approach && kind == WaypointKind::Viewpoint) ||
                           (before == WaypointKind::Viewpoint && kind == WaypointKind::Retract);
        const bool rapid = k == 0 || (m_o.rapidLinks && !axial);
        QString line =
            QStringLiteral("%1 X%2 Y%3 Z%4 %5%6 C%7")
                .arg(rapid ? QStringLiteral("G0") : QStringLiteral("G1"), post::fixed(m.x(), 3),
                     post::fixed(m.y(), 3), post::fixed(m.z(), 3),
                     QString(QLatin1Char(m_o.layout.tilt)), post::fixed(a.tiltDeg, kAngleDecimals),
                     post::fixed(a.cDeg, kAngleDecimals));
        if (!rapid) {
            const double wanted = 60.0 * (axial ? m_s.approachSpeedMmS : m_s.travelSpeedMmS);
            if (wanted != feed)
                line += QStringLiteral(" F") + post::fixed(wanted, 1);
            feed = wanted;
        }
        return line;
    }

    void dwell(QStringList& lines) const {
        const int out = m_s.triggerOutput;
        if (out > 0)
            lines << QStringLiteral("M%1 P%2").arg(m_o.triggerOn).arg(out);
        if (m_o.dwellFormat == QLatin1String("p-milliseconds"))
            lines << QStringLiteral("G4 P%1").arg(post::fixed(m_s.dwellS * 1000.0, 0));
        else if (m_o.dwellFormat == QLatin1String("x-seconds"))
            lines << QStringLiteral("G4 X%1").arg(post::fixed(m_s.dwellS, 3));
        else
            lines << QStringLiteral("G4 P%1").arg(post::fixed(m_s.dwellS, 3));
        if (out > 0)
            lines << QStringLiteral("M%1 P%2").arg(m_o.triggerOff).arg(out);
    }

    const TravelPath& m_path;
    const PostSettings& m_s;
    const GcodeOptions& m_o;
    const QStringList& m_setNames;
};

// `values` are validated by the host (every key present): the defaults live in parameters() only.
GcodeOptions readOptions(const pluginapi::ParameterValues& values) {
    GcodeOptions o;
    const QString rotary = values.value(QStringLiteral("rotary")).toString();
    for (const Layout& l : kLayouts)
        if (rotary == QLatin1String(l.name))
            o.layout = l;
    o.limits.tiltMinDeg = values.value(QStringLiteral("tilt_min_deg")).toDouble();
    o.limits.tiltMaxDeg = values.value(QStringLiteral("tilt_max_deg")).toDouble();
    o.limits.cLimitDeg = values.value(QStringLiteral("c_limit_deg")).toDouble();
    if (o.limits.tiltMinDeg > o.limits.tiltMaxDeg)
        throw InputError("parameter 'tilt_min_deg' must not exceed 'tilt_max_deg' for gcode");
    if (o.limits.cLimitDeg > 0.0 && o.limits.cLimitDeg < 180.0)
        throw InputError("parameter 'c_limit_deg' must be 0 (endless) or at least 180 for gcode: "
                         "C must reach every direction");
    o.pivotMm = values.value(QStringLiteral("pivot_mm")).toDouble();
    o.triggerOn = values.value(QStringLiteral("trigger_mcode")).toInt();
    o.triggerOff = values.value(QStringLiteral("trigger_off_mcode")).toInt();
    o.dwellFormat = values.value(QStringLiteral("dwell_format")).toString();
    o.rapidLinks = values.value(QStringLiteral("rapid_links")).toBool();
    o.programNumber = values.value(QStringLiteral("program_number")).toInt();
    return o;
}

QByteArray joined(const QStringList& lines) {
    return (lines.join(QLatin1Char('\n')) + QLatin1Char('\n')).toLatin1();
}

} // namespace

pluginapi::ParameterSchema GcodePlugin::parameters() const {
    pluginapi::ParameterSchema schema = post::commonParameters();
    schema.push_back(post::choice("rotary",
                                  {QStringLiteral("ac-head"), QStringLiteral("bc-head"),
                                   QStringLiteral("ac-table"), QStringLiteral("bc-table")},
                                  tr("Rotary axes: A or B tilt and C, in the head or the table "
                                     "(a table's wobj is relative to the rotary centre)")));
    schema.push_back(post::number("tilt_min_deg", -120.0, -360.0, 360.0, "deg",
                                  tr("Lowest tilt (A or B) the machine reaches")));
    schema.push_back(post::number("tilt_max_deg", 120.0, -360.0, 360.0, "deg",
                                  tr("Highest tilt (A or B) the machine reaches")));
    schema.push_back(post::number("c_limit_deg", 0.0, 0.0, 1e6, "deg",
                                  tr("C stays within ±this, unwinding when it would not (0: "
                                     "endless C)")));
    schema.push_back(post::number("pivot_mm", 0.0, 0.0, 10000.0, "mm",
                                  tr("Program the pivot this far behind the camera along the "
                                     "tool axis (0: the camera, TCP control on)")));
    schema.push_back(post::whole("trigger_mcode", 64, 0, 9999,
                                 tr("M-code that sets the trigger output (P word)")));
    schema.push_back(post::whole("trigger_off_mcode", 65, 0, 9999,
                                 tr("M-code that clears the trigger output (P word)")));
    schema.push_back(post::choice("dwell_format",
                                  {QStringLiteral("p-seconds"), QStringLiteral("p-milliseconds"),
                                   QStringLiteral("x-seconds")},
                                  tr("G4 dwell word: P in seconds (RS-274/NGC), P in "
                                     "milliseconds or X in seconds (Fanuc)")));
    schema.push_back(
        post::flag("rapid_links", false, tr("Links and lifts as G0 (off: G1 at the link speed)")));
    schema.push_back(post::whole("program_number", 1000, 1, 9000,
                                 tr("O-number of the main program; sub-programs follow it")));
    return schema;
}

std::vector<pluginapi::PostFile>
GcodePlugin::generate(const pluginapi::PostRequest& request,
                      const pluginapi::ParameterValues& values) const {
    const TravelPath path = post::programPath(values, request.path);
    const PostSettings settings = post::readSettings(values, path);
    GcodeOptions options = readOptions(values);
    options.cycle = request.cycleTime;
    const QString stem = post::fileStem(request.fileName);
    const QString suffix = post::fileSuffix(request.fileName);
    const QString ext =
        suffix.isEmpty() ? QStringLiteral("nc") : QFileInfo(request.fileName).suffix();
    const QString name = settings.programName.isEmpty() ? stem : settings.programName;

    const Writer writer(path, settings, options, request.setNames);
    const std::vector<QStringList> motions = writer.motions();
    const auto ranges = post::programRanges(path, settings);
    auto body = [&](std::size_t begin, std::size_t end) {
        QStringList lines;
        for (std::size_t k = begin; k < end; ++k)
            lines << motions[k];
        return lines;
    };

    std::vector<pluginapi::PostFile> files;
    QStringList main = writer.header(options.programNumber, name);
    if (ranges.size() == 1) {
        main << body(ranges[0].first, ranges[0].second) << QStringLiteral("M30")
             << QStringLiteral("%");
        files.push_back({stem + QLatin1Char('.') + ext, joined(main)});
        return files;
    }
    const int count = static_cast<int>(ranges.size());
    if (options.programNumber + count > 9999)
        throw InputError(QStringLiteral("gcode: %1 sub-programs after O%2 pass O9999 (raise "
                                        "parameter 'max_points' or lower 'program_number')")
                             .arg(count)
                             .arg(options.programNumber)
                             .toStdString());
    for (int r = 0; r < count; ++r)
        main << QStringLiteral("M98 P%1").arg(options.programNumber + r + 1);
    main << QStringLiteral("M30") << QStringLiteral("%");
    files.push_back({stem + QLatin1Char('.') + ext, joined(main)});
    for (int r = 0; r < count; ++r) {
        const QString sub = post::subprogramName(stem, r + 1, count, 255);
        QStringList lines = writer.header(options.programNumber + r + 1,
                                          post::subprogramName(name, r + 1, count, 255));
        lines << body(ranges[r].first, ranges[r].second) << QStringLiteral("M99")
              << QStringLiteral("%");
        files.push_back({sub + QLatin1Char('.') + ext, joined(lines)});
    }
    return files;
}

} // namespace geocover::plugins
