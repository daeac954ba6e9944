# geocover::geometry — the panel mesh, its connectivity, ray queries and geodesic tracing.
# Plain C++20 with Eigen and Embree: no Qt here, so planning code and tests stay light.
add_library(geocover_geometry STATIC
    src/mesh.cpp
    src/large_buffer.cpp
    src/mesh_cleanup.cpp
    src/vertex_weld.cpp
    src/mesh_topology.cpp
    src/panel_mesh.cpp
    src/ray_caster.cpp
    src/surface_point.cpp
    src/geodesic_trace.cpp
    src/detail/geodesic_vertex.cpp
    src/detail/quad_pairing.cpp
    src/detail/walk_layout.cpp
)
add_library(geocover::geometry ALIAS geocover_geometry)
target_include_directories(geocover_geometry PUBLIC "${PROJECT_SOURCE_DIR}/core")
find_package(Threads REQUIRED)
target_link_libraries(geocover_geometry PUBLIC Eigen3::Eigen PRIVATE embree Threads::Threads)
set_target_properties(geocover_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)
geocover_set_warnings(geocover_geometry)
