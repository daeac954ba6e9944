// RAPID reader for the tests: the data declarations and PROC statements GeoCover writes.

#include "program_readers.h"

#include <QRegularExpression>
#include <array>
#include <cmath>
#include <optional>

namespace geocover::testing {
namespace {

constexpr int kRapidMaxName = 32;

/// A RAPID aggregate value: a number, a string, a bool, or a list in brackets.
struct Value {
    enum class Type { Number, String, Bool, List } type = Type::Number;
    double number = 0.0;
    QString text;
    std::vector<Value> items;

    const Value& at(std::size_t k) const {
        if (type != Type::List || k >= items.size())
            throw ReadError("aggregate too short");
        return items[k];
    }
    double num() const {
        if (type != Type::Number)
            throw ReadError("expected a number in the aggregate");
        return number;
    }
    Vec vec3() const {
        if (items.size() != 3)
            throw ReadError("expected [x,y,z]");
        return Vec(at(0).num(), at(1).num(), at(2).num());
    }
};

class ValueParser {
public:
    explicit ValueParser(const QString& s)
        : m_s(s) {}

    Value parse() {
        Value v = value();
        if (m_k != m_s.size())
            throw ReadError("trailing characters after the aggregate");
        return v;
    }

private:
    Value value() {
        Value v;
        if (m_k >= m_s.size())
            throw ReadError("aggregate ends early");
        if (m_s[m_k] == QLatin1Char('[')) {
            v.type = Value::Type::List;
            ++m_k;
            while (true) {
                v.items.push_back(value());
                if (m_k < m_s.size() && m_s[m_k] == QLatin1Char(',')) {
                    ++m_k;
                    continue;
                }
                if (m_k < m_s.size() && m_s[m_k] == QLatin1Char(']')) {
                    ++m_k;
                    return v;
                }
                throw ReadError("expected ',' or ']'");
            }
        }
        if (m_s[m_k] == QLatin1Char('"')) {
            const qsizetype end = m_s.indexOf(QLatin1Char('"'), m_k + 1);
            if (end < 0)
                throw ReadError("unterminated string");
            v.type = Value::Type::String;
            v.text = m_s.mid(m_k + 1, end - m_k - 1);
            m_k = end + 1;
            return v;
        }
        qsizetype end = m_k;
        while (end < m_s.size() && m_s[end] != QLatin1Char(',') && m_s[end] != QLatin1Char(']'))
            ++end;
        const QString token = m_s.mid(m_k, end - m_k);
        m_k = end;
        if (token == QLatin1String("TRUE") || token == QLatin1String("FALSE")) {
            v.type = Value::Type::Bool;
            v.text = token;
            return v;
        }
        bool ok = false;
        v.number = token.toDouble(&ok);
        if (!ok)
            throw ReadError(("not a number: " + token).toStdString());
        return v;
    }

    QString m_s;
    qsizetype m_k = 0;
};

/// Scalar-first quaternion to rotation, checking it is normalised as RAPID requires.
Rot quaternion(const Value& q) {
    if (q.items.size() != 4)
        throw ReadError("expected [q1,q2,q3,q4]");
    const double w = q.at(0).num(), x = q.at(1).num(), y = q.at(2).num(), z = q.at(3).num();
    if (std::abs(w * w + x * x + y * y + z * z - 1.0) > 1e-6)
        throw ReadError("quaternion not normalised");
    Rot r;
    r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), //
        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),  //
        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
    return r;
}

struct Target {
    Vec position = Vec::Zero();
    Rot rotation = Rot::Identity();
};

class RapidParser {
public:
    RapidParser(Program& p, const QString& file)
        : m_p(p)
        , m_file(file) {}

    [[noreturn]] void fail(int line, const QString& why) const {
        throw ReadError(QStringLiteral("%1:%2: %3").arg(m_file).arg(line).arg(why).toStdString());
    }

