# viewport tests: the camera math, the widget and its view objects offscreen (no OpenGL), and a
# rendering test of real pixels under Xvfb.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
geocover_add_test(test_viewport_camera SOURCES test_view_camera.cpp
    LIBRARIES geocover::viewport LABELS viewport)
# Where the report's off-screen picture window goes on one or several screens.
geocover_add_test(test_snapshot_placement SOURCES test_snapshot_placement.cpp
    LIBRARIES geocover::viewport LABELS viewport)
geocover_add_test(test_viewport SOURCES test_viewport.cpp
    LIBRARIES geocover::viewport geocover::samples geocover::planning Qt6::Widgets LABELS viewport)

# The rendering test: real pixels under xvfb-run (skipped where there is no X server).
geocover_add_render_test(test_viewport_render SOURCES test_viewport_render.cpp
    LIBRARIES Qt6::Widgets geocover::viewport geocover::samples geocover::planning
    LABELS viewport)
