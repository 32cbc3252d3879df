// Body of `rovercosim node --role plant|terrain|controller|logger`: transport, configuration,
// the node (the StepNode the monolithic runner uses), heartbeats, start, the step loop, end.
#include "rovercosim/distributed/node_process.hpp"

#include <csignal>
#include <cstdlib>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "console.hpp"
#include "fault.hpp"
#include "heartbeat.hpp"
#include "names.hpp"
#include "progress.hpp"
#include "rovercosim/distributed/reports.hpp"
#include "rovercosim/runtime/progress.hpp"
#include "rovercosim/runtime/recorders.hpp"
#include "rovercosim/runtime/run_report.hpp"
#include "rovercosim/transport/factory.hpp"

namespace rovercosim::distributed {
namespace {

using messages::RunConfig;
using messages::RunControl;
using messages::RunResult;
using runtime::StepNode;

std::atomic<bool> g_stop{false};
std::atomic<int> g_stop_signal{0};

extern "C" void onStopSignal(int sig) {
  g_stop_signal.store(sig);
  g_stop.store(true);
}

/// How often a waiting node says it is still waiting, and on what.
constexpr auto kWaitingNote = 5s;

/// A line for people on stderr: "plant: ...".
void say(Role role, const std::string& text) { detail::printLine(messages::roleName(role) + ": " + text); }

/// A time in seconds as given ("1.5", "30").
std::string secondsText(double s) {
  std::ostringstream text;
  text << s;
  return text.str();
}

/// Whole seconds since `t`, for "still waiting after N s".
std::string wholeSecondsSince(Clock::time_point t) { return std::to_string(static_cast<long>(secondsSince(t))) + " s"; }

/// How the step loop of a process ended (kRejoin: not matched in time, join again).
enum class End { kNone, kStop, kAbort, kCoordinatorLost, kSignal, kFailed, kRejoin };

/// Exit codes of one membership that ask runNodeProcess to join again with a new participant:
/// endpoints not matched in time, or no run configuration in time (either said before).
constexpr int kRejoinCode = -1;
constexpr int kRejoinWithoutConfigCode = -2;

/// Under DDS Security a pair of Fast DDS 2.9 participants now and then does not finish its
/// handshake for half a minute or more while each side has authenticated every other peer
/// (docs/security.md, "Known problems"); the handshakes of a healthy start take 1-4 s on the
/// loaded 2-core machine. A node waiting this long for a participant it discovered joins again
/// at once, a new participant and so a new pair, instead of waiting out rejoin_after_s.
constexpr double kAuthenticationStallS = 10.0;

/// True (and said) when the node should join again because a discovered participant has not
/// authenticated within kAuthenticationStallS.
bool authenticationStalled(Role role, const transport::Transport& t) {
  if (t.unauthenticatedForS() <= kAuthenticationStallS) return false;
  say(role, "a participant discovered " + std::to_string(static_cast<int>(kAuthenticationStallS)) +
                " s ago is still not authenticated (DDS: " + t.discoveryReport() + ")");
  return true;
}

/// The control side every node process shares: run control (on `control`), the coordinator's
/// and the logger's heartbeats (on `status`, detail::statusTransport).
class ControlWatch {
 public:
  ControlWatch(transport::Transport& control, transport::Transport& status, double coordinator_timeout_s)
      : control_(control.reader<RunControl>()), status_(status.reader<NodeStatus>()), timeout_s_(coordinator_timeout_s) {}

