# motion tests: collision checks, timing and sequencing against analytic answers.
foreach(name test_collision test_sequencing)
    geocover_add_test(${name} SOURCES ${name}.cpp motion_test_support.h
                      LIBRARIES geocover::motion geocover::robot)
    target_compile_definitions(${name} PRIVATE
        GEOCOVER_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
endforeach()
