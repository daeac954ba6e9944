# libFuzzer targets for every reader of outside input (GitHub issue #8): the STL reader, the
# assimp import path (OBJ/PLY/OFF), the .cppproj loader and the plugin metadata check. Built by
# the asan preset, whose libraries carry -fsanitize=fuzzer-no-link so libFuzzer sees their
# coverage; packaging/sanitize.sh runs each for a bounded time on a copy of corpus/<target>/.
# Each corpus is also replayed once by ctest (label "fuzz"): regression seeds stay fixed.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR
        "GEOCOVER_BUILD_FUZZERS needs clang (libFuzzer), but the C++ compiler is "
        "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Use the asan preset "
        "(cmake --preset asan) or -DCMAKE_CXX_COMPILER=clang++, or set GEOCOVER_BUILD_FUZZERS=OFF.")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
    message(STATUS "Fuzzers: the libraries are built without -fsanitize=fuzzer-no-link, so "
                   "libFuzzer sees only the fuzz targets' own coverage (the asan preset adds it)")
endif()

add_library(geocover_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(geocover_fuzz_support PUBLIC geocover::geometry)
geocover_set_warnings(geocover_fuzz_support)

set(GEOCOVER_FUZZ_CORPUS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/corpus")

# geocover_add_fuzzer(<name> LIBRARIES ...): <name>.cpp defines LLVMFuzzerTestOneInput.
function(geocover_add_fuzzer name)
    cmake_parse_arguments(F "" "" "LIBRARIES" ${ARGN})
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE geocover_fuzz_support ${F_LIBRARIES})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    geocover_set_warnings(${name})
    # Replays every seed once (no mutation): a fixed crash input stays fixed.
    add_test(NAME ${name}_corpus
             COMMAND ${name} -runs=0 -timeout=10 -rss_limit_mb=2048
                     "${GEOCOVER_FUZZ_CORPUS_DIR}/${name}")
    set_tests_properties(${name}_corpus PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

geocover_add_fuzzer(fuzz_stl LIBRARIES geocover::io)
geocover_add_fuzzer(fuzz_assimp LIBRARIES geocover::io)
geocover_add_fuzzer(fuzz_project LIBRARIES geocover::document geocover::pluginapi Qt6::Core)
geocover_add_fuzzer(fuzz_plugin_metadata LIBRARIES geocover::host Qt6::Core)
