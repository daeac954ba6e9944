# Opening a two-face B-spline wing skin STEP file (2.5 x 3 m) through the STEP/IGES importer
# plugin, against the former sequential 0.1 mm tessellation. In its own folder because it is a
# benchmark that finds OpenCASCADE, whose config adds compile definitions to the calling
# directory (BUILD-NOTES); it writes its input with the importer test's OCCT fixtures.
find_package(OpenCASCADE REQUIRED)
find_package(benchmark REQUIRED)
add_executable(bench_step bench_step.cpp ${PROJECT_SOURCE_DIR}/tests/plugins/occt_fixtures.cpp)
target_link_libraries(bench_step PRIVATE geocover::host benchmark::benchmark Qt6::Core
                      TKSTEP TKIGES TKXSBase TKMesh TKGeomAlgo TKTopAlgo TKBRep TKG3d TKG2d
                      TKGeomBase TKMath TKernel)
target_include_directories(bench_step PRIVATE "${PROJECT_SOURCE_DIR}/tests/plugins")
target_include_directories(bench_step SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
target_compile_definitions(bench_step PRIVATE GEOCOVER_PLUGIN_DIR="${GEOCOVER_PLUGIN_BUILD_DIR}")
add_dependencies(bench_step geocover_importer_step)
geocover_set_warnings(bench_step)
