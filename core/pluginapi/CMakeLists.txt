# geocover::pluginapi — plugin interfaces, metadata checks, PluginManager, parameter schema, and
# importPanel(), the one entry point for reading any panel file.
#
# STATIC (with PIC, so plugin modules can link it too) rather than SHARED: the library holds no
# mutable global state (no singleton, no registry: each PluginManager is owned by its caller),
# interfaces are matched across the host/plugin boundary by IID string (qobject_cast /
# qt_metacast), not by typeinfo address, and the interface and exception classes compare by
# name in libstdc++, so a copy in each plugin is harmless, and there is no extra shared library
# to install and find through RPATH.
configure_file(plugin_api_version.h.in
               "${CMAKE_CURRENT_BINARY_DIR}/include/pluginapi/plugin_api_version.h" @ONLY)

add_library(geocover_pluginapi STATIC
    src/importer_plugin.cpp
    src/panel_import.cpp
    src/parameter_schema.cpp
    src/plugin_kind.cpp
    src/plugin_manager.cpp
    src/plugin_metadata.cpp
    src/program_files.cpp
)
add_library(geocover::pluginapi ALIAS geocover_pluginapi)
target_include_directories(geocover_pluginapi PUBLIC
    "${PROJECT_SOURCE_DIR}/core"
    "${CMAKE_CURRENT_BINARY_DIR}/include")
# io: importPanel() hands plain mesh formats to core/io's reader.
# Criterion, travel and post-processor interfaces speak in planning types.
target_link_libraries(geocover_pluginapi PUBLIC Qt6::Core geocover::geometry geocover::io
                                                geocover::planning)
target_compile_definitions(geocover_pluginapi PRIVATE
    GEOCOVER_INSTALLED_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${GEOCOVER_PLUGIN_INSTALL_DIR}"
    QT_NO_CAST_FROM_ASCII)
set_target_properties(geocover_pluginapi PROPERTIES POSITION_INDEPENDENT_CODE ON)
geocover_set_warnings(geocover_pluginapi)