  void setRunId(std::uint64_t run_id) {
    run_id_ = run_id;
    coordinator_seen_ = Clock::now();
  }
  /// The run's coordinator is matched (its run-control writer: tagged "coordinator", so another
  /// program's writer on the topic does not count).
  bool coordinatorMatched() const {
    const auto tags = control_->matchedWriterTags();
    return std::find(tags.begin(), tags.end(), messages::roleName(Role::kCoordinator)) != tags.end();
  }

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
    takeStatus();
    if (end_ != End::kNone) return end_;
    if (secondsSince(coordinator_seen_) > timeout_s_) return End::kCoordinatorLost;
    return End::kNone;
  }
  /// Waits up to `timeout` for a heartbeat, then takes what came (the logger's step).
  void waitForStatus(std::chrono::nanoseconds timeout) {
    status_->waitForData(timeout);
    takeStatus();
  }
  /// The step the logger of this run last said it reached (0 before it said anything).
  std::uint64_t loggerStep() const { return logger_step_; }
  bool started() const { return started_; }
  /// This node's step, for stepAtCoordinatorSeen() (cheap, every loop).
  void noteStep(std::uint64_t step) { step_ = step; }
  /// This node's step when the coordinator was last heard: where a lost coordinator left the run.
  std::uint64_t stepAtCoordinatorSeen() const { return step_at_coordinator_seen_; }
  const std::string& reason() const { return reason_; }
  /// Blocks until a control sample may be there, at most `timeout`.
  void wait(std::chrono::nanoseconds timeout) { control_->waitForData(timeout); }
  /// Waits up to `limit` for the coordinator's next word; returns the end it gives, if any.
  End waitFor(std::chrono::nanoseconds limit) {
    End end = End::kNone;
    for (auto until = Clock::now() + limit; end == End::kNone && Clock::now() < until;) {
      wait(50ms);
      end = check();
    }
    return end;
  }

 private:
  void takeStatus() {
    NodeStatus s;
    while (status_->take(s)) {
      if (s.run_id != run_id_) continue;
      if (s.role == Role::kCoordinator) {
        coordinator_seen_ = Clock::now();
        step_at_coordinator_seen_ = step_;
      } else if (s.role == Role::kLogger) {
        logger_step_ = std::max(logger_step_, s.step);
      }
    }
  }

  std::unique_ptr<transport::Reader<RunControl>> control_;
  std::unique_ptr<transport::Reader<NodeStatus>> status_;
  double timeout_s_;
  std::uint64_t run_id_ = 0;
  Clock::time_point coordinator_seen_ = Clock::now();
  bool started_ = false;
  std::uint64_t step_ = 0;
  std::uint64_t step_at_coordinator_seen_ = 0;
  std::uint64_t logger_step_ = 0;
  End end_ = End::kNone;
  std::string reason_;
};

/// One node process: the transport and what every role shares.
struct Process {
  const NodeProcessOptions& options;
  int rejoins;  ///< how many times this process joined the domain again before this membership
  std::unique_ptr<transport::Transport> transport;
  std::unique_ptr<transport::Transport> own_status;  ///< heartbeats' own participant, if needed
  ControlWatch control;
  detail::Heartbeat heartbeat;
  bool coordinator_lost = false;  ///< the node left because the coordinator fell silent

  Process(const NodeProcessOptions& o, int rejoin_count)
      : options(o),
        rejoins(rejoin_count),
        transport(transport::makeTransport(o.vendor, o.domain_id, detail::taggedOptions(o.role))),
        own_status(detail::ownStatusTransport(*transport, o.vendor, o.domain_id, o.role)),
        control(*transport, status(), o.coordinator_timeout_s),
        heartbeat(status(), o.role) {}

  /// Where heartbeats go and come from: not a participant that a data writer can stall.
  transport::Transport& status() { return own_status ? *own_status : *transport; }

  /// The node's report for the coordinator, with what the process adds (rejoins, why it left).
  std::string report(runtime::NodeReport r) const {
    r.rejoins = static_cast<std::uint64_t>(rejoins);
    r.coordinator_lost = coordinator_lost;
    return encodeNodeReport(r);
  }
  std::string report(const StepNode& node) const { return report(node.report()); }

