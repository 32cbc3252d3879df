// `rovercosim run` and `rovercosim max-slope` (docs/product.md §5).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "rovercosim/distributed/launcher.hpp"
#include "rovercosim/distributed/node_process.hpp"
#include "rovercosim/runtime/files.hpp"
#include "rovercosim/runtime/progress.hpp"
#include "rovercosim/runtime/recorders.hpp"
#include "rovercosim/runtime/run_report.hpp"
#include "rovercosim/runtime/runner.hpp"
#include "rovercosim/runtime/scenario_edit.hpp"
#include "rovercosim/runtime/scenario_json.hpp"
#include "rovercosim/transport/dds_options.hpp"

namespace rovercosim::cli {
namespace {

/// `run`'s options: the launcher's (the monolithic run reads the ones it shares), and the mode.
struct RunCliOptions {
  std::string mode = "distributed";
  int controller_delay_ms = 0;
  std::vector<std::string> sets;  ///< --set KEY=VALUE, in order
  distributed::LaunchOptions launch;
  bool out_given = false;
};

/// Creates `dir` if needed and checks that files can be written into it; UsageError naming
/// `option` otherwise (exit 2, before anything runs).
void ensureWritableDir(const std::string& dir, const std::string& option) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError(option + " " + dir + ": cannot create the folder: " + ec.message());
  const std::filesystem::path probe = std::filesystem::path(dir) / ".rovercosim-write-test";
  if (!std::ofstream(probe)) throw UsageError(option + " " + dir + ": cannot write into the folder");
  std::filesystem::remove(probe, ec);
}

/// --set's VALUE: JSON when it parses as JSON (numbers, true, false, "text", objects), else text.
nlohmann::json setValue(const std::string& text) {
  nlohmann::json v = nlohmann::json::parse(text, nullptr, false);
  return v.is_discarded() ? nlohmann::json(text) : v;
}

/// The scenario with the --set keys applied, saved as OUT/scenario.input.json: the file the run
/// (and, distributed, the coordinator) reads. Keys and errors as `sweep --param`.
std::string applySets(const RunCliOptions& o) {
  nlohmann::json j = o.launch.scenario_path.empty() ? nlohmann::json{{"name", "defaults"}}
                                                    : runtime::loadScenarioForEditing(o.launch.scenario_path);
  for (const std::string& item : o.sets) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set " + item + ": expected KEY=VALUE, e.g. --set dt_s=0.002");
    const std::string key = item.substr(0, eq);
    try {
      runtime::setDottedKey(j, key, setValue(item.substr(eq + 1)), "--set");
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  try {  // once all are set (one may need another), the run's own check, naming the key
    runtime::setupFromScenarioJson(j.dump(), "scenario");
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--set: ") + e.what());
  }
  const std::filesystem::path file = std::filesystem::path(o.launch.out_dir) / "scenario.input.json";
  runtime::writeJsonAtomic(file.string(), j);
  return file.string();
}

runtime::RunSetup loadSetup(const std::string& path) {
  if (path.empty()) return runtime::setupFromScenarioJson(R"({"name": "defaults"})", "scenario");
  if (!std::filesystem::is_regular_file(path)) throw UsageError("SCENARIO: no such file: " + path);
  return runtime::setupFromScenarioFile(path);
}

/// One window's results, rounded to what they mean: eta and pulls to 0.1 N, slip to 0.1 %.
std::string windowLine(const nlohmann::json& w) {
  const nlohmann::json& ss = w.at("steady_state");
  const std::string span = runtime::formatFixed(ss.value("start_s", 0.0), 2) + "-" + runtime::formatFixed(ss.value("end_s", 0.0), 2) + " s: ";
  if (!w.contains("nfd_N")) return span + "not reached (no step recorded in the window)";
  return span + "eta " + runtime::formatFixed(w.value("nfd_N", 0.0), 1) + " N, mean slip " + runtime::formatFixed(100.0 * w.value("mean_slip", 0.0), 1) +
         " %, drawbar pull " + runtime::formatFixed(w.value("drawbar_pull_N", 0.0), 1) + " N";
}

/// What a finished run says on stderr: status, steps, speed, the steady-state results, where.
void reportRun(const nlohmann::json& s, const std::string& how, const std::string& out_dir) {
  const std::string status = s.value("status", std::string("?"));
  std::cerr << "run " << s.value("scenario", std::string("?")) << " (" << how << "): " << status;
  if (s.value("steps", 0) > 0) {
    std::cerr << ", " << s.value("steps", 0) << " steps in " << runtime::formatFixed(s.value("wall_time_s", 0.0), 2) << " s ("
              << runtime::formatFixed(s.value("steps_per_s", 0.0), 0) << " steps/s)";
  }
  std::cerr << "; wrote " << out_dir << "/summary.json\n";
  if (s.contains("steady_state")) std::cerr << "  steady state " << windowLine(s) << '\n';
  for (const auto& w : s.value("windows", nlohmann::json::array())) {
    std::cerr << "  window " << w.value("name", std::string("?")) << ", " << windowLine(w) << '\n';
  }
  if (status != "completed") {
    const std::string node = s.value("failed_node", std::string());
    std::cerr << status << ": " << (node.empty() ? "" : node + ": ") << s.value("reason", std::string("no reason given"))
              << '\n';
  }
}

int runDistributed(const RunCliOptions& o, const runtime::RunSetup& setup) {
  distributed::LaunchOptions l = o.launch;
  l.controller_delay = std::chrono::milliseconds(o.controller_delay_ms);
  l.external_controller = setup.external_controller;
  l.external_terrain = setup.external_terrain;
  const int code = distributed::launchDistributed(l);
  const auto report = runtime::readJsonObject((std::filesystem::path(l.out_dir) / runtime::kSummaryFileName).string());
  if (report) reportRun(*report, "distributed, " + report->value("dds", l.dds), l.out_dir);
  return code;
}

int runScenario(RunCliOptions o) {
  runtime::RunSetup setup = loadSetup(o.launch.scenario_path);  // bad scenario: exit 2, nothing started
  if (!o.out_given) o.launch.out_dir = (std::filesystem::path("out") / setup.scenario_name).string();
  ensureWritableDir(o.launch.out_dir, "--out");
  if (!o.sets.empty()) {
    o.launch.scenario_path = applySets(o);
    setup = loadSetup(o.launch.scenario_path);
  }
  setup.run_id = runtime::makeRunId();
  transport::validateDomainId(o.launch.domain_id, "--domain");
  if (o.controller_delay_ms < 0) throw UsageError("--controller-delay-ms must be >= 0");
  if (!o.launch.live.empty()) {
    try {  // both modes: a bad address is exit 2 before anything starts, not a logger that fails
      live::parseLiveAddress(o.launch.live, "--live");
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  if (o.mode == "distributed") return runDistributed(o, setup);
  if (setup.external_terrain) {
    throw UsageError("terrain.mode = \"external\": another process plays the terrain, which needs --mode distributed");
  }
  runtime::RecorderOptions recording;
  recording.csv = o.launch.csv;
  runtime::RunOptions options;
  options.sinks = runtime::makeRecorders(setup, o.launch.out_dir, recording);
  if (!o.launch.live.empty()) {
    options.sinks.push_back(distributed::startLiveView(o.launch.live, o.launch.live_rate_hz, setup, "memory", "monolithic"));
  }
  options.sinks.push_back(std::make_unique<runtime::ProgressSink>("run " + setup.scenario_name, setup.total_steps,
                                                                  setup.summary.dt_s, setup.summary.wheel_radius_m));
  options.realtime = o.launch.realtime;
  distributed::installStopHandlers();  // Ctrl-C: the run ends as interrupted, its outputs written
  options.stop = &distributed::stopRequested();
  const runtime::RunOutcome outcome = runtime::runMonolithic(setup, std::move(options));
  const nlohmann::json summary = runtime::runReport(setup, outcome);
  runtime::writeJsonAtomic((std::filesystem::path(o.launch.out_dir) / runtime::kSummaryFileName).string(), summary);
  runtime::writeRunOutputs(setup, o.launch.out_dir, recording);
  reportRun(summary, "monolithic", o.launch.out_dir);
  return outcome.completed ? kExitOk : outcome.interrupted ? kExitInterrupted : kExitFailure;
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
  cmd->add_option("--out", l.out_dir, "Output directory (default: out/<scenario name>)")
      ->each([o](const std::string&) { o->out_given = true; });
  cmd->add_option("--set", o->sets,
                  "KEY=VALUE: set one scenario key for this run (repeatable; dotted keys as sweep --param, e.g. "
                  "dt_s=0.002, controller.schedule.1.torque_Nm=30, controller.mode=passive)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--realtime", l.realtime, "Pace steps to the wall clock (hardware in the loop)");
  cmd->add_flag("--csv,!--no-csv", l.csv, "Write the per-step CSV time series (default on)");
  cmd->add_option("--live", l.live,
                  "Foxglove live view: a WebSocket server (foxglove.websocket.v1) at HOST:PORT or PORT, default "
                  "127.0.0.1:8765; port 0: any free one, said on stderr. Open it in Foxglove or Lichtblick "
                  "(docs/telemetry.md)")
      ->expected(0, 1)
      ->default_str("127.0.0.1:8765");
  cmd->add_option("--live-rate", l.live_rate_hz, "Live view: frames per second at most (wall clock)")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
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
