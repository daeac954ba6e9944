# planning tests
geocover_add_test(test_footprint SOURCES test_footprint.cpp
                  LIBRARIES geocover::planning geocover::samples geocover_geometry_testkit)
geocover_add_test(test_coverage SOURCES test_coverage.cpp
                  LIBRARIES geocover::planning geocover::samples geocover_geometry_testkit)
geocover_add_test(test_coverage_model_cache SOURCES test_coverage_model_cache.cpp
                  LIBRARIES geocover::planning geocover_geometry_testkit)
geocover_add_test(test_coverage_occlusion_free SOURCES test_coverage_occlusion_free.cpp
                  LIBRARIES geocover::planning geocover::samples geocover_geometry_testkit)
geocover_add_test(test_node_insertion SOURCES test_node_insertion.cpp LIBRARIES geocover::planning geocover::samples)
geocover_add_test(test_node_insertion_batched SOURCES test_node_insertion_batched.cpp
                  LIBRARIES geocover::planning geocover::samples geocover_geometry_testkit)
geocover_add_test(test_complete_coverage SOURCES test_complete_coverage.cpp
                  LIBRARIES geocover::planning geocover::samples geocover_geometry_testkit)
geocover_add_test(test_set_cover_row_generation SOURCES test_set_cover_row_generation.cpp
                  LIBRARIES geocover::planning)
geocover_add_test(test_reachable_coverage SOURCES test_reachable_coverage.cpp
                  LIBRARIES geocover::planning geocover_geometry_testkit)
