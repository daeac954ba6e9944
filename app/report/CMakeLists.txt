# geocover::report — the inspection plan report (PDF and XHTML), shared by geocover-cli and the
# GUI. QtGui only (QPdfWriter, QTextDocument, QPainter): no widgets and no Qt 3D, so the panel
# pictures are drawn in software and the report works on a headless server.
find_package(Qt6 REQUIRED COMPONENTS Gui)
add_library(geocover_report STATIC
    report_data.cpp
    viewing_statistics.cpp
    panel_render.cpp
    report_plots.cpp
    report_sections.cpp
    report_html.cpp
    report_writer.cpp
)
add_library(geocover::report ALIAS geocover_report)
# Included as "report/...", as the core libraries are.
target_include_directories(geocover_report PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(geocover_report PUBLIC geocover::document geocover::planning
                      geocover::geometry Qt6::Gui)
geocover_set_warnings(geocover_report)
