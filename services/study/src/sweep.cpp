// `rovercosim sweep` and the pieces reproduce and the commands share with it: sweep values.
#include "rovercosim/study/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "rovercosim/messages/rover.hpp"
#include "rovercosim/runtime/files.hpp"
#include "rovercosim/runtime/process.hpp"
#include "rovercosim/runtime/progress.hpp"
#include "rovercosim/runtime/run_report.hpp"
#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/runtime/scenario_edit.hpp"
#include "rovercosim/runtime/scenario_json.hpp"

namespace rovercosim::study {
namespace fs = std::filesystem;
namespace {

double parseNumber(const std::string& token, const std::string& field, const std::string& whole,
                   const std::string& expected) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (token.empty() || used != token.size() || !std::isfinite(v)) {
    throw std::invalid_argument(field + " '" + whole + "': '" + token + "' is not a finite number (expected " +
                                expected + ")");
  }
  return v;
}

constexpr const char* kSweepForms = "a,b,c or start:stop:step";

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

std::vector<double> parseNumberList(const std::string& text, const std::string& field, const std::string& expected) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(parseNumber(item, field, text, expected));
  if (!text.empty() && text.back() == ',') parseNumber("", field, text, expected);
  return out;
}

std::vector<double> parseSweepValues(const std::string& text, const std::string& field) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<double> parts;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ':');) parts.push_back(parseNumber(item, field, text, kSweepForms));
    if (parts.size() != 3) throw std::invalid_argument(field + " '" + text + "': expected start:stop:step");
    const double start = parts[0], stop = parts[1], step = parts[2];
    if (!(step > 0.0)) throw std::invalid_argument(field + " '" + text + "': step must be > 0");
    if (!(stop >= start)) throw std::invalid_argument(field + " '" + text + "': stop must be >= start");
    if ((stop - start) / step > 10000) throw std::invalid_argument(field + " '" + text + "': more than 10000 values");
    for (int i = 0;; ++i) {
      const double v = start + i * step;
      if (v > stop + 1e-9 * step) break;
      out.push_back(v);
    }
  } else {
    out = parseNumberList(text, field, kSweepForms);
  }
  if (out.empty()) throw std::invalid_argument(field + ": give at least one value");
  return out;
}

namespace {

/// One worker job per value, every variant validated before anything runs.
std::vector<runtime::WorkerJob> buildJobs(const SweepOptions& o, const std::vector<double>& values,
                                          const nlohmann::json& base, const fs::path& base_dir,
                                          const std::string& name, std::vector<fs::path>& dirs) {
  std::vector<nlohmann::json> variants;
  for (std::size_t i = 0; i < values.size(); ++i) {
    nlohmann::json j = base;
    try {
      runtime::setDottedKey(j, o.param, values[i]);
      j["name"] = name + "-" + std::to_string(i);
      runtime::setupFromScenarioJson(j.dump(), "scenario", base_dir.string());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--param " + o.param + " = " + number(values[i]) + ": " + e.what());
    }
    variants.push_back(std::move(j));
  }
  // Only now, with every variant valid, does anything go to disk: a bad value leaves no folders.
  std::vector<runtime::WorkerJob> jobs;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const nlohmann::json& j = variants[i];
    const fs::path dir = fs::path(o.out) / ("run-" + std::to_string(i));
    dirs.push_back(dir);
    runtime::WorkerJob job;
    job.argv = {o.executable, "run", (dir / "scenario.json").string(), "--mode", "monolithic", "--out", dir.string()};
    if (!o.csv) job.argv.push_back("--no-csv");
    job.log_path = (dir / "log.txt").string();
    job.label = o.param + " = " + number(values[i]);
    jobs.push_back(job);
    fs::create_directories(dir);
    std::ofstream(dir / "scenario.json") << j.dump(2) << '\n';
  }
  return jobs;
}

