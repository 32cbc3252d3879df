// `rovercosim replay FILE --dds fastdds|cyclonedds --domain N [--rate 1.0|max] [--topics ...]`:
// republishes recorded step topics on DDS, at the recorded pace (scaled by --rate) or as fast
// as the transport takes them, so a controller can be exercised against a recording.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <thread>

#include "commands.hpp"
#include "rovercosim/logger/telemetry.hpp"
#include "rovercosim/messages/topics.hpp"
#include "rovercosim/transport/factory.hpp"

namespace rovercosim::cli {
namespace {

namespace fs = std::filesystem;
namespace rl = rovercosim::logger;
using Clock = std::chrono::steady_clock;

struct ReplayCliOptions {
  std::string file;
  std::string dds = "fastdds";
  int domain = 0;
  std::string rate = "1.0";
  std::vector<std::string> topics{"sensors"};
  double wait_readers_s = 10.0;
  double linger_s = 4.0;  // > Fast DDS default heartbeat period (3 s): resends can finish
};

// Short topic names accepted by --topics, and the recorded topic each one is.
constexpr const char* kShortNames[] = {"kinematics", "contacts", "sensors", "commands"};

template <class W>
bool waitMatched(W& writer, Clock::time_point deadline) {
  while (writer.matchedReaders() == 0) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

/// --rate: a factor of the recorded pace, or 0 for "max".
double parseRate(const std::string& text) {
  if (text == "max") return 0.0;
  double rate = 0.0;
  try {
    std::size_t used = 0;
    rate = std::stod(text, &used);
    if (used != text.size()) rate = NAN;
  } catch (const std::exception&) {
    rate = NAN;
  }
  if (!(rate > 0.0) || !std::isfinite(rate)) {
    throw UsageError("--rate " + text + ": expected a factor > 0 (1.0 = recorded pace) or max");
  }
  return rate;
}

/// --topics: the short topic names chosen ("all": every one).
std::set<std::string> parseTopics(const std::vector<std::string>& topics) {
  std::set<std::string> chosen;
  for (const auto& t : topics) {
    if (t == "all") {
      for (const char* n : kShortNames) chosen.insert(n);
      continue;
    }
    bool known = false;
    for (const char* n : kShortNames) known = known || t == n;
    if (!known) throw UsageError("--topics " + t + ": allowed kinematics, contacts, sensors, commands, all");
    chosen.insert(t);
  }
  return chosen;
}

int runReplay(const ReplayCliOptions& o) {
  if (!fs::is_regular_file(o.file)) throw UsageError("FILE: no such file: " + o.file);
  const double rate = parseRate(o.rate);  // 0 = max
  if (!(o.wait_readers_s >= 0.0) || !(o.linger_s >= 0.0)) throw UsageError("--wait-readers/--linger must be >= 0 s");
  const std::set<std::string> chosen = parseTopics(o.topics);
  rl::Recording rec;
  try {
    rec = rl::readRecording(o.file);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("FILE: ") + e.what());
  }
  if (rec.file.truncated) std::cerr << "replay: " << o.file << " was cut; replaying its " << rec.steps.size()
                                    << " complete steps\n";
  std::unique_ptr<transport::Transport> transport;
  try {
    transport = transport::makeTransport(o.dds, o.domain);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--dds/--domain: ") + e.what());
  }
  std::unique_ptr<transport::Writer<messages::WheelKinematics>> w_kin;
  std::unique_ptr<transport::Writer<messages::WheelContacts>> w_con;
  std::unique_ptr<transport::Writer<messages::SensorReadings>> w_sen;
  std::unique_ptr<transport::Writer<messages::ActuatorCommands>> w_cmd;
  if (chosen.count("kinematics")) w_kin = transport->writer<messages::WheelKinematics>();
  if (chosen.count("contacts")) w_con = transport->writer<messages::WheelContacts>();
  if (chosen.count("sensors")) w_sen = transport->writer<messages::SensorReadings>();
  if (chosen.count("commands")) w_cmd = transport->writer<messages::ActuatorCommands>();
  // Step data are volatile: samples written before a reader matched are never delivered.
  if (o.wait_readers_s > 0.0) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(o.wait_readers_s));
    bool ok = true;
    if (w_kin) ok = waitMatched(*w_kin, deadline) && ok;
    if (w_con) ok = waitMatched(*w_con, deadline) && ok;
    if (w_sen) ok = waitMatched(*w_sen, deadline) && ok;
    if (w_cmd) ok = waitMatched(*w_cmd, deadline) && ok;
    if (!ok) std::cerr << "replay: no reader matched within " << o.wait_readers_s << " s; publishing anyway\n";
  }
  const auto start_wall = Clock::now();
  const double t0 = rec.steps.empty() ? 0.0 : rec.steps.front().kinematics.time_s;
  std::uint64_t published = 0;
  for (const rl::StepRecord& r : rec.steps) {
    if (rate > 0.0) {
      const double due_s = (r.kinematics.time_s - t0) / rate;
      std::this_thread::sleep_until(start_wall + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(due_s)));
    }
    if (w_kin) w_kin->write(r.kinematics), ++published;
    if (w_con) w_con->write(r.contacts), ++published;
    if (w_sen) w_sen->write(r.sensors), ++published;
    if (w_cmd) w_cmd->write(r.commands), ++published;
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - start_wall).count();
  // Reliable delivery finishes in the background: keep the writers alive a moment.
  std::this_thread::sleep_for(std::chrono::duration<double>(o.linger_s));
  std::cerr << "replay: " << published << " samples of " << rec.steps.size() << " steps on " << o.dds
            << " domain " << o.domain << " in " << wall_s << " s\n";
  return kExitOk;
}

}  // namespace

void registerReplay(CLI::App& app, Action& action) {
  auto o = std::make_shared<ReplayCliOptions>();
  auto* cmd = app.add_subcommand("replay", "Republish recorded topics of an MCAP recording on DDS");
  cmd->add_option("FILE", o->file, "MCAP recording (DIR/telemetry.mcap of `run`)")->required();
  cmd->add_option("--dds", o->dds, "DDS vendor: fastdds or cyclonedds")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}))
      ->capture_default_str();
  cmd->add_option("--domain", o->domain, "DDS domain id [0, 232]")->capture_default_str();
  cmd->add_option("--rate", o->rate, "Pace: factor of the recorded rate (1.0 = as recorded) or max")
      ->capture_default_str();
  cmd->add_option("--topics", o->topics, "Topics: kinematics, contacts, sensors, commands, all (comma separated)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--wait-readers", o->wait_readers_s, "Wait up to this long for matched readers first [s]")
      ->capture_default_str();
  cmd->add_option("--linger", o->linger_s, "Keep the writers alive this long after the last sample [s]")
      ->capture_default_str();
  cmd->callback([o, &action] { action = [o] { return runReplay(*o); }; });
}

}  // namespace rovercosim::cli
