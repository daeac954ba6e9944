# Travel planning: the Qt-free algorithms and robot frames, then the planner plugins and the
# travel result file (added once the plugin targets exist).
geocover_add_test(test_travel_planning
    SOURCES test_travel_planning.cpp travel_fixtures.h
    LIBRARIES geocover::planning
    LABELS travel)
geocover_add_test(test_travel_frames
    SOURCES test_robot_frames.cpp
    LIBRARIES geocover::planning
    LABELS travel)

if(TARGET geocover_travel_boustrophedon AND TARGET geocover_travel_tsp AND TARGET geocover::document)
    geocover_add_test(test_travel_plugins
        SOURCES test_travel_plugins.cpp travel_fixtures.h
        LIBRARIES geocover::document geocover::host geocover::planning
        LABELS travel)
    # The test loads the plugins from the build tree's plugin folder: build them first.
    add_dependencies(test_travel_plugins geocover_travel_boustrophedon geocover_travel_tsp)
endif()

if(TARGET geocover_cli AND TARGET geocover_travel_boustrophedon AND TARGET geocover_post_gcode)
    geocover_add_test(test_travel_cli
        SOURCES test_travel_cli.cpp travel_fixtures.h
        LIBRARIES geocover::document geocover::planning
        LABELS travel cli)
    add_dependencies(test_travel_cli geocover_cli geocover_travel_boustrophedon geocover_travel_tsp
                     geocover_post_kuka_krl geocover_post_abb_rapid geocover_post_gcode)
endif()
