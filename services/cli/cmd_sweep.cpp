// `rovercosim sweep`: one scenario run for each value of a dotted scenario key, in parallel
// worker processes (this executable re-executed as `run --mode monolithic`), with progress on
// stderr and one combined CSV row per value.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "rovercosim/services/json_schema.hpp"
#include "rovercosim/services/reproduce.hpp"
#include "rovercosim/services/run_setup.hpp"

namespace rovercosim::cli {
namespace {
namespace fs = std::filesystem;

struct SweepOptions {
  std::string scenario;
  std::string param;
  std::string values;
  int jobs = 2;
  std::string out = "sweep";
  bool csv = false;
};

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

int runSweep(const SweepOptions& o) {
  if (o.jobs < 1 || o.jobs > 64) throw UsageError("--jobs " + std::to_string(o.jobs) + ": must be in [1, 64]");
  if (!fs::is_regular_file(o.scenario)) throw UsageError("SCENARIO: no such file: " + o.scenario);
  std::vector<double> values;
  try {
    values = services::parseSweepValues(o.values, "--values");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::string text = services::readTextFile(o.scenario);
  nlohmann::json base = nlohmann::json::parse(text, nullptr, false);
  if (base.is_discarded() || !base.is_object()) {
    services::setupFromScenarioFile(o.scenario);  // reports the parse error
    throw UsageError("SCENARIO: not a JSON object");
  }
  const fs::path base_dir = fs::absolute(fs::path(o.scenario)).parent_path();
  // The variants live in the output folder: keep a relative soil file pointing at the original.
  if (base.contains("soil") && base["soil"].is_object() && base["soil"].contains("file") &&
      base["soil"]["file"].is_string() && fs::path(base["soil"]["file"].get<std::string>()).is_relative()) {
    base["soil"]["file"] = (base_dir / base["soil"]["file"].get<std::string>()).string();
  }
  const std::string name = base.value("name", fs::path(o.scenario).stem().string());

  // Build and validate every variant before starting anything: a bad key is exit 2, nothing runs.
  fs::create_directories(o.out);
  std::vector<services::WorkerJob> jobs;
  std::vector<fs::path> dirs;
  const std::string self = services::selfExecutable();
  for (std::size_t i = 0; i < values.size(); ++i) {
    nlohmann::json j = base;
    try {
      services::setDottedKey(j, o.param, values[i]);
      j["name"] = name + "-" + std::to_string(i);
      services::setupFromScenarioJson(j.dump(), "scenario", base_dir.string());
    } catch (const std::invalid_argument& e) {
      throw UsageError("--param " + o.param + " = " + number(values[i]) + ": " + e.what());
    }
    const fs::path dir = fs::path(o.out) / ("run-" + std::to_string(i));
    fs::create_directories(dir);
    std::ofstream(dir / "scenario.json") << j.dump(2) << '\n';
    services::WorkerJob job;
    job.argv = {self, "run", (dir / "scenario.json").string(), "--mode", "monolithic", "--out", dir.string()};
    if (!o.csv) job.argv.push_back("--no-csv");
    job.log_path = (dir / "log.txt").string();
    job.label = o.param + " = " + number(values[i]);
    jobs.push_back(job);
    dirs.push_back(dir);
  }
  std::cerr << "sweep " << name << ": " << o.param << " over " << values.size() << " values, " << o.jobs
            << " worker processes, output " << o.out << '\n';
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> codes =
      services::runWorkers(jobs, o.jobs, [&](std::size_t i, int code, std::size_t done, std::size_t all) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cerr << "sweep: [" << done << "/" << all << "] " << jobs[i].label
                  << (code == 0 ? " done" : " FAILED, exit " + std::to_string(code) + ", see " + jobs[i].log_path)
                  << " (" << static_cast<int>(s) << " s)\n";
      });

  // Combined CSV: the key's value, the status and the summary numbers. Wheel order FL FR ML MR RL RR.
  const fs::path csv_path = fs::path(o.out) / "sweep.csv";
  std::ofstream csv(csv_path);
  csv << o.param << ",status,nfd_N,nfd_sample_N,mean_slip,rover_slip,body_speed_m_s,drawbar_pull_N,winch_tension_N";
  for (const char* w : {"FL", "FR", "ML", "MR", "RL", "RR"}) csv << ",normal_" << w << "_N";
  csv << ",wall_time_s,dir\n";
  int failed = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    nlohmann::json s;
    std::ifstream in(dirs[i] / "summary.json");
    if (in) s = nlohmann::json::parse(in, nullptr, false);
    const bool ok = codes[i] == 0 && s.is_object();
    failed += ok ? 0 : 1;
    const auto field = [&](const char* key) { return ok && s.contains(key) && s[key].is_number() ? number(s[key].get<double>()) : std::string(); };
    csv << number(values[i]) << ',' << (ok ? s.value("status", "completed") : std::string("failed"));
    for (const char* k : {"nfd_N", "nfd_sample_N", "mean_slip", "rover_slip", "body_speed_m_s", "drawbar_pull_N", "winch_tension_N"}) {
      csv << ',' << field(k);
    }
    for (int w = 0; w < 6; ++w) {
      csv << ',';
      if (ok && s.contains("wheel_normal_forces_N") && s["wheel_normal_forces_N"].size() == 6) {
        csv << number(s["wheel_normal_forces_N"][w].get<double>());
      }
    }
    csv << ',' << field("wall_time_s") << ',' << dirs[i].string() << '\n';
  }
  csv.close();
  std::cerr << "sweep: wrote " << csv_path.string() << (failed ? " (" + std::to_string(failed) + " runs failed)" : "") << '\n';
  return failed ? kExitFailure : kExitOk;
}

}  // namespace

void registerSweep(CLI::App& app, Action& action) {
  auto o = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand("sweep", "Run a scenario for each value of one scenario key, in parallel processes; combined CSV");
  cmd->add_option("SCENARIO", o->scenario, "Scenario JSON file")->required();
  cmd->add_option("--param", o->param,
                  "Dotted scenario key to vary, e.g. slope_deg, rover.payload_position_m, controller.schedule.0.torque_Nm")
      ->required();
  cmd->add_option("--values", o->values, "Values: a,b,c or start:stop:step (stop included)")->required();
  cmd->add_option("--jobs", o->jobs, "Worker processes at a time")->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder: run-i/ per value and sweep.csv")->capture_default_str();
  cmd->add_flag("--csv", o->csv, "Also write each run's per-step CSV time series");
  cmd->callback([o, &action] { action = [o] { return runSweep(*o); }; });
}

}  // namespace rovercosim::cli
