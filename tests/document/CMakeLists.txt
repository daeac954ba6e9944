# Tests for geocover::document: undo commands, the property test, the .cppproj file (round
# trip, damaged-file corpus, kill test), background previews and autosave. The criteria are
# the real plugins, loaded by a PluginManager from the build tree.
add_library(document_test_support STATIC document_test_support.cpp)
target_link_libraries(document_test_support PUBLIC
    geocover::document geocover::host geocover::samples Qt6::Core)
target_compile_definitions(document_test_support PRIVATE
    GEOCOVER_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
geocover_set_warnings(document_test_support)

set(document_test_plugins)
foreach(plugin geocover_criterion_direct geocover_criterion_indirect
               geocover_coverage_geodesic geocover_coverage_optimise)
    if(TARGET ${plugin})
        list(APPEND document_test_plugins ${plugin})
    endif()
endforeach()

foreach(name commands property file preview autosave integrity zone background exports)
    geocover_add_test(test_document_${name} SOURCES test_document_${name}.cpp
                      LIBRARIES document_test_support LABELS document TIMEOUT 120)
    if(document_test_plugins)
        add_dependencies(test_document_${name} ${document_test_plugins})
    endif()
endforeach()

# The walk's reordered mesh copy is invisible to a project; reads a real STL through the importer.
geocover_add_test(test_document_walk_order SOURCES test_document_walk_order.cpp
                  LIBRARIES document_test_support geocover::io LABELS document TIMEOUT 120)
if(document_test_plugins)
    add_dependencies(test_document_walk_order ${document_test_plugins})
endif()

# The kill test's child: saves a large project in a loop until killed.
add_executable(document_save_loop save_loop_main.cpp)
target_link_libraries(document_save_loop PRIVATE document_test_support)
geocover_set_warnings(document_save_loop)
geocover_add_test(test_document_kill SOURCES test_document_kill.cpp
                  LIBRARIES geocover::document LABELS document TIMEOUT 180)
add_dependencies(test_document_kill document_save_loop)

# geocover-cli project new|info|run|export, end to end.
if(TARGET geocover_cli)
    geocover_add_test(test_project_cli SOURCES test_project_cli.cpp
                      LIBRARIES geocover::document geocover::samples LABELS document cli TIMEOUT 180)
    add_dependencies(test_project_cli geocover_cli)
    foreach(plugin geocover_criterion_direct geocover_criterion_indirect
                   geocover_coverage_geodesic geocover_travel_boustrophedon
                   geocover_post_kuka_krl)
        if(TARGET ${plugin})
            add_dependencies(test_project_cli ${plugin})
        endif()
    endforeach()
endif()

# The robot cell: its undo step and .cppproj field, and the reachability and placement jobs
# (the library robots solved by OPW directly, no plugins).
geocover_add_test(test_document_cell SOURCES test_document_cell.cpp
                  LIBRARIES geocover::document LABELS document TIMEOUT 180)
target_compile_definitions(test_document_cell PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")

# The simulation of the travel path with the robot cell (issue 16), OPW directly, no plugins.
geocover_add_test(test_document_simulation SOURCES test_document_simulation.cpp
                  LIBRARIES geocover::document LABELS document TIMEOUT 180)
target_compile_definitions(test_document_simulation PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")

# Automatic coverage kept to the robot cell's reach, through the coverage planner plugins.
geocover_add_test(test_document_reachable SOURCES test_document_reachable.cpp
                  LIBRARIES document_test_support LABELS document TIMEOUT 300)
target_compile_definitions(test_document_reachable PRIVATE
    GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
if(document_test_plugins)
    add_dependencies(test_document_reachable ${document_test_plugins})
endif()
