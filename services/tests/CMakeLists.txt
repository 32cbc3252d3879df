# Tests of the runtime pieces that need no network (schema loading, CLI behaviour).
add_executable(services_tests json_schema_test.cpp)
target_link_libraries(services_tests PRIVATE rovercosim::services_core GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(services_tests PROPERTIES LABELS "unit")

# Command-line behaviour of the real executable (exit codes, messages, outputs).
add_test(NAME cli.wheel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_wheel_test.sh $<TARGET_FILE:rovercosim>)
set_tests_properties(cli.wheel PROPERTIES LABELS "cli")
