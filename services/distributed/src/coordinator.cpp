// The coordinator: configuration out, readiness and heartbeats in, start and end of the run.
#include "rovercosim/distributed/coordinator.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "console.hpp"
#include "fault.hpp"
#include "heartbeat.hpp"
#include "names.hpp"
#include "rovercosim/distributed/node_process.hpp"
#include "rovercosim/distributed/reports.hpp"
#include "rovercosim/runtime/run_report.hpp"
#include "rovercosim/transport/factory.hpp"
#include "silence.hpp"

namespace rovercosim::distributed {
namespace {

using messages::roleName;
using runtime::RunOutcome;

constexpr Role kRequired[] = {Role::kPlant, Role::kTerrain, Role::kController, Role::kLogger};

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << v;
  return s.str();
}

/// What the coordinator knows of one role of this run.
struct Seen {
  bool any = false;
  Clock::time_point last{};
  NodeState state = NodeState::kStarting;
  std::uint64_t step = 0;
  std::string name, vendor;
  runtime::NodeReport report;
};

class Coordinator {
 public:
  Coordinator(const RunSetup& setup, const CoordinatorOptions& o)
      : setup_(setup),
        o_(o),
        fault_(detail::faultFromEnvironment(Role::kCoordinator)),  // tests only
        t_(transport::makeTransport(o.vendor, o.domain_id, detail::taggedOptions(Role::kCoordinator))),
        own_status_(detail::ownStatusTransport(*t_, o.vendor, o.domain_id, Role::kCoordinator)),
        status_reader_(status().reader<NodeStatus>()),  // before anything is published: miss no beat
        config_writer_(t_->writer<messages::RunConfig>()),
        control_writer_(t_->writer<messages::RunControl>()),
        result_writer_(t_->writer<messages::RunResult>()),
        // The nodes note their step whenever they hear the coordinator: where a lost
        // coordinator left the run. Every 20 ms keeps that within ~100 steps at full speed.
        hb_(status(), Role::kCoordinator, std::chrono::milliseconds(20)),
        judge_(silenceTimes(o.heartbeat_timeout_s)) {
    hb_.setRunId(setup.run_id);
    out_.mode = "distributed";
  }

  RunOutcome run() {
    publishConfig();
    while (!ended_ && !stopRequested().load()) {
      status_reader_->waitForData(20ms);
      drainStatus();
      checkFailedRoles();
      if (!ended_ && started_) checkSilences();
      if (ended_) break;
      if (!started_) {
        startWhenReady();
        continue;
      }
      watchProgress();
    }
    if (started_ && out_.wall_time_s == 0.0) out_.wall_time_s = secondsSince(started_at_);
    if (!ended_) interrupted();
    collectOutcome();
    endRun();
    return out_;
  }

 private:
  /// Heartbeats come every 100 ms: heard within 3 periods is fresh, silences that began within
  /// 3 periods of each other are one stall, waited out for 6 periods (still well inside the 2 s
  /// a fault may take to be named); nobody heard for 2 s past the timeout: cut off.
  static detail::SilenceTimes silenceTimes(double timeout_s) {
    detail::SilenceTimes t;
    t.timeout_s = timeout_s;
    t.fresh_s = 0.3;
    t.shared_window_s = 0.3;
    t.grace_s = 0.6;
    t.blind_limit_s = timeout_s + 2.0;
    return t;
  }

  /// Heartbeats go through a participant no data writer can stall (detail::statusTransport).
  transport::Transport& status() { return own_status_ ? *own_status_ : *t_; }

  Seen& seen(Role role) { return seen_[static_cast<std::size_t>(role)]; }
  Seen& plant() { return seen(Role::kPlant); }
  Seen& logger() { return seen(Role::kLogger); }

  void abort(Role role, std::string reason, std::uint64_t step) {
    out_.completed = false;
    out_.failed_node = roleName(role);
    out_.reason = std::move(reason);
    failed_step_ = step;
    ended_ = true;
  }

