// Body of `rovercosim node --role plant|terrain|controller|logger`: transport, configuration,
// the node (the very class the monolithic runner uses), heartbeats, start, the step loop, end.
#include <csignal>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "fault.hpp"
#include "heartbeat.hpp"
#include "rovercosim/services/distributed.hpp"
#include "rovercosim/services/recorders.hpp"
#include "rovercosim/services/runner.hpp"
#include "rovercosim/transport/factory.hpp"

namespace rovercosim::services {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::atomic<bool> g_stop{false};

extern "C" void onStopSignal(int) { g_stop.store(true); }

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// How the step loop of a process ended.
enum class End { kNone, kStop, kAbort, kCoordinatorLost, kSignal, kFailed };

/// The control side every node process shares: run control, the coordinator's heartbeat.
class ControlWatch {
 public:
  ControlWatch(Transport& t, double coordinator_timeout_s)
      : control_(t.reader<RunControl>()), status_(t.reader<NodeStatus>()), timeout_s_(coordinator_timeout_s) {}

  void setRunId(std::uint64_t run_id) {
    run_id_ = run_id;
    coordinator_seen_ = Clock::now();
  }
  std::size_t controlWriters() const { return control_->matchedWriters(); }

  /// Takes what arrived; returns the end it implies, if any. Cheap enough every ~20 ms.
  End check() {
    if (g_stop.load()) return End::kSignal;
    RunControl c;
    while (control_->take(c)) {
      if (c.run_id != run_id_) continue;
      if (c.command == RunCommand::kStart) started_ = true;
      if (c.command == RunCommand::kStop) end_ = End::kStop;
      if (c.command == RunCommand::kAbort) {
        end_ = End::kAbort;
        reason_ = c.reason;
      }
    }
    NodeStatus s;
    while (status_->take(s)) {
      if (s.role == Role::kCoordinator && s.run_id == run_id_) {
        coordinator_seen_ = Clock::now();
        step_at_coordinator_seen_ = step_;
      }
    }
    if (end_ != End::kNone) return end_;
    if (secondsSince(coordinator_seen_) > timeout_s_) return End::kCoordinatorLost;
    return End::kNone;
  }
  bool started() const { return started_; }
  /// This node's step, for stepAtCoordinatorSeen() (cheap, every loop).
  void noteStep(std::uint64_t step) { step_ = step; }
  /// This node's step when the coordinator was last heard: where a lost coordinator left the run.
  std::uint64_t stepAtCoordinatorSeen() const { return step_at_coordinator_seen_; }
  const std::string& reason() const { return reason_; }
  /// Blocks until a control sample may be there, at most `timeout`.
  void wait(std::chrono::nanoseconds timeout) { control_->waitForData(timeout); }