    void read(const QByteArray& text) {
        const QStringList ls = QString::fromLatin1(text).split(QLatin1Char('\n'));
        if (!text.endsWith('\n') || ls.size() < 3)
            fail(0, QStringLiteral("expected lines ending in a newline"));
        static const QRegularExpression module(QStringLiteral("^MODULE ([A-Za-z][A-Za-z0-9_]*)$"));
        const auto m = module.match(ls[0]);
        if (!m.hasMatch())
            fail(1, QStringLiteral("expected MODULE name"));
        m_p.name = m.captured(1);
        checkName(m_p.name, 1);
        if (ls[ls.size() - 2] != QLatin1String("ENDMODULE"))
            fail(int(ls.size()) - 1, QStringLiteral("expected ENDMODULE"));
        bool inProc = false;
        for (int k = 1; k < ls.size() - 2; ++k) {
            m_p.longestLine = std::max(m_p.longestLine, int(ls[k].size()));
            const QString s = ls[k].trimmed();
            if (s.startsWith(QLatin1Char('!'))) {
                m_p.comments << s.mid(1).trimmed();
            } else if (s.startsWith(QStringLiteral("PROC "))) {
                if (inProc)
                    fail(k + 1, QStringLiteral("PROC inside PROC"));
                inProc = true;
            } else if (s == QLatin1String("ENDPROC")) {
                if (!inProc)
                    fail(k + 1, QStringLiteral("ENDPROC without PROC"));
                inProc = false;
            } else if (!s.endsWith(QLatin1Char(';'))) {
                fail(k + 1, QStringLiteral("statement without ';'"));
            } else if (inProc) {
                statement(s.chopped(1), k + 1);
            } else {
                declaration(s.chopped(1), k + 1);
            }
        }
        if (inProc)
            fail(int(ls.size()), QStringLiteral("PROC not closed"));
    }

private:
    void checkName(const QString& n, int line) {
        m_p.longestName = std::max(m_p.longestName, int(n.size()));
        if (n.size() > kRapidMaxName)
            fail(line, QStringLiteral("name '%1' longer than %2").arg(n).arg(kRapidMaxName));
    }

    void declaration(const QString& s, int line) {
        static const QRegularExpression decl(QStringLiteral(
            "^LOCAL (PERS|CONST) (tooldata|wobjdata|speeddata|robtarget|jointtarget) "
            "([A-Za-z][A-Za-z0-9_]*) := (.*)$"));
        const auto m = decl.match(s);
        if (!m.hasMatch())
            fail(line, QStringLiteral("not a declaration: %1").arg(s));
        checkName(m.captured(3), line);
        try {
            const Value v = ValueParser(m.captured(4)).parse();
            const QString type = m.captured(2);
            if (type == QLatin1String("jointtarget")) {
                // [[robax 1..6],[extax 1..6]], degrees
                if (v.at(0).items.size() != 6 || v.at(1).items.size() != 6)
                    fail(line, QStringLiteral("jointtarget needs robax[6] and extax[6]"));
                std::array<double, 6> q{};
                for (std::size_t i = 0; i < q.size(); ++i)
                    q[i] = v.at(0).at(i).num();
                m_joints.insert(m.captured(3), q);
            } else if (type == QLatin1String("robtarget")) {
                m_targets.insert(m.captured(3), {v.at(0).vec3(), quaternion(v.at(1))});
                if (v.at(2).items.size() != 4 || v.at(3).items.size() != 6)
                    fail(line, QStringLiteral("robtarget needs confdata[4] and extax[6]"));
            } else if (type == QLatin1String("speeddata")) {
                if (v.items.size() != 4 || v.at(0).num() <= 0.0)
                    fail(line, QStringLiteral("speeddata needs [v_tcp>0,v_ori,v_leax,v_reax]"));
                m_speeds.insert(m.captured(3), v.at(0).num());
            } else if (type == QLatin1String("tooldata")) {
                m_p.toolOrigin = v.at(1).at(0).vec3();
                m_p.toolRotation = quaternion(v.at(1).at(1));
                if (!(v.at(2).at(0).num() > 0.0))
                    fail(line, QStringLiteral("tool mass must be above 0"));
                m_tools << m.captured(3);
            } else {
                m_p.baseOrigin = v.at(3).at(0).vec3();
                m_p.baseRotation = quaternion(v.at(3).at(1));
                m_wobjs << m.captured(3);
            }
        } catch (const ReadError& e) {
            fail(line, QString::fromStdString(e.what()));
        }
    }

