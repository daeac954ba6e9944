#include "bench_results.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace geocover::bench {
namespace {

double toMs(double value, const QString& unit) {
    if (unit == QLatin1String("ns"))
        return value * 1e-6;
    if (unit == QLatin1String("us"))
        return value * 1e-3;
    if (unit == QLatin1String("s"))
        return value * 1e3;
    return value; // "ms"
}

double median(QList<double> values) {
    std::sort(values.begin(), values.end());
    const qsizetype n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

ProgramResults readProgram(const QString& file) {
    QFile in(file);
    if (!in.open(QIODevice::ReadOnly))
        throw std::runtime_error(file.toStdString() + ": cannot open (" +
                                 in.errorString().toStdString() + ")");
    // Google Benchmark writes NaN and Infinity (a coefficient of variation of zeros), which
    // JSON has no words for: they are read as null.
    QString text = QString::fromUtf8(in.readAll());
    text.replace(QRegularExpression(QStringLiteral(":\\s*-?(NaN|Infinity)\\b")),
                 QStringLiteral(": null"));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &error);
    if (!doc.isObject())
        throw std::runtime_error(file.toStdString() + ": not a benchmark JSON file (" +
                                 error.errorString().toStdString() + ")");
    ProgramResults program;
    program.program = QFileInfo(file).completeBaseName();
    program.context = doc.object().value(QLatin1String("context")).toObject();
    for (const QJsonValue& entry : doc.object().value(QLatin1String("benchmarks")).toArray()) {
        const QJsonObject run = entry.toObject();
        // Aggregates (mean, median, stddev) are recomputed from the repetitions themselves.
        if (run.value(QLatin1String("run_type")).toString() != QLatin1String("iteration") ||
            run.contains(QLatin1String("error_occurred")))
            continue;
        const QString name = run.value(QLatin1String("run_name")).toString();
        if (!program.runs.contains(name))
            program.order << name;
        program.runs[name] << run;
    }
    return program;
}

} // namespace

BenchResults::BenchResults(const QStringList& files) {
    for (const QString& file : files)
        m_programs << readProgram(file);
}

const ProgramResults* BenchResults::program(const QString& name) const {
    for (const ProgramResults& p : m_programs)
        if (p.program == name)
            return &p;
    return nullptr;
}

QStringList BenchResults::find(const QString& program, const QString& pattern) const {
    QStringList names;
    const ProgramResults* p = this->program(program);
    if (!p)
        return names;
    const QRegularExpression re(pattern);
    for (const QString& name : p->order)
        if (re.match(name).hasMatch())
            names << name;
    return names;
}

QString BenchResults::first(const QString& program, const QString& pattern) const {
    const QStringList names = find(program, pattern);
    return names.isEmpty() ? QString() : names.first();
}

std::optional<double> BenchResults::value(const QString& program, const QString& run,
                                          const QString& field) const {
    const ProgramResults* p = this->program(program);
    if (!p || !p->runs.contains(run))
        return std::nullopt;
    const bool time = field == QLatin1String("cpu_time") || field == QLatin1String("real_time");
    QList<double> values;
    for (const QJsonObject& r : p->runs[run]) {
        if (!r.contains(field))
            continue;
        const double v = r.value(field).toDouble();
        values << (time ? toMs(v, r.value(QLatin1String("time_unit")).toString()) : v);
    }
    if (values.isEmpty())
        return std::nullopt;
    return median(values);
}

std::optional<double> BenchResults::spread(const QString& program, const QString& run,
                                           const QString& field) const {
    const ProgramResults* p = this->program(program);
    if (!p || p->runs.value(run).size() < 2)
        return std::nullopt;
    QList<double> values;
    for (const QJsonObject& r : p->runs[run])
        values << r.value(field).toDouble();
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    const double mid = median(values);
    return mid > 0 ? std::optional<double>((*high - *low) / mid) : std::nullopt;
}

QString formatNumber(double value, int digits) {
    if (!std::isfinite(value))
        return QStringLiteral("—");
    if (value == 0.0)
        return QStringLiteral("0");
    const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(value))));
    const int decimals = std::max(0, digits - 1 - magnitude);
    const double scale = std::pow(10.0, std::max(0, magnitude + 1 - digits));
    const double rounded = decimals > 0 ? value : std::round(value / scale) * scale;
    QLocale english(QLocale::English);
    return english.toString(rounded, 'f', decimals);
}

QString formatCount(double value) {
    if (std::isfinite(value) && value == std::round(value) && std::abs(value) < 1e15)
        return QLocale(QLocale::English).toString(static_cast<qint64>(value));
    return formatNumber(value, 4);
}

QString formatSpan(const QString& low, const QString& high) {
    if (low == high)
        return low;
    const qsizetype lowUnit = low.lastIndexOf(' ');
    const qsizetype highUnit = high.lastIndexOf(' ');
    if (lowUnit > 0 && highUnit > 0 && low.mid(lowUnit) == high.mid(highUnit))
        return low.left(lowUnit) + QStringLiteral("–") + high;
    if (low.endsWith(QStringLiteral("×")) && high.endsWith(QStringLiteral("×")))
        return low.chopped(1) + QStringLiteral("–") + high.mid(high.startsWith('~') ? 1 : 0);
    return low + QStringLiteral("–") + high;
}

QString formatMs(double ms) {
    if (ms >= 1000.0)
        return formatNumber(ms / 1000.0) + QStringLiteral(" s");
    return formatNumber(ms, ms < 1.0 ? 2 : 3) + QStringLiteral(" ms");
}

QString formatRate(double perSecond) {
    if (perSecond >= 1e6)
        return formatNumber(perSecond / 1e6) + QStringLiteral(" M/s");
    if (perSecond >= 1e3)
        return formatNumber(perSecond / 1e3) + QStringLiteral(" k/s");
    return formatNumber(perSecond) + QStringLiteral(" /s");
}

QString formatRatio(double ratio) {
    return QStringLiteral("~") + formatNumber(ratio, 2) + QStringLiteral("×");
}

} // namespace geocover::bench
