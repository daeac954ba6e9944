// KRL reader for the tests: .src statements and .dat declarations of the subset GeoCover writes.

#include "program_readers.h"

#include <QRegularExpression>
#include <cmath>
#include <numbers>

namespace geocover::testing {

Rot zyxRotation(double a, double b, double c) {
    const double k = std::numbers::pi / 180.0;
    const double ca = std::cos(a * k), sa = std::sin(a * k);
    const double cb = std::cos(b * k), sb = std::sin(b * k);
    const double cc = std::cos(c * k), sc = std::sin(c * k);
    Rot r;
    r << ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc, //
        sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc,  //
        -sb, cb * sc, cb * cc;
    return r;
}

Rot expectedToolFrame(const Vec& axis, const Vec& right) {
    Rot r;
    r.col(0) = right;
    r.col(1) = axis.cross(right);
    r.col(2) = axis;
    return r;
}

double angleBetween(const Rot& a, const Rot& b) {
    const Eigen::Quaterniond rel = Eigen::Quaterniond(a).conjugate() * Eigen::Quaterniond(b);
    return 2.0 * std::atan2(rel.vec().norm(), std::abs(rel.w())) * 180.0 / std::numbers::pi;
}

namespace {

constexpr int kKrlMaxName = 24;
constexpr int kKrlMaxLine = 255;

struct Frame6 {
    Vec origin = Vec::Zero();
    Rot rotation = Rot::Identity();
};

class KrlParser {
public:
    explicit KrlParser(Program& program)
        : m_program(program) {}

    [[noreturn]] void fail(const QString& file, int line, const QString& why) const {
        throw ReadError(QStringLiteral("%1:%2: %3").arg(file).arg(line).arg(why).toStdString());
    }

    QStringList lines(const QByteArray& text, const QString& file) {
        if (!text.endsWith("\r\n"))
            fail(file, 0, QStringLiteral("lines must end with CR LF"));
        const QStringList out = QString::fromLatin1(text).split(QStringLiteral("\r\n"));
        for (int k = 0; k < out.size(); ++k) {
            m_program.longestLine = std::max(m_program.longestLine, int(out[k].size()));
            if (out[k].size() > kKrlMaxLine)
                fail(file, k + 1, QStringLiteral("line longer than %1").arg(kKrlMaxLine));
            for (QChar c : out[k])
                if (c.unicode() < 0x20 || c.unicode() > 0x7e)
                    fail(file, k + 1, QStringLiteral("non-ASCII character"));
        }
        return out.mid(0, out.size() - 1);
    }

