# tests for geocover::io — fixtures are generated in temporary directories by the tests
# themselves (io_test_util), plus the real third-party meshes in the shared data folder.
add_library(geocover_io_test_util STATIC io_test_util.cpp)
target_link_libraries(geocover_io_test_util PUBLIC geocover::geometry Qt6::Core Qt6::Test)
geocover_set_warnings(geocover_io_test_util)

geocover_add_test(test_io_stl_reader SOURCES test_stl_reader.cpp
                  LIBRARIES geocover::io geocover_io_test_util LABELS io)
geocover_add_test(test_io_mesh_reader SOURCES test_mesh_reader.cpp
                  LIBRARIES geocover::io geocover_io_test_util LABELS io)
geocover_add_test(test_io_stl_writer SOURCES test_stl_writer.cpp
                  LIBRARIES geocover::io geocover_io_test_util LABELS io)
# Opening a panel gives the same answers, bit for bit, as before issue #18's faster load.
if(TARGET geocover::samples)
    geocover_add_test(test_panel_load SOURCES test_panel_load.cpp
                      LIBRARIES geocover::io geocover::geometry geocover::samples
                                geocover_geometry_testkit
                      LABELS io geometry)
endif()
