# robot tests: models, kinematics against KDL and the published reference poses, reachability.
foreach(name test_robot_kinematics test_reachability test_arm_configuration test_base_placement)
    geocover_add_test(${name} SOURCES ${name}.cpp robot_test_support.h
                      LIBRARIES geocover::robot geocover::planning)
    target_compile_definitions(${name} PRIVATE
        GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
endforeach()

geocover_add_test(test_kinematics_plugins SOURCES test_kinematics_plugins.cpp robot_test_support.h
                  LIBRARIES geocover::host geocover::robot LABELS plugins)
target_compile_definitions(test_kinematics_plugins PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
add_dependencies(test_kinematics_plugins geocover_kinematics_opw geocover_kinematics_kdl)

geocover_add_test(test_reach_cli SOURCES test_reach_cli.cpp
                  LIBRARIES geocover::document geocover::planning LABELS cli)
add_dependencies(test_reach_cli geocover_cli geocover_kinematics_opw geocover_kinematics_kdl)

geocover_add_test(test_reachable_plan SOURCES test_reachable_plan.cpp robot_test_support.h
                  LIBRARIES geocover::robot geocover::planning geocover_geometry_testkit)
target_compile_definitions(test_reachable_plan PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")

geocover_add_test(test_reachable_cli SOURCES test_reachable_cli.cpp
                  LIBRARIES geocover::document LABELS cli TIMEOUT 600)
target_include_directories(test_reachable_cli PRIVATE "${PROJECT_SOURCE_DIR}/tests")
add_dependencies(test_reachable_cli geocover_cli geocover_kinematics_opw geocover_kinematics_kdl
                 geocover_coverage_geodesic geocover_criterion_direct)
