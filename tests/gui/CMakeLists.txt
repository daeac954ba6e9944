# The main window driven through its own actions (offscreen, no OpenGL: the viewport shows its
# placeholder, picking still works), and the screenshot mode rendered for real under Xvfb.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
geocover_add_test(test_gui_workflow SOURCES test_gui_workflow.cpp
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
geocover_add_test(test_gui_panels SOURCES test_gui_panels.cpp
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
add_dependencies(test_gui_workflow geocover_plugins)
add_dependencies(test_gui_panels geocover_plugins)
# Plan → Edit Inspection Zone with the mouse: box, patch, brush, undo, coverage of the zone.
geocover_add_test(test_gui_zone SOURCES test_gui_zone.cpp
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
add_dependencies(test_gui_zone geocover_plugins)

# geocover --screenshot under xvfb-run: the PNG's pixels show the panel, the grid and the preview.
geocover_add_render_test(test_gui_screenshot SOURCES test_gui_screenshot.cpp
    LIBRARIES Qt6::Gui geocover::samples LABELS gui)
target_include_directories(test_gui_screenshot PRIVATE "${PROJECT_SOURCE_DIR}/tests/viewport")
add_dependencies(test_gui_screenshot geocover geocover_cli geocover_plugins)

geocover_add_test(test_translations SOURCES test_translations.cpp
    LIBRARIES geocover::gui LABELS gui)
target_compile_definitions(test_translations PRIVATE GEOCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Robot dock: the cell edited as undo steps, reachability in the table and the viewport,
# base placement and its map (the kinematics plugins are among geocover_plugins).
geocover_add_test(test_gui_robot SOURCES test_gui_robot.cpp robot_fixtures.h
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
add_dependencies(test_gui_robot geocover_plugins)
# The Travel dock: Simulate, the figures, the playback timeline posing the robot (offscreen).
geocover_add_test(test_gui_playback SOURCES test_gui_playback.cpp robot_fixtures.h
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
add_dependencies(test_gui_playback geocover_plugins)
# The robot drawn for real under Xvfb (gui-robot-render.png in the build folder).
geocover_add_render_test(test_gui_robot_render SOURCES test_gui_robot_render.cpp
    LIBRARIES geocover::gui LABELS gui)
target_include_directories(test_gui_robot_render PRIVATE "${PROJECT_SOURCE_DIR}/tests/viewport")
add_dependencies(test_gui_robot_render geocover_plugins)
# Playback drawn for real under Xvfb: the robot mid-move, the link at fault red.
geocover_add_render_test(test_gui_playback_render SOURCES test_gui_playback_render.cpp
    LIBRARIES geocover::gui LABELS gui)
target_include_directories(test_gui_playback_render PRIVATE "${PROJECT_SOURCE_DIR}/tests/viewport")
add_dependencies(test_gui_playback_render geocover_plugins)
# File → Export Program with a robot cell: S/T and the cycle time, "Export Anyway" (offscreen).
geocover_add_test(test_gui_robot_export SOURCES test_gui_robot_export.cpp
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
add_dependencies(test_gui_robot_export geocover_plugins)

# PanelLoader: the walk layout after the panel, as a background job the next load drops.
geocover_add_test(test_gui_panel_loader SOURCES test_gui_panel_loader.cpp
    LIBRARIES geocover::gui LABELS gui)
# File → Export Program records the files in the project; saved, reopened, and checked by the
# report (unchanged, changed).
geocover_add_test(test_gui_export_record SOURCES test_gui_export_record.cpp
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
add_dependencies(test_gui_export_record geocover_plugins)
