# geocover::host — the programs' side of the plugin API: PluginManager (discovery, metadata checks
# before any plugin code runs, loading), the one look-up of a plugin by kind and id, importPanel()
# (the one entry point for reading any panel file), writing a post-processor's files, and the
# providers that hand plugins to the Document. The CLI and the GUI link it; plugins never do
# (checked at configure time: cmake/GeocoverPlugin.cmake, geocover_check_plugin_links).
#
# STATIC: the programs are its only users and it holds no global state (each PluginManager is
# owned by its caller).
add_library(geocover_host STATIC
    src/metadata_check.cpp
    src/panel_import.cpp
    src/plugin_coverage_planner_provider.cpp
    src/plugin_criterion_provider.cpp
    src/plugin_lookup.cpp
    src/plugin_manager.cpp
    src/program_files.cpp
    src/robot_loading.cpp
    src/robot_program.cpp
)
add_library(geocover::host ALIAS geocover_host)
target_include_directories(geocover_host PUBLIC "${PROJECT_SOURCE_DIR}/core")
# pluginapi: the interfaces it loads; io: importPanel() hands plain mesh formats to core/io's
# reader; document: the providers implement its CriterionProvider; geometry and planning: the
# mesh clean-up after import and the criteria the provider makes.
target_link_libraries(geocover_host PUBLIC geocover::pluginapi geocover::document geocover::io
                                           geocover::geometry geocover::planning Qt6::Core)
# motion: robot_program.h runs a robot cell's simulation for the programs' exports.
target_link_libraries(geocover_host PUBLIC geocover::motion)
target_compile_definitions(geocover_host PRIVATE
    GEOCOVER_INSTALLED_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${GEOCOVER_PLUGIN_INSTALL_DIR}"
    QT_NO_CAST_FROM_ASCII)
geocover_set_warnings(geocover_host)
