// The watchdog's own test: one test that hangs when asked to (ROVERCOSIM_WATCHDOG_SELFTEST=1),
// run by watchdog_test.sh with a 1 s limit. Skipped otherwise, so listing or running the binary
// plainly passes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

TEST(Watchdog, HangsWhenAsked) {
  if (std::getenv("ROVERCOSIM_WATCHDOG_SELFTEST") == nullptr) GTEST_SKIP() << "set ROVERCOSIM_WATCHDOG_SELFTEST=1";
  std::this_thread::sleep_for(std::chrono::seconds(60));
}
