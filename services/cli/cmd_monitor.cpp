// `rovercosim monitor`: watches a live distributed run from outside. A pure reader of the run's
// status (rovercosim/node_status), observer (rovercosim/run_progress, best effort) and result
// (rovercosim/run_result) topics: it writes nothing, so the coordinator neither counts nor waits
// for it, and it never reads the step topics, so the run does not slow down for it.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "commands.hpp"
#include "rovercosim/runtime/progress.hpp"
#include "rovercosim/distributed/node_process.hpp"
#include "rovercosim/transport/dds_options.hpp"
#include "rovercosim/transport/factory.hpp"

namespace rovercosim::cli {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using messages::NodeState;
using messages::NodeStatus;
using messages::Role;
using messages::RunProgress;
using messages::RunResult;

/// Exit code when no run was seen on the domain within --timeout.
constexpr int kExitNoRun = 3;
/// A watched run whose coordinator is silent this long (and no result came) has ended without one.
constexpr double kCoordinatorSilenceS = 5.0;

struct MonitorOptions {
  int domain_id = -1;
  std::string vendor = "fastdds";
  bool json = false;
  double timeout_s = 30.0;
  double interval_s = 1.0;
};

/// A number as a person writes it (3, 0.5).
std::string plain(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string stateName(NodeState s) {
  switch (s) {
    case NodeState::kStarting: return "starting";
    case NodeState::kReady: return "ready";
    case NodeState::kRunning: return "running";
    case NodeState::kDone: return "done";
    case NodeState::kFailed: return "failed";
  }
  return "unknown";
}

/// What the monitor knows of one role (its newest node).
struct RoleView {
  NodeStatus status;
  Clock::time_point last_seen;
  std::uint64_t rate_step = 0;        ///< step at the previous update, for the rate
  Clock::time_point rate_time;
  double steps_per_s = 0.0;
  bool rated = false;
};

/// The run as seen so far.
struct RunView {
  std::optional<std::uint64_t> run_id;
  std::map<Role, RoleView> roles;
  std::optional<RunProgress> progress;  ///< newest sample with samples > 0
  std::optional<RunResult> result;
  Clock::time_point coordinator_seen = Clock::now();
};

/// The error text of a failed node's report (NodeStatus.message is a JSON report, or plain text).
std::string reportError(const std::string& message) {
  const nlohmann::json j = nlohmann::json::parse(message, nullptr, false);
  if (j.is_object()) return j.value("error", std::string{});
  return message;
}

/// The nodes' DDS options (loopback by default, ROVERCOSIM_DDS_LOOPBACK), heartbeats read best
/// effort: a stopped monitor holds no acknowledgement a node's status writer waits on.
transport::DdsOptions observerOptions() {
  transport::DdsOptions options = transport::ddsOptionsFromEnvironment();
  options.best_effort_status_readers = true;
  options.endpoint_tag = "observer";  // never counted as one of the run's roles
  return options;
}

class Monitor {
 public:
  explicit Monitor(const MonitorOptions& o)
      : o_(o),
        transport_(transport::makeTransport(o.vendor, o.domain_id, observerOptions())),
        status_(transport_->reader<NodeStatus>()),
        progress_(transport_->reader<RunProgress>()),
        result_(transport_->reader<RunResult>()) {}

  /// Watches until the run's result (0 completed, 1 otherwise), a silence, or a stop request.
  int run();

 private:
  /// Whether a sample of `run_id` belongs to the watched run. The first run that `may_watch`
  /// says is going is the one watched.
  bool mine(std::uint64_t run_id, bool may_watch) {
    if (run_id == 0) return view_.run_id.has_value();  // a node still waiting for its configuration
    if (!view_.run_id && may_watch) {
      view_.run_id = run_id;
      view_.coordinator_seen = Clock::now();
    }
    return view_.run_id == run_id;
  }
  void drain();
  void updateRates();
  void printUpdate();
  int finish();
  int lostCoordinator();

  MonitorOptions o_;
  std::unique_ptr<transport::Transport> transport_;
  std::unique_ptr<transport::Reader<NodeStatus>> status_;
  std::unique_ptr<transport::Reader<RunProgress>> progress_;
  std::unique_ptr<transport::Reader<RunResult>> result_;
  RunView view_;
};

/// Calls use(sample) for every sample `reader` holds. A sample a converter rejects (e.g. an enum
/// out of range from a foreign writer) is skipped, said once on stderr.
template <class T, class Use> void drainReader(transport::Reader<T>& reader, Use&& use) {
  static bool said = false;
  for (int i = 0; i < 100000; ++i) {
    T sample;
    try {
      if (!reader.take(sample)) return;
    } catch (const std::invalid_argument& e) {
      if (!said) std::cerr << "monitor: sample skipped: " << e.what() << '\n';
      said = true;
      continue;
    }
    use(sample);
  }
}

void Monitor::drain() {
  drainReader(*status_, [&](const NodeStatus& s) {
    // A coordinator still running marks a live run (not the lingering end of an earlier one).
    const bool live = s.role == Role::kCoordinator && s.state != NodeState::kDone && s.state != NodeState::kFailed;
    if (!mine(s.run_id, live)) return;
    RoleView& r = view_.roles[s.role];
    r.status = s;
    r.last_seen = Clock::now();
    if (s.role == Role::kCoordinator) view_.coordinator_seen = r.last_seen;
  });
  drainReader(*progress_, [&](const RunProgress& p) {
    if (mine(p.run_id, true) && p.samples > 0) view_.progress = p;
  });
  drainReader(*result_, [&](const RunResult& r) {
    if (mine(r.run_id, true)) view_.result = r;
  });
}

void Monitor::updateRates() {
  const auto now = Clock::now();
  for (auto& [role, r] : view_.roles) {
    if (r.rated) {
      const double dt = std::chrono::duration<double>(now - r.rate_time).count();
      const double steps = r.status.step >= r.rate_step ? static_cast<double>(r.status.step - r.rate_step) : 0.0;
      r.steps_per_s = dt > 0.0 ? steps / dt : 0.0;
    }
    r.rated = true;
    r.rate_step = r.status.step;
    r.rate_time = now;
  }
}

nlohmann::json progressJson(const RunProgress& p) {
  return {{"step", p.step},           {"total_steps", p.total_steps}, {"time_s", p.time_s},
          {"samples", p.samples},     {"nfd_N", p.nfd_N},             {"rover_slip", p.rover_slip},
          {"mean_slip", p.mean_slip}, {"steps_per_s", p.steps_per_s}};
}

void Monitor::printUpdate() {
  if (o_.json) {
    nlohmann::json j{{"event", "update"}, {"domain", o_.domain_id}, {"run_id", std::to_string(*view_.run_id)}};
    nlohmann::json roles = nlohmann::json::object();
    for (const auto& [role, r] : view_.roles) {
      roles[messages::roleName(role)] = {{"node", r.status.node_name}, {"state", stateName(r.status.state)},
                                         {"step", r.status.step},     {"steps_per_s", r.steps_per_s},
                                         {"vendor", r.status.vendor}, {"silent_s", secondsSince(r.last_seen)}};
    }
    j["roles"] = roles;
    j["progress"] = view_.progress ? progressJson(*view_.progress) : nlohmann::json(nullptr);
    std::cout << j.dump() << std::endl;
    return;
  }
  std::ostringstream out;
  out << "run " << *view_.run_id << " on DDS domain " << o_.domain_id;
  if (const auto& p = view_.progress) {
    const double pct = p->total_steps > 0 ? 100.0 * static_cast<double>(p->step + 1) / p->total_steps : 0.0;
    out << ": step " << p->step + 1 << "/" << p->total_steps << " (" << runtime::formatFixed(pct, 0) << " %), t = "
        << runtime::formatFixed(p->time_s, 2) << " s, eta " << runtime::formatFixed(p->nfd_N, 1) << " N, slip " << runtime::formatFixed(100.0 * p->rover_slip, 1)
        << " %";
  }
  out << '\n';
  for (const auto& [role, r] : view_.roles) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-11s %-8s step %8llu  %7.0f steps/s  %s", messages::roleName(role).c_str(),
                  stateName(r.status.state).c_str(), static_cast<unsigned long long>(r.status.step), r.steps_per_s,
                  r.status.vendor.c_str());
    out << line << (r.status.state == NodeState::kFailed ? "  " + reportError(r.status.message) : "") << '\n';
  }
  std::cout << out.str() << std::flush;
}

