add_executable(transport_tests transport_tests.cpp)
target_link_libraries(transport_tests PRIVATE rovercosim::transport GTest::gtest_main rovercosim_warnings)
# Each test runs in its own process (gtest_discover_tests) on its own DDS domain, over loopback.
gtest_discover_tests(transport_tests
  PROPERTIES ENVIRONMENT "ROVERCOSIM_DDS_LOOPBACK=1" TIMEOUT 120
  DISCOVERY_TIMEOUT 30)
