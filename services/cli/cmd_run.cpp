// `rovercosim run` and `rovercosim max-slope` (SPEC.md §5).
#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "rovercosim/services/distributed.hpp"
#include "rovercosim/services/json_schema.hpp"
#include "rovercosim/services/recorders.hpp"
#include "rovercosim/services/runner.hpp"

namespace rovercosim::cli {
namespace {

struct RunCliOptions {
  std::string scenario;
  std::string mode = "distributed";
  std::string dds = "fastdds";
  std::string out = "out";
  bool realtime = false;
  bool csv = true;
  int domain = 0;
  int controller_delay_ms = 0;
  double heartbeat_timeout_s = 1.0;
};

services::RunSetup loadSetup(const std::string& path) {
  if (path.empty()) return services::setupFromScenarioJson("{}", "scenario");
  if (!std::filesystem::is_regular_file(path)) throw UsageError("SCENARIO: no such file: " + path);
  return services::setupFromScenarioFile(path);
}

void writeJson(const std::filesystem::path& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  out << j.dump(2) << '\n';
}

int runDistributed(const RunCliOptions& o, bool external_controller) {
  services::LaunchOptions l;
  l.scenario_path = o.scenario;
  l.dds = o.dds;
  l.out_dir = o.out;
  l.realtime = o.realtime;
  l.csv = o.csv;
  l.domain_id = o.domain;
  l.controller_delay = std::chrono::milliseconds(o.controller_delay_ms);
  l.heartbeat_timeout_s = o.heartbeat_timeout_s;
  l.external_controller = external_controller;
  const int code = services::launchDistributed(l);
  std::ifstream in(std::filesystem::path(o.out) / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  if (s.is_object()) {
    std::cerr << "run " << s.value("scenario", std::string("?")) << " (distributed, " << s.value("dds", o.dds)
              << "): " << s.value("status", std::string("?")) << ", " << s.value("steps", 0) << " steps in "
              << s.value("wall_time_s", 0.0) << " s (" << s.value("steps_per_s", 0.0) << " steps/s)";
    if (s.contains("nfd_N")) std::cerr << "; eta = " << s["nfd_N"] << " N, mean slip = " << s.value("mean_slip", 0.0);
    std::cerr << "; wrote " << o.out << "/summary.json\n";
    if (s.value("status", std::string()) != "completed") {
      std::cerr << "aborted: " << s.value("failed_node", std::string("?")) << ": " << s.value("reason", std::string("?")) << '\n';
    }
  }
  return code;
}

int runScenario(const RunCliOptions& o) {
  services::RunSetup setup = loadSetup(o.scenario);  // bad scenario: exit 2, nothing started
  setup.run_id = services::makeRunId();
  if (o.domain < 0 || o.domain > 232) throw UsageError("--domain = " + std::to_string(o.domain) + ", allowed [0, 232]");
  if (o.controller_delay_ms < 0) throw UsageError("--controller-delay-ms must be >= 0");
  if (o.mode == "distributed") return runDistributed(o, setup.external_controller);
  std::filesystem::create_directories(o.out);
  services::RecorderOptions recording;
  recording.csv = o.csv;
  services::RunOptions options;
  options.sinks = services::makeRecorders(setup, o.out, recording);
  options.progress = services::terminalProgress("run " + setup.scenario_name);
  options.realtime = o.realtime;
  const services::RunOutcome outcome = services::runMonolithic(setup, std::move(options));
  const nlohmann::json summary = services::summaryJson(setup, outcome);
  writeJson(std::filesystem::path(o.out) / "summary.json", summary);
  services::writeRunOutputs(setup, o.out, recording);
  std::cerr << "run " << setup.scenario_name << ": " << summary["status"].get<std::string>() << ", "
            << outcome.steps << " steps in " << outcome.wall_time_s << " s; eta = " << outcome.summary.nfd_N
            << " N, mean slip = " << outcome.summary.mean_slip << "; wrote " << o.out << "/summary.json\n";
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
  const std::string text = services::readTextFile(o.scenario);
  const std::string base = std::filesystem::path(o.scenario).parent_path().string();
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    services::setupFromScenarioFile(o.scenario);  // reports the error with the key
    throw UsageError("SCENARIO: not a JSON object");
  }
  nlohmann::json trials = nlohmann::json::array();
  const auto slipAt = [&](double slope_deg) {
    j["slope_deg"] = slope_deg;
    services::RunSetup setup = services::setupFromScenarioJson(j.dump(), "scenario", base.empty() ? "." : base);
    setup.run_id = services::makeRunId();
    const services::RunOutcome out = services::runMonolithic(setup, {});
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
  cmd->add_option("SCENARIO", o->scenario, "Scenario JSON file (see scenarios/); default: built-in defaults");
  cmd->add_option("--mode", o->mode,
                  "distributed: one process per component over DDS; monolithic: all in one process")
      ->check(CLI::IsMember({"monolithic", "distributed"}))
      ->capture_default_str();
  cmd->add_option("--dds", o->dds, "DDS vendor for distributed runs: fastdds, cyclonedds or mixed")
      ->check(CLI::IsMember({"fastdds", "cyclonedds", "mixed"}))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--realtime", o->realtime, "Pace steps to the wall clock (hardware in the loop)");
  cmd->add_flag("--csv,!--no-csv", o->csv, "Write the per-step CSV time series (default on)");
  cmd->add_option("--domain", o->domain, "Distributed: DDS domain id (0: pick a free one in [1, 40]; ids above 101 put DDS ports in the kernel's ephemeral range)")
      ->capture_default_str();
  cmd->add_option("--controller-delay-ms", o->controller_delay_ms,
                  "Distributed: make the controller answer this late (tests a slow controller)")
      ->capture_default_str();
  cmd->add_option("--heartbeat-timeout", o->heartbeat_timeout_s,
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
