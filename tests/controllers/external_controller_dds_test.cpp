// The example external controller (examples/external_controller) as a separate process over
// real DDS, against a stand-in plant written with the project's own transport
// (rovercosim::transport): proves that the example's QoS, topic names and types match the
// nodes', that it echoes the run id and the step of the reading it answers, that it closes
// the loop at its own rate, and that it stops on RunControl STOP / ABORT.
// Until `rovercosim run --mode distributed --realtime` exists this stands in for the
// end-to-end test.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "rovercosim/transport/domain_id.hpp"
#include "rovercosim/transport/factory.hpp"

namespace svc = rovercosim::messages;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

/// This test process's domain id, held with a lock file for the process's life (DomainLock),
/// so parallel tests never share one.
int testDomain() {
  static const rovercosim::transport::DomainLock lock;
  return lock.id();
}

/// The example controller as a child process (killed on destruction if still running).
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    pid_ = ::fork();
    if (pid_ == 0) {
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !exit_code_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// Exit code, or nullopt if it has not exited within `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (!exit_code_ && Clock::now() < end) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      } else {
        std::this_thread::sleep_for(10ms);
      }
    }
    return exit_code_;
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

struct LoopResult {
  std::size_t commands = 0;
  double last_torque_Nm = 0.0;
  bool run_ids_ok = true;
  bool steps_ok = true;       ///< every command's step <= the newest published step, increasing
  bool wheel_speeds_ok = true;
  bool heartbeat_seen = false;
};

/// Stand-in plant: a quasi-static side bogie (2.5 N per N m from the middle to the front
/// wheel, loads 200 / 300 / 240 N at T = 0) published at ~1 kHz for `duration`, then a
/// RunControl `stop_command`.
LoopResult runPlant(const std::string& vendor, svc::RunCommand stop_command,
                    std::optional<int>& exit_code) {
  const int domain = testDomain();
  const std::uint64_t run_id = 0x5eed0000ULL + static_cast<std::uint64_t>(::getpid());
  auto transport = rovercosim::transport::makeTransport(vendor, domain);
  auto config_w = transport->writer<svc::RunConfig>();
  auto control_w = transport->writer<svc::RunControl>();
  auto sensors_w = transport->writer<svc::SensorReadings>();
  auto commands_r = transport->reader<svc::ActuatorCommands>();
  auto status_r = transport->reader<svc::NodeStatus>();
  svc::RunConfig config;
  config.run_id = run_id;
  config.scenario_json = "{}";
  config.total_steps = 1000000;
  config.dt_s = 0.001;
  config_w->write(config);

  Child child({ROVERCOSIM_EXTERNAL_CONTROLLER_EXE, "--domain", std::to_string(domain), "--rate", "200",
               "--start-time", "0.1", "--timeout", "60", "--quiet"});
  LoopResult r;
  if (!child.started()) return r;
  // Discovery both ways before the first step (volatile samples are not replayed).
  const auto match_deadline = Clock::now() + 15s;
  while ((sensors_w->matchedReaders() == 0 || commands_r->matchedWriters() == 0 || status_r->matchedWriters() == 0) &&
         Clock::now() < match_deadline) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_GT(sensors_w->matchedReaders(), 0u) << vendor << ": the controller's reader never matched";
  EXPECT_GT(status_r->matchedWriters(), 0u) << vendor << ": the controller's status writer never matched";

  svc::SensorReadings s;
  s.run_id = run_id;
  svc::ActuatorCommands c;
  svc::NodeStatus st;
  double torque_Nm = 0.0;
  std::uint64_t last_command_step = 0;
  const auto t0 = Clock::now();
  constexpr std::uint64_t kSteps = 3000;
  for (std::uint64_t k = 0; k < kSteps; ++k) {
    s.step = k;
    s.time_s = 0.001 * static_cast<double>(k);
    const double shift = 2.5 * torque_Nm;
    s.leg_normal_N = {200 + shift, 200 + shift, 300 - shift, 300 - shift, 240, 240};
    sensors_w->write(s);
    while (commands_r->take(c)) {
      ++r.commands;
      r.run_ids_ok = r.run_ids_ok && c.run_id == run_id;
      r.steps_ok = r.steps_ok && c.step <= k && (r.commands == 1 || c.step > last_command_step);
      last_command_step = c.step;
      for (double w : c.wheel_speed_rad_s) r.wheel_speeds_ok = r.wheel_speeds_ok && w == 0.4;
      torque_Nm = c.bogie_torque_Nm[0];  // applied until the next command, as on hardware
    }
    // Status is keep-last: read it as it comes, not only at the end.
    while (status_r->take(st)) r.heartbeat_seen = r.heartbeat_seen || st.role == svc::Role::kController;
    std::this_thread::sleep_until(t0 + std::chrono::microseconds(1000 * (k + 1)));
  }
  while (status_r->take(st)) r.heartbeat_seen = r.heartbeat_seen || st.role == svc::Role::kController;
  r.last_torque_Nm = torque_Nm;

  svc::RunControl control;
  control.run_id = run_id;
  control.command = stop_command;
  control.step = kSteps;
  control_w->write(control);
  exit_code = child.wait(15s);
  return r;
}

class ExternalControllerDds : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(ExternalControllerDds, ClosesTheLoopEchoesRunAndStepAndStopsOnStop) {
  std::optional<int> exit_code;
  const LoopResult r = runPlant(GetParam(), svc::RunCommand::kStop, exit_code);
  // 3 s at 200 Hz is ~600 commands; a loaded 2-core machine may drop the rate a lot.
  EXPECT_GT(r.commands, 60u);
  EXPECT_TRUE(r.run_ids_ok);
  EXPECT_TRUE(r.steps_ok) << "a command answered a step not yet published, or steps went back";
  EXPECT_TRUE(r.wheel_speeds_ok);
  EXPECT_TRUE(r.heartbeat_seen) << "no NodeStatus heartbeat with role controller";
  // The PI evens front and middle: e = 100 N - 5 N/(N m) * T vanishes at T = 20 N m.
  EXPECT_NEAR(r.last_torque_Nm, 20.0, 1.0);
  ASSERT_TRUE(exit_code.has_value()) << "the controller did not stop on RunControl STOP";
  EXPECT_EQ(*exit_code, 0);
}

TEST_P(ExternalControllerDds, ExitsWithOneOnAbort) {
  std::optional<int> exit_code;
  const LoopResult r = runPlant(GetParam(), svc::RunCommand::kAbort, exit_code);
  EXPECT_GT(r.commands, 0u);
  ASSERT_TRUE(exit_code.has_value()) << "the controller did not stop on RunControl ABORT";
  EXPECT_EQ(*exit_code, 1);
}

// The plant side on either vendor: the example uses Fast DDS, so "cyclonedds" checks the
// cross-vendor path as well.
INSTANTIATE_TEST_SUITE_P(PlantVendor, ExternalControllerDds, ::testing::Values("fastdds", "cyclonedds"),
                         [](const auto& info) { return info.param; });
