# Minimal reproducers of bugs the fuzzers found (GoogleTest). Each fails until its bug is fixed;
# the inputs themselves are in regressions/<target>/ and replayed by fuzz_replay_<target>.
add_executable(fuzz_regression_tests regression_test.cpp)
target_link_libraries(fuzz_regression_tests PRIVATE rovercosim::runtime
  GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(fuzz_regression_tests PROPERTIES LABELS "fuzz")