/// The run's final η and slip: from the result's summary when it carries them, else the last
/// RunProgress (means over the last steps the logger recorded).
void finalMeans(const nlohmann::json& summary, const std::optional<RunProgress>& p, nlohmann::json& j) {
  if (summary.is_object() && summary.contains("nfd_N") && summary.contains("rover_slip")) {
    j["nfd_N"] = summary["nfd_N"];
    j["rover_slip"] = summary["rover_slip"];
    j["means_over"] = "run summary";
  } else if (p) {
    j["nfd_N"] = p->nfd_N;
    j["rover_slip"] = p->rover_slip;
    j["means_over"] = "last " + std::to_string(p->samples) + " steps recorded";
  }
}

int Monitor::finish() {
  const RunResult& r = *view_.result;
  const nlohmann::json summary = nlohmann::json::parse(r.summary_json, nullptr, false);
  const bool completed = r.status == messages::RunStatus::kCompleted;
  const bool interrupted = summary.is_object() && summary.value("interrupted", false);
  nlohmann::json j{{"event", "result"},
                   {"domain", o_.domain_id},
                   {"run_id", std::to_string(r.run_id)},
                   {"status", completed ? "completed" : interrupted ? "interrupted" : "aborted"},
                   {"steps", r.steps},
                   {"failed_node", r.failed_node},
                   {"reason", r.reason}};
  finalMeans(summary, view_.progress, j);
  if (summary.is_object()) j["summary"] = summary;
  if (o_.json) {
    std::cout << j.dump() << std::endl;
  } else {
    std::cout << "run " << r.run_id << " " << j["status"].get<std::string>() << ", " << r.steps << " steps";
    if (!completed) std::cout << "; " << (r.failed_node.empty() ? "" : r.failed_node + ": ") << r.reason;
    if (j.contains("nfd_N")) {
      std::cout << "; eta " << runtime::formatFixed(j["nfd_N"].get<double>(), 1) << " N, slip "
                << runtime::formatFixed(100.0 * j["rover_slip"].get<double>(), 1) << " % (" << j["means_over"].get<std::string>()
                << ")";
    }
    std::cout << std::endl;
  }
  return completed ? kExitOk : kExitFailure;
}

