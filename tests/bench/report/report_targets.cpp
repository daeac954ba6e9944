#include "report_targets.h"

#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace geocover::bench {
namespace {

const QString kNotRun = QStringLiteral("not run");

QString status(bool met) {
    return met ? QStringLiteral("met") : QStringLiteral("**missed**");
}

struct Range {
    double low = INFINITY;
    double high = -INFINITY;
    void add(double v) {
        low = std::min(low, v);
        high = std::max(high, v);
    }
    bool empty() const { return low > high; }
};

// ---- one preview (bench_planning) ----

TargetRow previewRow(const BenchResults& r, int density, const QString& size, double targetMs) {
    TargetRow row;
    row.what = QStringLiteral("One preview (node insertion), `cylinder-cutouts`, direct, pf 1.1, "
                              "%1 (`bench_planning`)")
                   .arg(size);
    const QString run =
        r.first("bench_planning", QStringLiteral("^BM_Preview/%1(/|$)").arg(density));
    const auto ms = r.value("bench_planning", run, "cpu_time");
    row.target = targetMs > 0 ? QStringLiteral("< %1 ms").arg(targetMs) : QString();
    if (!ms) {
        row.measured = kNotRun;
        return row;
    }
    row.measured =
        QStringLiteral("%1 (%2 nodes, %3 triangles)")
            .arg(formatMs(*ms), formatCount(r.value("bench_planning", run, "nodes").value_or(NAN)),
                 formatCount(r.value("bench_planning", run, "triangles").value_or(NAN)));
    if (targetMs > 0)
        row.status = status(*ms < targetMs);
    const QString paper =
        r.first("bench_planning", QStringLiteral("^BM_PaperPreview/%1(/|$)").arg(density));
    if (const auto base = r.value("bench_planning", paper, "cpu_time")) {
        row.baseline = formatMs(*base);
        row.ratio = formatRatio(*base / *ms);
    }
    return row;
}

// ---- geodesics (bench_geodesic) ----

struct TraceKey {
    QString panel;
    QString length;
    bool operator<(const TraceKey& o) const {
        return std::tie(panel, length) < std::tie(o.panel, o.length);
    }
};

// faces/s of every trace (or baseline) run at one mesh size, by panel and length.
QMap<TraceKey, double> faceRates(const BenchResults& r, const QString& kind, int triangles) {
    QMap<TraceKey, double> rates;
    const QRegularExpression re(
        QStringLiteral("^%1/([^/]+)/tris:%2/L:(\\d+)").arg(kind).arg(triangles));
    for (const QString& run : r.find("bench_geodesic", re.pattern())) {
        const auto match = re.match(run);
        if (const auto v = r.value("bench_geodesic", run, "faces/s"))
            rates[{match.captured(1), match.captured(2)}] = *v;
    }
    return rates;
}

TargetRow geodesicRow(const BenchResults& r, int triangles, const QString& size) {
    TargetRow row;
    row.what = QStringLiteral("Geodesic tracing, faces crossed per second, %1 (`bench_geodesic`: "
                              "3 panels, L 100 and 1000 mm)")
                   .arg(size);
    const QMap<TraceKey, double> ours = faceRates(r, "trace", triangles);
    const QMap<TraceKey, double> paper = faceRates(r, "baseline", triangles);
    Range rate, base, ratio;
    for (auto it = ours.begin(); it != ours.end(); ++it) {
        rate.add(it.value());
        if (paper.contains(it.key())) {
            base.add(paper[it.key()]);
            ratio.add(it.value() / paper[it.key()]);
        }
    }
    if (triangles == 10000) {
        row.target = QStringLiteral("> 1 M/s");
        if (!rate.empty())
            row.status = status(rate.low > 1e6);
    }
    row.measured = rate.empty() ? kNotRun : formatSpan(formatRate(rate.low), formatRate(rate.high));
    if (!base.empty()) {
        row.baseline = formatSpan(formatRate(base.low), formatRate(base.high));
        row.ratio = formatSpan(formatRatio(ratio.low), formatRatio(ratio.high));
    }
    return row;
}

// The cost of a trace must not depend on the mesh size at equal triangle size.
TargetRow equalSizeRow(const BenchResults& r) {
    TargetRow row;
    row.what = QStringLiteral("Geodesic, 200 mm traces on 10 mm grid cells, growing panel "
                              "(`bench_geodesic`, flat-grid-10mm-cells)");
    row.target = QStringLiteral("faces per trace independent of the mesh size");
    QStringList perTrace, tris, rates;
    Range faces;
    for (const QString& run : r.find("bench_geodesic", "^trace/flat-grid-10mm-cells/")) {
        const double f = r.value("bench_geodesic", run, "faces/trace").value_or(NAN);
        faces.add(f);
        perTrace << formatNumber(f);
        tris << formatNumber(r.value("bench_geodesic", run, "mesh_tris").value_or(NAN), 2);
        rates << formatRate(r.value("bench_geodesic", run, "faces/s").value_or(NAN));
    }
    if (faces.empty()) {
        row.measured = kNotRun;
        return row;
    }
    row.measured = QStringLiteral("%1 faces a trace at %2 triangles (%3)")
                       .arg(perTrace.join(" / "), tris.join(" / "), rates.join(" / "));
    row.status = status(faces.high <= 1.01 * faces.low);
    return row;
}

// ---- the walk alone (bench_walk) ----

// faces/s of a bench_walk run: kind "walk", "walk-batch" or "halfedge-baseline"; `extra` the
// rest of its name after the order (layout or batch size).
std::optional<double> walkRate(const BenchResults& r, const QString& kind, int cells, int shuffled,
                               const QString& extra) {
    const QString run = r.first("bench_walk", QStringLiteral("^%1/cylinder/cells:%2/shuffled:%3/%4")
                                                  .arg(kind)
                                                  .arg(cells)
                                                  .arg(shuffled)
                                                  .arg(extra));
    return r.value("bench_walk", run, "faces/s");
}

// Issue #18: the walk at 2M triangles within 1.5 x of its rate at 20k, in row order and in a
// scanner's shuffled order. `batch` 0 reads the one-at-a-time walk at 2M, else traceGeodesics
// in batches of that size (against the one-at-a-time rate at 20k, the faster one there).
TargetRow walkRow(const BenchResults& r, int batch) {
    TargetRow row;
    row.what = batch == 0 ? QStringLiteral("Geodesic walk alone, one trace at a time, 2M against "
                                           "20k triangles, row order / shuffled (`bench_walk`)")
                          : QStringLiteral("The same, the 2M traces in batches of %1 "
                                           "(`traceGeodesics`) against one at a time at 20k")
                                .arg(batch);
    row.target = QStringLiteral("2M within 1.5 × of 20k");
    QStringList small, large, slowdown, base, ratios;
    bool met = true;
    for (const int shuffled : {0, 1}) {
        const auto at20k = walkRate(r, "walk", 100, shuffled, "layout:-1");
        const auto at2m = batch == 0 ? walkRate(r, "walk", 1000, shuffled, "layout:-1")
                                     : walkRate(r, "walk-batch", 1000, shuffled,
                                                QStringLiteral("batch:%1").arg(batch));
        if (!at20k || !at2m) {
            row.measured = kNotRun;
            return row;
        }
        small << formatRate(*at20k);
        large << formatRate(*at2m);
        slowdown << formatRatio(*at20k / *at2m);
        met = met && *at20k <= 1.5 * *at2m;
        if (batch != 0)
            continue;
        for (const int cells : {100, 1000})
            if (const auto b = walkRate(r, "halfedge-baseline", cells, shuffled, "layout:-1")) {
                base << formatRate(*b);
                ratios << formatRatio(*(cells == 100 ? at20k : at2m) / *b);
            }
    }
    row.measured = QStringLiteral("%1 at 20k, %2 at 2M: %3 slower")
                       .arg(small.join(" / "), large.join(" / "), slowdown.join(" / "));
    row.status = status(met);
    if (!base.isEmpty()) {
        row.baseline = QStringLiteral("plain half-edge walk: %1 (20k, 2M row; 20k, 2M shuffled)")
                           .arg(base.join(" / "));
        row.ratio = ratios.join(" / ");
    }
    return row;
}

// faces/s of bench_planning's insert/cylinder: node insertion over the same cylinder, `batch`
// parents a trace call (-1 the whole front, the default; 0 one trace at a time).
std::optional<double> insertionRate(const BenchResults& r, int cells, int batch) {
    const QString run =
        r.first("bench_planning",
                QStringLiteral("^insert/cylinder/cells:%1/batch:%2(/|$)").arg(cells).arg(batch));
    return r.value("bench_planning", run, "faces/s");
}

// Issue #18's tracing target from the product's own tracer: node insertion, which traces its
// front in batches, at 2M against 20k (where it runs the same path: no walk layout's batches).
TargetRow insertionRow(const BenchResults& r) {
    TargetRow row;
    row.what = QStringLiteral("Node insertion's tracing rate (the planners' tracer, the front "
                              "in batches), 2M against 20k triangles (`bench_planning`, "
                              "insert/cylinder)");
    row.target = QStringLiteral("2M within 1.5 × of 20k");
    const auto at20k = insertionRate(r, 100, -1);
    const auto at2m = insertionRate(r, 1000, -1);
    if (!at20k || !at2m) {
        row.measured = kNotRun;
        return row;
    }
    row.measured = QStringLiteral("%1 at 20k, %2 at 2M: %3 slower")
                       .arg(formatRate(*at20k), formatRate(*at2m), formatRatio(*at20k / *at2m));
    if (const auto single = insertionRate(r, 1000, 0))
        row.measured += QStringLiteral(" (one trace at a time at 2M: %1, %2)")
                            .arg(formatRate(*single), formatRatio(*at20k / *single));
    row.status = status(*at20k <= 1.5 * *at2m);
    return row;
}

// ---- coverage (bench_coverage) and travel (bench_travel) ----

// targetMs 0: no target.
TargetRow timedRow(const BenchResults& r, const QString& program, const QString& pattern,
                   const QString& what, double targetMs) {
    TargetRow row;
    row.what = what;
    if (targetMs > 0)
        row.target = targetMs >= 1000 ? QStringLiteral("< %1 s").arg(targetMs / 1000)
                                      : QStringLiteral("< %1 ms").arg(targetMs);
    const QString run = r.first(program, pattern);
    const auto cpu = r.value(program, run, "cpu_time");
    if (!cpu) {
        row.measured = kNotRun;
        return row;
    }
    row.measured = QStringLiteral("%1 CPU (%2 wall)")
                       .arg(formatMs(*cpu), formatMs(*r.value(program, run, "real_time")));
    if (const auto covered = r.value(program, run, "coverage"))
        row.measured += QStringLiteral(", %1 % covered").arg(formatNumber(100 * *covered));
    if (targetMs > 0)
        row.status = status(*cpu < targetMs);
    return row;
}

TargetRow gridTourRow(const BenchResults& r) {
    TargetRow row = timedRow(r, "bench_travel", "^BM_TspGrid(/|$)",
                             "TSP over a scrambled 40 × 25 grid (`bench_travel`)", 0);
    const QString run = r.first("bench_travel", "^BM_TspGrid(/|$)");
    const auto cost = r.value("bench_travel", run, "cost_mm");
    const auto optimum = r.value("bench_travel", run, "optimum_mm");
    if (cost && optimum) {
        row.target = QStringLiteral("the optimal tour");
        row.measured +=
            QStringLiteral(", tour %1 × the optimum").arg(formatNumber(*cost / *optimum, 4));
        row.status = status(*cost <= *optimum * 1.0001);
    }
    return row;
}

// ---- large files (bench_load) ----

std::optional<double> loadValue(const BenchResults& r, int millions, const QString& field) {
    const QString run =
        r.first("bench_load", "^BM_Load/tris:" + QString::number(millions * 1000000) + "/");
    return r.value("bench_load", run, field);
}

TargetRow loadRow(const BenchResults& r, int millions) {
    TargetRow row;
    row.what = QStringLiteral("Opening a %1M-triangle binary STL: read, clean-up, PanelMesh with "
                              "topology and Embree scene (`bench_load`)")
                   .arg(millions);
    const auto phase = [&](const char* field) { return loadValue(r, millions, field); };
    const auto read = phase("read_s"), cleanup = phase("cleanup_s"), panel = phase("panel_s");
    const auto peak = phase("peak_B_per_tri");
    if (!read || !cleanup || !panel || !peak) {
        row.measured = kNotRun;
        return row;
    }
    // BM_Load's own CPU time also holds the walk layout, built after the open (the GUI builds it
    // on a worker once the panel shows): the open is the sum of the phases up to the ray index.
    const double openS = *read + *cleanup + *panel + phase("rayindex_s").value_or(0.0);
    const auto seconds = [](std::optional<double> v) { return formatNumber(v.value_or(NAN), 2); };
    row.measured =
        QStringLiteral("%1 CPU to the ray index (read %2, clean-up %3, PanelMesh with its ray "
                       "index %4 s; %5 s wall); peak %6 MB = **%7 bytes/triangle**, %8 once "
                       "loaded; then the walk layout %9 s CPU, %10 bytes/triangle more")
            .arg(formatMs(1000.0 * openS), seconds(read), seconds(cleanup), seconds(panel),
                 seconds(phase("open_wall_s")), formatNumber(phase("peak_MB").value_or(NAN)),
                 formatNumber(*peak), formatNumber(phase("resident_B_per_tri").value_or(NAN)),
                 seconds(phase("walk_s")))
            .arg(formatNumber(phase("walk_B_per_tri").value_or(NAN)));
    row.target = QStringLiteral("bounded memory (bytes per triangle)");
    if (millions == 5) { // issue #18
        row.target = QStringLiteral("≤ 3 s CPU, ≤ 200 bytes/triangle");
        row.status = status(openS <= 3.0 && *peak <= 200.0);
        return row;
    }
    const auto small = loadValue(r, 1, "peak_B_per_tri");
    if (millions > 1 && small) {
        // Bounded: the peak grows with the triangle count, not faster.
        row.status =
            status(*peak <= 1.15 * *small) + QStringLiteral(" (%1 → %2 B/triangle from 1M)")
                                                 .arg(formatNumber(*small), formatNumber(*peak));
    }
    return row;
}

// ---- STEP import (bench_step) ----

TargetRow stepRow(const BenchResults& r) {
    TargetRow row;
    row.what = QStringLiteral("Opening a STEP wing skin, 2 B-spline faces, 2.5 × 3 m: read, "
                              "parallel mesh, area check, weld, clean-up (`bench_step`)");
    row.target = QStringLiteral("≤ 1 s wall, area within 0.05 % of the B-rep");
    const QString run = r.first("bench_step", "^BM_StepOpen/");
    const auto cpu = r.value("bench_step", run, "cpu_time");
    const auto wall = r.value("bench_step", run, "real_time");
    const auto error = r.value("bench_step", run, "area_err_pct");
    if (!cpu || !wall || !error) {
        row.measured = kNotRun;
        return row;
    }
    row.measured = QStringLiteral("%1 CPU (%2 wall), %3 triangles, area %4 % off")
                       .arg(formatMs(*cpu), formatMs(*wall),
                            formatCount(r.value("bench_step", run, "triangles").value_or(NAN)),
                            formatNumber(*error, 2));
    const QString before = r.first("bench_step", "^BM_StepMeshBefore/");
    if (const auto old = r.value("bench_step", before, "cpu_time"))
        row.measured +=
            QStringLiteral("; before (sequential, 0.1 mm): %1 CPU (%2 wall), %3 triangles")
                .arg(formatMs(*old),
                     formatMs(r.value("bench_step", before, "real_time").value_or(NAN)),
                     formatCount(r.value("bench_step", before, "triangles").value_or(NAN)));
    row.status = status(*wall <= 1000.0 && *error < 0.05);
    return row;
}

} // namespace

