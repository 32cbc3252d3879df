add_executable(transport_tests transport_tests.cpp)
# The converter tests reach into src/ and the generated types; the rest uses the public API.
target_include_directories(transport_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(transport_tests PRIVATE
  rovercosim::transport rovercosim::idl_fastdds rovercosim::idl_cyclonedds GTest::gtest_main rovercosim_warnings)
# Each test runs in its own process (gtest_discover_tests) on its own DDS domain, over loopback.
gtest_discover_tests(transport_tests
  PROPERTIES ENVIRONMENT "ROVERCOSIM_DDS_LOOPBACK=1" TIMEOUT 120
  DISCOVERY_TIMEOUT 30)