  /// Says why the node gives up, and stays a moment so the coordinator reads it.
  void fail(const std::string& error) {
    runtime::NodeReport r;
    r.error = error;
    heartbeat.setState(NodeState::kFailed, report(r));
    detail::printLine(messages::roleName(options.role) + ": " + error);
    std::this_thread::sleep_for(1500ms);
  }
};

/// Why a node leaves, for people; `waiting`: what its next step waited for ("" when nothing).
std::string endText(End end, const ControlWatch& control, std::uint64_t step, const std::string& waiting) {
  const std::string at = " at step " + std::to_string(step);
  const std::string then = waiting.empty() ? "" : " (waiting for " + waiting + ")";
  switch (end) {
    case End::kStop: return "run completed" + at + "; leaving";
    case End::kAbort:
      return "run aborted by the coordinator" + at + then + (control.reason().empty() ? "" : ": " + control.reason());
    case End::kCoordinatorLost: return "coordinator lost (silent)" + at + then + "; stopping";
    case End::kSignal: return "interrupted by " + signalText(stopSignal()) + at + then + "; leaving";
    default: return "stopped" + at + then;
  }
}

/// What waitForConfig got: the configuration, a stop request (neither set), or no configuration
/// within `rejoin_after_s` while `may_rejoin` (join again: this participant may be the one whose
/// secure handshakes never finish, docs/distributed.md).
struct ConfigWait {
  std::optional<RunConfig> config;
  bool rejoin = false;
};

/// Waits for the durable RunConfig (any run; the newest wins), saying every few seconds that it
/// still waits.
ConfigWait waitForConfig(transport::Reader<RunConfig>& reader, const transport::Transport& discovery,
                         const NodeProcessOptions& o, bool may_rejoin) {
  RunConfig config;
  bool have = false;
  const auto since = Clock::now();
  const auto give_up_at =
      since + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.rejoin_after_s));
  auto next_note = since + kWaitingNote;
  while (!g_stop.load()) {
    reader.waitForData(100ms);
    while (reader.take(config)) have = true;
    if (have) return {config, false};
    if (may_rejoin && (Clock::now() > give_up_at || authenticationStalled(o.role, discovery))) return {std::nullopt, true};
    if (Clock::now() >= next_note) {
      next_note += kWaitingNote;
      const std::string dds = discovery.discoveryReport();
      say(o.role, "still no run configuration after " + wholeSecondsSince(since) + " on DDS domain " +
                      std::to_string(o.domain_id) + " (" + o.vendor + (dds.empty() ? "" : "; " + dds) +
                      "): is a coordinator running on this domain, reachable from this host?");
    }
  }
  return {};
}

/// The run's setup from the coordinator's configuration (every process derives the same).
RunSetup setupOf(const RunConfig& config) {
  RunSetup setup = runtime::setupFromScenarioJson(config.scenario_json, "scenario");
  setup.run_id = config.run_id;
  if (setup.total_steps != config.total_steps) {
    throw std::invalid_argument("RunConfig.total_steps = " + std::to_string(config.total_steps) +
                                " but the scenario gives " + std::to_string(setup.total_steps));
  }
  return setup;
}

