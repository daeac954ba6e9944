// bench_report: turns the JSON files of the benchmark programs into docs/performance.md — every
// figure the issues set a target for, next to its target and, where one exists, the paper's
// approach and the ratio; then every benchmark run. Run by packaging/bench.sh:
//
//   bench_report -o docs/performance.md build/release/bench-results/*.json
//
// Only the part between the markers is rewritten when the file exists; prose around it stays.

#include "bench_results.h"
#include "report_targets.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QFile>
#include <QJsonArray>
#include <QSaveFile>
#include <QTextStream>
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <unistd.h>
#include <utility>

using namespace geocover::bench;

namespace {

const QString kBegin = QStringLiteral("<!-- performance:begin -->");
const QString kEnd = QStringLiteral("<!-- performance:end -->");

QString cpuModel() {
    QFile cpuinfo(QStringLiteral("/proc/cpuinfo"));
    if (cpuinfo.open(QIODevice::ReadOnly | QIODevice::Text)) {
        for (const QByteArray& line : cpuinfo.readAll().split('\n'))
            if (line.startsWith("model name"))
                return QString::fromUtf8(line.mid(line.indexOf(':') + 1)).trimmed();
    }
    return QStringLiteral("unknown CPU");
}

// "bench_geodesic 2.4, ..." and the highest of them.
std::pair<QString, double> loadAverages(const BenchResults& results) {
    QStringList parts;
    double highest = 0.0;
    for (const ProgramResults& p : results.programs()) {
        const QJsonArray load = p.context.value(QLatin1String("load_avg")).toArray();
        if (load.isEmpty())
            continue;
        parts << QStringLiteral("%1 %2").arg(p.program, formatNumber(load.at(0).toDouble(), 2));
        highest = std::max(highest, load.at(0).toDouble());
    }
    return {parts.join(QStringLiteral(", ")), highest};
}

QString machineSection(const BenchResults& results, const QString& buildType) {
    const QString runDate = results.programs().isEmpty()
                                ? QString()
                                : results.programs().first().context.value("date").toString();
    QString text;
    QTextStream out(&text);
    out << "* **Machine:** " << cpuModel() << ", " << sysconf(_SC_NPROCESSORS_ONLN)
        << " logical CPUs (nproc)\n";
    out << "* **Date:** " << runDate << " (report written "
        << QDateTime::currentDateTimeUtc().toString(Qt::ISODate) << ")\n";
    out << "* **Build type:** " << buildType << " (" << GEOCOVER_COMPILER << ")\n";
    const auto [loads, highest] = loadAverages(results);
    out << "* **Load average (1 min) when each program started:** " << loads
        << " (a running benchmark counts for about 1). ";
    if (highest > 1.5)
        out << "Other jobs shared the machine while these figures were taken, so wall-clock "
               "times are inflated; ";
    out << "**CPU time is reported** throughout. Where a benchmark runs on several threads "
           "(coverage's TBB loops, Embree's BVH build, all of `bench_load`) it is the CPU time "
           "of the whole process, summed over its threads: an upper bound of the wall time on "
           "an idle machine.\n";
    return text;
}

void writeTargets(QTextStream& out, const QList<TargetRow>& rows) {
    out << "| figure | GeoCover | target | status | paper's approach | ratio |\n";
    out << "|---|---|---|---|---|---|\n";
    for (const TargetRow& r : rows)
        out << "| " << r.what << " | " << r.measured << " | " << r.target << " | " << r.status
            << " | " << r.baseline << " | " << r.ratio << " |\n";
}

// Every run of every program: CPU and real time, iterations and the counters.
void writeAllRuns(QTextStream& out, const BenchResults& results) {
    static const QStringList kFixed = {"name",
                                       "family_index",
                                       "per_family_instance_index",
                                       "run_name",
                                       "run_type",
                                       "repetitions",
                                       "repetition_index",
                                       "threads",
                                       "iterations",
                                       "real_time",
                                       "cpu_time",
                                       "time_unit",
                                       "aggregate_name",
                                       "aggregate_unit"};
    for (const ProgramResults& p : results.programs()) {
        out << "\n### " << p.program << "\n\n";
        out << "| run | CPU | real | repetitions | CPU spread | counters |\n"
               "|---|---|---|---|---|---|\n";
        for (const QString& name : p.order) {
            QStringList counters;
            for (const QString& key : p.runs[name].first().keys())
                if (!kFixed.contains(key))
                    counters << key + "=" + formatCount(*results.value(p.program, name, key));
            const auto spread = results.spread(p.program, name, "cpu_time");
            out << "| `" << name << "` | " << formatMs(*results.value(p.program, name, "cpu_time"))
                << " | " << formatMs(*results.value(p.program, name, "real_time")) << " | "
                << p.runs[name].size() << " | "
                << (spread ? formatNumber(100 * *spread, 2) + " %" : QString()) << " | "
                << counters.join(", ") << " |\n";
        }
    }
}

QString generatedBlock(const BenchResults& results, const QString& buildType) {
    QString text;
    QTextStream out(&text);
    out << kBegin << "\n";
    out << machineSection(results, buildType) << "\n";
    out << "## Targets\n\n";
    writeTargets(out, targetRows(results));
    out << "\n## Every run\n\nMedians over the repetitions, times per iteration; CPU spread is "
           "(max − min) / median of the CPU time over the repetitions.\n";
    writeAllRuns(out, results);
    out << kEnd << "\n";
    return text;
}

QString defaultProse() {
    return QStringLiteral(
        "# Performance\n\n"
        "Generated by `packaging/bench.sh` (which runs every `tests/bench` program and then "
        "`bench_report`); only the part between the markers is rewritten.\n\n");
}

// The existing file's prose with the block between the markers replaced, or a new file.
QString merge(const QString& existing, const QString& block) {
    const qsizetype begin = existing.indexOf(kBegin);
    const qsizetype end = existing.indexOf(kEnd);
    if (begin < 0 || end < begin)
        return (existing.isEmpty() ? defaultProse() : existing + "\n") + block;
    return existing.left(begin) + block + existing.mid(end + kEnd.size() + 1);
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription("Writes docs/performance.md from benchmark JSON files.");
    parser.addHelpOption();
    const QCommandLineOption output({"o", "output"}, "Markdown file to write.", "FILE");
    const QCommandLineOption buildType("build-type", "Build type to state.", "TYPE",
                                       QStringLiteral(GEOCOVER_BUILD_TYPE));
    parser.addOptions({output, buildType});
    parser.addPositionalArgument("json", "Benchmark JSON files (--benchmark_out).", "FILE...");
    parser.process(app);
    if (!parser.isSet(output) || parser.positionalArguments().isEmpty()) {
        std::fprintf(stderr, "bench_report: need -o FILE and at least one JSON file\n");
        return 2;
    }
    try {
        const BenchResults results(parser.positionalArguments());
        QFile old(parser.value(output));
        const QString existing = old.open(QIODevice::ReadOnly | QIODevice::Text)
                                     ? QString::fromUtf8(old.readAll())
                                     : QString();
        QSaveFile file(parser.value(output));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
            throw std::runtime_error(parser.value(output).toStdString() + ": cannot write");
        file.write(merge(existing, generatedBlock(results, parser.value(buildType))).toUtf8());
        if (!file.commit())
            throw std::runtime_error(parser.value(output).toStdString() + ": cannot write");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_report: %s\n", e.what());
        return 1;
    }
    return 0;
}
