# Robot motion benchmarks (include from tests/bench/CMakeLists.txt): collision checks of one
# pose against a 100k-triangle panel; sequencing and checking of a 500-viewpoint program.
find_package(benchmark REQUIRED)
add_executable(bench_motion ${CMAKE_CURRENT_LIST_DIR}/bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE geocover::motion geocover::robot benchmark::benchmark)
target_compile_definitions(bench_motion PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
geocover_set_warnings(bench_motion)
