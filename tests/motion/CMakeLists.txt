# motion tests: collision checks, timing and sequencing against analytic answers.
foreach(name test_collision test_sequencing test_controller_config test_playback)
    geocover_add_test(${name} SOURCES ${name}.cpp motion_test_support.h
                      LIBRARIES geocover::motion geocover::robot)
    target_compile_definitions(${name} PRIVATE
        GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
endforeach()

geocover_add_test(test_simulate_cli SOURCES test_simulate_cli.cpp
                  LIBRARIES geocover::document geocover::planning LABELS cli)
add_dependencies(test_simulate_cli geocover_cli geocover_kinematics_opw geocover_kinematics_kdl
                 geocover_post_kuka_krl)
target_include_directories(test_simulate_cli PRIVATE "${PROJECT_SOURCE_DIR}/tests")
# The Document's simulation of a project against simulate's (support/library_robots.h).
target_compile_definitions(test_simulate_cli PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")

# export --robot: the programs' S/T and confdata decoded back to simulate's joints.
geocover_add_test(test_export_robot_cli SOURCES test_export_robot_cli.cpp
                  LIBRARIES geocover::motion geocover::robot geocover::document
                            geocover::planning LABELS cli)
target_include_directories(test_export_robot_cli PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(test_export_robot_cli PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
add_dependencies(test_export_robot_cli geocover_cli geocover_kinematics_opw geocover_kinematics_kdl
                 geocover_travel_boustrophedon geocover_post_kuka_krl geocover_post_abb_rapid)

# The programs are the simulated moves: KRL and RAPID read back move by move against simulate.
geocover_add_test(test_program_moves_cli SOURCES test_program_moves_cli.cpp program_text.h
                  LIBRARIES geocover::motion geocover::robot geocover::document
                            geocover::planning LABELS cli)
target_include_directories(test_program_moves_cli PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(test_program_moves_cli PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
add_dependencies(test_program_moves_cli geocover_cli geocover_kinematics_opw
                 geocover_travel_boustrophedon geocover_post_kuka_krl geocover_post_abb_rapid)
