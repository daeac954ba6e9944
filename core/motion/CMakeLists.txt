# geocover::motion — collision checks of a robot cell (FCL), joint-space sequencing over the
# solutions of each viewpoint, synchronised PTP timing and the simulation of a program. No Qt.
find_package(PkgConfig REQUIRED)
# FCL's pkg-config file asks for -std=c++11: take its include folders and libraries only.
pkg_check_modules(GEOCOVER_FCL REQUIRED fcl)
add_library(geocover_fcl INTERFACE)
target_include_directories(geocover_fcl SYSTEM INTERFACE ${GEOCOVER_FCL_INCLUDE_DIRS})
target_link_libraries(geocover_fcl INTERFACE ${GEOCOVER_FCL_LINK_LIBRARIES})
find_package(TBB REQUIRED)

add_library(geocover_motion STATIC
    src/collision_scene.cpp
    src/collision_shapes.cpp
    src/ptp_timing.cpp
    src/ladder.cpp
    src/sequencing.cpp
    src/simulation.cpp
    src/playback.cpp
    src/controller_config.cpp
)
add_library(geocover::motion ALIAS geocover_motion)
target_link_libraries(geocover_motion PUBLIC geocover::robot geocover::planning
                                      PRIVATE geocover_fcl TBB::tbb)
set_target_properties(geocover_motion PROPERTIES POSITION_INDEPENDENT_CODE ON)
geocover_set_warnings(geocover_motion)