/// Ready once every step endpoint sees its peers from this side too (transport README: a
/// volatile sample written before the remote reader matched is lost); then waits for START,
/// ready only while that holds (a peer that joins again unmatches and matches anew).
/// kRejoin when the endpoints did not match within `rejoin_after_s` and `may_rejoin`.
End waitForStart(Process& p, StepNode& node, std::uint64_t run_id, bool may_rejoin) {
  const auto matched = [&] { return node.matched() && p.control.coordinatorMatched(); };
  const auto since = Clock::now();
  const auto give_up_at = since + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(p.options.rejoin_after_s));
  auto next_note = since + kWaitingNote;
  End end = End::kNone;
  while (!matched()) {
    end = p.control.check();
    if (end != End::kNone && end != End::kCoordinatorLost) break;
    if (end == End::kCoordinatorLost) end = End::kNone;  // still starting: the coordinator may come later
    if (may_rejoin && authenticationStalled(node.role(), *p.transport)) return End::kRejoin;
    if (may_rejoin && Clock::now() > give_up_at) {
      const std::string dds = p.transport->discoveryReport();
      say(node.role(), "endpoints not matched " + secondsText(p.options.rejoin_after_s) + " s after the configuration: " +
                           node.unmatched() + (dds.empty() ? "" : " (DDS: " + dds + ")"));
      return End::kRejoin;
    }
    if (Clock::now() >= next_note) {
      next_note += kWaitingNote;
      const std::string control = p.control.coordinatorMatched() ? "" : "rovercosim/run_control: no coordinator";
      const std::string dds = p.transport->discoveryReport();
      say(node.role(), "still waiting for peers after " + wholeSecondsSince(since) + ": " +
                           runtime::joinNonEmpty({node.unmatched(), control}) + (dds.empty() ? "" : " (DDS: " + dds + ")"));
    }
    std::this_thread::sleep_for(5ms);
  }
  bool ready = end == End::kNone;
  if (ready) {
    p.heartbeat.setState(NodeState::kReady, p.report(node));
    if (!p.options.quiet) say(node.role(), "every peer matched; ready, waiting for the coordinator's START");
  }
  p.control.setRunId(run_id);  // coordinator timeout counts from here
  next_note = Clock::now() + kWaitingNote;
  while (end == End::kNone && !p.control.started()) {
    p.control.wait(50ms);
    end = p.control.check();
    if (Clock::now() >= next_note) {
      next_note += kWaitingNote;
      say(node.role(), "ready, still no START after " + wholeSecondsSince(since) +
                           " (the coordinator starts when every role is ready; see its output)");
    }
    if (matched() != ready) {
      ready = !ready;
      p.heartbeat.setState(ready ? NodeState::kReady : NodeState::kStarting, p.report(node));
    }
  }
  if (end == End::kNone) p.heartbeat.setState(NodeState::kRunning, p.report(node));
  return end;
}

/// What the node's next step waited for, for people: the plant, past its window, waits for the
/// logger's progress; any node may wait for a sample (StepNode::waitingFor).
std::string waitingFor(const Process& p, const StepNode& node) {
  if (node.role() == Role::kPlant && node.step() > p.control.loggerStep() + messages::kLoggerWindowSteps) {
    return "the logger, at step " + std::to_string(p.control.loggerStep());
  }
  return node.waitingFor();
}

/// Steps the node until the run ends (the logger: until it recorded every step).
End stepLoop(Process& p, StepNode& node, std::optional<detail::FaultParams>& fault) {
  End end = End::kNone;
  auto next_check = Clock::now();
  auto next_report = Clock::now();
  bool finished = false;
  // The plant stays within kLoggerWindowSteps of the logger's last word, so the step writers'
  // keep-last history (kStepHistoryDepth) still holds every sample the logger has not received.
  const bool windowed = node.role() == Role::kPlant;
  while (end == End::kNone) {
    if (!finished) {
      if (windowed && node.step() > p.control.loggerStep() + messages::kLoggerWindowSteps) {
        p.control.waitForStatus(10ms);
      } else if (fault && fault->holding) {
        p.control.wait(20ms);  // tests only: alive and heartbeating, not stepping
      } else if (!node.poll()) {
        node.waitForInput(20ms);
      }
      p.heartbeat.setStep(node.step());
      detail::maybeInjectFault(fault, node.step());  // tests only (ROVERCOSIM_FAULT)
      p.control.noteStep(node.step());
      if (node.failed()) {
        p.heartbeat.setState(NodeState::kFailed, p.report(node));
        return End::kFailed;
      }
      if (node.finished()) {
        finished = true;
        p.heartbeat.setState(NodeState::kDone, p.report(node));
        if (node.role() == Role::kLogger) return End::kNone;  // on to the result
      }
    } else {
      p.control.wait(50ms);
    }
    const auto now = Clock::now();
    if (now >= next_check) {
      next_check = now + 20ms;
      end = p.control.check();
      if (now >= next_report) {  // fresh counters for the coordinator (rejections, late commands)
        next_report = now + 100ms;
        p.heartbeat.setReport(p.report(node));
      }
    }
  }
  return end;
}

