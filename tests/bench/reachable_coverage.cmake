# Reachable coverage benchmarks (include from tests/bench/CMakeLists.txt): the reach filter per
# candidate, with and without the collision check, the admissible zone, gap filling with it.
find_package(benchmark REQUIRED)
add_executable(bench_reachable_coverage ${CMAKE_CURRENT_LIST_DIR}/bench_reachable_coverage.cpp)
target_link_libraries(bench_reachable_coverage PRIVATE geocover::document geocover::robot
                      geocover::planning geocover_geometry_testkit benchmark::benchmark)
target_compile_definitions(bench_reachable_coverage PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
geocover_set_warnings(bench_reachable_coverage)
