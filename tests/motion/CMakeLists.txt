# motion tests: collision checks against analytic clearances and contacts.
foreach(name test_collision)
    geocover_add_test(${name} SOURCES ${name}.cpp motion_test_support.h
                      LIBRARIES geocover::motion geocover::robot)
    target_compile_definitions(${name} PRIVATE
        GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
endforeach()
