geocover_add_plugin(geocover_coverage_optimise
    ID optimise KIND coverage CLASS_NAME OptimiseCoveragePlugin
    SOURCES optimise_plugin.h optimise_plugin.cpp
    LIBRARIES geocover::planning)
