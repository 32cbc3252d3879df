# Distributed-shell pieces that need no network, reaching into src/: ROVERCOSIM_FAULT parsing and
# the silence judge; the logger's progress publisher over the in-memory transport (label
# "monitor" too, with the `rovercosim monitor` runs of tests/distributed).
add_executable(distributed_tests fault_params_test.cpp)
add_executable(distributed_progress_tests progress_publisher_test.cpp)
foreach(_t distributed_tests distributed_progress_tests)
  target_include_directories(${_t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
  target_link_libraries(${_t} PRIVATE rovercosim::distributed GTest::gtest_main rovercosim_warnings)
endforeach()
gtest_discover_tests(distributed_tests TEST_PREFIX "distributed." PROPERTIES LABELS "unit")
gtest_discover_tests(distributed_progress_tests TEST_PREFIX "distributed." PROPERTIES LABELS "unit;monitor")
