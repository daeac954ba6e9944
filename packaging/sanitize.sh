#!/usr/bin/env bash
# Sanitizers and fuzzing (GitHub issue #8): builds the asan preset (clang, AddressSanitizer +
# UndefinedBehaviorSanitizer, libFuzzer coverage), runs the headless part of the test suite
# under the sanitizers with leak detection, then runs each fuzzer for a bounded time on a copy of
# its committed corpus. Exits non-zero on any test failure, sanitizer report, fuzzer crash, leak,
# timeout or out-of-memory.
#   GEOCOVER_FUZZ_SECONDS  seconds each fuzzer runs (default 45; 0 replays the corpus only)
#   GEOCOVER_JOBS          parallel build jobs (default: the number of cores)
#   packaging/sanitize.sh [extra ctest arguments]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

FUZZ_SECONDS="${GEOCOVER_FUZZ_SECONDS:-45}"
JOBS="${GEOCOVER_JOBS:-$(nproc)}"
BUILD_DIR="$GEOCOVER_ROOT/build/asan"
FUZZERS=(fuzz_stl fuzz_assimp fuzz_project fuzz_plugin_metadata)
# Everything headless: geometry, io, samples, planning, document (with the kill test and the
# project CLI), plugin API, plugins (STEP importer through OCCT, criteria), travel, post and the
# CLI. Left out: the viewport and GUI tests (Qt 3D/OpenGL is not what this run is about, and
# software GL under ASan is slow), the npm G-code reader (network) and the benchmarks; and
# test_panel_load, whose fingerprints of ray hits at exact ties (rays aimed at vertices) are the
# release build's floating point: the ASan build's -O1 code breaks some ties the other way.
TESTS=(
  test_mesh_core test_ray_caster test_ray_caster_quads test_surface_point test_geodesic_trace
  test_geodesic_curved test_geodesic_fuzz test_walk_order test_document_walk_order
  test_io_stl_reader test_io_mesh_reader test_io_stl_writer
  test_samples test_footprint test_coverage test_coverage_model_cache test_coverage_occlusion_free
  test_complete_coverage test_set_cover_row_generation
  test_node_insertion test_node_insertion_batched
  test_document_commands test_document_property test_document_file test_document_preview
  test_document_autosave test_document_kill test_project_cli test_document_zone
  test_document_cell test_document_background test_document_simulation
  test_plugin_metadata test_parameter_schema test_plugin_manager test_plugin_lookup
  test_step_importer test_criteria test_coverage_planners
  test_travel_planning test_travel_frames test_travel_plugins test_travel_cli
  test_post_processors test_cli test_report test_report_heatmap test_report_programs
  test_report_renderer_hook test_report_kept_samples
  test_document_exports
  test_collision test_sequencing test_controller_config test_playback test_simulate_cli
  test_export_robot_cli test_program_moves_cli test_reachability test_reachable_coverage
  test_reachable_plan test_document_reachable test_base_placement
)

# The same options as the asan test preset (CMakePresets.json); the suppressions file says why
# each entry is there (only third-party code, never GeoCover's).
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export ASAN_OPTIONS="$ASAN_OPTIONS:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$GEOCOVER_ROOT/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export QT_QPA_PLATFORM=offscreen
# Reports with function names and lines (llvm-14 from setup.sh; the unversioned name is optional).
if [ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
fi

seconds_since() { echo $(($(date +%s) - $1)); }

start=$(date +%s)
geocover_install_packages
geocover_build asan -j"$JOBS" "${TESTS[@]}" "${FUZZERS[@]}"
build_seconds=$(seconds_since "$start")

echo "== running ${#TESTS[@]} tests and the fuzz corpus replays under ASan+UBSan"
test_start=$(date +%s)
regex="^($(IFS='|'; echo "${TESTS[*]}")|fuzz_.*_corpus)\$"
(cd "$GEOCOVER_ROOT" && ctest --preset asan --timeout 900 -R "$regex" "$@")
test_seconds=$(seconds_since "$test_start")

fuzz_start=$(date +%s)
if [ "$FUZZ_SECONDS" -gt 0 ]; then
  work="$BUILD_DIR/fuzz-run"
  rm -rf "$work"
  mkdir -p "$work"
  for fuzzer in "${FUZZERS[@]}"; do
    echo "== $fuzzer: fuzzing for ${FUZZ_SECONDS} s"
    # A copy: libFuzzer adds every new interesting input to the corpus it is given.
    cp -r "$GEOCOVER_ROOT/tests/fuzz/corpus/$fuzzer" "$work/$fuzzer-corpus"
    mkdir -p "$work/$fuzzer-artifacts" "$work/tmp"
    args=(-max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
          -artifact_prefix="$work/$fuzzer-artifacts/" "$work/$fuzzer-corpus")
    # TMPDIR: fuzz_assimp's scratch file stays in the work folder even if the fuzzer dies.
    if ! (cd "$work" && TMPDIR="$work/tmp" "$BUILD_DIR/bin/$fuzzer" "${args[@]}" \
          >"$work/$fuzzer.log" 2>&1); then
      tail -n 60 "$work/$fuzzer.log"
      echo "== $fuzzer FAILED; the input is in $work/$fuzzer-artifacts/"
      echo "   replay it with: $BUILD_DIR/bin/$fuzzer <that file>"
      exit 1
    fi
    grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$work/$fuzzer.log" | tail -n 2 || true
  done
fi
fuzz_seconds=$(seconds_since "$fuzz_start")
echo "== sanitize.sh passed: build ${build_seconds} s, tests ${test_seconds} s," \
     "fuzzing ${fuzz_seconds} s, total $(seconds_since "$start") s"
