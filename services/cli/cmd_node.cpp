// `rovercosim node`: one process of a distributed run (multi-host entry point; the launcher
// starts the same command for every role).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "rovercosim/services/distributed.hpp"
#include "rovercosim/services/runner.hpp"
#include "rovercosim/transport/domain_id.hpp"

namespace rovercosim::cli {
namespace {

struct NodeCliOptions {
  std::string role;
  int domain = -1;
  std::string dds = "fastdds";
  std::string out = "out";
  std::string scenario;
  bool csv = true;
  bool realtime = false;
  int delay_ms = 0;
  bool progress = false;
  double heartbeat_timeout_s = 1.0;
  double ready_timeout_s = 60.0;
  double coordinator_timeout_s = 5.0;
};

int runNode(const NodeCliOptions& o) {
  const services::Role role = services::roleFromName(o.role, "--role");
  if (o.domain < 0 || o.domain > 232) throw UsageError("--domain = " + std::to_string(o.domain) + ", allowed [0, 232]");
  if (o.delay_ms < 0) throw UsageError("--delay-ms must be >= 0");
  if (role == services::Role::kCoordinator) {
    services::RunSetup setup;
    if (o.scenario.empty()) {
      setup = services::setupFromScenarioJson("{}", "scenario");
    } else {
      if (!std::filesystem::is_regular_file(o.scenario)) throw UsageError("--scenario: no such file: " + o.scenario);
      setup = services::setupFromScenarioFile(o.scenario);
    }
    setup.run_id = services::makeRunId();
    // Once per run: the coordinator is the one node every run has.
    if (const std::string w = transport::ephemeralPortWarning(o.domain); !w.empty()) std::cerr << "warning: " << w << '\n';
    services::installStopHandlers();
    services::CoordinatorOptions c;
    c.vendor = o.dds;
    c.domain_id = o.domain;
    c.out_dir = o.out;
    c.progress = o.progress;
    c.heartbeat_timeout_s = o.heartbeat_timeout_s;
    c.ready_timeout_s = o.ready_timeout_s;
    const services::RunOutcome out = services::runCoordinator(setup, c);
    std::cerr << "coordinator: run " << setup.run_id << " " << (out.completed ? "completed" : "aborted") << ", "
              << out.steps << " steps in " << out.wall_time_s << " s";
    if (!out.completed) std::cerr << "; " << out.failed_node << ": " << out.reason;
    if (out.rejected_samples > 0) std::cerr << "; " << out.rejected_samples << " samples rejected";
    std::cerr << '\n';
    return out.completed ? kExitOk : kExitFailure;
  }
  services::NodeProcessOptions n;
  n.role = role;
  n.vendor = o.dds;
  n.domain_id = o.domain;
  n.out_dir = o.out;
  n.csv = o.csv;
  n.realtime = o.realtime;
  n.answer_delay = std::chrono::milliseconds(o.delay_ms);
  n.coordinator_timeout_s = o.coordinator_timeout_s;
  return services::runNodeProcess(n);
}

}  // namespace

void registerNode(CLI::App& app, Action& action) {
  auto o = std::make_shared<NodeCliOptions>();
  auto* cmd = app.add_subcommand("node", "One process of a distributed run (start one per role, any order, any host)");
  cmd->add_option("--role", o->role, "plant, terrain, controller, logger or coordinator")
      ->required()
      ->check(CLI::IsMember({"plant", "terrain", "controller", "logger", "coordinator"}));
  cmd->add_option("--domain", o->domain, "DDS domain id of the run, [0, 232]; the same for every node")->required();
  cmd->add_option("--dds", o->dds, "DDS vendor of this process")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "logger: output directory; coordinator: where result.json goes")->capture_default_str();
  cmd->add_option("--scenario", o->scenario, "coordinator: scenario JSON file (default: built-in defaults)");
  cmd->add_flag("--csv,!--no-csv", o->csv, "logger: write the per-step CSV time series (default on)");
  cmd->add_flag("--realtime", o->realtime, "plant: pace steps to the wall clock, hold late commands");
  cmd->add_option("--delay-ms", o->delay_ms, "controller: answer each step this late (tests a slow controller)")
      ->capture_default_str();
  cmd->add_flag("--progress", o->progress, "coordinator: progress on stderr (terminals only)");
  cmd->add_option("--heartbeat-timeout", o->heartbeat_timeout_s, "coordinator: a node silent this long aborts the run (s)")
      ->capture_default_str();
  cmd->add_option("--ready-timeout", o->ready_timeout_s, "coordinator: all roles ready within this (s)")
      ->capture_default_str();
  cmd->add_option("--coordinator-timeout", o->coordinator_timeout_s,
                  "nodes: give up when the coordinator is silent this long (s)")
      ->capture_default_str();
  cmd->callback([o, &action] { action = [o] { return runNode(*o); }; });
}

}  // namespace rovercosim::cli
