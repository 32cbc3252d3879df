// `rovercosim run` and `rovercosim max-slope` (docs/product.md §5).
#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "rovercosim/distributed/launcher.hpp"
#include "rovercosim/runtime/recorders.hpp"
#include "rovercosim/runtime/run_report.hpp"
#include "rovercosim/runtime/runner.hpp"
#include "rovercosim/runtime/scenario_json.hpp"
#include "rovercosim/transport/dds_options.hpp"

namespace rovercosim::cli {
namespace {

/// `run`'s options: the launcher's (the monolithic run reads the ones it shares), and the mode.
struct RunCliOptions {
  std::string mode = "distributed";
  int controller_delay_ms = 0;
  distributed::LaunchOptions launch;
};

runtime::RunSetup loadSetup(const std::string& path) {
  if (path.empty()) return runtime::setupFromScenarioJson("{}", "scenario");
  if (!std::filesystem::is_regular_file(path)) throw UsageError("SCENARIO: no such file: " + path);
  return runtime::setupFromScenarioFile(path);
}

int runDistributed(const RunCliOptions& o, const runtime::RunSetup& setup) {
  distributed::LaunchOptions l = o.launch;
  l.controller_delay = std::chrono::milliseconds(o.controller_delay_ms);
  l.external_controller = setup.external_controller;
  l.external_terrain = setup.external_terrain;
  const int code = distributed::launchDistributed(l);
  const auto report = runtime::readJsonObject((std::filesystem::path(l.out_dir) / runtime::kSummaryFileName).string());
  if (report) {
    const nlohmann::json& s = *report;
    std::cerr << "run " << s.value("scenario", std::string("?")) << " (distributed, " << s.value("dds", l.dds)
              << "): " << s.value("status", std::string("?")) << ", " << s.value("steps", 0) << " steps in "
              << s.value("wall_time_s", 0.0) << " s (" << s.value("steps_per_s", 0.0) << " steps/s)";
    if (s.contains("nfd_N")) std::cerr << "; eta = " << s["nfd_N"] << " N, mean slip = " << s.value("mean_slip", 0.0);
    std::cerr << "; wrote " << l.out_dir << "/summary.json\n";
    if (s.value("status", std::string()) != "completed") {
      std::cerr << "aborted: " << s.value("failed_node", std::string("?")) << ": " << s.value("reason", std::string("?")) << '\n';
    }
  }
  return code;
}

int runScenario(const RunCliOptions& o) {
  runtime::RunSetup setup = loadSetup(o.launch.scenario_path);  // bad scenario: exit 2, nothing started
  setup.run_id = runtime::makeRunId();
  transport::validateDomainId(o.launch.domain_id, "--domain");
  if (o.controller_delay_ms < 0) throw UsageError("--controller-delay-ms must be >= 0");
  if (o.mode == "distributed") return runDistributed(o, setup);
  if (setup.external_terrain) {
    throw UsageError("terrain.mode = \"external\": another process plays the terrain, which needs --mode distributed");
  }
  std::filesystem::create_directories(o.launch.out_dir);
  runtime::RecorderOptions recording;
  recording.csv = o.launch.csv;
  runtime::RunOptions options;
  options.sinks = runtime::makeRecorders(setup, o.launch.out_dir, recording);
  options.progress = runtime::terminalProgress("run " + setup.scenario_name);
  options.realtime = o.launch.realtime;
  const runtime::RunOutcome outcome = runtime::runMonolithic(setup, std::move(options));
  const nlohmann::json summary = runtime::runReport(setup, outcome);
  runtime::writeJsonAtomic((std::filesystem::path(o.launch.out_dir) / runtime::kSummaryFileName).string(), summary);
  runtime::writeRunOutputs(setup, o.launch.out_dir, recording);
  std::cerr << "run " << setup.scenario_name << ": " << summary["status"].get<std::string>() << ", "
            << outcome.steps << " steps in " << outcome.wall_time_s << " s; eta = " << outcome.summary.nfd_N
            << " N, mean slip = " << outcome.summary.mean_slip << "; wrote " << o.launch.out_dir << "/summary.json\n";
  if (!outcome.completed) {
    std::cerr << "aborted: " << outcome.failed_node << ": " << outcome.reason << '\n';
    return kExitFailure;
  }
  return kExitOk;
}

struct MaxSlopeOptions {
  std::string scenario;
  double threshold = 0.9;
  double low_deg = 0.0;
  double high_deg = 30.0;
  double tolerance_deg = 0.1;
  bool json = false;
};

int runMaxSlope(const MaxSlopeOptions& o) {
  if (!(o.threshold > 0.0 && o.threshold <= 1.0)) throw UsageError("--threshold must be in (0, 1]");
  if (!(o.low_deg >= 0.0 && o.high_deg > o.low_deg && o.high_deg < 90.0)) {
    throw UsageError("--range: need 0 <= LOW < HIGH < 90 (deg)");
  }
  if (!(o.tolerance_deg > 0.0)) throw UsageError("--tolerance must be > 0 deg");
  if (!std::filesystem::is_regular_file(o.scenario)) throw UsageError("SCENARIO: no such file: " + o.scenario);
  const std::string text = runtime::readTextFile(o.scenario);
  const std::string base = std::filesystem::path(o.scenario).parent_path().string();
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    runtime::setupFromScenarioFile(o.scenario);  // reports the error with the key
    throw UsageError("SCENARIO: not a JSON object");
  }
  nlohmann::json trials = nlohmann::json::array();
  const auto slipAt = [&](double slope_deg) {
    j["slope_deg"] = slope_deg;
    runtime::RunSetup setup = runtime::setupFromScenarioJson(j.dump(), "scenario", base.empty() ? "." : base);
    setup.run_id = runtime::makeRunId();
    const runtime::RunOutcome out = runtime::runMonolithic(setup, {});
    if (!out.completed) throw std::runtime_error("run at " + std::to_string(slope_deg) + " deg aborted: " + out.reason);
    const double slip = out.summary.mean_slip;
    trials.push_back({{"slope_deg", slope_deg}, {"mean_slip", slip}, {"nfd_N", out.summary.nfd_N}});
    std::cerr << "max-slope: " << slope_deg << " deg -> steady slip " << slip << '\n';
    return slip;
  };
  double lo = o.low_deg, hi = o.high_deg;
  if (slipAt(lo) > o.threshold) throw std::runtime_error("the rover cannot climb even the lowest slope of the range");
  if (slipAt(hi) <= o.threshold) {
    lo = hi;
  } else {
    while (hi - lo > o.tolerance_deg) {
      const double mid = 0.5 * (lo + hi);
      (slipAt(mid) <= o.threshold ? lo : hi) = mid;
    }
  }
  nlohmann::json result{{"max_slope_deg", lo}, {"threshold_slip", o.threshold},
                        {"resolution_deg", o.tolerance_deg}, {"trials", trials}};
  if (o.json) {
    std::cout << result.dump(1) << '\n';
  } else {
    std::cout << "maximum climbable slope: " << lo << " deg (steady slip <= " << o.threshold << ", +/- "
              << o.tolerance_deg << " deg)\n";
  }
  return kExitOk;
}

}  // namespace

