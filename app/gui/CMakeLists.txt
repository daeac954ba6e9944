# geocover — the workstation GUI (README, docs/design.md): the main window, its docks and actions
# over one Document, the Qt 3D viewport bound to the document's signals, and the screenshot mode.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent LinguistTools)

add_subdirectory(widgets)

# Everything but main(), so the tests drive the same window the program shows.
add_library(geocover_gui STATIC
    document_binder.cpp
    gui_options.cpp
    main_window.cpp
    main_window_file.cpp
    main_window_plan.cpp
    panel_loader.cpp
    parameters_dock.cpp
    live_camera.cpp
    playback_view.cpp
    recent_files.cpp
    robot_cell_ui.cpp
    robot_cell_view.cpp
    robot_meshes.cpp
    report_exporter.cpp
    report_pictures.cpp
    screenshot.cpp
    task_progress.cpp
    translations.cpp
    travel_runner.cpp
    user_prompts.cpp
    viewport_shortcuts.cpp
    window_actions.cpp
    zone_editor.cpp
)
add_library(geocover::gui ALIAS geocover_gui)
set_target_properties(geocover_gui PROPERTIES AUTOMOC ON)
target_include_directories(geocover_gui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_compile_definitions(geocover_gui PUBLIC GEOCOVER_VERSION="${PROJECT_VERSION}")
target_link_libraries(geocover_gui PUBLIC
    geocover::guiwidgets geocover::viewport geocover::document geocover::pluginapi
    geocover::host geocover::samples geocover::io
    Qt6::Widgets Qt6::Concurrent)
# File → Export Report: the inspection plan report (app/report).
target_link_libraries(geocover_gui PUBLIC geocover::report)
geocover_set_warnings(geocover_gui)

# resources/geocover.qrc: the window icon where the installed hicolor theme is not there.
add_executable(geocover main.cpp "${PROJECT_SOURCE_DIR}/resources/geocover.qrc")
set_target_properties(geocover PROPERTIES AUTORCC ON)
target_link_libraries(geocover PRIVATE geocover::gui)
add_dependencies(geocover geocover_plugins) # it is nothing without them
geocover_set_warnings(geocover)
install(TARGETS geocover RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# German and French, compiled into the library's resources (":/i18n/geocover_<lang>.qm") so the
# program needs no translation folder beside it, installed or not. The strings are the window's,
# its widgets' and the document's (undo command names appear in the Edit menu and History).
file(GLOB geocover_translated_sources CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h"
    "${CMAKE_CURRENT_SOURCE_DIR}/widgets/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/widgets/*.h"
    "${PROJECT_SOURCE_DIR}/core/document/src/*.cpp"
    "${PROJECT_SOURCE_DIR}/core/document/src/commands/*.cpp")
qt_add_translations(geocover_gui
    TS_FILES
        "${PROJECT_SOURCE_DIR}/translations/geocover_de.ts"
        "${PROJECT_SOURCE_DIR}/translations/geocover_fr.ts"
    SOURCES ${geocover_translated_sources}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none)
