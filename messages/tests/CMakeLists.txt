# The schema files carry exactly the field lists (rovercosim.idl, telemetry.proto), and the checks
# derived from the lists.
add_executable(messages_tests schema_test.cpp)
target_link_libraries(messages_tests PRIVATE rovercosim::messages rovercosim::telemetry_proto
  GTest::gtest_main rovercosim_warnings)
target_compile_definitions(messages_tests PRIVATE ROVERCOSIM_IDL_FILE="${PROJECT_SOURCE_DIR}/idl/rovercosim.idl")
gtest_discover_tests(messages_tests TEST_PREFIX "messages." PROPERTIES LABELS "unit")