/// The coordinator's RunResult, waited for as the way the recording ended allows. Fills
/// `outcome` and `failed_step` from it; false when none came.
bool waitForResult(Process& p, transport::Reader<RunResult>& results, std::uint64_t run_id, End& end,
                   runtime::RunOutcome& outcome, std::optional<std::uint64_t>& failed_step) {
  // Completed recording: wait as long as the coordinator lives. Aborted: the result is
  // published just before the abort command, a short wait is enough. Coordinator lost or a
  // signal: no result is coming (the launcher kills us soon after SIGTERM).
  const bool result_may_come = end == End::kNone || end == End::kAbort || end == End::kStop;
  auto deadline = Clock::now() + (end == End::kNone ? 24h : result_may_come ? 1s : 0s);
  RunResult r;
  while (Clock::now() < deadline) {
    if (end == End::kNone) {
      end = p.control.check();
      if (end == End::kCoordinatorLost || end == End::kSignal) return false;
      if (end != End::kNone) deadline = std::min(deadline, Clock::now() + 1s);
    }
    results.waitForData(50ms);
    while (results.take(r)) {
      if (r.run_id != run_id) continue;
      try {
        outcomeFromJson(r.summary_json, outcome);
        const nlohmann::json extra = nlohmann::json::parse(r.summary_json, nullptr, false);
        if (extra.is_object() && extra.contains("failed_step") && extra["failed_step"].is_number_unsigned()) {
          failed_step = extra["failed_step"].get<std::uint64_t>();
        }
        return true;
      } catch (const std::invalid_argument& e) {
        detail::printLine(std::string("logger: ") + e.what());
      }
    }
  }
  return false;
}

/// The logger's end: the coordinator's result, summary.json from it, the plots.
End finishLogger(Process& p, StepNode& logger, const logger::SummaryAccumulator& summary, const RunSetup& setup,
                 transport::Reader<RunResult>& results, End end) {
  logger.close();
  runtime::RunOutcome outcome;
  outcome.mode = "distributed";
  std::optional<std::uint64_t> failed_step;  // from the coordinator's result, when aborted
  if (!waitForResult(p, results, setup.run_id, end, outcome, failed_step)) {  // no result: say what we know
    outcome.completed = false;
    outcome.steps = logger.step();
    outcome.failed_node = end == End::kCoordinatorLost ? "coordinator" : "";
    outcome.interrupted = end == End::kSignal;
    outcome.reason = !p.control.reason().empty() ? p.control.reason()
                   : end == End::kSignal ? "logger interrupted by " + signalText(stopSignal()) + " at step " +
                                               std::to_string(logger.step())
                                         : "no run result from the coordinator";
    outcome.vendors = p.transport->vendor();
    runtime::addReport(outcome, logger.report());
  }
  outcome.summary = summary.finish();
  // Without the coordinator's word, the step of the failure is where it was last heard from.
  const auto report = runtime::runReport(setup, outcome, failed_step.value_or(p.control.stepAtCoordinatorSeen()));
  runtime::writeJsonAtomic((std::filesystem::path(p.options.out_dir) / runtime::kSummaryFileName).string(), report);
  runtime::NodeReport rep = logger.report();
  rep.summary_written = true;
  p.coordinator_lost = end == End::kCoordinatorLost;
  p.heartbeat.setState(outcome.completed ? NodeState::kDone : NodeState::kFailed, p.report(rep));
  if (outcome.completed) {
    runtime::RecorderOptions rec;
    rec.csv = p.options.csv;
    rec.vendors = outcome.vendors;
    rec.mode = "distributed";
    runtime::writeRunOutputs(setup, p.options.out_dir, rec);
  }
  // Keep the process (and its readers) until the coordinator says so, briefly.
  if (end == End::kNone) end = p.control.waitFor(2s);
  if (end != End::kStop || !p.options.quiet) {
    say(Role::kLogger, std::string(outcome.completed ? "wrote " : "run not completed; wrote ") + p.options.out_dir +
                           "/" + runtime::kSummaryFileName + "; " +
                           endText(end, p.control, logger.step(), waitingFor(p, logger)));
  }
  return end;
}

