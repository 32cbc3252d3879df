// The coordinator: configuration out, readiness and heartbeats in, start and end of the run.
#include "rovercosim/services/coordinator.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "fault.hpp"
#include "heartbeat.hpp"
#include "silence.hpp"
#include "rovercosim/services/distributed.hpp"
#include "rovercosim/transport/factory.hpp"

namespace rovercosim::services {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr Role kRequired[] = {Role::kPlant, Role::kTerrain, Role::kController, Role::kLogger};

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// What the coordinator knows of one role of this run.
struct Seen {
  bool any = false;
  Clock::time_point last{};
  NodeState state = NodeState::kStarting;
  std::uint64_t step = 0;
  std::string name, vendor;
  NodeReport report;
};

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << v;
  return s.str();
}

}  // namespace

RunOutcome runCoordinator(const RunSetup& setup, const CoordinatorOptions& o) {
  if (!(o.heartbeat_timeout_s > 0.0)) throw std::invalid_argument("heartbeat_timeout_s must be > 0 s");
  if (!(o.ready_timeout_s > 0.0)) throw std::invalid_argument("ready_timeout_s must be > 0 s");
  std::optional<detail::FaultParams> fault = detail::faultFromEnvironment(Role::kCoordinator);  // tests only
  auto t = transport::makeTransport(o.vendor, o.domain_id);
  auto status_reader = t->reader<NodeStatus>();  // before anything is published: miss no beat
  auto config_writer = t->writer<RunConfig>();
  auto control_writer = t->writer<RunControl>();
  auto result_writer = t->writer<RunResult>();
  detail::Heartbeat hb(*t, Role::kCoordinator);
  hb.setRunId(setup.run_id);

  RunConfig config;
  config.run_id = setup.run_id;
  config.scenario_json = setup.scenario_json;
  config.total_steps = setup.total_steps;
  config.dt_s = setup.dt_s;
  config_writer->write(config);
  hb.setState(NodeState::kReady, {});

  std::array<Seen, 5> seen{};
  auto& plant = seen[static_cast<int>(Role::kPlant)];
  auto& logger = seen[static_cast<int>(Role::kLogger)];
  NodeStatus s;
  const auto drain = [&] {
    while (status_reader->take(s)) {
      if (s.run_id != setup.run_id || s.role == Role::kCoordinator) continue;
      const auto i = static_cast<std::size_t>(s.role);
      if (i >= seen.size()) continue;
      Seen& r = seen[i];
      r.any = true;
      r.last = Clock::now();
      r.state = s.state;
      r.step = s.step;
      r.name = s.node_name;
      r.vendor = s.vendor;
      r.report = decodeNodeReport(s.message);
    }
  };

  RunOutcome out;
  out.mode = "distributed";
  std::uint64_t failed_step = 0;  // step of the failure: the failed role's last reported step
  const auto abort = [&](Role role, std::string reason, std::uint64_t step) {
    out.completed = false;
    out.failed_node = roleName(role);
    out.reason = std::move(reason);
    failed_step = step;
  };
  const auto begin = Clock::now();
  ProgressFn progress = o.progress ? terminalProgress("run " + setup.scenario_name) : ProgressFn{};
  std::uint64_t last_plant_step = 0;
  auto plant_moved = Clock::now();
  auto next_progress = Clock::now();

  // ---- wait until every role is ready and matched ----
  bool started = false, ended = false;
  Clock::time_point started_at{};
  // Heartbeats come every 100 ms: silences within 3 periods of the longest are shared, and a
  // shared one is waited out for 6 periods (still well inside the 2 s the faults must take).
  detail::SilenceJudge judge(o.heartbeat_timeout_s, 0.3, 0.6);
  while (!ended && !stopRequested().load()) {
    status_reader->waitForData(20ms);
    drain();
    for (Role role : kRequired) {
      const Seen& r = seen[static_cast<int>(role)];
      if (r.any && r.state == NodeState::kFailed) {
        abort(role, roleName(role) + " failed at step " + std::to_string(r.step) + ": " +
                        (r.report.error.empty() ? "no reason given" : r.report.error), r.step);
        ended = true;
        break;
      }
    }
    if (!ended && started) {
      std::vector<double> silence_s;
      for (Role role : kRequired) silence_s.push_back(secondsSince(seen[static_cast<int>(role)].last));
      if (const auto lost = judge.judge(silence_s, secondsSince(begin))) {
        const Role lost_role = kRequired[*lost];
        const Seen& r = seen[static_cast<int>(lost_role)];
        std::string others;  // the other roles' silences: shows a stall that came with the loss
        for (std::size_t i = 0; i < silence_s.size(); ++i) {
          if (i != *lost) others += (others.empty() ? "" : ", ") + roleName(kRequired[i]) + " " + fmt(silence_s[i]);
        }
        const bool shared = judge.sharedBy(silence_s, *lost) > 1;
        abort(lost_role, roleName(lost_role) + " lost: no heartbeat for " + fmt(silence_s[*lost]) +
                             " s (last at its step " + std::to_string(r.step) + "; plant at step " +
                             std::to_string(plant.step) + "; others silent for " + others + " s" +
                             (shared ? "; a shared silence, waited out: blamed the longest" : "") + ")",
              r.step);
        ended = true;
      }
    }
    if (ended) break;
    if (!started) {
      bool all = true;
      std::string missing;
      for (Role role : kRequired) {
        const Seen& r = seen[static_cast<int>(role)];
        const bool ready = r.any && r.state != NodeState::kStarting && secondsSince(r.last) <= o.heartbeat_timeout_s;
        if (!ready) missing += (missing.empty() ? "" : ", ") + roleName(role);
        all = all && ready;
      }
      if (all) {
        RunControl c;
        c.run_id = setup.run_id;
        c.command = RunCommand::kStart;
        control_writer->write(c);
        started = true;
        started_at = plant_moved = Clock::now();
        hb.setState(NodeState::kRunning, {});
      } else if (secondsSince(begin) > o.ready_timeout_s) {
        const Role first = [&] {
          for (Role role : kRequired) {
            const Seen& r = seen[static_cast<int>(role)];
            if (!(r.any && r.state != NodeState::kStarting)) return role;
          }
          return Role::kPlant;
        }();
        abort(first, "not ready after " + fmt(o.ready_timeout_s) + " s: " + missing, 0);
        ended = true;
      }
      continue;
    }
    detail::maybeInjectFault(fault, plant.step);  // tests only (ROVERCOSIM_FAULT)
    if (plant.step != last_plant_step) {
      last_plant_step = plant.step;
      plant_moved = Clock::now();
    } else if (plant.state != NodeState::kDone && secondsSince(plant_moved) > o.stall_timeout_s) {
      abort(Role::kPlant, "run stalled at step " + std::to_string(plant.step) + " for " + fmt(o.stall_timeout_s) + " s",
            plant.step);
      ended = true;
    }
    if (plant.state == NodeState::kDone && out.wall_time_s == 0.0) out.wall_time_s = secondsSince(started_at);
    if (plant.state == NodeState::kDone && logger.state == NodeState::kDone && logger.step >= setup.total_steps) {
      out.completed = true;
      ended = true;
    }
    if (progress && Clock::now() >= next_progress) {
      next_progress = Clock::now() + 200ms;
      progress(plant.step, setup.total_steps);
    }
  }
  if (!ended) abort(Role::kCoordinator, "coordinator interrupted by a signal at step " + std::to_string(plant.step), plant.step);
  if (started && out.wall_time_s == 0.0) out.wall_time_s = secondsSince(started_at);
  if (progress && out.completed) progress(setup.total_steps, setup.total_steps);

  // ---- outcome ----
  out.steps = plant.state == NodeState::kDone ? setup.total_steps : plant.step;
  std::string vendors;
  bool mixed = false;
  for (Role role : kRequired) {
    const Seen& r = seen[static_cast<int>(role)];
    out.rejected_samples += r.report.rejected;
    out.first_rejections.insert(out.first_rejections.end(), r.report.first_rejections.begin(), r.report.first_rejections.end());
    if (!r.vendor.empty()) {
      if (vendors.empty()) vendors = r.vendor;
      else mixed = mixed || vendors != r.vendor;
    }
  }
  out.vendors = mixed ? "mixed" : vendors;
  out.late_commands = plant.report.late_commands;
  out.deadline_misses = plant.report.deadline_misses;

  RunResult result;
  result.run_id = setup.run_id;
  result.status = out.completed ? RunStatus::kCompleted : RunStatus::kAborted;
  result.steps = out.steps;
  result.failed_node = out.failed_node;
  result.reason = out.reason;
  nlohmann::json result_extra = nlohmann::json::parse(outcomeToJson(out));
  if (!out.completed) result_extra["failed_step"] = failed_step;  // the logger copies it to summary.json
  result.summary_json = result_extra.dump();
  result_writer->write(result);
  RunControl c;
  c.run_id = setup.run_id;
  c.step = plant.step;
  // The logger writes summary.json from the result before anyone goes: wait for its word
  // (briefly when aborting or when it is gone).
  const bool logger_alive = logger.any && secondsSince(logger.last) <= o.heartbeat_timeout_s;
  if (!out.completed) {
    c.command = RunCommand::kAbort;
    c.reason = out.failed_node + ": " + out.reason;
    control_writer->write(c);
  }
  const auto ack_deadline = Clock::now() + (out.completed ? 10s : 500ms);
  while (logger_alive && !logger.report.summary_written && Clock::now() < ack_deadline) {
    status_reader->waitForData(20ms);
    drain();
  }
  if (out.completed) {
    c.command = RunCommand::kStop;
    control_writer->write(c);
  }
  hb.setState(out.completed ? NodeState::kDone : NodeState::kFailed, {});
  if (!o.out_dir.empty()) {
    std::filesystem::create_directories(o.out_dir);
    const auto path = std::filesystem::path(o.out_dir) / "result.json";
    std::ofstream f(path.string() + ".tmp");
    nlohmann::json j = summaryJson(setup, out);
    if (!out.completed) j["failed_step"] = failed_step;
    f << j.dump(2) << '\n';
    f.close();
    std::filesystem::rename(path.string() + ".tmp", path);
  }
  // The control sample is durable but lives in this writer: give the nodes a moment to get it
  // (each leaves on it; the launcher reaps the rest).
  std::this_thread::sleep_for(150ms);
  hb.stop();
  return out;
}

}  // namespace rovercosim::services
