# What the test binaries share. rovercosim_test_watchdog: linked into the test binaries that
# talk DDS, it prints every thread's stack and aborts when one test hangs (watchdog.cpp).
add_library(rovercosim_test_watchdog OBJECT watchdog.cpp)
target_link_libraries(rovercosim_test_watchdog PRIVATE GTest::gtest rovercosim_warnings)

add_executable(watchdog_selftest watchdog_self_test.cpp)
target_link_libraries(watchdog_selftest PRIVATE GTest::gtest_main rovercosim_warnings rovercosim_test_watchdog)
add_test(NAME support.watchdog COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/watchdog_test.sh $<TARGET_FILE:watchdog_selftest>)
set_tests_properties(support.watchdog PROPERTIES LABELS unit TIMEOUT 60)