 private:
  std::unique_ptr<Reader<RunControl>> control_;
  std::unique_ptr<Reader<NodeStatus>> status_;
  double timeout_s_;
  std::uint64_t run_id_ = 0;
  Clock::time_point coordinator_seen_ = Clock::now();
  bool started_ = false;
  std::uint64_t step_ = 0;
  std::uint64_t step_at_coordinator_seen_ = 0;
  End end_ = End::kNone;
  std::string reason_;
};

/// Waits for the durable RunConfig (any run; the newest wins). Empty when stopped.
std::optional<RunConfig> waitForConfig(Reader<RunConfig>& reader) {
  RunConfig config;
  bool have = false;
  while (!g_stop.load()) {
    reader.waitForData(100ms);
    while (reader.take(config)) have = true;
    if (have) return config;
  }
  return std::nullopt;
}

template <class Node> NodeReport reportOf(const Node& node) {
  NodeReport r;
  r.rejected = node.rejections().count();
  r.first_rejections = node.rejections().first();
  return r;
}

/// Role-specific bits of the loop, one small adapter per node class.
struct PlantAdapter {
  PlantNode node;
  PlantAdapter(const RunSetup& s, Transport& t, const NodeProcessOptions& o) : node(s, t) { node.setRealtime(o.realtime); }
  std::uint64_t step() const { return node.step(); }
  bool finished() const { return node.done(); }
  bool failed() const { return node.failed(); }
  std::string error() const { return node.error(); }
  NodeReport report() const {
    NodeReport r = reportOf(node);
    r.late_commands = node.lateCommands();
    r.deadline_misses = node.deadlineMisses();
    r.error = node.error();
    return r;
  }
};

struct TerrainAdapter {
  TerrainNode node;
  std::uint64_t total;
  TerrainAdapter(const RunSetup& s, Transport& t, const NodeProcessOptions&) : node(s, t), total(s.total_steps) {}
  std::uint64_t step() const { return node.step(); }
  bool finished() const { return node.step() >= total; }
  bool failed() const { return false; }
  std::string error() const { return {}; }
  NodeReport report() const { return reportOf(node); }
};

struct ControllerAdapter {
  ControllerNode node;
  std::uint64_t total;
  ControllerAdapter(const RunSetup& s, Transport& t, const NodeProcessOptions& o) : node(s, t), total(s.total_steps) {
    node.setAnswerDelay(o.answer_delay);
  }
  std::uint64_t step() const { return node.step(); }
  bool finished() const { return node.step() >= total; }
  bool failed() const { return false; }
  std::string error() const { return {}; }
  NodeReport report() const { return reportOf(node); }
};

struct LoggerAdapter {
  LoggerNode node;
  LoggerAdapter(const RunSetup& s, Transport& t, const NodeProcessOptions& o) : node(s, t) {
    std::filesystem::create_directories(o.out_dir);
    RecorderOptions rec;
    rec.csv = o.csv;
    rec.vendors = t.vendor();
    rec.mode = "distributed";
    for (auto& sink : makeRecorders(s, o.out_dir, rec)) node.addSink(std::move(sink));
  }
  std::uint64_t step() const { return node.stepsRecorded(); }
  bool finished() const { return node.complete(); }
  bool failed() const { return false; }
  std::string error() const { return {}; }
  NodeReport report() const { return reportOf(node); }
};

void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& j) {
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(tmp + ": cannot write");
    out << j.dump(2) << '\n';
  }
  std::filesystem::rename(tmp, path);  // readers never see half a file
}

