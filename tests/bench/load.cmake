# Large-file loading benchmark (included from tests/bench/CMakeLists.txt): read, clean-up,
# PanelMesh and ray index of 1M- and 5M-triangle binary STL files, with peak memory.
find_package(benchmark REQUIRED)
add_executable(bench_load ${CMAKE_CURRENT_LIST_DIR}/bench_load.cpp)
target_link_libraries(bench_load PRIVATE geocover::geometry geocover::io geocover::samples
                                         benchmark::benchmark)
# The generated STL files (300 MB) stay in the build tree, made on first use.
target_compile_definitions(bench_load PRIVATE
    GEOCOVER_BENCH_DATA_DIR="${PROJECT_BINARY_DIR}/bench-data")
geocover_set_warnings(bench_load)