/// A node other than the logger after its loop: report how it ended.
int finishNode(Process& p, StepNode& node, End end) {
  if (end == End::kFailed) {
    say(node.role(), "failed at step " + std::to_string(node.step()) + ": " + node.report().error);
    // Stay until the coordinator reacts, so it reads our reason rather than a silence.
    p.control.waitFor(3s);
    return 1;
  }
  p.coordinator_lost = end == End::kCoordinatorLost;
  p.heartbeat.setState(end == End::kStop ? NodeState::kDone : NodeState::kFailed, p.report(node));
  if (end != End::kStop || !p.options.quiet) say(node.role(), endText(end, p.control, node.step(), waitingFor(p, node)));
  return end == End::kStop ? 0 : 1;
}

/// How long a node's DDS teardown may take once its run is over.
constexpr auto kTeardownLimit = 3s;

/// The run is over for this node and `code` is its exit code: from here on only the DDS
/// teardown (deleting the node's endpoints and the participant) is left. Fast DDS 2.9 can take
/// up to a minute deleting a writer with a full history while a reader has not acknowledged it
/// (a stopped outside reader: docs/NOTES.md), so past kTeardownLimit the process leaves without.
void limitTeardown(Role role, int code) {
  std::thread([role, code] {
    std::this_thread::sleep_for(kTeardownLimit);
    detail::printLine(messages::roleName(role) + ": DDS teardown still running after " +
              std::to_string(std::chrono::duration_cast<std::chrono::seconds>(kTeardownLimit).count()) +
              " s; leaving without it");
    std::_Exit(code);
  }).detach();
}

int runRole(Process& p, const RunSetup& setup, transport::Reader<RunResult>* results,
            std::optional<detail::FaultParams> fault, bool may_rejoin) {
  const NodeProcessOptions& o = p.options;
  runtime::NodeOptions node_options;
  node_options.realtime = o.realtime;
  node_options.answer_delay = o.answer_delay;
  const logger::SummaryAccumulator* summary = nullptr;
  if (o.role == Role::kLogger) {
    std::filesystem::create_directories(o.out_dir);
    auto acc = std::make_unique<logger::SummaryAccumulator>(setup.summary);
    summary = acc.get();
    node_options.sinks.push_back(std::move(acc));
    // For observers (`rovercosim monitor`): best effort, never in the way of the recording.
    node_options.sinks.push_back(std::make_unique<detail::ProgressPublisher>(*p.transport, setup));
    runtime::RecorderOptions rec;
    rec.csv = o.csv;
    rec.vendors = p.transport->vendor();
    rec.mode = "distributed";
    for (auto& sink : runtime::makeRecorders(setup, o.out_dir, rec)) node_options.sinks.push_back(std::move(sink));
    if (!o.live.empty()) node_options.sinks.push_back(startLiveView(o.live, o.live_rate_hz, setup, rec.vendors, rec.mode));
    if (o.progress) {
      node_options.sinks.push_back(std::make_unique<runtime::ProgressSink>(
          "run " + setup.scenario_name, setup.total_steps, setup.summary.dt_s, setup.summary.wheel_radius_m));
    }
  }
  p.heartbeat.reportEverySteps(o.role == Role::kLogger ? messages::kLoggerStatusEverySteps
                                                         : messages::kStatusEverySteps);
  const auto node = runtime::makeStepNode(o.role, setup, *p.transport, std::move(node_options));
  End end = waitForStart(p, *node, setup.run_id, may_rejoin);
  if (end == End::kRejoin) return kRejoinCode;
  if (end == End::kNone) end = stepLoop(p, *node, fault);
  int code = 0;
  if (o.role != Role::kLogger) {
    node->close();  // e.g. the terrain saves its soil state
    code = finishNode(p, *node, end);
  } else {
    end = finishLogger(p, *node, *summary, setup, *results, end);
    code = end == End::kStop ? 0 : 1;
  }
  limitTeardown(o.role, code);
  return code;
}

}  // namespace

std::atomic<bool>& stopRequested() { return g_stop; }

int stopSignal() { return g_stop_signal.load(); }

std::string signalText(int sig) {
  switch (sig) {
    case SIGINT: return "the user (SIGINT, Ctrl-C)";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP (terminal closed)";
    default: return sig == 0 ? "a stop request" : "signal " + std::to_string(sig);
  }
}

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