/// The logger's end: wait for the coordinator's RunResult, write summary.json from it.
End finishLogger(LoggerAdapter& logger, const RunSetup& setup, Transport& t, Reader<RunResult>& results,
                 ControlWatch& control, detail::Heartbeat& hb, const NodeProcessOptions& o, End end) {
  logger.node.close();
  RunOutcome outcome;
  outcome.mode = "distributed";
  bool have = false;
  std::optional<std::uint64_t> failed_step;  // from the coordinator's result, when aborted
  // Completed recording: wait as long as the coordinator lives. Aborted: the result is
  // published just before the abort command, a short wait is enough. Coordinator lost or a
  // signal: no result is coming, write at once (the launcher kills us soon after SIGTERM).
  const bool result_may_come = end == End::kNone || end == End::kAbort || end == End::kStop;
  auto deadline = Clock::now() + (end == End::kNone ? 24h : result_may_come ? 1s : 0s);
  RunResult r;
  while (!have && Clock::now() < deadline) {
    if (end == End::kNone) {
      end = control.check();
      if (end == End::kCoordinatorLost || end == End::kSignal) break;
      if (end != End::kNone) deadline = std::min(deadline, Clock::now() + 1s);
    }
    results.waitForData(50ms);
    while (results.take(r)) {
      if (r.run_id != setup.run_id) continue;
      try {
        outcomeFromJson(r.summary_json, outcome);
        const nlohmann::json extra = nlohmann::json::parse(r.summary_json, nullptr, false);
        if (extra.is_object() && extra.contains("failed_step") && extra["failed_step"].is_number_unsigned()) {
          failed_step = extra["failed_step"].get<std::uint64_t>();
        }
        have = true;
      } catch (const std::invalid_argument& e) {
        std::cerr << "logger: " << e.what() << '\n';
      }
    }
  }
  if (!have) {  // no result: say what we know
    outcome.completed = false;
    outcome.steps = logger.node.stepsRecorded();
    outcome.failed_node = end == End::kCoordinatorLost ? "coordinator" : "";
    outcome.reason = !control.reason().empty() ? control.reason()
                   : end == End::kSignal ? "logger interrupted by a signal"
                                         : "no run result from the coordinator";
    outcome.vendors = t.vendor();
    const NodeReport mine = logger.report();
    outcome.rejected_samples = mine.rejected;
    outcome.first_rejections = mine.first_rejections;
  }
  outcome.summary = logger.node.summary();
  nlohmann::json summary = summaryJson(setup, outcome);
  // Without the coordinator's word, the step of the failure is where it was last heard from.
  if (!outcome.completed) summary["failed_step"] = failed_step.value_or(control.stepAtCoordinatorSeen());
  writeJsonFile(std::filesystem::path(o.out_dir) / "summary.json", summary);
  NodeReport rep = logger.report();
  rep.summary_written = true;
  hb.setState(outcome.completed ? NodeState::kDone : NodeState::kFailed, encodeNodeReport(rep));
  if (outcome.completed) {
    RecorderOptions rec;
    rec.csv = o.csv;
    rec.vendors = outcome.vendors;
    rec.mode = "distributed";
    writeRunOutputs(setup, o.out_dir, rec);
  }
  return end;
}

template <class Adapter>
int runRole(const NodeProcessOptions& o, Transport& t, const RunSetup& setup, ControlWatch& control,
            detail::Heartbeat& hb, Reader<RunResult>* results, std::optional<detail::FaultParams> fault) {
  Adapter a(setup, t, o);
  // Ready once every step endpoint sees its peers from this side too (README of transport:
  // a volatile sample written before the remote reader matched is lost).
  End end = End::kNone;
  while (!a.node.matched() || control.controlWriters() == 0) {
    end = control.check();
    if (end != End::kNone && end != End::kCoordinatorLost) break;
    if (end == End::kCoordinatorLost) end = End::kNone;  // still starting: the coordinator may come later
    std::this_thread::sleep_for(5ms);
  }
  if (end == End::kNone) hb.setState(NodeState::kReady, encodeNodeReport(a.report()));
  control.setRunId(setup.run_id);  // coordinator timeout counts from here
  while (end == End::kNone && !control.started()) {
    control.wait(50ms);
    end = control.check();
  }
  if (end == End::kNone) hb.setState(NodeState::kRunning, encodeNodeReport(a.report()));

  auto next_check = Clock::now();
  auto next_report = Clock::now();
  bool finished = false;
  while (end == End::kNone) {
    if (!finished) {
      if (!a.node.poll()) a.node.waitForInput(20ms);
      hb.setStep(a.step());
      detail::maybeInjectFault(fault, a.step());  // tests only (ROVERCOSIM_FAULT)
      control.noteStep(a.step());
      if (a.failed()) {
        hb.setState(NodeState::kFailed, encodeNodeReport(a.report()));
        end = End::kFailed;
        break;
      }
      if (a.finished()) {
        finished = true;
        hb.setState(NodeState::kDone, encodeNodeReport(a.report()));
        if constexpr (std::is_same_v<Adapter, LoggerAdapter>) break;  // on to the result
      }
    } else {
      control.wait(50ms);
    }
    const auto now = Clock::now();
    if (now >= next_check) {
      next_check = now + 20ms;
      end = control.check();
      if (now >= next_report) {  // fresh counters for the coordinator (rejections, late commands)
        next_report = now + 100ms;
        hb.setReport(encodeNodeReport(a.report()));
      }
    }
  }
  if constexpr (std::is_same_v<Adapter, LoggerAdapter>) {
    end = finishLogger(a, setup, t, *results, control, hb, o, end);
    // Keep the process (and its readers) until the coordinator says so, briefly.
    for (auto until = Clock::now() + 2s; end == End::kNone && Clock::now() < until;) {
      control.wait(50ms);
      end = control.check();
    }
    return end == End::kStop ? 0 : 1;
  } else {
    if (end == End::kFailed) {
      std::cerr << roleName(o.role) << ": " << a.error() << '\n';
      // Stay until the coordinator reacts, so it reads our reason rather than a silence.
      for (auto until = Clock::now() + 3s; Clock::now() < until && control.check() == End::kNone;) control.wait(50ms);
      return 1;
    }
    hb.setState(end == End::kStop ? NodeState::kDone : NodeState::kFailed, encodeNodeReport(a.report()));
    if (end == End::kCoordinatorLost) std::cerr << roleName(o.role) << ": coordinator lost, stopping\n";
    return end == End::kStop ? 0 : 1;
  }
}

}  // namespace

