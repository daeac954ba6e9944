# Coverage and footprint benchmark (included from tests/bench/CMakeLists.txt).
find_package(benchmark REQUIRED)
add_executable(bench_coverage ${CMAKE_CURRENT_LIST_DIR}/bench_coverage.cpp)
target_link_libraries(bench_coverage PRIVATE geocover::planning geocover::samples
                                             benchmark::benchmark)
geocover_set_warnings(bench_coverage)

add_executable(bench_complete_coverage ${CMAKE_CURRENT_LIST_DIR}/bench_complete_coverage.cpp)
target_link_libraries(bench_complete_coverage PRIVATE geocover::planning geocover::samples
                                                      geocover::io benchmark::benchmark)
geocover_set_warnings(bench_complete_coverage)
