// `rovercosim reproduce`: the suite's simulations from the run table, each in a worker process
// (`rovercosim run` / `max-slope`, monolithic) so the two cores are used and one failed run never
// takes the report down with it; then the sections, their plots and the report.
#include "rovercosim/study/reproduce.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "rovercosim/logger/gnuplot.hpp"
#include "rovercosim/runtime/files.hpp"
#include "rovercosim/runtime/process.hpp"
#include "rovercosim/runtime/progress.hpp"
#include "rovercosim/runtime/run_report.hpp"
#include "rovercosim/runtime/scenario_edit.hpp"
#include "rovercosim/runtime/scenario_json.hpp"
#include "rovercosim/study/paper.hpp"
#include "sections.hpp"

namespace rovercosim::study {
namespace fs = std::filesystem;
using namespace detail;

namespace {

/// The scenario a run of the table uses: the suite's file, or a variant of it under runs/.
fs::path scenarioOf(const StudyRun& run, const fs::path& suite, const fs::path& runs) {
  if (run.kind == JobKind::kWheelTable) return {};
  const fs::path p = suite / (run.scenario + ".json");
  if (!fs::is_regular_file(p)) throw std::invalid_argument("suite: missing scenario " + p.string());
  if (run.set.empty()) return p;
  nlohmann::json j = nlohmann::json::parse(runtime::readTextFile(p.string()));
  for (const auto& [key, value] : run.set.items()) runtime::setDottedKey(j, key, value);
  j["name"] = run.name;
  const fs::path variant = runs / (run.name + ".json");
  std::ofstream(variant) << j.dump(2) << '\n';
  return variant;
}

runtime::WorkerJob jobOf(const StudyRun& run, const ReproduceOptions& o, const fs::path& scenario, const fs::path& dir) {
  runtime::WorkerJob j;
  j.label = run.name;
  j.log_path = (dir / "log.txt").string();
  if (run.kind == JobKind::kWheelTable) {
    // The quick set's range of slips and loads covers the suite's wheels (docs/terrain.md).
    j.argv = {o.executable, "wheel", "--soil", run.soil, "--slip", "-1:1:0.05", "--load", "25:700:25", "--passes", "3",
              "--table-out", (dir / "table.csv").string()};
    j.stdout_path = (dir / "rows.txt").string();
  } else if (run.kind == JobKind::kMaxSlope) {
    // 0.1 deg resolution, 90 % slip rule (study Fig. 9).
    j.argv = {o.executable, "max-slope", scenario.string(), "--json", "--low", "0", "--high", "45",
              "--tolerance", "0.1", "--threshold", "0.9"};
    j.stdout_path = (dir / "max_slope.json").string();
  } else {
    j.argv = {o.executable, "run", scenario.string(), "--mode", "monolithic", "--out", dir.string()};
    if (!run.csv) j.argv.push_back("--no-csv");
  }
  return j;
}

/// What a finished job gave.
RunResult resultOf(const StudyRun& run, int code, const fs::path& runs) {
  RunResult r;
  r.dir = (runs / run.name).string();
  if (run.kind == JobKind::kWheelTable) {
    r.ok = code == 0 && fs::is_regular_file(r.dir + "/table.csv");
    return r;
  }
  const bool max_slope = run.kind == JobKind::kMaxSlope;
  const auto j = runtime::readJsonObject(r.dir + (max_slope ? "/max_slope.json" : "/summary.json"));
  r.ok = code == 0 && j.has_value() && (!max_slope || j->contains("max_slope_deg"));
  if (j) r.summary = *j;
  if (r.ok && max_slope) r.max_slope_deg = (*j)["max_slope_deg"].get<double>();
  return r;
}

/// Runs every job of the set on the worker pool and collects what each gave: the soil tables
/// first (the `table` runs read them), then the simulations.
std::map<std::string, RunResult> simulate(const ReproduceOptions& o, const fs::path& runs) {
  std::vector<const StudyRun*> rounds[2];
  std::size_t total = 0;
  for (const StudyRun& r : studyRuns()) {
    if (o.quick && !r.quick) continue;
    rounds[r.kind == JobKind::kWheelTable ? 0 : 1].push_back(&r);
    ++total;
  }
  std::cerr << "reproduce: " << total << " jobs on " << o.jobs << " worker processes (" << (o.quick ? "quick" : "full")
            << " set)\n";
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t finished = 0;
  runtime::StatusLine status;  // terminals only: jobs done, elapsed, ETA, redrawn in place
  status.show(runtime::formatPoolProgress("reproduce", 0, total, 0.0));
  std::map<std::string, RunResult> results;
  for (const auto& round : rounds) {
    std::vector<runtime::WorkerJob> jobs;
    for (const StudyRun* r : round) {
      const fs::path dir = runs / r->name;
      fs::create_directories(dir);
      jobs.push_back(jobOf(*r, o, scenarioOf(*r, o.suite_dir, runs), dir));
    }
    const auto codes = runtime::runWorkers(jobs, o.jobs, [&](std::size_t i, int code, std::size_t, std::size_t) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      status.print("reproduce: [" + std::to_string(++finished) + "/" + std::to_string(total) + "] " + jobs[i].label +
                   (code == 0 ? " done" : " FAILED (exit " + std::to_string(code) + ")") + " after " + fmt(s, 0) + " s");
      status.show(runtime::formatPoolProgress("reproduce", finished, total, s));
    });
    for (std::size_t i = 0; i < round.size(); ++i) results[round[i]->name] = resultOf(*round[i], codes[i], runs);
  }
  status.finish();
  return results;
}

/// Writes every plot's data and script, and renders them with gnuplot (when there is one).
void renderPlots(const std::vector<PlotSpec>& plots, const fs::path& dir, bool gnuplot) {
  for (const PlotSpec& p : plots) {
    for (const auto& [path, content] : p.data_files) std::ofstream(path) << content;
    const fs::path gp = dir / (p.name + ".gp");
    std::ofstream(gp) << "set terminal pngcairo size 800,500 noenhanced\nset output '" << (dir / (p.name + ".png")).string()
                      << "'\nset grid\n" << p.script;
    if (!gnuplot) continue;
    try {
      logger::runGnuplot(gp.string());
    } catch (const std::runtime_error& e) {
      std::cerr << "reproduce: plot " << p.name << " not drawn: " << e.what() << '\n';
    }
  }
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return date;
}

void writeReport(const ReproduceOptions& o, const fs::path& out, const std::vector<Section>& sections,
                 const std::map<std::string, RunResult>& results, double wall_s, bool gnuplot) {
  std::vector<StudyCheck> checks;
  for (const Section& s : sections) checks.insert(checks.end(), s.checks.begin(), s.checks.end());
  std::size_t passed = 0;
  for (const auto& k : checks) passed += k.pass ? 1 : 0;
  const std::string date = utcNow();
  std::ofstream md(out / "validation.md");
  md << "# Validation: reproducing the study\n\n"
     << "Generated by `rovercosim reproduce" << (o.quick ? " --quick" : "") << "` from commit `" << o.commit << "` on " << date
     << "; " << results.size() << " jobs on " << o.jobs << " worker processes, " << fmt(wall_s, 0)
     << " s wall time on this machine. Study numbers: scenarios/study/paper.json. One parameter set for all studies "
        "(docs/calibration.md).\n\n"
     << "**" << passed << " of " << checks.size() << " results inside their tolerance"
     << (passed == checks.size() ? ".**" : "; every MISS below is a real miss (tolerances as in issue 7, not loosened).**")
     << "\n\n| result | study value | ours | difference | tolerance | status |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& k : checks) {
    md << "| " << k.study << ": " << k.result << " | " << k.study_value << " | " << k.ours << " | " << k.difference << " | "
       << k.tolerance << " | " << (k.pass ? "PASS" : "**MISS**") << " |\n";
  }
  for (const Section& s : sections) md << s.markdown;
  for (const auto& [name, r] : results) {
    if (!r.ok) md << "\n**Run " << name << " failed**: see " << r.dir << "/log.txt.\n";
  }
  if (!gnuplot) md << "\n(gnuplot not found: plots were not rendered; the .gp scripts are in plots/.)\n";
  nlohmann::json data = nlohmann::json::object();
  for (const Section& s : sections) data.update(s.data);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& k : checks) {
    list.push_back({{"id", k.id}, {"study", k.study}, {"result", k.result}, {"study_value", k.study_value},
                    {"ours", k.ours}, {"difference", k.difference}, {"tolerance", k.tolerance}, {"pass", k.pass}});
  }
  data["checks"] = list;
  data["commit"] = o.commit;
  data["date"] = date;
  data["wall_time_s"] = wall_s;
  data["quick"] = o.quick;
  std::ofstream(out / "results.json") << data.dump(1) << '\n';
  std::cerr << "reproduce: " << passed << " of " << checks.size() << " results inside tolerance; wrote "
            << (out / "validation.md").string() << " in " << fmt(wall_s, 0) << " s\n";
}

}  // namespace

