# The report read back with poppler-utils (pdftotext, pdftoppm), as a user would check it.
find_package(Qt6 REQUIRED COMPONENTS Gui)
find_program(GEOCOVER_PDFTOTEXT pdftotext REQUIRED)
find_program(GEOCOVER_PDFTOPPM pdftoppm REQUIRED)
geocover_add_test(test_report SOURCES test_report.cpp
                  LIBRARIES geocover::document geocover::planning Qt6::Gui TIMEOUT 600)
target_compile_definitions(test_report PRIVATE
    GEOCOVER_PDFTOTEXT="${GEOCOVER_PDFTOTEXT}" GEOCOVER_PDFTOPPM="${GEOCOVER_PDFTOPPM}")
add_dependencies(test_report geocover_cli geocover_criterion_indirect geocover_travel_tsp)
# A project with a robot cell: the report checks its reachability through the solvers.
add_dependencies(test_report geocover_kinematics_opw geocover_kinematics_kdl)
# Under ASan (packaging/sanitize.sh) LeakSanitizer's tracer dies at the exit of this project's
# geocover-cli report ("Tracer caught signal 11", before any finding; seen since 2026-12-17, to
# be found): leaks are not checked here, the rest of ASan and UBSan is. test_report_heatmap and
# test_report_programs run the same command with the leak check. Ignored by the release run.
# Suspected cause: a TBB worker still winding down during the exit-time check (thread logs);
# geocover-cli now joins TBB's workers before it exits (app/cli/main.cpp). The exception stays
# until repeated ASan runs of this test with detect_leaks=1 are clean: 20 of 20 were on
# 2026-12-17 (build/h-asan, after the join), not yet proof for a crash seen once in 54 runs.
set_property(TEST test_report APPEND PROPERTY ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:check_initialization_order=1:strict_init_order=1")

# The heat-map page's colours in the shares of a constructed plate's analytic overlap.
geocover_add_test(test_report_heatmap SOURCES test_report_heatmap.cpp
                  LIBRARIES geocover::document geocover::planning Qt6::Gui TIMEOUT 300)
target_compile_definitions(test_report_heatmap PRIVATE GEOCOVER_PDFTOPPM="${GEOCOVER_PDFTOPPM}")
target_include_directories(test_report_heatmap PRIVATE "${PROJECT_SOURCE_DIR}/tests")
add_dependencies(test_report_heatmap geocover_cli)

# export --record writes the programs into the project; the report checks them on disk.
geocover_add_test(test_report_programs SOURCES test_report_programs.cpp LIBRARIES Qt6::Core
                  TIMEOUT 300)
target_include_directories(test_report_programs PRIVATE "${PROJECT_SOURCE_DIR}/tests")
add_dependencies(test_report_programs geocover_cli geocover_criterion_indirect
                 geocover_travel_boustrophedon geocover_post_kuka_krl)

# File → Export Report in the main window: the save dialog's path, background work with
# progress, the written file, one clear message when there is nothing to report.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
geocover_add_test(test_gui_report SOURCES test_gui_report.cpp
                  LIBRARIES geocover::gui LABELS gui TIMEOUT 600)
target_include_directories(test_gui_report PRIVATE "${PROJECT_SOURCE_DIR}/tests/gui")
add_dependencies(test_gui_report geocover_cli geocover_criterion_indirect)

# The report's renderer hook (ReportContext::panelRenderer): the oblique views are the pictures it
# returns, labelled by the report; a picture it cannot give is the software one; captions say
# which.
geocover_add_test(test_report_renderer_hook SOURCES test_report_renderer_hook.cpp
                  LIBRARIES geocover::report Qt6::Gui TIMEOUT 300)
target_include_directories(test_report_renderer_hook PRIVATE "${PROJECT_SOURCE_DIR}/tests")
add_dependencies(test_report_renderer_hook geocover_cli geocover_criterion_indirect)

# The report on the Document's kept coverage samples: no second sampling, the same figures.
geocover_add_test(test_report_kept_samples SOURCES test_report_kept_samples.cpp
                  LIBRARIES geocover::report Qt6::Gui TIMEOUT 300)
target_include_directories(test_report_kept_samples PRIVATE "${PROJECT_SOURCE_DIR}/tests")
add_dependencies(test_report_kept_samples geocover_cli geocover_criterion_indirect)

# The report's Qt 3D pictures (gui::ReportPictures) against its software renderer under Xvfb:
# the same silhouette and the heat-map colours in the same proportions.
geocover_add_render_test(test_report_qt3d_picture SOURCES test_report_qt3d_picture.cpp
                         LIBRARIES geocover::gui geocover::samples LABELS gui)
target_include_directories(test_report_qt3d_picture PRIVATE "${PROJECT_SOURCE_DIR}/tests"
                           "${PROJECT_SOURCE_DIR}/tests/viewport")

# File → Export Report under Xvfb: the oblique views are the Qt 3D pictures, read back from the
# XHTML report and compared with the software ones; with no time for a frame it falls back.
geocover_add_render_test(test_report_render SOURCES test_report_render.cpp
                         LIBRARIES geocover::gui LABELS gui)
target_include_directories(test_report_render PRIVATE "${PROJECT_SOURCE_DIR}/tests"
                           "${PROJECT_SOURCE_DIR}/tests/gui" "${PROJECT_SOURCE_DIR}/tests/viewport")
add_dependencies(test_report_render geocover_cli geocover_criterion_indirect)
