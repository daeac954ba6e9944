# Robot kinematics benchmarks (include from tests/bench/CMakeLists.txt): OPW and KDL inverse
# kinematics, reachability of 1,000 viewpoints, base placement.
find_package(benchmark REQUIRED)
add_executable(bench_robot ${CMAKE_CURRENT_LIST_DIR}/bench_robot.cpp)
target_link_libraries(bench_robot PRIVATE geocover::robot benchmark::benchmark)
target_compile_definitions(bench_robot PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
geocover_set_warnings(bench_robot)
