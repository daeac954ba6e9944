# Tests for geocover::pluginapi (the host's loading and checks are tested in tests/host).
geocover_add_test(test_parameter_schema SOURCES test_parameter_schema.cpp
                  LIBRARIES geocover::pluginapi LABELS pluginapi)