void registerRun(CLI::App& app, Action& action) {
  auto o = std::make_shared<RunCliOptions>();
  auto* cmd = app.add_subcommand("run", "Run a scenario: writes DIR/summary.json and DIR/timeseries.csv");
  distributed::LaunchOptions& l = o->launch;
  cmd->add_option("SCENARIO", l.scenario_path, "Scenario JSON file (see scenarios/); default: built-in defaults");
  cmd->add_option("--mode", o->mode,
                  "distributed: one process per component over DDS; monolithic: all in one process")
      ->check(CLI::IsMember({"monolithic", "distributed"}))
      ->capture_default_str();
  cmd->add_option("--dds", l.dds, "DDS vendor for distributed runs: fastdds, cyclonedds or mixed")
      ->check(CLI::IsMember({"fastdds", "cyclonedds", "mixed"}))
      ->capture_default_str();
  cmd->add_option("--out", l.out_dir, "Output directory")->capture_default_str();
  cmd->add_flag("--realtime", l.realtime, "Pace steps to the wall clock (hardware in the loop)");
  cmd->add_flag("--csv,!--no-csv", l.csv, "Write the per-step CSV time series (default on)");
  cmd->add_option("--domain", l.domain_id, "Distributed: DDS domain id (0: pick a free one in [1, 40]; ids above 101 put DDS ports in the kernel's ephemeral range)")
      ->capture_default_str();
  cmd->add_option("--controller-delay-ms", o->controller_delay_ms,
                  "Distributed: make the controller answer this late (tests a slow controller)")
      ->capture_default_str();
  cmd->add_option("--heartbeat-timeout", l.heartbeat_timeout_s,
                  "Distributed: a node silent this long aborts the run (s)")
      ->capture_default_str();
  cmd->callback([o, &action] { action = [o] { return runScenario(*o); }; });
}

void registerMaxSlope(CLI::App& app, Action& action) {
  auto o = std::make_shared<MaxSlopeOptions>();
  auto* cmd = app.add_subcommand("max-slope", "Largest slope the rover climbs with steady slip <= threshold (bisection)");
  cmd->add_option("SCENARIO", o->scenario, "Scenario JSON file; its slope_deg is varied")->required();
  cmd->add_option("--threshold", o->threshold, "Largest acceptable steady slip, in (0, 1]")->capture_default_str();
  cmd->add_option("--low", o->low_deg, "Lower end of the search range (deg)")->capture_default_str();
  cmd->add_option("--high", o->high_deg, "Upper end of the search range (deg)")->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance_deg, "Bisection resolution (deg)")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the result and every trial as JSON");
  cmd->callback([o, &action] { action = [o] { return runMaxSlope(*o); }; });
}

}  // namespace rovercosim::cli
