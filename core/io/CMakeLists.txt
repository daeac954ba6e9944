# geocover::io — mesh import and export. STL has GeoCover's own reader and writer (assimp
# misjudges binary STL files whose header starts with "solid" and lets NaN through); every other
# format goes through assimp. Plain C++20: no Qt here.
find_package(assimp REQUIRED)

add_library(geocover_io STATIC
    src/assimp_import.cpp
    src/assimp_log.cpp
    src/byte_source.cpp
    src/exact_welder.cpp
    src/file_access.cpp
    src/float_corner_welder.cpp
    src/format_guards.cpp
    src/mesh_reader.cpp
    src/ply_writer.cpp
    src/stl_ascii.cpp
    src/stl_binary.cpp
    src/stl_reader.cpp
    src/stl_writer.cpp
    src/text_scanner.cpp
    src/units.cpp
)
add_library(geocover::io ALIAS geocover_io)
target_include_directories(geocover_io PUBLIC "${PROJECT_SOURCE_DIR}/core")
target_link_libraries(geocover_io PUBLIC geocover::geometry PRIVATE assimp::assimp)
set_target_properties(geocover_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
geocover_set_warnings(geocover_io)
