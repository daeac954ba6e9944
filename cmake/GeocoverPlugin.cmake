# geocover_add_plugin(<target> ID <id> KIND <kind> CLASS_NAME <class> SOURCES ... [LIBRARIES ...]
#                     [DISPLAY_NAME ...] [DESCRIPTION ...])
#
# Builds one GeoCover plugin: a Qt plugin module whose metadata JSON is generated from
# <id>.json.in in the plugin's folder, placed in the build tree's plugin folder (so tests and
# the programs find it exactly as an installed program would) and installed beside the others.
# The template sees @GEOCOVER_PLUGIN_ID@, @GEOCOVER_PLUGIN_KIND@, @GEOCOVER_PLUGIN_VERSION@,
# @GEOCOVER_PLUGIN_API_VERSION@, @GEOCOVER_PLUGIN_DISPLAY_NAME@ and @GEOCOVER_PLUGIN_DESCRIPTION@;
# the source names the generated file: Q_PLUGIN_METADATA(IID ... FILE "<id>.json").
# geocover_plugins builds every plugin (programs and tests that load them depend on it).
if(NOT TARGET geocover_plugins)
    add_custom_target(geocover_plugins)
endif()

function(geocover_add_plugin target)
    cmake_parse_arguments(PLUGIN "" "ID;KIND;CLASS_NAME;DISPLAY_NAME;DESCRIPTION"
                          "SOURCES;LIBRARIES" ${ARGN})
    foreach(required ID KIND CLASS_NAME SOURCES)
        if(NOT PLUGIN_${required})
            message(FATAL_ERROR "geocover_add_plugin(${target}): ${required} is required")
        endif()
    endforeach()

    set(GEOCOVER_PLUGIN_ID "${PLUGIN_ID}")
    set(GEOCOVER_PLUGIN_KIND "${PLUGIN_KIND}")
    set(GEOCOVER_PLUGIN_VERSION "${PROJECT_VERSION}")
    set(GEOCOVER_PLUGIN_API_VERSION "${GEOCOVER_PLUGIN_API_VERSION}")
    set(GEOCOVER_PLUGIN_DISPLAY_NAME "${PLUGIN_DISPLAY_NAME}")
    set(GEOCOVER_PLUGIN_DESCRIPTION "${PLUGIN_DESCRIPTION}")
    configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${PLUGIN_ID}.json.in"
                   "${CMAKE_CURRENT_BINARY_DIR}/${PLUGIN_ID}.json" @ONLY)

    # Qt 6.4 drops sources passed to qt_add_plugin itself (docs/build-notes.md): add them
    # afterwards.
    qt_add_plugin(${target} SHARED CLASS_NAME ${PLUGIN_CLASS_NAME})
    target_sources(${target} PRIVATE ${PLUGIN_SOURCES})
    add_dependencies(geocover_plugins ${target})
    set_property(GLOBAL APPEND PROPERTY GEOCOVER_PLUGIN_TARGETS ${target})
    # qt_add_plugin does not turn moc on, and without moc there is no Q_PLUGIN_METADATA section:
    # QPluginLoader would refuse the module ("metadata not found"). moc finds <id>.json through
    # the include path and AUTOMOC rebuilds when it changes.
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
    target_link_libraries(${target} PRIVATE geocover::pluginapi ${PLUGIN_LIBRARIES})
    # The static core libraries bring their own link dependencies (assimp, embree) that most
    # plugins never call: do not make loading a plugin load those too.
    target_link_options(${target} PRIVATE "LINKER:--as-needed")
    set_target_properties(${target} PROPERTIES
        OUTPUT_NAME "geocover_${PLUGIN_KIND}_${PLUGIN_ID}"
        LIBRARY_OUTPUT_DIRECTORY "${GEOCOVER_PLUGIN_BUILD_DIR}"
        PREFIX "lib")
    geocover_set_warnings(${target})
    install(TARGETS ${target} LIBRARY DESTINATION "${GEOCOVER_PLUGIN_INSTALL_DIR}")
endfunction()

# _geocover_link_closure(<target> <out-var>): every target <target> links, directly or through
# other targets (LINK_LIBRARIES, then INTERFACE_LINK_LIBRARIES of each dependency), by real name.
function(_geocover_link_closure target out)
    set(seen)
    set(queue ${target})
    set(first TRUE)
    while(queue)
        list(POP_FRONT queue current)
        if(first)
            get_target_property(links ${current} LINK_LIBRARIES)
            set(first FALSE)
        else()
            get_target_property(links ${current} INTERFACE_LINK_LIBRARIES)
        endif()
        if(NOT links)
            continue()
        endif()
        foreach(item IN LISTS links)
            # Static libraries' private dependencies arrive as $<LINK_ONLY:x>.
            string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
            if(NOT TARGET "${item}")
                continue()
            endif()
            get_target_property(aliased "${item}" ALIASED_TARGET)
            if(aliased)
                set(item "${aliased}")
            endif()
            if(NOT item IN_LIST seen)
                list(APPEND seen "${item}")
                list(APPEND queue "${item}")
            endif()
        endforeach()
    endwhile()
    set(${out} "${seen}" PARENT_SCOPE)
endfunction()

# geocover_check_plugin_links(): fails the configure step when a plugin links the host or the
# application (plugins link pluginapi and the core parts they use, docs/plugins.md), or when
# pluginapi itself grows a link to the host, the document or a core library. Called once every
# target exists (the top-level CMakeLists.txt, at the end).
function(geocover_check_plugin_links)
    set(forbidden geocover_host geocover_cli geocover_gui geocover_gui_widgets geocover_viewport
                  geocover)
    get_property(plugins GLOBAL PROPERTY GEOCOVER_PLUGIN_TARGETS)
    foreach(plugin IN LISTS plugins)
        _geocover_link_closure(${plugin} closure)
        foreach(bad IN LISTS forbidden)
            if(bad IN_LIST closure)
                message(FATAL_ERROR "plugin ${plugin} links ${bad}: plugins link "
                                    "geocover::pluginapi and core libraries only, never the host "
                                    "or the application")
            endif()
        endforeach()
    endforeach()
    _geocover_link_closure(geocover_pluginapi closure)
    foreach(bad geocover_host geocover_document geocover_io geocover_planning geocover_geometry
                geocover_robot)
        if(bad IN_LIST closure)
            message(FATAL_ERROR "geocover_pluginapi links ${bad}: it holds the interfaces only "
                                "(core/pluginapi/CMakeLists.txt says why)")
        endif()
    endforeach()
endfunction()
