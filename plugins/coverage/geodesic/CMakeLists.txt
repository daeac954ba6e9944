geocover_add_plugin(geocover_coverage_geodesic
    ID geodesic KIND coverage CLASS_NAME GeodesicCoveragePlugin
    SOURCES geodesic_plugin.h geodesic_plugin.cpp
    LIBRARIES geocover::planning)