QList<TargetRow> targetRows(const BenchResults& r) {
    QList<TargetRow> rows;
    rows << previewRow(r, 100, "~10k triangles", 5) << previewRow(r, 1000, "~100k triangles", 0)
         << previewRow(r, 10000, "~1M triangles, after load", 50);
    rows << geodesicRow(r, 10000, "~10k triangles") << geodesicRow(r, 100000, "~100k triangles")
         << geodesicRow(r, 1000000, "~1M triangles") << equalSizeRow(r);
    rows << walkRow(r, 0) << walkRow(r, 64) << insertionRow(r);
    rows << timedRow(r, "bench_coverage", "^BM_Coverage/1000000/400/",
                     "Coverage of 400 viewpoints on a 1M-triangle hemisphere, occlusion on "
                     "(`bench_coverage`; issue #18's target, #8's was < 1 s)",
                     150)
         << timedRow(r, "bench_coverage", "^BM_CoverageOnModel/1000000/400/",
                     "The same on the samples the Document keeps between evaluations "
                     "(`bench_coverage`)",
                     0)
         << timedRow(r, "bench_coverage", "^BM_PanelMeshAndRayIndex/1000000/",
                     "Cold start before coverage: PanelMesh and Embree index, 1M triangles "
                     "(`bench_coverage`)",
                     0);
    rows << timedRow(r, "bench_travel", "^BM_TspHemisphere/1000(/|$)",
                     "TSP over 1,000 viewpoints, hemisphere (`bench_travel`)", 1000)
         << gridTourRow(r);
    rows << loadRow(r, 1) << loadRow(r, 5);
    rows << stepRow(r);
    return rows;
}

} // namespace geocover::bench
