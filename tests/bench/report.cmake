# bench_report (included from tests/bench/CMakeLists.txt): writes docs/performance.md from the
# benchmark programs' JSON files; packaging/bench.sh runs everything and then this.
add_executable(bench_report
    ${CMAKE_CURRENT_LIST_DIR}/report/bench_report.cpp
    ${CMAKE_CURRENT_LIST_DIR}/report/bench_results.cpp
    ${CMAKE_CURRENT_LIST_DIR}/report/bench_results.h
    ${CMAKE_CURRENT_LIST_DIR}/report/report_targets.cpp
    ${CMAKE_CURRENT_LIST_DIR}/report/report_targets.h)
target_link_libraries(bench_report PRIVATE Qt6::Core)
# The build type and compiler the benchmarks of this build tree were compiled with.
target_compile_definitions(bench_report PRIVATE
    GEOCOVER_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
    GEOCOVER_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
geocover_set_warnings(bench_report)