namespace {

/// One membership of the run's domain: a participant, the configuration, the role. When
/// `may_rejoin`: kRejoinWithoutConfigCode if no configuration came in time, kRejoinCode if the
/// endpoints did not match in time.
int joinAndRun(const NodeProcessOptions& o, const std::optional<detail::FaultParams>& fault, int rejoins,
               bool may_rejoin) {
  const auto joined = Clock::now();
  Process p(o, rejoins);
  auto config_reader = p.transport->reader<RunConfig>();
  std::unique_ptr<transport::Reader<RunResult>> results;
  if (o.role == Role::kLogger) results = p.transport->reader<RunResult>();

  if (!o.quiet) say(o.role, "started (" + o.vendor + ", DDS domain " + std::to_string(o.domain_id) +
                 "); waiting for the coordinator's run configuration");
  const ConfigWait got = waitForConfig(*config_reader, *p.transport, o, may_rejoin);
  if (got.rejoin) {
    const std::string dds = p.transport->discoveryReport();
    say(o.role, (secondsSince(joined) >= o.rejoin_after_s ? "no run configuration " + secondsText(o.rejoin_after_s) + " s after joining"
                                                           : "no run configuration yet") +
                    (dds.empty() ? "" : " (DDS: " + dds + ")"));
    return kRejoinWithoutConfigCode;
  }
  const std::optional<RunConfig>& config = got.config;
  if (!config) {
    say(o.role, "interrupted by " + signalText(stopSignal()) + " before any run configuration came; leaving");
    return 1;
  }
  RunSetup setup;
  try {
    setup = setupOf(*config);
  } catch (const std::exception& e) {
    p.heartbeat.setRunId(config->run_id);
    p.fail(std::string("bad run configuration: ") + e.what());
    return 1;
  }
  p.heartbeat.setRunId(setup.run_id);
  p.control.setRunId(setup.run_id);
  if (!o.quiet) say(o.role, "run " + std::to_string(setup.run_id) + ": scenario " + setup.scenario_name + ", " +
                  std::to_string(setup.total_steps) + " steps; matching with the other roles");
  try {
    return runRole(p, setup, results.get(), fault, may_rejoin);
  } catch (const std::exception& e) {
    p.fail(e.what());  // the coordinator names us with this text instead of a silence
  }
  return 1;
}

}  // namespace

std::unique_ptr<live::LiveServer> startLiveView(const std::string& address, double rate_hz, const runtime::RunSetup& setup,
                                                const std::string& vendors, const std::string& mode,
                                                const std::string& option) {
  live::LiveOptions o = live::parseLiveAddress(address, option);
  o.rate_hz = rate_hz;
  auto server = std::make_unique<live::LiveServer>(o, runtime::runHeaderOf(setup, vendors, mode),
                                                   runtime::sceneGeometryOf(setup));
  const std::string host = o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host;  // IPv6
  detail::printLine("live: Foxglove WebSocket server on ws://" + host + ":" + std::to_string(server->port()) +
            " (Foxglove or Lichtblick: Open connection, Foxglove WebSocket; up to " + secondsText(rate_hz) + " frames/s)");
  return server;
}

int runNodeProcess(const NodeProcessOptions& o) {
  if (o.role == Role::kCoordinator) throw std::invalid_argument("role = \"coordinator\": use runCoordinator");
  installStopHandlers();
  const std::optional<detail::FaultParams> fault = detail::faultFromEnvironment(o.role);  // bad value: throws
  for (int rejoin = 0;; ++rejoin) {
    const int code = joinAndRun(o, fault, rejoin, rejoin < o.max_rejoins);
    if (code != kRejoinCode && code != kRejoinWithoutConfigCode) return code;
    detail::printLine(messages::roleName(o.role) + ": joining the domain again with a new participant (" +
              std::to_string(rejoin + 1) + " of " + std::to_string(o.max_rejoins) + ")");
  }
}

}  // namespace rovercosim::distributed
