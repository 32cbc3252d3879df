# The printed schema carries exactly the field lists (the IDL, telemetry.proto), the per-wheel
# interface moves every field, and the checks derived from the lists.
add_executable(messages_tests schema_test.cpp)
target_link_libraries(messages_tests PRIVATE rovercosim::messages rovercosim::telemetry_proto
  GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(messages_tests TEST_PREFIX "messages." PROPERTIES LABELS "unit")
