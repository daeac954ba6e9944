#pragma once

// The figures the issues set targets for, each read from the benchmark results: one row of
// docs/performance.md's target table per figure.

#include "bench_results.h"

#include <QList>
#include <QString>

namespace geocover::bench {

/// One row of the target table, every cell already formatted ("" where nothing applies).
struct TargetRow {
    QString what;     ///< the figure and which benchmark measures it
    QString measured; ///< GeoCover's figure, "not run" when its benchmark is missing
    QString target;
    QString status;   ///< "met", "**missed**" or ""
    QString baseline; ///< the paper's approach (tests/bench/paper_baseline.cpp)
    QString ratio;    ///< paper's approach ÷ GeoCover
};

/// The rows, in the order of the issues: preview, geodesics, coverage, travel, large files,
/// STEP import.
QList<TargetRow> targetRows(const BenchResults& results);

} // namespace geocover::bench
