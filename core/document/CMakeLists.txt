# geocover::document — plans, the Document with its undo stack, and the .cppproj file.
# QtCore (and later QtGui) only: no Widgets, so it is testable headless.
add_library(geocover_document STATIC
    src/json_reader.cpp
    src/plan.cpp
    src/plan_json.cpp
    src/node_json.cpp
    src/path_json.cpp
)
add_library(geocover::document ALIAS geocover_document)
target_link_libraries(geocover_document PUBLIC geocover::planning Qt6::Core)
set_target_properties(geocover_document PROPERTIES POSITION_INDEPENDENT_CODE ON)
geocover_set_warnings(geocover_document)

# The Document: project data, undo commands (QUndoStack is in QtGui in Qt 6, as is QColor),
# background previews, the .cppproj file, autosave. Still no Widgets.
find_package(Qt6 REQUIRED COMPONENTS Gui)
target_sources(geocover_document PRIVATE
    src/project_data.cpp
    src/placement.cpp
    src/mesh_codec.cpp
    src/json_extras.cpp
    src/project_json.cpp
    src/project_entities_json.cpp
    src/file_hash.cpp
    src/background_task.cpp
    src/background_jobs.cpp
    src/document.cpp
    src/document_actions.cpp
    src/document_zone.cpp
    src/document_background.cpp
    src/document_coverage.cpp
    src/document_autosave.cpp
    src/robot_cell.cpp
    src/cell_json.cpp
    src/cell_reachability.cpp
    src/robot_jobs.cpp
    src/document_cell.cpp
    src/document_robot_jobs.cpp
    src/cell_simulation.cpp
    src/reachable_viewpoints.cpp
    src/simulation_job.cpp
    src/document_simulation.cpp
    src/travel_staleness.cpp
    src/commands/panel_commands.cpp
    src/commands/session_commands.cpp
    src/commands/set_commands.cpp
    document.h
)
# robot: the robot cell's reachability and base placement jobs (solvers come from the
# programs through RobotProvider).
target_link_libraries(geocover_document PUBLIC Qt6::Gui geocover::robot)
# motion: the simulation of the travel path with the robot cell (collisions, cycle time).
target_link_libraries(geocover_document PUBLIC geocover::motion)
set_target_properties(geocover_document PROPERTIES AUTOMOC ON)
