# Runtime pieces that need no network: scenario loading and the error messages it gives,
# the scenario layer's edits, readiness by role, a run's setup from its scenario.
add_executable(runtime_tests scenario_json_test.cpp scenario_edit_test.cpp step_node_test.cpp run_setup_test.cpp)
target_link_libraries(runtime_tests PRIVATE rovercosim::runtime GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(runtime_tests TEST_PREFIX "runtime." PROPERTIES LABELS "unit")
