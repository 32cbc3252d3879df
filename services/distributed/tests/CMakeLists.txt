# Distributed-shell pieces that need no network, reaching into src/: ROVERCOSIM_FAULT parsing and
# the silence judge; the logger's progress publisher over the in-memory transport.
add_executable(distributed_tests fault_params_test.cpp progress_publisher_test.cpp)
target_include_directories(distributed_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(distributed_tests PRIVATE rovercosim::distributed GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(distributed_tests TEST_PREFIX "distributed." PROPERTIES LABELS "unit")
