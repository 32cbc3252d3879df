# Unit tests of the controller library (no network, no files). The study's Tables 9 and 10 are
# checked in services/study/tests, which reads the study's numbers.
add_executable(controller_tests
  polynomial_test.cpp
  load_optimizer_test.cpp
  controllers_test.cpp
)
target_link_libraries(controller_tests PRIVATE rovercosim::controller GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(controller_tests TEST_PREFIX "controller." DISCOVERY_TIMEOUT 30 PROPERTIES LABELS "unit")
