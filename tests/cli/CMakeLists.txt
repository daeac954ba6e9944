geocover_add_test(test_cli SOURCES test_cli.cpp TIMEOUT 600)
# auto, fill and the optimiser run through the coverage planner plugins.
add_dependencies(test_cli geocover_cli geocover_importer_step geocover_criterion_indirect
                 geocover_criterion_direct geocover_coverage_geodesic geocover_coverage_optimise)
# The demo's steps: the project's travel path and its KRL program.
add_dependencies(test_cli geocover_travel_boustrophedon geocover_post_kuka_krl)
