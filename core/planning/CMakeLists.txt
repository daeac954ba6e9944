# geocover::planning — camera model, nodes, node insertion, footprints, coverage (no Qt).
find_package(nanoflann REQUIRED)
find_package(TBB REQUIRED)
# CBC/CLP for the exact set cover and its LP lower bound (coinor-libcbc-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET GLOBAL cbc)
add_library(geocover_planning STATIC
    src/camera_model.cpp
    src/viewpoint.cpp
    src/saved_node_index.cpp
    src/node_insertion.cpp
    src/auto_coverage.cpp
    src/footprint.cpp
    src/coverage.cpp
    src/coverage_model.cpp
    src/coverage_model_cache.cpp
    src/inspection_zone.cpp
    src/gap_filling.cpp
    src/viewpoint_filter.cpp
    src/set_cover.cpp
    src/set_cover_exact.cpp
    src/set_cover_search.cpp
    src/set_cover_row_generation.cpp
    src/optimised_coverage.cpp
    src/coverage_samples.cpp
    src/coverage_occlusion_free.cpp
    src/coverage_regions.cpp
    src/robot_frames.cpp
    src/travel_path.cpp
    src/travel_boustrophedon.cpp
    src/travel_tsp.cpp
)
add_library(geocover::planning ALIAS geocover_planning)
target_link_libraries(geocover_planning PUBLIC geocover::geometry PRIVATE nanoflann::nanoflann TBB::tbb PkgConfig::CBC)
set_target_properties(geocover_planning PROPERTIES POSITION_INDEPENDENT_CODE ON)
geocover_set_warnings(geocover_planning)
