// A watchdog for the test binaries that talk DDS. A test that hangs until ctest's timeout leaves
// only "Timeout" behind, and a test that fails once is a bug with a signature: when one test
// runs longer than ROVERCOSIM_TEST_WATCHDOG_S seconds (default 90; ctest gives these binaries
// 120), this prints the test's name and every thread's stack (gdb, a test package of
// scripts/setup.sh) and aborts, so the failure names the wait it hung in.
//
// Linked in as an object library: it registers itself with GoogleTest before main.
#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

namespace {

using Clock = std::chrono::steady_clock;

/// ROVERCOSIM_TEST_WATCHDOG_S, 1..3600 (default 90). A bad value ends the binary with a message.
std::chrono::seconds limitFromEnvironment() {
  const char* text = std::getenv("ROVERCOSIM_TEST_WATCHDOG_S");
  if (text == nullptr || *text == '\0') return std::chrono::seconds(90);
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 1 || value > 3600) {
    std::fprintf(stderr, "ROVERCOSIM_TEST_WATCHDOG_S='%s': a whole number of seconds in [1, 3600]\n", text);
    std::exit(2);
  }
  return std::chrono::seconds(value);
}

/// Prints every thread's stack of this process on stderr: gdb attached from a child, at most 60 s.
void printStacks() {
  const std::string pid = std::to_string(::getpid());
  const char* argv[] = {"gdb", "-p", pid.c_str(), "-batch", "-nx", "-ex", "thread apply all bt 30", nullptr};
  ::prctl(PR_SET_PTRACER, PR_SET_PTRACER_ANY, 0, 0, 0);  // Yama: let the child attach to us
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(STDERR_FILENO, STDOUT_FILENO);
    ::execvp("gdb", const_cast<char* const*>(argv));
    static const char kNoGdb[] = "watchdog: gdb not found: no stacks\n";
    [[maybe_unused]] const auto n = ::write(STDERR_FILENO, kNoGdb, sizeof kNoGdb - 1);
    ::_exit(127);
  }
  if (child < 0) return;
  const auto until = Clock::now() + std::chrono::seconds(60);
  while (::waitpid(child, nullptr, WNOHANG) == 0) {
    if (Clock::now() > until) {
      ::kill(child, SIGKILL);
      ::waitpid(child, nullptr, 0);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

class Watchdog final : public testing::EmptyTestEventListener {
 public:
  explicit Watchdog(std::chrono::seconds limit) : limit_(limit), thread_([this] { watch(); }) {}
  ~Watchdog() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  void OnTestStart(const testing::TestInfo& info) override {
    std::lock_guard<std::mutex> lock(mutex_);
    test_ = std::string(info.test_suite_name()) + "." + info.name();
    deadline_ = Clock::now() + limit_;
    armed_ = true;
    wake_.notify_all();
  }
  void OnTestEnd(const testing::TestInfo&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    armed_ = false;
    wake_.notify_all();
  }

 private:
  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
      if (!armed_) {
        wake_.wait(lock);
      } else if (Clock::now() < deadline_) {
        wake_.wait_until(lock, deadline_);
      } else {
        std::fprintf(stderr, "watchdog: %s still running after %lld s (ROVERCOSIM_TEST_WATCHDOG_S); every thread's stack:\n",
                     test_.c_str(), static_cast<long long>(limit_.count()));
        std::fflush(stderr);
        printStacks();
        std::abort();
      }
    }
  }

  const std::chrono::seconds limit_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool armed_ = false;
  std::string test_;
  Clock::time_point deadline_{};
  std::thread thread_;  // last: starts once the rest is constructed
};

[[maybe_unused]] const bool kRegistered = [] {
  testing::UnitTest::GetInstance()->listeners().Append(new Watchdog(limitFromEnvironment()));
  return true;
}();

}  // namespace
