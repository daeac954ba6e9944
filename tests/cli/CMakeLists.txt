geocover_add_test(test_cli SOURCES test_cli.cpp TIMEOUT 600)
# auto, fill and the optimiser run through the coverage planner plugins.
add_dependencies(test_cli geocover_cli geocover_importer_step geocover_criterion_indirect
                 geocover_criterion_direct geocover_coverage_geodesic geocover_coverage_optimise)
# The demo's steps: the project's travel path and its KRL program.
add_dependencies(test_cli geocover_travel_boustrophedon geocover_post_kuka_krl)

# Every option of the command line's help is in the manual page.
geocover_add_test(test_man_page SOURCES test_man_page.cpp LABELS cli)
target_include_directories(test_man_page PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(test_man_page PRIVATE
    GEOCOVER_MAN_PAGE="${PROJECT_SOURCE_DIR}/packaging/deb/geocover-cli.1.in")
add_dependencies(test_man_page geocover_cli)