std::atomic<bool>& stopRequested() { return g_stop; }

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

int runNodeProcess(const NodeProcessOptions& o) {
  if (o.role == Role::kCoordinator) throw std::invalid_argument("role = \"coordinator\": use runCoordinator");
  installStopHandlers();
  const std::optional<detail::FaultParams> fault = detail::faultFromEnvironment(o.role);  // bad value: throws
  auto t = transport::makeTransport(o.vendor, o.domain_id);
  auto config_reader = t->reader<RunConfig>();
  std::unique_ptr<Reader<RunResult>> results;
  if (o.role == Role::kLogger) results = t->reader<RunResult>();
  ControlWatch control(*t, o.coordinator_timeout_s);
  detail::Heartbeat hb(*t, o.role);

  const std::optional<RunConfig> config = waitForConfig(*config_reader);
  if (!config) return 1;
  RunSetup setup;
  try {
    setup = setupFromScenarioJson(config->scenario_json, "scenario");
    setup.run_id = config->run_id;
    if (setup.total_steps != config->total_steps) {
      throw std::invalid_argument("RunConfig.total_steps = " + std::to_string(config->total_steps) +
                                  " but the scenario gives " + std::to_string(setup.total_steps));
    }
  } catch (const std::exception& e) {
    NodeReport r;
    r.error = std::string("bad run configuration: ") + e.what();
    hb.setRunId(config->run_id);
    hb.setState(NodeState::kFailed, encodeNodeReport(r));
    std::cerr << roleName(o.role) << ": " << r.error << '\n';
    std::this_thread::sleep_for(1500ms);  // let the coordinator read it
    return 1;
  }
  hb.setRunId(setup.run_id);
  control.setRunId(setup.run_id);
  try {
    switch (o.role) {
      case Role::kPlant: return runRole<PlantAdapter>(o, *t, setup, control, hb, nullptr, fault);
      case Role::kTerrain: return runRole<TerrainAdapter>(o, *t, setup, control, hb, nullptr, fault);
      case Role::kController: return runRole<ControllerAdapter>(o, *t, setup, control, hb, nullptr, fault);
      case Role::kLogger: return runRole<LoggerAdapter>(o, *t, setup, control, hb, results.get(), fault);
      case Role::kCoordinator: break;
    }
  } catch (const std::exception& e) {
    // Say why before going: the coordinator names us with this text instead of a silence.
    NodeReport r;
    r.error = e.what();
    hb.setState(NodeState::kFailed, encodeNodeReport(r));
    std::cerr << roleName(o.role) << ": " << e.what() << '\n';
    std::this_thread::sleep_for(1500ms);
  }
  return 1;
}

}  // namespace rovercosim::services
