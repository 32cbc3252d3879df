// Example external terrain: a stand-alone process that plays the terrain of a co-simulation run
// (scenario terrain.mode "external") through the public DDS topics only, the way a test rig or
// another soil model would. It links nothing of the project but the Fast DDS types generated
// from rovercosim.idl (printed by the build from messages/); its soil law (soil_law.hpp) is its
// own. See README.md.
//
//   rovercosim_external_terrain --domain 7 [--timeout 600] [--idle-timeout 5] [--mu 0.55] [--s0 0.25]
//       [--n 1] [--kc 1400] [--kphi 2e6] [--radius 0.175] [--width 0.15] [--malformed-from STEP] [--quiet]
//
// Exit status: 0 stopped by RunControl STOP or the run's RunResult, 1 RunControl ABORT,
// 2 bad command line, 3 timed out, 4 DDS set-up failed.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <thread>

#include <rovercosim/idl/fastdds/rovercosim.h>
#include <rovercosim/idl/fastdds/rovercosimPubSubTypes.h>

#include "fastdds_participant.hpp"
#include "soil_law.hpp"

namespace {

namespace idl = rovercosim::idl;
namespace et = rovercosim::external_terrain;
using namespace rovercosim::examples;
using Clock = std::chrono::steady_clock;

constexpr std::uint8_t kRoleTerrain = 2;  // messages::Role::kTerrain
constexpr std::uint8_t kStop = 2, kAbort = 3;  // messages::RunCommand
constexpr int kWheels = 6;

struct Options {
  int domain = -1;
  double timeout_s = 600.0;
  double idle_timeout_s = 5.0;
  long long malformed_from = -1;  ///< test knob: from this step on, answer with a NaN normal force
  bool quiet = false;
  et::LawParams law;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "rovercosim_external_terrain: " << why << "\n"
            << "usage: rovercosim_external_terrain --domain ID [--timeout S] [--idle-timeout S] [--mu MU] [--s0 S0]\n"
            << "       [--n N] [--kc KC] [--kphi KPHI] [--radius M] [--width M] [--malformed-from STEP] [--quiet]\n";
  std::exit(2);
}

double number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) usage(flag + ": not a number: " + text);
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quiet") {
      o.quiet = true;
      continue;
    }
    if (a == "--help" || a == "-h") usage("plays the terrain of a run (terrain.mode external) over the public DDS topics");
    if (i + 1 >= argc) usage(a + ": missing value");
    const double v = number(a, argv[++i]);
    if (a == "--domain") o.domain = static_cast<int>(v);
    else if (a == "--timeout") o.timeout_s = v;
    else if (a == "--idle-timeout") o.idle_timeout_s = v;
    else if (a == "--malformed-from") o.malformed_from = static_cast<long long>(v);
    else if (a == "--mu") o.law.mu = v;
    else if (a == "--s0") o.law.s0 = v;
    else if (a == "--n") o.law.n = v;
    else if (a == "--kc") o.law.k_c = v;
    else if (a == "--kphi") o.law.k_phi = v;
    else if (a == "--radius") o.law.radius_m = v;
    else if (a == "--width") o.law.width_m = v;
    else usage("unknown option " + a);
  }
  if (o.domain < 0 || o.domain > 232) usage("--domain: give the run's DDS domain id, 0..232");
  if (!(o.timeout_s > 0.0) || !(o.idle_timeout_s > 0.0)) usage("--timeout, --idle-timeout: allowed > 0 s");
  try {
    et::validate(o.law);
  } catch (const std::invalid_argument& e) {
    usage(e.what());
  }
  return o;
}

/// The contacts answering one kinematics sample (the same run id and step).
void answer(const Options& o, const idl::WheelKinematics& k, idl::WheelContacts& c) {
  c.run_id(k.run_id());
  c.step(k.step());
  c.time_s(k.time_s());
  for (int i = 0; i < kWheels; ++i) {
    const et::WheelState w{k.v_lon_m_s()[i], k.v_lat_m_s()[i], k.omega_rad_s()[i], k.sinkage_rate_m_s()[i], k.sinkage_m()[i]};
    const et::Wrench f = et::wrench(o.law, w);
    const auto j = et::jacobian(o.law, w);
    c.force_lon_N()[i] = f.f[0];
    c.force_lat_N()[i] = f.f[1];
    c.force_normal_N()[i] = f.f[2];
    c.resisting_torque_Nm()[i] = f.f[3];
    c.slip()[i] = f.slip;
    c.sinkage_m()[i] = w.sinkage_m;
    c.passes()[i] = 0;
    for (int e = 0; e < 16; ++e) c.jacobian()[i * 16 + e] = j[e];
  }
  if (o.malformed_from >= 0 && k.step() >= static_cast<std::uint64_t>(o.malformed_from)) {
    c.force_normal_N()[0] = std::numeric_limits<double>::quiet_NaN();
  }
}

