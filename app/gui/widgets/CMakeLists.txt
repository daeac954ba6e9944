# geocover::guiwidgets — reusable widgets of the workstation window: parameter form built from a
# plugin's schema, viewpoint table, project tree, message log and the small dialogs. Knows the
# Document and the plugin API, not the main window nor Qt 3D.
find_package(Qt6 REQUIRED COMPONENTS Widgets)

add_library(geocover_gui_widgets STATIC
    about_plugins_dialog.cpp
    coverage_regions_view.cpp
    heatmap_legend.cpp
    message_log.cpp
    parameter_form.cpp
    preferences.cpp
    preferences_dialog.cpp
    project_tree.cpp
    reach_text.cpp
    robot_dock.cpp
    shortcuts_dialog.cpp
    simulation_settings_dialog.cpp
    timeline_widget.cpp
    tolerant_spin_box.cpp
    travel_dock.cpp
    viewpoints_model.cpp
    viewpoints_view.cpp
    zone_tools.cpp
)
add_library(geocover::guiwidgets ALIAS geocover_gui_widgets)
set_target_properties(geocover_gui_widgets PROPERTIES AUTOMOC ON)
# Headers are included as "widgets/parameter_form.h".
target_include_directories(geocover_gui_widgets PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(geocover_gui_widgets
    PUBLIC geocover::document geocover::host Qt6::Widgets)
# Every user-visible string goes through tr(): no implicit QString from a C string.
target_compile_definitions(geocover_gui_widgets PRIVATE QT_NO_CAST_FROM_ASCII)
geocover_set_warnings(geocover_gui_widgets)
