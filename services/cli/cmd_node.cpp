// `rovercosim node`: one process of a distributed run (multi-host entry point; the launcher
// starts the same command for every role).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "rovercosim/distributed/coordinator.hpp"
#include "rovercosim/distributed/node_process.hpp"
#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/transport/dds_options.hpp"
#include "rovercosim/transport/domain_id.hpp"

namespace rovercosim::cli {
namespace {

/// `node`'s options: the node process's, the coordinator's own, and what both share.
struct NodeCliOptions {
  std::string role;
  std::string scenario;
  int delay_ms = 0;
  distributed::NodeProcessOptions node = [] {
    distributed::NodeProcessOptions n;
    n.domain_id = -1;
    return n;
  }();
  distributed::CoordinatorOptions coordinator;
};

runtime::RunSetup coordinatorSetup(const std::string& scenario) {
  if (scenario.empty()) return runtime::setupFromScenarioJson("{}", "scenario");
  if (!std::filesystem::is_regular_file(scenario)) throw UsageError("--scenario: no such file: " + scenario);
  return runtime::setupFromScenarioFile(scenario);
}

int runCoordinator(const NodeCliOptions& o) {
  runtime::RunSetup setup = coordinatorSetup(o.scenario);
  setup.run_id = runtime::makeRunId();
  // Once per run: the coordinator is the one node every run has.
  const int domain = o.node.domain_id;
  if (const std::string w = transport::ephemeralPortWarning(domain); !w.empty()) std::cerr << "warning: " << w << '\n';
  distributed::installStopHandlers();
  distributed::CoordinatorOptions c = o.coordinator;
  c.vendor = o.node.vendor;
  c.domain_id = domain;
  c.out_dir = o.node.out_dir;
  const runtime::RunOutcome out = distributed::runCoordinator(setup, c);
  std::cerr << "coordinator: run " << setup.run_id << " "
            << (out.completed ? "completed" : out.interrupted ? "interrupted" : "aborted") << ", " << out.steps
            << " steps in " << std::fixed << std::setprecision(2) << out.wall_time_s << " s";
  if (!out.completed) std::cerr << "; " << (out.failed_node.empty() ? "" : out.failed_node + ": ") << out.reason;
  if (out.rejected_samples > 0) std::cerr << "; " << out.rejected_samples << " samples rejected";
  std::cerr << '\n';
  return out.completed ? kExitOk : kExitFailure;
}

int runNode(const NodeCliOptions& o) {
  const messages::Role role = messages::roleFromName(o.role, "--role");
  transport::validateDomainId(o.node.domain_id, "--domain");
  if (o.delay_ms < 0) throw UsageError("--delay-ms must be >= 0");
  if (role == messages::Role::kCoordinator) return runCoordinator(o);
  distributed::NodeProcessOptions n = o.node;
  n.role = role;
  n.answer_delay = std::chrono::milliseconds(o.delay_ms);
  return distributed::runNodeProcess(n);
}

}  // namespace

void registerNode(CLI::App& app, Action& action) {
  auto o = std::make_shared<NodeCliOptions>();
  auto* cmd = app.add_subcommand("node", "One process of a distributed run (start one per role, any order, any host)");
  cmd->add_option("--role", o->role, "plant, terrain, controller, logger or coordinator")
      ->required()
      ->check(CLI::IsMember({"plant", "terrain", "controller", "logger", "coordinator"}));
  distributed::NodeProcessOptions& n = o->node;
  distributed::CoordinatorOptions& c = o->coordinator;
  cmd->add_option("--domain", n.domain_id, "DDS domain id of the run, [0, 232]; the same for every node")->required();
  cmd->add_option("--dds", n.vendor, "DDS vendor of this process")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}))
      ->capture_default_str();
  cmd->add_option("--out", n.out_dir, "logger: output directory; coordinator: where result.json goes")->capture_default_str();
  cmd->add_option("--scenario", o->scenario, "coordinator: scenario JSON file (default: built-in defaults)");
  cmd->add_flag("--csv,!--no-csv", n.csv, "logger: write the per-step CSV time series (default on)");
  cmd->add_flag("--realtime", n.realtime, "plant: pace steps to the wall clock, hold late commands");
  cmd->add_flag("--quiet", n.quiet, "nodes: on stderr only waiting notes (every 5 s) and abnormal ends");
  cmd->add_option("--delay-ms", o->delay_ms, "controller: answer each step this late (tests a slow controller)")
      ->capture_default_str();
  cmd->add_option("--live", n.live,
                  "logger: Foxglove live view, a WebSocket server at HOST:PORT or PORT (e.g. 127.0.0.1:8765; port 0: any "
                  "free one, said on stderr)");
  cmd->add_option("--live-rate", n.live_rate_hz, "logger: live frames per second at most")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  cmd->add_flag("--progress", n.progress,
                "logger: the run's status line on stderr, redrawn in place (terminals only; steps, time, ETA, eta, slip)");
  cmd->add_option("--heartbeat-timeout", c.heartbeat_timeout_s, "coordinator: a node silent this long aborts the run (s)")
      ->capture_default_str();
  cmd->add_option("--ready-timeout", c.ready_timeout_s, "coordinator: all roles ready within this (s)")
      ->capture_default_str();
  cmd->add_option("--coordinator-timeout", n.coordinator_timeout_s,
                  "nodes: give up when the coordinator is silent this long (s)")
      ->capture_default_str();
  cmd->add_option("--rejoin-after", n.rejoin_after_s,
                  "nodes: no run configuration this long after joining, or endpoints not matched this long after "
                  "the configuration (s): join again with a new participant, at most 3 times (under DDS Security "
                  "also after 10 s waiting for one discovered participant's authentication)")
      ->check(CLI::Range(0.5, 3600.0))
      ->capture_default_str();
  cmd->callback([o, &action] { action = [o] { return runNode(*o); }; });
}

}  // namespace rovercosim::cli