const std::vector<std::string>& studyColumns() { return historyColumns(); }

std::vector<StudyCheck> reproduceStudy(const ReproduceOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.suite_dir.empty() || !fs::is_directory(o.suite_dir)) {
    throw std::invalid_argument("--suite " + o.suite_dir + ": no such folder (expected scenarios/study)");
  }
  const fs::path out = o.out_dir, runs = out / "runs", plots = out / "plots";
  fs::create_directories(runs);
  fs::create_directories(plots);
  const bool gnuplot = o.plots && !logger::findGnuplot().empty();
  const nlohmann::json paper = loadPaper(o.suite_dir);
  const std::map<std::string, RunResult> results = simulate(o, runs);

  const Inputs in{paper, results, o.suite_dir, plots.string(), o.quick};
  std::vector<Section> sections;
  for (auto* section : {tables9and10, singleWheelCurves, table3, section6, fig9, timeHistories, otherRuns, soilModels}) {
    sections.push_back(section(in));
  }
  for (const Section& s : sections) {
    for (const StudyCheck& k : s.checks) {
      std::cerr << "reproduce: " << (k.pass ? "PASS " : "MISS ") << k.id << ": ours " << k.ours << ", study "
                << k.study_value << " (" << k.tolerance << ")\n";
    }
    renderPlots(s.plots, plots, gnuplot);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeReport(o, out, sections, results, wall, gnuplot);
  std::vector<StudyCheck> checks;
  for (const Section& s : sections) checks.insert(checks.end(), s.checks.begin(), s.checks.end());
  return checks;
}

}  // namespace rovercosim::study