    void name(const QString& n, const QString& file, int line) {
        static const QRegularExpression re(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
        m_program.longestName = std::max(m_program.longestName, int(n.size()));
        if (n.size() > kKrlMaxName || !re.match(n).hasMatch())
            fail(file, line, QStringLiteral("'%1' is not a KRL name").arg(n));
    }

    Frame6 aggregate(const QString& body, const QString& file, int line) {
        QMap<QString, double> parts;
        for (const QString& part : body.split(QLatin1Char(','))) {
            const QStringList kv = part.trimmed().split(QLatin1Char(' '));
            bool ok = false;
            const double v = kv.size() == 2 ? kv[1].toDouble(&ok) : 0.0;
            if (!ok || parts.contains(kv[0]))
                fail(file, line, QStringLiteral("bad aggregate component '%1'").arg(part));
            parts.insert(kv[0], v);
        }
        // An E6POS may carry the status S and turn T (whole numbers) after the frame.
        for (const char* key : {"S", "T"}) {
            if (!parts.contains(key))
                continue;
            const double v = parts.take(key);
            if (v != std::floor(v) || v < 0 || v > 63)
                fail(file, line, QStringLiteral("%1 must be a whole number 0..63").arg(key));
        }
        if (parts.keys() != QStringList({"A", "B", "C", "X", "Y", "Z"}))
            fail(file, line, QStringLiteral("expected X, Y, Z, A, B, C (then S, T)"));
        return {Vec(parts["X"], parts["Y"], parts["Z"]),
                zyxRotation(parts["A"], parts["B"], parts["C"])};
    }

    /// An E6AXIS "A1 …,A2 …,…,A6 …" (degrees, each axis once, in order).
    std::array<double, 6> axes(const QString& body, const QString& file, int line) {
        const QStringList parts = body.split(QLatin1Char(','));
        std::array<double, 6> out{};
        if (parts.size() != 6)
            fail(file, line, QStringLiteral("an E6AXIS needs A1 to A6"));
        for (int i = 0; i < 6; ++i) {
            const QStringList kv = parts[i].trimmed().split(QLatin1Char(' '));
            bool ok = false;
            out[i] = kv.size() == 2 ? kv[1].toDouble(&ok) : 0.0;
            if (!ok || kv[0] != QStringLiteral("A%1").arg(i + 1))
                fail(file, line, QStringLiteral("bad E6AXIS component '%1'").arg(parts[i]));
        }
        return out;
    }

    void readDat(const QByteArray& text, const QString& file) {
        static const QRegularExpression decl(
            QStringLiteral("^DECL (FRAME|E6POS|E6AXIS) ([A-Za-z0-9_]+)=\\{([^}]*)\\}$"));
        const QStringList ls = lines(text, file);
        int k = 0;
        while (k < ls.size() && ls[k].startsWith(QLatin1Char('&')))
            ++k;
        if (k >= ls.size() || ls[k] != QStringLiteral("DEFDAT ") + m_program.name)
            fail(file, k + 1, QStringLiteral("expected DEFDAT %1").arg(m_program.name));
        if (ls.last() != QStringLiteral("ENDDAT"))
            fail(file, int(ls.size()), QStringLiteral("expected ENDDAT"));
        for (++k; k < ls.size() - 1; ++k) {
            if (ls[k].startsWith(QLatin1Char(';')))
                continue;
            const auto m = decl.match(ls[k]);
            if (!m.hasMatch())
                fail(file, k + 1, QStringLiteral("not a declaration: %1").arg(ls[k]));
            name(m.captured(2), file, k + 1);
            if (m_points.contains(m.captured(2)) || m_frames.contains(m.captured(2)) ||
                m_axes.contains(m.captured(2)))
                fail(file, k + 1, QStringLiteral("declared twice"));
            if (m.captured(1) == QLatin1String("E6AXIS"))
                m_axes.insert(m.captured(2), axes(m.captured(3), file, k + 1));
            else
                (m.captured(1) == QLatin1String("FRAME") ? m_frames : m_points)
                    .insert(m.captured(2), aggregate(m.captured(3), file, k + 1));
        }
    }

    void readSrc(const QByteArray& text, const QString& file) {
        const QStringList ls = lines(text, file);
        int k = 0;
        while (k < ls.size() && ls[k].startsWith(QLatin1Char('&')))
            ++k;
        static const QRegularExpression def(QStringLiteral("^DEF ([A-Za-z0-9_]+)\\( \\)$"));
        const auto m = k < ls.size() ? def.match(ls[k]) : QRegularExpressionMatch();
        if (!m.hasMatch() || m.captured(1) != m_program.name)
            fail(file, k + 1, QStringLiteral("expected DEF %1( )").arg(m_program.name));
        if (ls.last() != QStringLiteral("END"))
            fail(file, int(ls.size()), QStringLiteral("expected END"));
        int folds = 0;
        for (++k; k < ls.size() - 1; ++k) {
            const QString& s = ls[k];
            if (s.startsWith(QStringLiteral(";FOLD")))
                ++folds;
            else if (s.startsWith(QStringLiteral(";ENDFOLD")) && --folds < 0)
                fail(file, k + 1, QStringLiteral("ENDFOLD without FOLD"));
            else if (s.startsWith(QLatin1Char(';')))
                m_program.comments << s.mid(1).trimmed();
            else
                statement(s, file, k + 1);
        }
        if (folds != 0)
            fail(file, int(ls.size()), QStringLiteral("unbalanced FOLD"));
    }

private:
    void statement(const QString& s, const QString& file, int line) {
        static const QRegularExpression vel(QStringLiteral("^\\$VEL\\.CP=([0-9.]+)$"));
        static const QRegularExpression ori(QStringLiteral("^\\$VEL\\.ORI[12]=([0-9.]+)$"));
        static const QRegularExpression out(QStringLiteral("^\\$OUT\\[([0-9]+)\\]=(TRUE|FALSE)$"));
        static const QRegularExpression wait(QStringLiteral("^WAIT SEC ([0-9.]+)$"));
        static const QRegularExpression motion(QStringLiteral("^(PTP|LIN) ([A-Za-z0-9_]+)$"));
        static const QRegularExpression call(QStringLiteral("^([A-Za-z0-9_]+)\\( \\)$"));
        static const QStringList fixedLines{
            QStringLiteral("GLOBAL INTERRUPT DECL 3 WHEN $STOPMESS==TRUE DO IR_STOPM ( )"),
            QStringLiteral("INTERRUPT ON 3"), QStringLiteral("BAS (#INITMOV,0 )")};
        // BAS takes a REAL: a robot cell's program commands the simulated percentage.
        static const QRegularExpression basPtp(
            QStringLiteral("^BAS \\(#(VEL|ACC)_PTP,([0-9]+(\\.[0-9]+)?) \\)$"));
        QRegularExpressionMatch m;
        if (fixedLines.contains(s) || ori.match(s).hasMatch()) {
            return;
        } else if ((m = basPtp.match(s)).hasMatch()) {
            const double percent = m.captured(2).toDouble();
            if (!(percent > 0.0 && percent <= 100.0))
                fail(file, line, QStringLiteral("PTP velocity or acceleration out of (0, 100]"));
            (m.captured(1) == QLatin1String("VEL") ? m_program.ptpVelocityPercent
                                                   : m_program.ptpAccelerationPercent) = percent;
        } else if (s == QStringLiteral("$BASE=WOBJ") || s == QStringLiteral("$TOOL=TCP")) {
            const QString frame = s.section(QLatin1Char('='), 1);
            if (!m_frames.contains(frame))
                fail(file, line, frame + QStringLiteral(" is not declared in the .dat"));
            const bool base = s.startsWith(QStringLiteral("$BASE"));
            (base ? m_program.baseOrigin : m_program.toolOrigin) = m_frames[frame].origin;
            (base ? m_program.baseRotation : m_program.toolRotation) = m_frames[frame].rotation;
        } else if ((m = vel.match(s)).hasMatch()) {
            m_speed = m.captured(1).toDouble() * 1000.0; // m/s
        } else if ((m = out.match(s)).hasMatch()) {
            Step step;
            step.kind = m.captured(2) == QLatin1String("TRUE") ? Step::Kind::TriggerOn
                                                               : Step::Kind::TriggerOff;
            step.output = m.captured(1).toInt();
            add(step, line);
        } else if ((m = wait.match(s)).hasMatch()) {
            Step step;
            step.kind = Step::Kind::Wait;
            step.seconds = m.captured(1).toDouble();
            add(step, line);
        } else if ((m = motion.match(s)).hasMatch()) {
            if (m.captured(2) == QLatin1String("XHOME"))
                return; // the controller's home position ($config.dat)
            const bool axis = m_axes.contains(m.captured(2));
            if (!m_points.contains(m.captured(2)) && !axis)
                fail(file, line, m.captured(2) + QStringLiteral(" is not declared in the .dat"));
            if (m_speed <= 0.0)
                fail(file, line, QStringLiteral("motion before $VEL.CP is set"));
            Step step;
            step.motion = m.captured(1);
            if (axis) {
                step.jointsDeg = m_axes[m.captured(2)];
            } else {
                step.position = m_points[m.captured(2)].origin;
                step.rotation = m_points[m.captured(2)].rotation;
                step.opticalAxis = step.rotation.col(2);
            }
            step.speedMmS = m_speed;
            add(step, line);
        } else if ((m = call.match(s)).hasMatch()) {
            name(m.captured(1), file, line);
            Step step;
            step.kind = Step::Kind::Call;
            step.target = m.captured(1);
            add(step, line);
        } else {
            fail(file, line, QStringLiteral("unknown statement: %1").arg(s));
        }
    }

    void add(Step step, int line) {
        step.line = line;
        m_program.steps.push_back(step);
    }

    Program& m_program;
    QMap<QString, Frame6> m_points;
    QMap<QString, Frame6> m_frames;
    QMap<QString, std::array<double, 6>> m_axes;
    double m_speed = 0.0;
};

} // namespace

Program readKrl(const QByteArray& src, const QByteArray& dat, const QString& srcName,
                const QString& datName) {
    Program program;
    program.name = srcName.section(QLatin1Char('.'), 0, 0);
    if (datName.section(QLatin1Char('.'), 0, 0) != program.name)
        throw ReadError("the .src and .dat must share their name");
    KrlParser parser(program);
    parser.name(program.name, srcName, 0);
    parser.readDat(dat, datName);
    parser.readSrc(src, srcName);
    return program;
}

} // namespace geocover::testing