int run(const Options& o) {
  Participant p(o.domain, "rovercosim_external_terrain");
  auto* config_reader = p.reader<idl::RunConfigPubSubType>("rovercosim/run_config", Qos::kConfiguration);
  auto* control_reader = p.reader<idl::RunControlPubSubType>("rovercosim/run_control", Qos::kConfiguration);
  auto* result_reader = p.reader<idl::RunResultPubSubType>("rovercosim/run_result", Qos::kConfiguration);
  auto* kin_reader = p.reader<idl::WheelKinematicsPubSubType>("rovercosim/wheel_kinematics", Qos::kStepData);
  auto* contacts_writer = p.writer<idl::WheelContactsPubSubType>("rovercosim/wheel_contacts", Qos::kStepData);
  auto* status_writer = p.writer<idl::NodeStatusPubSubType>("rovercosim/node_status", Qos::kStatus);

  idl::RunConfig config;
  idl::RunControl control;
  idl::RunResult result;
  idl::WheelKinematics kin;
  idl::WheelContacts contacts;
  idl::NodeStatus status;
  status.role(kRoleTerrain);
  status.node_name("external_terrain");
  status.vendor("fastdds");
  std::uint64_t run_id = 0, next_step = 0, answered = 0, sequence = 0;
  int exit_code = -1;
  std::string stop = "timed out";
  const auto t0 = Clock::now();
  auto last_sample = t0, last_status = t0 - std::chrono::seconds(1);
  while (exit_code < 0) {
    const auto now = Clock::now();
    while (takeNext(config_reader, config)) run_id = config.run_id();  // the newest run
    while (takeNext(control_reader, control)) {
      if (control.run_id() != run_id) continue;
      if (control.command() == kStop) exit_code = 0, stop = "RunControl STOP";
      if (control.command() == kAbort) exit_code = 1, stop = "RunControl ABORT";
    }
    while (takeNext(result_reader, result)) {
      if (result.run_id() == run_id && run_id != 0) exit_code = 0, stop = "RunResult received";
    }
    // Lock-step: answer every kinematics sample of this run, in step order.
    while (takeNext(kin_reader, kin)) {
      if (kin.run_id() != run_id || kin.step() != next_step) continue;
      answer(o, kin, contacts);
      contacts_writer->write(&contacts);
      ++next_step;
      ++answered;
      last_sample = now;
    }
    // Ready once the run is known and the plant's and logger's endpoints see ours.
    const bool ready = run_id != 0 && matchedReaders(contacts_writer) >= 2 && matchedWriters(kin_reader) >= 1;
    if (now - last_status >= std::chrono::milliseconds(100)) {
      last_status = now;
      status.run_id(run_id);
      status.state(answered > 0 ? kRunning : ready ? kReady : kStarting);
      status.step(next_step);
      status.sequence(sequence++);
      status_writer->write(&status);
    }
    const double since_start = std::chrono::duration<double>(now - t0).count();
    const double idle = std::chrono::duration<double>(now - last_sample).count();
    if (since_start > o.timeout_s || (answered > 0 && idle > o.idle_timeout_s)) {
      exit_code = 3;
      stop = answered > 0 ? "no kinematics for --idle-timeout" : "--timeout";
    }
    kin_reader->wait_for_unread_message(eprosima::fastrtps::Duration_t{0, 1'000'000});
  }
  status.state(exit_code == 0 ? kDone : kFailed);
  status.message(stop);
  status.sequence(sequence++);
  status_writer->write(&status);
  if (!o.quiet) {
    std::cerr << "external_terrain: run " << run_id << ": " << stop << "; " << answered << " steps answered\n";
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the last status go out
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  return guardedMain("rovercosim_external_terrain", [&] { return run(options); });
}