  /// Stopped by a signal (Ctrl-C on the launcher reaches the run here): not a failure of any
  /// role; the step reached and the time taken, for people.
  void interrupted() {
    out_.completed = false;
    out_.interrupted = true;
    out_.failed_node.clear();
    const std::uint64_t step = plant().step;
    out_.reason = "interrupted by " + signalText(stopSignal()) + " at step " + std::to_string(step) + " of " +
                  std::to_string(setup_.total_steps) +
                  (started_ ? ", " + fmt(out_.wall_time_s) + " s after the start" : ", before the run started");
    failed_step_ = step;
    ended_ = true;
  }

  void publishConfig() {
    messages::RunConfig config;
    config.run_id = setup_.run_id;
    config.scenario_json = setup_.scenario_json;
    config.total_steps = setup_.total_steps;
    config.dt_s = setup_.dt_s;
    config_writer_->write(config);
    hb_.setState(NodeState::kReady, {});
  }

  void drainStatus() {
    NodeStatus s;
    while (status_reader_->take(s)) {
      if (s.run_id != setup_.run_id || s.role == Role::kCoordinator) continue;
      const auto i = static_cast<std::size_t>(s.role);
      if (i >= seen_.size()) continue;
      Seen& r = seen_[i];
      r.any = true;
      r.last = Clock::now();
      r.state = s.state;
      r.step = s.step;
      r.name = s.node_name;
      r.vendor = s.vendor;
      r.report = decodeNodeReport(s.message);
    }
  }

  /// A role that says it failed ends the run with its reason; one that left because it lost
  /// this coordinator names the coordinator.
  void checkFailedRoles() {
    for (Role role : kRequired) {
      const Seen& r = seen(role);
      if (r.any && r.state == NodeState::kFailed && r.report.coordinator_lost) {
        abort(Role::kCoordinator, roleName(role) + " lost the coordinator (no word from it in time) at its step " +
                                      std::to_string(r.step), r.step);
        return;
      }
      if (r.any && r.state == NodeState::kFailed) {
        abort(role, roleName(role) + " failed at step " + std::to_string(r.step) + ": " +
                        (r.report.error.empty() ? "no reason given" : r.report.error), r.step);
        return;
      }
    }
  }

  /// A role silent for longer than the heartbeat timeout while others are heard is lost
  /// (detail::SilenceJudge); nobody heard for long: this coordinator is cut off.
  void checkSilences() {
    std::vector<double> silence_s;
    for (Role role : kRequired) silence_s.push_back(secondsSince(seen(role).last));
    // Two or more roles silent at once, beyond one heartbeat period: a stall to report.
    out_.shared_silence_max_s = std::max(out_.shared_silence_max_s, detail::sharedSilence(silence_s));
    const detail::SilenceVerdict v = judge_.judge(silence_s, secondsSince(begin_));
    std::string silences;  // every role's silence: shows a stall that came with the loss
    for (std::size_t i = 0; i < silence_s.size(); ++i) {
      silences += (silences.empty() ? "" : ", ") + roleName(kRequired[i]) + " " + fmt(silence_s[i]);
    }
    if (v.kind == detail::SilenceVerdict::Kind::kBlind) {
      abort(Role::kCoordinator, "heard none of the roles for " + fmt(judge_.times().blind_limit_s) +
                                    " s (silent for: " + silences + " s; plant last at step " +
                                    std::to_string(plant().step) + "): this coordinator is cut off from the run, or every node is gone",
            plant().step);
      return;
    }
    if (v.kind != detail::SilenceVerdict::Kind::kLost) return;
    const Role lost_role = kRequired[v.node];
    const Seen& r = seen(lost_role);
    abort(lost_role, roleName(lost_role) + " lost: no heartbeat for " + fmt(silence_s[v.node]) + " s while others were heard (last at its step " +
                         std::to_string(r.step) + "; plant at step " + std::to_string(plant().step) +
                         "; silent for: " + silences + " s" +
                         (v.silent > 1 ? "; " + std::to_string(v.silent) + " roles silent together: named the first to stop" : "") + ")",
          r.step);
  }

