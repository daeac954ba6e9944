# geocover::viewport — the workstation's Qt 3D view: one view object per drawn entity, CAD
# navigation, Embree picking and render capture. The only place Qt 3D is used (docs/design.md);
# its public headers carry no Qt 3D types.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets 3DCore 3DRender 3DExtras 3DInput 3DLogic)

add_library(geocover_viewport STATIC
    view_types.cpp
    view_camera.cpp
    geometry_batch.cpp
    materials.cpp
    glyphs.cpp
    background_object.cpp
    grid_object.cpp
    axes_object.cpp
    panel_object.cpp
    set_object.cpp
    start_frame_object.cpp
    travel_object.cpp
    highlight_object.cpp
    live_camera_object.cpp
    cell_object.cpp
    scene.cpp
    frame_graph.cpp
    gl_probe.cpp
    input_handler.cpp
    viewport.cpp
    widget_grab.cpp
    panel_snapshot.cpp
)
add_library(geocover::viewport ALIAS geocover_viewport)
set_target_properties(geocover_viewport PROPERTIES AUTOMOC ON)
# Headers are included as "viewport/viewport.h".
target_include_directories(geocover_viewport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(geocover_viewport
    PUBLIC geocover::geometry geocover::planning Qt6::Widgets Qt6::Gui
    PRIVATE Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::3DLogic)
geocover_set_warnings(geocover_viewport)
