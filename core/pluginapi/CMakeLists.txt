# geocover::pluginapi — what a plugin sees: one interface per plugin kind, the kinds and their
# IIDs, the metadata fields and the parameter schema. Loading, checking and using plugins is the
# host's (core/host); a plugin links this and the core libraries it calls, never the host.
#
# STATIC (with PIC, so plugin modules can link it too) rather than SHARED: the library holds no
# mutable global state, interfaces are matched across the host/plugin boundary by IID string
# (qobject_cast / qt_metacast), not by typeinfo address, and the interface and exception classes
# compare by name in libstdc++, so a copy in each plugin is harmless, and there is no extra shared
# library to install and find through RPATH.
configure_file(plugin_api_version.h.in
               "${CMAKE_CURRENT_BINARY_DIR}/include/pluginapi/plugin_api_version.h" @ONLY)

add_library(geocover_pluginapi STATIC
    src/importer_plugin.cpp
    src/parameter_schema.cpp
    src/plugin_kind.cpp
)
add_library(geocover::pluginapi ALIAS geocover_pluginapi)
target_include_directories(geocover_pluginapi PUBLIC
    "${PROJECT_SOURCE_DIR}/core"
    "${CMAKE_CURRENT_BINARY_DIR}/include")
# The interface headers speak in core types: geometry::TriangleMesh (importer),
# planning::StoppageCriterion (criterion), planning::TravelPath (travel, post),
# robot::KinematicsSolver (kinematics), document::CoverageRequest and CoveragePlan (coverage
# planner: plain structs, the Document runs planners too). Those are declarations only (the headers include Eigen,
# hence the link), so pluginapi links none of the core libraries: each plugin links the one whose
# code it calls (geocover_add_plugin LIBRARIES), and a post-processor does not pull in Embree,
# TBB, CBC or assimp through its API. InputError (geometry/error.h) is header-only.
target_link_libraries(geocover_pluginapi PUBLIC Qt6::Core Eigen3::Eigen)
# ... and says so for the include layering check (cmake/GeocoverLayering.cmake).
set_target_properties(geocover_pluginapi PROPERTIES
    GEOCOVER_HEADER_ONLY_USES "geometry;planning;robot;document")
target_compile_definitions(geocover_pluginapi PRIVATE QT_NO_CAST_FROM_ASCII)
set_target_properties(geocover_pluginapi PROPERTIES POSITION_INDEPENDENT_CODE ON)
geocover_set_warnings(geocover_pluginapi)
