# Tests for geocover::host: metadata checks, PluginManager on good and broken plugin files, the
# one look-up by kind and id.
geocover_add_test(test_plugin_metadata SOURCES test_plugin_metadata.cpp
                  LIBRARIES geocover::host LABELS host)

# Fixture plugins, most of them deliberately broken. They go to a directory of their own, never
# the real plugin directory, or geocover-cli would list them.
set(GEOCOVER_FIXTURE_PLUGIN_DIR "${PROJECT_BINARY_DIR}/lib/geocover/test-plugins")
math(EXPR FIXTURE_NEXT_API_VERSION "${GEOCOVER_PLUGIN_API_VERSION} + 1")

# geocover_add_fixture_plugin(<name> SOURCE <cpp> METADATA <tests/data/plugins/x.json.in>):
# like geocover_add_plugin, but with hand-written metadata and no install.
function(geocover_add_fixture_plugin name)
    cmake_parse_arguments(F "" "SOURCE;METADATA" "" ${ARGN})
    set(target "host_fixture_${name}")
    set(json_dir "${CMAKE_CURRENT_BINARY_DIR}/fixture_json/${name}")
    configure_file("${PROJECT_SOURCE_DIR}/tests/data/plugins/${F_METADATA}"
                   "${json_dir}/fixture.json" @ONLY)
    qt_add_plugin(${target} SHARED CLASS_NAME FixturePlugin)
    target_sources(${target} PRIVATE "fixtures/${F_SOURCE}")
    target_include_directories(${target} PRIVATE "${json_dir}")
    target_link_libraries(${target} PRIVATE geocover::pluginapi)
    target_link_options(${target} PRIVATE "LINKER:--as-needed")
    set_target_properties(${target} PROPERTIES
        AUTOMOC ON
        OUTPUT_NAME "fixture_${name}"
        PREFIX "lib"
        LIBRARY_OUTPUT_DIRECTORY "${GEOCOVER_FIXTURE_PLUGIN_DIR}")
    geocover_set_warnings(${target})
    set(fixture_targets ${fixture_targets} ${target} PARENT_SCOPE)
endfunction()

set(fixture_targets)
geocover_add_fixture_plugin(good SOURCE importer_fixture.cpp METADATA good.json.in)
geocover_add_fixture_plugin(api_next SOURCE importer_fixture.cpp METADATA api-next.json.in)
geocover_add_fixture_plugin(upper_id SOURCE importer_fixture.cpp METADATA upper-id.json.in)
geocover_add_fixture_plugin(kind_mismatch SOURCE importer_fixture.cpp
                            METADATA kind-mismatch.json.in)
geocover_add_fixture_plugin(no_api SOURCE importer_fixture.cpp METADATA no-api.json.in)
geocover_add_fixture_plugin(bad_version SOURCE importer_fixture.cpp METADATA bad-version.json.in)
geocover_add_fixture_plugin(foreign_iid SOURCE foreign_iid_fixture.cpp METADATA foreign.json.in)
geocover_add_fixture_plugin(no_interface SOURCE no_interface_fixture.cpp METADATA liar.json.in)
geocover_add_fixture_plugin(unresolved SOURCE unresolved_fixture.cpp METADATA unresolved.json.in)

# A shared library that is not a Qt plugin at all.
add_library(host_fixture_not_qt MODULE fixtures/not_qt_fixture.cpp)
set_target_properties(host_fixture_not_qt PROPERTIES
    OUTPUT_NAME "fixture_not_qt"
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY "${GEOCOVER_FIXTURE_PLUGIN_DIR}")
geocover_set_warnings(host_fixture_not_qt)
list(APPEND fixture_targets host_fixture_not_qt)

geocover_add_test(test_plugin_manager SOURCES test_plugin_manager.cpp
                  LIBRARIES geocover::host LABELS host)
target_compile_definitions(test_plugin_manager PRIVATE
    GEOCOVER_FIXTURE_PLUGIN_DIR="${GEOCOVER_FIXTURE_PLUGIN_DIR}")
# The manager test also copies the real STEP importer next to the fixtures.
add_dependencies(test_plugin_manager ${fixture_targets} geocover_importer_step)

geocover_add_test(test_plugin_lookup SOURCES test_plugin_lookup.cpp
                  LIBRARIES geocover::host LABELS host)
target_compile_definitions(test_plugin_lookup PRIVATE
    GEOCOVER_FIXTURE_PLUGIN_DIR="${GEOCOVER_FIXTURE_PLUGIN_DIR}")
add_dependencies(test_plugin_lookup ${fixture_targets} geocover_plugins)
