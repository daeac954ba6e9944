# geocover-cli: the headless command line over the same core as the GUI (README, "The command
# line").
add_executable(geocover_cli
    main.cpp
    cli_support.cpp
    command_table.cpp
    commands/plugins_command.cpp
    commands/sample_command.cpp
    commands/info_command.cpp
    commands/trace_command.cpp
    commands/plan_command.cpp
    commands/auto_command.cpp
    commands/coverage_command.cpp
    commands/fill_command.cpp
    commands/demo_command.cpp
    commands/travel_command.cpp
    commands/export_command.cpp
    commands/results_command.cpp
    commands/project_command.cpp
    commands/robots_command.cpp
    commands/reach_command.cpp
    commands/robot_options.cpp
    commands/reachable_options.cpp
    commands/simulate_command.cpp
    commands/simulation_options.cpp
    commands/report_command.cpp
    coverage_output.cpp
    planning_options.cpp
)
set_target_properties(geocover_cli PROPERTIES OUTPUT_NAME geocover-cli)
target_include_directories(geocover_cli PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(geocover_cli PRIVATE GEOCOVER_VERSION="${PROJECT_VERSION}")
target_link_libraries(geocover_cli PRIVATE
    geocover::geometry geocover::io geocover::samples geocover::planning geocover::document
    geocover::pluginapi geocover::host geocover::robot geocover::motion Qt6::Core)
# main() joins TBB's worker threads before the process exits (main.cpp says why).
find_package(TBB REQUIRED)
target_link_libraries(geocover_cli PRIVATE TBB::tbb)
# `report`: the inspection plan report (app/report).
target_link_libraries(geocover_cli PRIVATE geocover::report)
geocover_set_warnings(geocover_cli)
install(TARGETS geocover_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
