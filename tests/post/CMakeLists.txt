# Post-processors: every program parsed back by readers of the tests' own, golden files for a
# small plan, and the G-code fed to an independent parser from the npm registry.
if(NOT (TARGET geocover_post_kuka_krl AND TARGET geocover_post_abb_rapid
        AND TARGET geocover_post_gcode))
    return()
endif()

set(GEOCOVER_POST_OUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/out")
geocover_add_test(test_post_processors
    SOURCES test_post_processors.cpp post_test_support.h program_readers.h
            krl_reader.cpp rapid_reader.cpp gcode_reader.cpp
    LIBRARIES geocover::planning geocover::host
    LABELS post)
target_include_directories(test_post_processors PRIVATE "${PROJECT_SOURCE_DIR}/tests/travel")
target_compile_definitions(test_post_processors PRIVATE
    GEOCOVER_POST_OUT_DIR="${GEOCOVER_POST_OUT_DIR}")
add_dependencies(test_post_processors
    geocover_post_kuka_krl geocover_post_abb_rapid geocover_post_gcode)
# It also writes the G-code the independent reader below checks.
set_tests_properties(test_post_processors PROPERTIES FIXTURES_SETUP geocover_post_gcode_files)

# Independent reader: gcode-parser (cncjs) from the npm registry, installed into the build
# tree (never the source tree) when npm is there; the check is skipped, saying why, otherwise.
set(GEOCOVER_NPM_PREFIX "${PROJECT_BINARY_DIR}/npm")
find_program(GEOCOVER_NPM npm)
find_program(GEOCOVER_NODE node)
add_test(NAME test_post_npm_install
    COMMAND "${CMAKE_COMMAND}" "-DNPM=${GEOCOVER_NPM}" "-DPREFIX=${GEOCOVER_NPM_PREFIX}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/npm_install.cmake")
set_tests_properties(test_post_npm_install PROPERTIES
    FIXTURES_SETUP geocover_npm_gcode_parser LABELS post TIMEOUT 300)
if(GEOCOVER_NODE)
    add_test(NAME test_post_gcode_npm
        COMMAND "${GEOCOVER_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/gcode_npm_check.js"
                "${GEOCOVER_NPM_PREFIX}" "${GEOCOVER_POST_OUT_DIR}/gcode")
else()
    add_test(NAME test_post_gcode_npm
        COMMAND sh -c "echo 'SKIP: node is not installed, the independent G-code reader cannot run'; exit 77")
endif()
set_tests_properties(test_post_gcode_npm PROPERTIES
    FIXTURES_REQUIRED "geocover_post_gcode_files;geocover_npm_gcode_parser"
    SKIP_RETURN_CODE 77 LABELS post TIMEOUT 120)
