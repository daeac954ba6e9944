#!/usr/bin/env bash
# The performance suite in one command: builds every Google Benchmark program of tests/bench
# and bench_report in BUILD_DIR (default build/release, configured with the release preset if it
# is not yet), runs each program with JSON output into BUILD_DIR/bench-results/, and writes
# docs/performance.md (every figure the issues set a target for, its target, the paper-baseline
# ratio, then every run). 3-8 minutes on two cores, 2.5 of them running the benchmarks; the
# first run also writes bench_load's 1M- and 5M-triangle STL files into BUILD_DIR/bench-data/
# (300 MB).
#   packaging/bench.sh [BUILD_DIR]
# Environment: GEOCOVER_BENCH_REPETITIONS (default 3), GEOCOVER_JOBS (ninja -j, default nproc).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

build="${1:-$GEOCOVER_ROOT/build/release}"
repetitions="${GEOCOVER_BENCH_REPETITIONS:-3}"
programs=(bench_planning bench_geodesic bench_walk bench_coverage bench_travel bench_load bench_step)

geocover_install_packages
if [ ! -f "$build/build.ninja" ]; then
  echo "== configuring $build"
  if [ "$build" = "$GEOCOVER_ROOT/build/release" ]; then
    cmake --preset release -S "$GEOCOVER_ROOT" >/dev/null
  else
    cmake -S "$GEOCOVER_ROOT" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  fi
fi
echo "== building ${programs[*]} bench_report"
ninja -C "$build" -j "${GEOCOVER_JOBS:-$(nproc)}" "${programs[@]}" bench_report

results="$build/bench-results"
mkdir -p "$results"
rm -f "$results"/*.json
start=$SECONDS
echo "== running the benchmarks ($repetitions repetitions; load:$(cut -d' ' -f1-3 /proc/loadavg))"
for program in "${programs[@]}"; do
  echo "-- $program"
  "$build/bin/$program" --benchmark_repetitions="$repetitions" \
    --benchmark_out="$results/$program.json" --benchmark_out_format=json \
    --benchmark_counters_tabular=true >"$results/$program.txt"
done
echo "== $((SECONDS - start)) s; load:$(cut -d' ' -f1-3 /proc/loadavg)"

"$build/bin/bench_report" -o "$GEOCOVER_ROOT/docs/performance.md" "$results"/*.json
echo "== wrote docs/performance.md (console tables and JSON in $results)"
