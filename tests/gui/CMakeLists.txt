# The main window driven through its own actions (offscreen, no OpenGL: the viewport shows its
# placeholder, picking still works), and the screenshot mode rendered for real under Xvfb.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
geocover_add_test(test_gui_workflow SOURCES test_gui_workflow.cpp
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
geocover_add_test(test_gui_panels SOURCES test_gui_panels.cpp
    LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
add_dependencies(test_gui_workflow geocover_plugins)
add_dependencies(test_gui_panels geocover_plugins)

# geocover --screenshot under xvfb-run: the PNG's pixels show the panel, the grid and the preview.
add_executable(test_gui_screenshot test_gui_screenshot.cpp)
target_link_libraries(test_gui_screenshot PRIVATE Qt6::Test Qt6::Gui)
target_include_directories(test_gui_screenshot PRIVATE "${PROJECT_SOURCE_DIR}/tests/viewport")
target_compile_definitions(test_gui_screenshot PRIVATE
    GEOCOVER_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
    GEOCOVER_RENDER_OUTPUT_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_gui_screenshot geocover geocover_plugins)
set_target_properties(test_gui_screenshot PROPERTIES AUTOMOC ON)
geocover_set_warnings(test_gui_screenshot)
find_program(GEOCOVER_XVFB_RUN xvfb-run)
if(GEOCOVER_XVFB_RUN)
    add_test(NAME test_gui_screenshot
             COMMAND ${GEOCOVER_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                     $<TARGET_FILE:test_gui_screenshot>)
    set(screenshot_env "QT_QPA_PLATFORM=xcb")
else()
    add_test(NAME test_gui_screenshot COMMAND test_gui_screenshot)
    set(screenshot_env "GEOCOVER_NO_XVFB=1")
endif()
set_tests_properties(test_gui_screenshot PROPERTIES
    TIMEOUT 300
    LABELS "gui;render"
    SKIP_RETURN_CODE 77
    ENVIRONMENT "${screenshot_env};QT3D_RENDERER=opengl;XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/xdg-runtime")

geocover_add_test(test_translations SOURCES test_translations.cpp
    LIBRARIES geocover::gui LABELS gui)
target_compile_definitions(test_translations PRIVATE GEOCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
