add_executable(transport_tests transport_test.cpp)
# The converter tests reach into src/ and the generated types; the rest uses the public API.
target_include_directories(transport_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src/fastdds ${CMAKE_CURRENT_SOURCE_DIR}/../src/cyclonedds)
target_link_libraries(transport_tests PRIVATE
  rovercosim::transport rovercosim::idl_fastdds rovercosim::idl_cyclonedds GTest::gtest_main rovercosim_warnings
  rovercosim_test_watchdog)  # a hung test prints its stacks (tests/support)
# Each test runs in its own process (gtest_discover_tests) on its own DDS domain, over loopback
# (the tests ask for loopback explicitly).
set(_transport_test_env "")
if(ROVERCOSIM_SANITIZE)
  # Fast DDS 2.9.1 itself deletes an RTPSReader through the wrong type when a participant is
  # destroyed (WLP::~WLP); not ours, and harmless in practice.
  set(_transport_test_env ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
# layout: not a unit test: they run the DDS vendors' participants (loopback, seconds each).
gtest_discover_tests(transport_tests
  PROPERTIES TIMEOUT 120 LABELS "transport" ${_transport_test_env}
  DISCOVERY_TIMEOUT 30)
