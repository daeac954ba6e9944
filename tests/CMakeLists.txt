# geocover_add_test(<name> SOURCES ... [LIBRARIES ...] [LABELS ...] [TIMEOUT s])
# One Qt Test executable registered with ctest, run offscreen with a private runtime dir.
# Sanitizer builds run several times slower than release ones: their preset scales every
# test's time limit (a limit catches a hang, not a slow machine).
set(GEOCOVER_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor applied to every test's TIMEOUT")
function(geocover_add_test name)
    cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE Qt6::Test Qt6::Core ${T_LIBRARIES})
    target_compile_definitions(${name} PRIVATE
        GEOCOVER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
        GEOCOVER_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
        GEOCOVER_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    geocover_set_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 300)
    endif()
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${GEOCOVER_TEST_TIMEOUT_SCALE}")
    set_tests_properties(${name} PROPERTIES
        TIMEOUT ${T_TIMEOUT}
        LABELS "${T_LABELS}"
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/xdg-runtime")
endfunction()
# geocover_add_render_test(<name> SOURCES ... LIBRARIES ... LABELS ...)
# A Qt Test executable that renders for real: registered as `xvfb-run <exe>` (Mesa llvmpipe,
# Qt 3D's OpenGL renderer); it exits 77 (skipped) when there is no X server.
find_program(GEOCOVER_XVFB_RUN xvfb-run)
function(geocover_add_render_test name)
    cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES;LABELS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBRARIES})
    target_compile_definitions(${name} PRIVATE
        GEOCOVER_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
        GEOCOVER_RENDER_OUTPUT_DIR="${PROJECT_BINARY_DIR}")
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    geocover_set_warnings(${name})
    if(GEOCOVER_XVFB_RUN)
        add_test(NAME ${name} COMMAND ${GEOCOVER_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                                      $<TARGET_FILE:${name}>)
        set(render_env "QT_QPA_PLATFORM=xcb")
    else()
        add_test(NAME ${name} COMMAND ${name})
        set(render_env "GEOCOVER_NO_XVFB=1")
    endif()
    set_tests_properties(${name} PROPERTIES
        TIMEOUT 300
        LABELS "${T_LABELS};render"
        SKIP_RETURN_CODE 77
        ENVIRONMENT "${render_env};QT3D_RENDERER=opengl;XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/xdg-runtime")
endfunction()

# The include layering check (cmake/GeocoverLayering.cmake) on a planning header that includes
# the document layer: refused while document is not among planning's libraries, accepted once
# it is (so the refusal is the include's, not a broken script's).
set(layering_args -DDIR=${PROJECT_SOURCE_DIR}/tests/data/layering/planning -DSELF=planning
                  -DKNOWN=geometry,planning,document)
add_test(NAME layering_refuses_an_upward_include
         COMMAND ${CMAKE_COMMAND} ${layering_args} -DALLOWED=geometry
                 -P ${PROJECT_SOURCE_DIR}/cmake/GeocoverLayering.cmake)
set_tests_properties(layering_refuses_an_upward_include PROPERTIES
    PASS_REGULAR_EXPRESSION "upward.h: #include \"document/document.h\"" LABELS build)
add_test(NAME layering_accepts_a_linked_include
         COMMAND ${CMAKE_COMMAND} ${layering_args} -DALLOWED=geometry,document
                 -P ${PROJECT_SOURCE_DIR}/cmake/GeocoverLayering.cmake)
set_tests_properties(layering_accepts_a_linked_include PROPERTIES LABELS build)

file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/xdg-runtime")
file(CHMOD "${PROJECT_BINARY_DIR}/xdg-runtime" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(samples)
add_subdirectory(planning)
add_subdirectory(robot)
add_subdirectory(motion)
add_subdirectory(document)
add_subdirectory(pluginapi)
add_subdirectory(host)
add_subdirectory(plugins)
add_subdirectory(cli)
add_subdirectory(report)
add_subdirectory(travel)
add_subdirectory(post)
if(GEOCOVER_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
add_subdirectory(viewport)

# libFuzzer targets (clang only; the asan preset turns them on).
option(GEOCOVER_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(GEOCOVER_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
add_subdirectory(gui_widgets)
add_subdirectory(gui)
