# Google Benchmark suites, one executable per area. Not run by ctest (timings are not tests):
# build and run them by hand, e.g. `bench_geodesic --benchmark_counters_tabular=true`, or all
# of them with packaging/bench.sh, which writes docs/performance.md through bench_report.
find_package(benchmark REQUIRED)

if(TARGET geocover::samples AND TARGET geocover_geometry_testkit)
    # The paper's whole-mesh-search approach, the side-by-side baseline of two benchmarks.
    add_library(geocover_paper_baseline STATIC paper_baseline.cpp)
    target_link_libraries(geocover_paper_baseline PUBLIC geocover::geometry)
    target_include_directories(geocover_paper_baseline PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    geocover_set_warnings(geocover_paper_baseline)

    # The panels and random starts bench_geodesic and bench_walk share.
    add_library(geocover_bench_workloads STATIC bench_workloads.cpp)
    target_link_libraries(geocover_bench_workloads PUBLIC geocover::geometry)
    target_include_directories(geocover_bench_workloads PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    geocover_set_warnings(geocover_bench_workloads)

    add_executable(bench_geodesic bench_geodesic.cpp)
    target_link_libraries(bench_geodesic PRIVATE geocover::geometry geocover::samples
                                                 geocover_paper_baseline
                                                 geocover_geometry_testkit geocover_bench_workloads
                                                 benchmark::benchmark)
    geocover_set_warnings(bench_geodesic)

    # The walk alone against a plain half-edge walk of the same algorithm (issue #18).
    add_executable(bench_walk bench_walk.cpp halfedge_baseline.cpp)
    target_link_libraries(bench_walk PRIVATE geocover::geometry geocover_geometry_testkit
                                             geocover_bench_workloads benchmark::benchmark)
    geocover_set_warnings(bench_walk)
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/coverage.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/load.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/report.cmake)
# Its own directory: it finds OpenCASCADE, which must not leak into the other benchmarks.
if(TARGET geocover_importer_step)
    add_subdirectory(step)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/travel.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/travel.cmake)
endif()

if(TARGET geocover_paper_baseline)
    add_executable(bench_planning bench_planning.cpp)
    target_link_libraries(bench_planning PRIVATE geocover::planning geocover::samples
                          geocover::host geocover_paper_baseline geocover_geometry_testkit
                          benchmark::benchmark Qt6::Core)
    target_compile_definitions(bench_planning PRIVATE
        GEOCOVER_PLUGIN_DIR="${GEOCOVER_PLUGIN_BUILD_DIR}")
    add_dependencies(bench_planning geocover_criterion_direct)
    geocover_set_warnings(bench_planning)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/bench_robot.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/bench_motion.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/reachable_coverage.cmake)
