// Example external controller: a stand-alone process that drives a co-simulation run (scenario
// controller.mode "external") through the public DDS topics only, the way a real rover
// controller would. It links nothing of the project but the Fast DDS types generated from
// rovercosim.idl (printed by the build from messages/). See README.md.
//
//   rovercosim_external_controller --domain 7 [--rate 200] [--timeout 600] [--idle-timeout 2]
//       [--wheel-speed 0.4] [--kp 0.2] [--ki 1.0] [--torque-limit 60] [--rate-limit 100]
//       [--start-time 1.0] [--run-id ID] [--quiet]
//
// Exit status: 0 stopped by RunControl STOP or the run's RunResult, 1 RunControl ABORT,
// 2 bad command line, 3 timed out, 4 DDS set-up failed.

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include <rovercosim/idl/fastdds/rovercosim.h>
#include <rovercosim/idl/fastdds/rovercosimPubSubTypes.h>

#include "control_law.hpp"
#include "fastdds_participant.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
namespace idl = rovercosim::idl;
namespace ec = rovercosim::external_controller;
using Clock = std::chrono::steady_clock;

struct Options {
  int domain = 0;
  double rate_hz = 200.0;
  double timeout_s = 600.0;
  double idle_timeout_s = 2.0;
  std::uint64_t run_id = 0;
  bool quiet = false;
  ec::LawParams law;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "rovercosim_external_controller: " << why << "\n"
            << "usage: rovercosim_external_controller --domain ID [--rate HZ] [--timeout S] [--idle-timeout S]\n"
            << "       [--wheel-speed RAD_S] [--kp NM_PER_N] [--ki NM_PER_NS] [--torque-limit NM]\n"
            << "       [--rate-limit NM_S] [--start-time S] [--run-id ID] [--quiet]\n";
  std::exit(2);
}

double number(const char* flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) usage(std::string(flag) + ": not a number: " + text);
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quiet") { o.quiet = true; continue; }
    if (a == "--help" || a == "-h") usage("drives an external-controller run over the public DDS topics");
    if (i + 1 >= argc) usage(a + ": missing value");
    const char* v = argv[++i];
    if (a == "--domain") o.domain = static_cast<int>(number("--domain", v));
    else if (a == "--rate") o.rate_hz = number("--rate", v);
    else if (a == "--timeout") o.timeout_s = number("--timeout", v);
    else if (a == "--idle-timeout") o.idle_timeout_s = number("--idle-timeout", v);
    else if (a == "--run-id") o.run_id = std::strtoull(v, nullptr, 10);
    else if (a == "--wheel-speed") o.law.wheel_speed_rad_s = number("--wheel-speed", v);
    else if (a == "--kp") o.law.kp_Nm_per_N = number("--kp", v);
    else if (a == "--ki") o.law.ki_Nm_per_N_s = number("--ki", v);
    else if (a == "--torque-limit") o.law.torque_limit_Nm = number("--torque-limit", v);
    else if (a == "--rate-limit") o.law.rate_limit_Nm_s = number("--rate-limit", v);
    else if (a == "--start-time") o.law.start_time_s = number("--start-time", v);
    else usage("unknown option " + a);
  }
  if (o.domain < 0 || o.domain > 232) usage("--domain " + std::to_string(o.domain) + ": allowed 0..232");
  if (!(o.rate_hz > 0.0 && o.rate_hz <= 10000.0)) usage("--rate: allowed (0, 10000] Hz");
  if (!(o.timeout_s > 0.0)) usage("--timeout: allowed > 0 s");
  if (!(o.idle_timeout_s > 0.0)) usage("--idle-timeout: allowed > 0 s");
  try {
    ec::validate(o.law);
  } catch (const std::invalid_argument& e) {
    usage(e.what());
  }
  return o;
}

using rovercosim::examples::Participant;
using rovercosim::examples::Qos;
using rovercosim::examples::takeNext;
using namespace rovercosim::examples;  // NodeState

constexpr std::uint8_t kRoleController = 3;  // messages::Role::kController