    void statement(const QString& s, int line) {
        static const QRegularExpression move(QStringLiteral(
            "^(MoveJ|MoveL|MoveAbsJ) ([A-Za-z0-9_]+), ([A-Za-z0-9_]+)(?: \\\\T:=([0-9.]+))?, "
            "(fine|z[0-9]+), ([A-Za-z0-9_]+) \\\\WObj:=([A-Za-z0-9_]+)$"));
        static const QRegularExpression setDo(
            QStringLiteral("^SetDO ([A-Za-z][A-Za-z0-9_]*), ([01])$"));
        static const QRegularExpression pulse(
            QStringLiteral("^PulseDO \\\\PLength:=([0-9.]+), ([A-Za-z][A-Za-z0-9_]*)$"));
        static const QRegularExpression wait(QStringLiteral("^WaitTime \\\\InPos, ([0-9.]+)$"));
        static const QRegularExpression call(QStringLiteral("^([A-Za-z][A-Za-z0-9_]*)$"));
        QRegularExpressionMatch m;
        Step step;
        step.line = line;
        static const QRegularExpression conf(QStringLiteral("^Conf[JL] \\\\(On|Off)$"));
        if (conf.match(s).hasMatch()) {
            return;
        } else if ((m = move.match(s)).hasMatch()) {
            const bool absJ = m.captured(1) == QLatin1String("MoveAbsJ");
            if (!(absJ ? m_joints.contains(m.captured(2)) : m_targets.contains(m.captured(2))) ||
                !m_speeds.contains(m.captured(3)) || !m_tools.contains(m.captured(6)) ||
                !m_wobjs.contains(m.captured(7)))
                fail(line, QStringLiteral("undeclared data in: %1").arg(s));
            step.motion = m.captured(1);
            if (absJ) {
                step.jointsDeg = m_joints[m.captured(2)];
            } else {
                step.position = m_targets[m.captured(2)].position;
                step.rotation = m_targets[m.captured(2)].rotation;
                step.opticalAxis = step.rotation.col(2);
            }
            step.speedMmS = m_speeds[m.captured(3)];
            step.target = m.captured(5);             // the zone
            step.seconds = m.captured(4).toDouble(); // \T, 0 without
        } else if ((m = setDo.match(s)).hasMatch()) {
            step.kind = m.captured(2) == QLatin1String("1") ? Step::Kind::TriggerOn
                                                            : Step::Kind::TriggerOff;
            step.target = m.captured(1);
        } else if ((m = pulse.match(s)).hasMatch()) {
            step.kind = Step::Kind::Pulse;
            step.seconds = m.captured(1).toDouble();
            step.target = m.captured(2);
        } else if ((m = wait.match(s)).hasMatch()) {
            step.kind = Step::Kind::Wait;
            step.seconds = m.captured(1).toDouble();
        } else if ((m = call.match(s)).hasMatch()) {
            step.kind = Step::Kind::Call;
            step.target = m.captured(1);
        } else {
            fail(line, QStringLiteral("unknown statement: %1").arg(s));
        }
        m_p.steps.push_back(step);
    }

    Program& m_p;
    QString m_file;
    QMap<QString, Target> m_targets;
    QMap<QString, std::array<double, 6>> m_joints;
    QMap<QString, double> m_speeds;
    QStringList m_tools;
    QStringList m_wobjs;
};

} // namespace

Program readRapid(const QByteArray& mod, const QString& name) {
    Program program;
    RapidParser(program, name).read(mod);
    return program;
}

} // namespace geocover::testing
