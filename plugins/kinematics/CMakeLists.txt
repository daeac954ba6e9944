# Inverse-kinematics solvers (kind "kinematics"): one folder a plugin, named by its id. The
# solvers themselves live in geocover::robot (tests, benchmarks and base placement call them
# directly); each plugin makes its solver available to the programs by id.
add_subdirectory(opw)
add_subdirectory(kdl)