int run(const Options& o) {
  Participant p(o.domain, "rovercosim_external_controller");
  dds::DataReader* config_reader = p.reader<idl::RunConfigPubSubType>("rovercosim/run_config", Qos::kConfiguration);
  dds::DataReader* control_reader = p.reader<idl::RunControlPubSubType>("rovercosim/run_control", Qos::kConfiguration);
  dds::DataReader* result_reader = p.reader<idl::RunResultPubSubType>("rovercosim/run_result", Qos::kConfiguration);
  dds::DataReader* sensor_reader = p.reader<idl::SensorReadingsPubSubType>("rovercosim/sensor_readings", Qos::kStepData);
  dds::DataWriter* command_writer = p.writer<idl::ActuatorCommandsPubSubType>("rovercosim/actuator_commands", Qos::kStepData);
  dds::DataWriter* status_writer = p.writer<idl::NodeStatusPubSubType>("rovercosim/node_status", Qos::kStatus);

  ec::RunTracker tracker;
  tracker.run_id = o.run_id;
  tracker.fixed = o.run_id != 0;
  ec::LawState law_state;
  idl::RunConfig config;
  idl::RunControl control;
  idl::RunResult result;
  idl::SensorReadings sensors;
  idl::ActuatorCommands command;
  idl::NodeStatus status;
  status.role(kRoleController);
  status.node_name("external_controller");
  status.vendor("fastdds");
  std::uint64_t commands_sent = 0, readings_used = 0, sequence = 0;

  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
  const auto t0 = Clock::now();
  auto last_reading = t0, last_status = t0 - std::chrono::seconds(1);
  for (std::uint64_t tick = 0; tracker.stop == ec::StopReason::kRunning; ++tick) {
    const auto now = Clock::now();
    while (takeNext(config_reader, config)) {
      tracker.onRunConfig(config.run_id());
    }
    while (takeNext(control_reader, control)) tracker.onRunControl(control.run_id(), control.command());
    while (takeNext(result_reader, result)) tracker.onRunResult(result.run_id());

    // Free-running: use only the newest reading of this run that arrived since the last tick.
    bool fresh = false;
    ec::LawInput in;
    while (takeNext(sensor_reader, sensors)) {
      if (!tracker.acceptReading(sensors.run_id(), sensors.step())) continue;
      fresh = true;
      in.time_s = sensors.time_s();
      in.leg_normal_N = sensors.leg_normal_N();
    }
    if (fresh) {
      last_reading = now;
      ++readings_used;
      const ec::LawOutput out = ec::lawStep(o.law, law_state, in);
      command.run_id(tracker.run_id);
      command.step(tracker.newest_step);  // echo: the step of the reading this command answers
      command.wheel_speed_rad_s(out.wheel_speed_rad_s);
      command.bogie_torque_Nm(out.bogie_torque_Nm);
      command.payload_position_m(0.0);
      command_writer->write(&command);
      ++commands_sent;
    }
    if (now - last_status >= std::chrono::milliseconds(100)) {  // heartbeat
      last_status = now;
      status.run_id(tracker.run_id);
      status.state(tracker.saw_readings ? kRunning : (tracker.run_id != 0 ? kReady : kStarting));
      status.step(tracker.newest_step);
      status.sequence(sequence++);
      status_writer->write(&status);
    }
    const std::chrono::duration<double> since_reading = now - last_reading, since_start = now - t0;
    tracker.checkTimeouts(since_reading.count(), since_start.count(), o.idle_timeout_s, o.timeout_s);
    std::this_thread::sleep_until(t0 + (tick + 1) * period);
  }
  status.state(tracker.stop == ec::StopReason::kStopCommand || tracker.stop == ec::StopReason::kRunFinished ? kDone
                                                                                                           : kFailed);
  status.message(ec::describe(tracker.stop));
  status.sequence(sequence++);
  status_writer->write(&status);
  if (!o.quiet) {
    std::cerr << "external_controller: run " << tracker.run_id << ": " << ec::describe(tracker.stop) << "; "
              << readings_used << " readings used, " << commands_sent << " commands sent, last step "
              << tracker.newest_step << ", torque " << law_state.torque_Nm << " N m\n";
  }
  return ec::exitCode(tracker.stop);
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  return guardedMain("rovercosim_external_controller", [&] { return run(options); });
}