/// Combined CSV: the key's value, the status and the summary numbers. Returns the failed runs.
int writeSweepCsv(const SweepOptions& o, const runtime::RunSetup& setup, const std::vector<double>& values,
                  const std::vector<fs::path>& dirs, const std::vector<int>& codes) {
  const fs::path csv_path = fs::path(o.out) / "sweep.csv";
  std::ofstream csv(csv_path);
  const char* const keys[] = {"nfd_N", "nfd_sample_N", "mean_slip", "rover_slip", "body_speed_m_s", "drawbar_pull_N",
                              "winch_tension_N"};
  csv << o.param << ",status";
  for (const char* k : keys) csv << ',' << k;
  for (auto w : kWheelNames) csv << ",normal_" << w << "_N";
  // The further steady windows of the scenario (e.g. one per torque level), a column group each.
  const char* const window_keys[] = {"nfd_N", "mean_slip", "drawbar_pull_N"};
  std::vector<std::string> windows;
  for (const auto& w : setup.summary.windows) {
    windows.push_back(w.name);
    for (const char* k : window_keys) csv << ',' << w.name << '.' << k;
  }
  csv << ",wall_time_s,dir\n";
  int failed = 0;
  std::set<std::string> main_results;  // the main window's numbers of each completed run
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto s = runtime::readJsonObject((dirs[i] / runtime::kSummaryFileName).string());
    const bool ok = codes[i] == 0 && s.has_value();
    failed += ok ? 0 : 1;
    const auto field = [&](const nlohmann::json* obj, const char* key) {
      return ok && obj && obj->contains(key) && (*obj)[key].is_number() ? number((*obj)[key].get<double>())
                                                                       : std::string();
    };
    const nlohmann::json* top = ok ? &*s : nullptr;
    csv << number(values[i]) << ',' << (ok ? s->value("status", "completed") : std::string("failed"));
    for (const char* k : keys) csv << ',' << field(top, k);
    if (ok) {  // to what the numbers mean: 0.1 N, 0.1 % slip
      char key[96];
      std::snprintf(key, sizeof key, "%.1f %.3f %.1f", s->value("nfd_N", 0.0), s->value("mean_slip", 0.0),
                    s->value("drawbar_pull_N", 0.0));
      main_results.insert(key);
    }
    const bool forces = ok && s->contains("wheel_normal_forces_N") && (*s)["wheel_normal_forces_N"].size() == kWheelCount;
    for (int w = 0; w < kWheelCount; ++w) {
      csv << ',' << (forces ? number((*s)["wheel_normal_forces_N"][w].get<double>()) : std::string());
    }
    for (std::size_t w = 0; w < windows.size(); ++w) {
      const bool has = ok && s->contains("windows") && (*s)["windows"].is_array() && (*s)["windows"].size() > w;
      for (const char* k : window_keys) csv << ',' << field(has ? &(*s)["windows"][w] : nullptr, k);
    }
    csv << ',' << field(top, "wall_time_s") << ',' << dirs[i].string() << '\n';
  }
  if (values.size() > 1 && main_results.size() == 1 && failed == 0) {
    std::cerr << "sweep: note: every value gives the same main-window results (nfd_N, mean_slip, drawbar_pull_N): "
                 "does " << o.param << " act before the steady window of " << setup.summary.steady_start_s << "-"
              << setup.summary.steady_end_s << " s? (further windows: the name.* columns)\n";
  }
  std::cerr << "sweep: wrote " << csv_path.string() << (failed ? " (" + std::to_string(failed) + " runs failed)" : "") << '\n';
  return failed;
}

}  // namespace

int runSweep(const SweepOptions& o) {
  if (o.jobs < 1 || o.jobs > 64) throw std::invalid_argument("--jobs " + std::to_string(o.jobs) + ": must be in [1, 64]");
  if (!fs::is_regular_file(o.scenario)) throw std::invalid_argument("SCENARIO: no such file: " + o.scenario);
  const std::vector<double> values = parseSweepValues(o.values, "--values");
  const fs::path base_dir = fs::absolute(fs::path(o.scenario)).parent_path();
  const nlohmann::json base = runtime::loadScenarioForEditing(o.scenario);
  const std::string name = base.value("name", fs::path(o.scenario).stem().string());
  const runtime::RunSetup setup = runtime::setupFromScenarioJson(base.dump(), "scenario", base_dir.string());
  // Build and validate every variant before starting anything: a bad key is exit 2, nothing runs.
  std::vector<fs::path> dirs;
  const std::vector<runtime::WorkerJob> jobs = buildJobs(o, values, base, base_dir, name, dirs);
  std::cerr << "sweep " << name << ": " << o.param << " over " << values.size() << " values, " << o.jobs
            << " worker processes, output " << o.out << '\n';
  const auto t0 = std::chrono::steady_clock::now();
  runtime::StatusLine status;  // terminals only: runs done, elapsed, ETA, redrawn in place
  status.show(runtime::formatPoolProgress("sweep " + name, 0, jobs.size(), 0.0));
  const std::vector<int> codes =
      runtime::runWorkers(jobs, o.jobs, [&](std::size_t i, int code, std::size_t done, std::size_t all) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        status.print("sweep: [" + std::to_string(done) + "/" + std::to_string(all) + "] " + jobs[i].label +
                     (code == 0 ? " done" : " FAILED, exit " + std::to_string(code) + ", see " + jobs[i].log_path) +
                     " (" + std::to_string(static_cast<int>(s)) + " s)");
        status.show(runtime::formatPoolProgress("sweep " + name, done, all, s));
      });
  status.finish();
  return writeSweepCsv(o, setup, values, dirs, codes);
}

}  // namespace rovercosim::study
