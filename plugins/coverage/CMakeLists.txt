# Coverage planners (kind "coverage"): one folder a plugin, named by its id. The planners
# themselves live in geocover::planning (the CLI's results, tests and benchmarks call them
# directly); each plugin makes one available to the programs by id, with its parameters as data.
# A third planner is a third folder.
add_subdirectory(geodesic)
add_subdirectory(optimise)
