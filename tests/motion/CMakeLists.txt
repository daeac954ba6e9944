# motion tests: collision checks, timing and sequencing against analytic answers.
foreach(name test_collision test_sequencing test_controller_config test_playback)
    geocover_add_test(${name} SOURCES ${name}.cpp motion_test_support.h
                      LIBRARIES geocover::motion geocover::robot)
    target_compile_definitions(${name} PRIVATE
        GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
endforeach()

geocover_add_test(test_simulate_cli SOURCES test_simulate_cli.cpp
                  LIBRARIES geocover::document geocover::planning LABELS cli)
add_dependencies(test_simulate_cli geocover_cli geocover_kinematics_opw geocover_kinematics_kdl)