  /// Starts the run once every role is ready and heard from lately; gives up after the ready timeout.
  void startWhenReady() {
    std::string missing, why;
    for (Role role : kRequired) {
      const Seen& r = seen(role);
      const bool ready = r.any && r.state != NodeState::kStarting && secondsSince(r.last) <= o_.heartbeat_timeout_s;
      if (ready) continue;
      missing += (missing.empty() ? "" : ", ") + roleName(role);
      why += (why.empty() ? "" : ", ") + roleName(role) +
             (!r.any ? " (never heard on this domain)" : r.state == NodeState::kStarting ? " (matching its peers)" : " (silent)");
    }
    if (!missing.empty() && Clock::now() >= next_waiting_note_) {  // first after 5 s: a usual start takes 1
      const std::string dds = t_->discoveryReport();
      detail::printLine("coordinator: waiting " + std::to_string(static_cast<long>(secondsSince(begin_))) + " s for " + why +
                " on DDS domain " + std::to_string(o_.domain_id) + " (gives up after " + fmt(o_.ready_timeout_s) + " s" +
                (dds.empty() ? "" : "; " + dds) + ")");
      next_waiting_note_ = Clock::now() + 5s;
    }
    if (missing.empty()) {
      messages::RunControl c;
      c.run_id = setup_.run_id;
      c.command = RunCommand::kStart;
      control_writer_->write(c);
      started_ = true;
      started_at_ = plant_moved_ = logger_moved_ = Clock::now();
      out_.ready_s = secondsSince(begin_);
      hb_.setState(NodeState::kRunning, {});
    } else if (secondsSince(begin_) > o_.ready_timeout_s) {
      Role first = Role::kPlant;  // the first role that never said it was configured
      for (Role role : kRequired) {
        const Seen& r = seen(role);
        if (!(r.any && r.state != NodeState::kStarting)) {
          first = role;
          break;
        }
      }
      abort(first, "not ready after " + fmt(o_.ready_timeout_s) + " s: " + missing, 0);
    }
  }

  /// While running: a stalled plant aborts, and so does a stalled logger once the plant is done;
  /// the plant and logger both done complete the run.
  void watchProgress() {
    detail::maybeInjectFault(fault_, plant().step);  // tests only (ROVERCOSIM_FAULT)
    if (plant().step != last_plant_step_) {
      last_plant_step_ = plant().step;
      plant_moved_ = Clock::now();
    } else if (plant().state != NodeState::kDone && secondsSince(plant_moved_) > o_.stall_timeout_s) {
      abort(Role::kPlant, "run stalled at step " + std::to_string(plant().step) + " for " + fmt(o_.stall_timeout_s) + " s",
            plant().step);
      return;
    }
    if (plant().state == NodeState::kDone && out_.wall_time_s == 0.0) {
      out_.wall_time_s = secondsSince(started_at_);
      plant_done_at_ = Clock::now();
    }
    // The plant done, the logger still recording: its step must move as well (a sample it waits
    // for that never comes would otherwise keep the run alive for ever; it says which).
    if (logger().step != last_logger_step_) {
      last_logger_step_ = logger().step;
      logger_moved_ = Clock::now();
    } else if (plant().state == NodeState::kDone && logger().state != NodeState::kDone &&
               secondsSince(std::max(logger_moved_, plant_done_at_)) > o_.stall_timeout_s) {
      abort(Role::kLogger, "logger stalled at step " + std::to_string(logger().step) + " for " +
                               fmt(o_.stall_timeout_s) + " s after the plant finished",
            logger().step);
      return;
    }
    if (plant().state == NodeState::kDone && logger().state == NodeState::kDone && logger().step >= setup_.total_steps) {
      out_.completed = true;
      ended_ = true;
    }
  }

  void collectOutcome() {
    out_.steps = plant().state == NodeState::kDone ? setup_.total_steps : plant().step;
    std::string vendors;
    bool mixed = false;
    for (Role role : kRequired) {
      const Seen& r = seen(role);
      out_.rejected_samples += r.report.rejected;
      out_.rejoins += r.report.rejoins;
      out_.first_rejections.insert(out_.first_rejections.end(), r.report.first_rejections.begin(),
                                   r.report.first_rejections.end());
      if (!r.vendor.empty()) {
        if (vendors.empty()) vendors = r.vendor;
        else mixed = mixed || vendors != r.vendor;
      }
    }
    out_.vendors = mixed ? "mixed" : vendors;
    out_.late_commands = plant().report.late_commands;
    out_.deadline_misses = plant().report.deadline_misses;
  }

