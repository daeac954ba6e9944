# geocover::robot — robot models read from URDF (urdfdom), forward kinematics, the inverse
# kinematics solvers (closed-form OPW, numeric KDL), reachability and base placement. No Qt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GEOCOVER_ROBOT_DEPS REQUIRED IMPORTED_TARGET urdfdom orocos-kdl)
find_package(TBB REQUIRED)

add_library(geocover_robot STATIC
    src/urdf_loader.cpp
    src/robot_model.cpp
    src/opw_solver.cpp
    src/kdl_solver.cpp
    src/reachability.cpp
    src/reachability_filter.cpp
    src/base_placement.cpp
    src/robot_library.cpp
    src/arm_configuration.cpp
)
add_library(geocover::robot ALIAS geocover_robot)
target_link_libraries(geocover_robot PUBLIC geocover::planning
                                     PRIVATE PkgConfig::GEOCOVER_ROBOT_DEPS TBB::tbb)
target_compile_definitions(geocover_robot PRIVATE
    GEOCOVER_ROBOTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/robots"
    GEOCOVER_ROBOTS_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/geocover/robots")
set_target_properties(geocover_robot PROPERTIES POSITION_INDEPENDENT_CODE ON)
geocover_set_warnings(geocover_robot)

install(DIRECTORY "${PROJECT_SOURCE_DIR}/resources/robots/"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/geocover/robots" FILES_MATCHING PATTERN "*.urdf")
