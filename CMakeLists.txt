cmake_minimum_required(VERSION 3.25)
project(GeoCover VERSION 0.1.0 DESCRIPTION "Inspection viewpoint and path planning for curved panels"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GeocoverWarnings)
include(GeocoverPlugin)
include(GeocoverLayering)

option(GEOCOVER_BUILD_TESTS "Build the test suite" ON)
option(GEOCOVER_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
# Plugins live in <prefix>/lib/geocover/plugins, found from the executable's own location
# (bin/../lib/geocover/plugins), the same relative layout as the build tree.
set(GEOCOVER_PLUGIN_INSTALL_DIR "lib/geocover/plugins")
# In the build tree every binary and plugin lands in one place, so tests find plugins as
# an installed program would.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(GEOCOVER_PLUGIN_BUILD_DIR "${PROJECT_BINARY_DIR}/lib/geocover/plugins")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
set(GEOCOVER_PLUGIN_API_VERSION 1)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)

if(GEOCOVER_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

include(GeocoverPackaging)
geocover_check_plugin_links()
geocover_check_include_layering()