  /// Result out, the logger's summary.json waited for, STOP or ABORT, result.json.
  void endRun() {
    messages::RunResult result;
    result.run_id = setup_.run_id;
    result.status = out_.completed ? messages::RunStatus::kCompleted : messages::RunStatus::kAborted;
    result.steps = out_.steps;
    result.failed_node = out_.failed_node;
    result.reason = out_.reason;
    nlohmann::json result_extra = nlohmann::json::parse(outcomeToJson(out_));
    if (!out_.completed) result_extra["failed_step"] = failed_step_;  // the logger copies it to summary.json
    result.summary_json = result_extra.dump();
    result_writer_->write(result);
    messages::RunControl c;
    c.run_id = setup_.run_id;
    c.step = plant().step;
    // The logger writes summary.json from the result before anyone goes: wait for its word
    // (briefly when aborting or when it is gone).
    const bool logger_alive = logger().any && secondsSince(logger().last) <= o_.heartbeat_timeout_s;
    if (!out_.completed) {
      c.command = RunCommand::kAbort;
      c.reason = out_.failed_node.empty() ? out_.reason : out_.failed_node + ": " + out_.reason;
      control_writer_->write(c);
    }
    const auto ack_deadline = Clock::now() + (out_.completed ? 10s : 500ms);
    while (logger_alive && !logger().report.summary_written && Clock::now() < ack_deadline) {
      status_reader_->waitForData(20ms);
      drainStatus();
    }
    if (out_.completed) {
      c.command = RunCommand::kStop;
      control_writer_->write(c);
    }
    hb_.setState(out_.completed ? NodeState::kDone : NodeState::kFailed, {});
    if (!o_.out_dir.empty()) {
      std::filesystem::create_directories(o_.out_dir);
      runtime::writeJsonAtomic((std::filesystem::path(o_.out_dir) / runtime::kResultFileName).string(),
                               runtime::runVerdict(setup_, out_, failed_step_));
    }
    // The control sample is durable but lives in this writer: give the nodes a moment to get it
    // (each leaves on it; the launcher reaps the rest).
    std::this_thread::sleep_for(150ms);
    hb_.stop();
  }

  const RunSetup& setup_;
  const CoordinatorOptions& o_;
  std::optional<detail::FaultParams> fault_;
  std::unique_ptr<transport::Transport> t_;
  std::unique_ptr<transport::Transport> own_status_;  ///< heartbeats' own participant, if needed
  std::unique_ptr<transport::Reader<NodeStatus>> status_reader_;
  std::unique_ptr<transport::Writer<messages::RunConfig>> config_writer_;
  std::unique_ptr<transport::Writer<messages::RunControl>> control_writer_;
  std::unique_ptr<transport::Writer<messages::RunResult>> result_writer_;
  detail::Heartbeat hb_;
  detail::SilenceJudge judge_;
  std::array<Seen, 5> seen_{};
  RunOutcome out_;
  std::uint64_t failed_step_ = 0;  ///< step of the failure: the failed role's last reported step
  bool started_ = false, ended_ = false;
  const Clock::time_point begin_ = Clock::now();
  Clock::time_point started_at_{}, plant_moved_ = Clock::now(), logger_moved_ = Clock::now();
  Clock::time_point plant_done_at_{};
  Clock::time_point next_waiting_note_ = Clock::now() + 5s;  ///< "waiting for ..." while not all ready
  std::uint64_t last_plant_step_ = 0, last_logger_step_ = 0;
};

}  // namespace

RunOutcome runCoordinator(const RunSetup& setup, const CoordinatorOptions& o) {
  if (!(o.heartbeat_timeout_s > 0.0)) throw std::invalid_argument("heartbeat_timeout_s must be > 0 s");
  if (!(o.ready_timeout_s > 0.0)) throw std::invalid_argument("ready_timeout_s must be > 0 s");
  return Coordinator(setup, o).run();
}

}  // namespace rovercosim::distributed
