# Geometry tests. Analytic test meshes and the trace invariants live in a small helper library
# shared by the tests here and the benchmarks in tests/bench.
add_library(geocover_geometry_testkit STATIC test_meshes.cpp trace_checks.cpp)
target_include_directories(geocover_geometry_testkit PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(geocover_geometry_testkit PUBLIC geocover::geometry)
geocover_set_warnings(geocover_geometry_testkit)

# The reference panels join the corpus as soon as the samples library exists.
set(GEOCOVER_GEODESIC_TEST_LIBRARIES geocover::geometry geocover_geometry_testkit)
if(TARGET geocover::samples)
    list(APPEND GEOCOVER_GEODESIC_TEST_LIBRARIES geocover::samples)
endif()

geocover_add_test(test_surface_point
    SOURCES test_surface_point.cpp
    LIBRARIES ${GEOCOVER_GEODESIC_TEST_LIBRARIES}
    LABELS geometry)
geocover_add_test(test_geodesic_trace
    SOURCES test_geodesic_trace.cpp
    LIBRARIES ${GEOCOVER_GEODESIC_TEST_LIBRARIES}
    LABELS geometry)
geocover_add_test(test_geodesic_curved
    SOURCES test_geodesic_curved.cpp
    LIBRARIES ${GEOCOVER_GEODESIC_TEST_LIBRARIES}
    LABELS geometry)
geocover_add_test(test_geodesic_fuzz
    SOURCES test_geodesic_fuzz.cpp
    LIBRARIES ${GEOCOVER_GEODESIC_TEST_LIBRARIES}
    LABELS geometry
    TIMEOUT 120)
geocover_add_test(test_walk_order
    SOURCES test_walk_order.cpp
    LIBRARIES ${GEOCOVER_GEODESIC_TEST_LIBRARIES}
    LABELS geometry)
if(TARGET geocover::samples)
    foreach(test test_surface_point test_geodesic_trace test_geodesic_curved
                 test_geodesic_fuzz test_walk_order)
        target_compile_definitions(${test} PRIVATE GEOCOVER_HAVE_SAMPLES=1)
    endforeach()
endif()

geocover_add_test(test_mesh_core SOURCES test_mesh_core.cpp LIBRARIES geocover::geometry
    LABELS geometry)
geocover_add_test(test_ray_caster SOURCES test_ray_caster.cpp LIBRARIES geocover::geometry
    LABELS geometry)
# The quad layout's pairing is an internal of geometry (src/detail), tested directly.
geocover_add_test(test_ray_caster_quads SOURCES test_ray_caster_quads.cpp
    LIBRARIES geocover::geometry geocover_geometry_testkit LABELS geometry)
target_include_directories(test_ray_caster_quads PRIVATE "${PROJECT_SOURCE_DIR}/core/geometry/src")
