# Tests for the plugins. The STEP importer test writes its CAD files with OpenCASCADE itself, so
# it is the one test that finds OCCT (here, not higher up: its config adds compile definitions
# to the calling directory). The plugin itself is loaded through PluginManager, never linked.
find_package(OpenCASCADE REQUIRED)

geocover_add_test(test_step_importer SOURCES test_step_importer.cpp occt_fixtures.cpp
                  LIBRARIES geocover::host TKSTEP TKIGES TKXSBase TKPrim TKGeomAlgo
                            TKTopAlgo TKBRep TKG3d TKG2d TKGeomBase TKMath TKernel
                  LABELS plugins)
target_include_directories(test_step_importer SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
set_target_properties(test_step_importer PROPERTIES AUTOMOC ON)
add_dependencies(test_step_importer geocover_importer_step)
# Under ASan: full malloc stacks (OCCT has no frame pointers), so that tests/fuzz/lsan.supp can
# name the OCCT functions whose leaks it suppresses. Other builds ignore ASAN_OPTIONS.
set_property(TEST test_step_importer APPEND PROPERTY ENVIRONMENT_MODIFICATION
             "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")

geocover_add_test(test_criteria SOURCES test_criteria.cpp
                  LIBRARIES geocover::host geocover::planning geocover::samples
                  LABELS plugins)
add_dependencies(test_criteria geocover_criterion_indirect geocover_criterion_direct)

geocover_add_test(test_coverage_planners SOURCES test_coverage_planners.cpp
                  LIBRARIES geocover::host geocover::planning geocover_geometry_testkit
                  LABELS plugins TIMEOUT 300)
add_dependencies(test_coverage_planners geocover_coverage_geodesic geocover_coverage_optimise
                 geocover_criterion_direct)
