#pragma once

// Google Benchmark JSON output (--benchmark_out_format=json) read back for bench_report: the
// runs of every program by name, repetitions folded into their median.

#include <QJsonObject>
#include <QList>
#include <QMap>
#include <QString>
#include <QStringList>
#include <optional>

namespace geocover::bench {

/// One benchmark program's results file.
struct ProgramResults {
    QString program;                        ///< "bench_geodesic", from the file name
    QJsonObject context;                    ///< date, num_cpus, load_avg, ...
    QStringList order;                      ///< run names in the order they ran
    QMap<QString, QList<QJsonObject>> runs; ///< run name -> its repetitions
};

class BenchResults {
public:
    /// Reads the files; throws std::runtime_error naming a file that is missing or not JSON.
    explicit BenchResults(const QStringList& files);

    const QList<ProgramResults>& programs() const { return m_programs; }
    const ProgramResults* program(const QString& name) const;

    /// Names of program's runs that match the regular expression, in run order.
    QStringList find(const QString& program, const QString& pattern) const;
    /// The median over repetitions of a field: "cpu_time" and "real_time" in milliseconds,
    /// anything else (a counter) as stored. Nothing when the run or field is missing.
    std::optional<double> value(const QString& program, const QString& run,
                                const QString& field) const;
    /// (max − min) / median of a field over the repetitions; nothing with fewer than two.
    std::optional<double> spread(const QString& program, const QString& run,
                                 const QString& field) const;
    /// The first run matching pattern, or an empty string.
    QString first(const QString& program, const QString& pattern) const;

private:
    QList<ProgramResults> m_programs;
};

/// "0.27 ms", "3.3 ms", "1.23 s".
QString formatMs(double ms);
/// "11.8 M/s", "2.7 k/s", "410 /s".
QString formatRate(double perSecond);
/// Two significant digits with thousands separators: "~3,100×".
QString formatRatio(double ratio);
/// A plain number with `digits` significant digits, thousands separated.
QString formatNumber(double value, int digits = 3);
/// A whole number as it is ("10,162"); other values as formatNumber(value, 4).
QString formatCount(double value);
/// "low–high", the unit written once when both share it ("10.1–15.1 M/s").
QString formatSpan(const QString& low, const QString& high);

} // namespace geocover::bench