int Monitor::lostCoordinator() {
  const std::string reason = "no run result, and the coordinator silent for " + runtime::formatFixed(kCoordinatorSilenceS, 0) +
                             " s: the run ended without one (coordinator lost?)";
  if (o_.json) {
    const nlohmann::json j{{"event", "result"},       {"domain", o_.domain_id},
                           {"run_id", std::to_string(*view_.run_id)}, {"status", "lost"},
                           {"failed_node", "coordinator"}, {"reason", reason}};
    std::cout << j.dump() << std::endl;
  } else {
    std::cout << "run " << *view_.run_id << " lost: " << reason << std::endl;
  }
  return kExitFailure;
}

int Monitor::run() {
  const auto started = Clock::now();
  const auto interval = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.interval_s));
  auto next_update = started;
  for (;;) {
    if (distributed::stopRequested().load()) return kExitInterrupted;
    status_->waitForData(50ms);
    drain();
    if (view_.result) {
      std::this_thread::sleep_for(100ms);  // the logger's last RunProgress, if still on its way
      drain();
      return finish();
    }
    if (!view_.run_id) {
      if (secondsSince(started) > o_.timeout_s) {
        std::cerr << "monitor: no run seen on DDS domain " << o_.domain_id << " in " << o_.timeout_s << " s ("
                  << o_.vendor << "; is a run going on this domain, reachable from this host?)\n";
        return kExitNoRun;
      }
      continue;
    }
    if (secondsSince(view_.coordinator_seen) > std::min(kCoordinatorSilenceS, o_.timeout_s)) return lostCoordinator();
    if (Clock::now() >= next_update) {
      next_update = Clock::now() + interval;
      updateRates();
      printUpdate();
    }
  }
}

int runMonitor(const MonitorOptions& o) {
  transport::validateDomainId(o.domain_id, "--domain");
  if (!(o.timeout_s > 0.0)) throw UsageError("--timeout must be > 0 (s), got " + plain(o.timeout_s));
  if (!(o.interval_s >= 0.05)) throw UsageError("--interval must be >= 0.05 (s), got " + plain(o.interval_s));
  distributed::installStopHandlers();
  if (!o.json) {
    std::cerr << "monitor: watching DDS domain " << o.domain_id << " (" << o.vendor << "), waiting for a run\n";
  }
  Monitor monitor(o);
  return monitor.run();
}

constexpr const char* kMonitorHelp =
    "Watch a live distributed run on DDS domain N without slowing it.\n"
    "Reads only rovercosim/node_status, rovercosim/run_progress (published by the logger, best effort, ~5 Hz)\n"
    "and rovercosim/run_result; writes nothing, so the run neither counts nor waits for the monitor.\n"
    "Either vendor sees a run of either vendor. The first run seen going on the domain is the one watched.\n"
    "Roles show up as discovery matches them, within a second or two of their start.\n"
    "About once a second: per role its state, step and step rate, and the run's eta (normal-force dispersion,\n"
    "N) and rover slip over the latest steps; --json: one JSON object per line instead, full precision\n"
    "(\"event\":\"update\"), and a final one (\"event\":\"result\").\n"
    "Exit codes: 0 the run completed; 1 it aborted, was interrupted or lost its coordinator (the result names\n"
    "the failed node and why); 2 bad options; 3 no run seen on the domain within --timeout; 130 Ctrl-C.";

}  // namespace

void registerMonitor(CLI::App& app, Action& action) {
  auto o = std::make_shared<MonitorOptions>();
  auto* cmd =
      app.add_subcommand("monitor", "Watch a live distributed run (status and progress only; exits when it ends)");
  cmd->footer(kMonitorHelp);
  cmd->add_option("--domain", o->domain_id, "DDS domain id of the run to watch, [0, 232]")->required();
  cmd->add_option("--dds", o->vendor, "DDS vendor of the monitor (either sees a run of either vendor)")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "one JSON object per line per update, and a final one with the result");
  cmd->add_option("--timeout", o->timeout_s, "give up (exit 3) when no run is seen on the domain within this (s)")
      ->capture_default_str();
  cmd->add_option("--interval", o->interval_s, "time between updates (s)")->capture_default_str();
  cmd->callback([o, &action] { action = [o] { return runMonitor(*o); }; });
}

}  // namespace rovercosim::cli
