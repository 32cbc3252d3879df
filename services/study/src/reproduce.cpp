// Reproducing the study: sweeps, the worker-process pool, the study checks and the report.
// Every simulation runs in a worker process (`rovercosim run` / `max-slope`, monolithic) so the
// two cores are used and one failed run never takes the report down with it; the quasi-static
// single-wheel curves and Tables 9–10 are computed here, in-process.
#include "rovercosim/services/reproduce.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rovercosim/controller/load_optimizer.hpp"
#include "rovercosim/controller/polynomial.hpp"
#include "rovercosim/services/json_schema.hpp"
#include "rovercosim/services/soil_loader.hpp"
#include "rovercosim/terrain/soil.hpp"
#include "rovercosim/terrain/wheel_soil.hpp"

namespace rovercosim::services {
namespace fs = std::filesystem;

namespace {

double parseNumber(const std::string& token, const std::string& field, const std::string& whole) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (token.empty() || used != token.size() || !std::isfinite(v)) {
    throw std::invalid_argument(field + " '" + whole + "': '" + token +
                                "' is not a finite number (expected a,b,c or start:stop:step)");
  }
  return v;
}

std::string fmt(double v, int digits = 1) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string signedFmt(double v, int digits = 1) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", digits, v);
  return buf;
}

}  // namespace

std::vector<double> parseSweepValues(const std::string& text, const std::string& field) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<double> parts;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ':');) parts.push_back(parseNumber(item, field, text));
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
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');) out.push_back(parseNumber(item, field, text));
    if (!text.empty() && text.back() == ',') parseNumber("", field, text);
  }
  if (out.empty()) throw std::invalid_argument(field + ": give at least one value");
  return out;
}

void setDottedKey(nlohmann::json& scenario, const std::string& key, double value) {
  if (key.empty()) throw std::invalid_argument("--param: empty key");
  std::vector<std::string> parts;
  std::stringstream s(key);
  for (std::string item; std::getline(s, item, '.');) {
    if (item.empty()) throw std::invalid_argument("--param " + key + ": empty segment in the dotted key");
    parts.push_back(item);
  }
  if (key.back() == '.') throw std::invalid_argument("--param " + key + ": empty segment in the dotted key");
  nlohmann::json* node = &scenario;
  std::string path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    path += (i ? "." : "") + part;
    const bool last = i + 1 == parts.size();
    const bool index = std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (node->is_array()) {
      if (!index) throw std::invalid_argument("--param " + key + ": " + path + " indexes a list; use a number");
      const std::size_t k = std::stoul(part);
      if (k >= node->size()) {
        throw std::invalid_argument("--param " + key + ": " + path + " is out of range (the list has " +
                                    std::to_string(node->size()) + " entries)");
      }
      node = &(*node)[k];
    } else {
      if (node->is_null()) *node = nlohmann::json::object();
      if (!node->is_object()) throw std::invalid_argument("--param " + key + ": " + path + " is not inside an object");
      node = &(*node)[part];
    }
    if (last) *node = value;
  }
}

std::string selfExecutable(const char* argv0_fallback) {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0_fallback) : p.string();
}

std::vector<int> runWorkers(const std::vector<WorkerJob>& jobs, int parallel, const WorkerDoneFn& done) {
  if (parallel < 1) throw std::invalid_argument("jobs: " + std::to_string(parallel) + " must be >= 1");
  std::vector<int> codes(jobs.size(), -1);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, finished = 0;
  const auto start = [&](std::size_t i) {
    const WorkerJob& job = jobs[i];
    if (job.argv.empty()) throw std::invalid_argument("runWorkers: job " + std::to_string(i) + " has no argv");
    std::vector<char*> argv;
    for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      // Child: only async-signal-safe calls between fork and exec.
      const char* log = job.log_path.empty() ? "/dev/null" : job.log_path.c_str();
      const int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, STDERR_FILENO);
        if (job.stdout_path.empty()) dup2(fd, STDOUT_FILENO);
      }
      if (!job.stdout_path.empty()) {
        const int fo = open(job.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fo >= 0) dup2(fo, STDOUT_FILENO);
      }
      execvp(argv[0], argv.data());
      _exit(127);
    }
    running[pid] = i;
  };
  while (finished < jobs.size()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) start(next++);
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error("waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t i = it->second;
    running.erase(it);
    codes[i] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    ++finished;
    if (done) done(i, codes[i], finished, jobs.size());
  }
  return codes;
}

// ------------------------------------------------------------------------------------------
// The study.
namespace {

struct RunResult {
  bool ok = false;
  nlohmann::json summary;       ///< summary.json of a run
  double max_slope_deg = NAN;   ///< max-slope jobs only
  std::string dir;
};

double num(const RunResult& r, const char* key) {
  if (!r.ok || !r.summary.contains(key) || !r.summary[key].is_number()) return NAN;
  return r.summary[key].get<double>();
}

struct Context {
  ReproduceOptions opt;
  fs::path out;
  fs::path runs;
  std::vector<StudyCheck> checks;
  std::map<std::string, RunResult> results;
  std::ostringstream body;   ///< per-study sections of the report
  nlohmann::json data;       ///< results.json
  bool gnuplot = false;
  std::vector<std::string> plot_scripts;
};

void addCheck(Context& c, StudyCheck k) {
  std::cerr << "reproduce: " << (k.pass ? "PASS " : "MISS ") << k.id << ": ours " << k.ours << ", study "
            << k.study_value << " (" << k.tolerance << ")\n";
  c.checks.push_back(std::move(k));
}

/// Check |ours - study| <= tol (absolute).
void checkAbs(Context& c, const std::string& id, const std::string& study, const std::string& what,
              double study_value, double ours, double tol, const std::string& tol_text, int digits = 1) {
  const double d = ours - study_value;
  addCheck(c, {id, study, what, fmt(study_value, digits), fmt(ours, digits), signedFmt(d, digits), tol_text,
               std::isfinite(d) && std::fabs(d) <= tol});
}

/// Check within ±rel of the study value (or ±abs_floor, whichever is larger).
void checkRel(Context& c, const std::string& id, const std::string& study, const std::string& what,
              double study_value, double ours, double rel, double abs_floor, const std::string& tol_text,
              int digits = 1) {
  const double tol = std::max(rel * std::fabs(study_value), abs_floor);
  const double d = ours - study_value;
  addCheck(c, {id, study, what, fmt(study_value, digits), fmt(ours, digits), signedFmt(d, digits), tol_text,
               std::isfinite(d) && std::fabs(d) <= tol});
}

void checkRelation(Context& c, const std::string& id, const std::string& study, const std::string& what,
                   const std::string& study_text, const std::string& ours_text, bool pass) {
  addCheck(c, {id, study, what, study_text, ours_text, "-", "relation holds", pass});
}

nlohmann::json readJsonFile(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nlohmann::json();
  return nlohmann::json::parse(in, nullptr, false);
}

/// Queues simulation jobs, runs them on the pool, collects their results.
struct Batch {
  std::vector<WorkerJob> jobs;
  std::vector<std::string> names;
  std::vector<bool> is_max_slope;

  void run(Context& c, const std::string& name, const fs::path& scenario, bool csv) {
    const fs::path dir = c.runs / name;
    fs::create_directories(dir);
    WorkerJob j;
    j.argv = {c.opt.executable, "run", scenario.string(), "--mode", "monolithic", "--out", dir.string()};
    if (!csv) j.argv.push_back("--no-csv");
    j.log_path = (dir / "log.txt").string();
    j.label = name;
    jobs.push_back(j);
    names.push_back(name);
    is_max_slope.push_back(false);
  }
  void maxSlope(Context& c, const std::string& name, const fs::path& scenario) {
    const fs::path dir = c.runs / name;
    fs::create_directories(dir);
    WorkerJob j;
    // 0.1 deg resolution (SPEC §2.4), 90 % slip rule (study Fig. 9).
    j.argv = {c.opt.executable, "max-slope", scenario.string(), "--json", "--low", "0", "--high", "45",
              "--tolerance", "0.1", "--threshold", "0.9"};
    j.log_path = (dir / "log.txt").string();
    j.stdout_path = (dir / "max_slope.json").string();
    j.label = name;
    jobs.push_back(j);
    names.push_back(name);
    is_max_slope.push_back(true);
  }
  void execute(Context& c) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto codes = runWorkers(jobs, c.opt.jobs, [&](std::size_t i, int code, std::size_t n, std::size_t all) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << "reproduce: [" << n << "/" << all << "] " << names[i] << (code == 0 ? " done" : " FAILED (exit ")
                << (code == 0 ? "" : std::to_string(code) + ")") << " after " << fmt(s, 0) << " s\n";
    });
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      RunResult r;
      r.dir = (c.runs / names[i]).string();
      if (is_max_slope[i]) {
        const nlohmann::json j = readJsonFile(c.runs / names[i] / "max_slope.json");
        r.ok = codes[i] == 0 && j.is_object() && j.contains("max_slope_deg");
        if (r.ok) r.max_slope_deg = j["max_slope_deg"].get<double>();
        r.summary = j;
      } else {
        r.summary = readJsonFile(c.runs / names[i] / "summary.json");
        r.ok = codes[i] == 0 && r.summary.is_object();
      }
      c.results[names[i]] = r;
    }
    jobs.clear();
    names.clear();
    is_max_slope.clear();
  }
};

fs::path scenarioPath(const Context& c, const std::string& name) {
  const fs::path p = fs::path(c.opt.suite_dir) / (name + ".json");
  if (!fs::is_regular_file(p)) throw std::invalid_argument("suite: missing scenario " + p.string());
  return p;
}

/// A copy of a suite scenario with one key changed, written under runs/.
fs::path variant(Context& c, const std::string& base, const std::string& name, const std::string& key, double value) {
  nlohmann::json j = nlohmann::json::parse(readTextFile(scenarioPath(c, base).string()));
  setDottedKey(j, key, value);
  j["name"] = name;
  const fs::path p = c.runs / (name + ".json");
  std::ofstream(p) << j.dump(2) << '\n';
  return p;
}

/// Downsampled time history of a run (time, eta, mean slip, winch tension, bogie torque).
bool writeHistory(const fs::path& csv, const fs::path& dat) {
  std::ifstream in(csv);
  if (!in) return false;
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  {
    std::stringstream s(header);
    for (std::string n; std::getline(s, n, ',');) names.push_back(n);
  }
  const auto col = [&](const std::string& n) {
    const auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  };
  const int t = col("time_s"), eta = col("nfd_N"), tension = col("winch_tension_N"), torque = col("sl_torque_Nm");
  std::vector<int> slips;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    if (n.size() > 5 && n.compare(n.size() - 5, 5, "_slip") == 0) slips.push_back(static_cast<int>(i));
  }
  if (t < 0 || eta < 0 || slips.empty()) return false;
  std::ofstream out(dat);
  out << "# time_s eta_N mean_slip_pct winch_tension_N bogie_torque_Nm\n";
  std::vector<double> v;
  std::size_t row = 0;
  for (std::string line; std::getline(in, line); ++row) {
    if (row % 20 != 0) continue;
    v.clear();
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) v.push_back(std::strtod(f.c_str(), nullptr));
    if (v.size() < names.size()) continue;
    double slip = 0.0;
    for (int k : slips) slip += v[k];
    slip /= static_cast<double>(slips.size());
    out << v[t] << ' ' << v[eta] << ' ' << 100.0 * slip << ' ' << (tension >= 0 ? v[tension] : 0.0) << ' '
        << (torque >= 0 ? v[torque] : 0.0) << '\n';
  }
  return true;
}

void plot(Context& c, const std::string& name, const std::string& script) {
  const fs::path gp = c.out / "plots" / (name + ".gp");
  std::ofstream(gp) << "set terminal pngcairo size 800,500 noenhanced\nset output '" << (c.out / "plots" / (name + ".png")).string()
                    << "'\nset grid\n" << script;
  c.plot_scripts.push_back(gp.string());
  c.body << "\n![" << name << "](plots/" << name << ".png)\n";
}

// ---- Tables 9 and 10 from the published polynomials (eq. 14 / eq. 16).
void tables9and10(Context& c, const nlohmann::json& paper) {
  c.body << "\n## Tables 9 and 10: optimal load distribution from the published F_D(F_n) polynomials\n\n"
            "Solved with `controller::optimizeLoad` (eq. 13, NLopt SLSQP), w_t = 1424.7 N, two wheels per curve. "
            "Tolerance: 2 N per wheel (the published coefficients are rounded).\n\n"
            "| table | wheel | study F_n (N) | ours F_n (N) | difference (N) |\n| --- | --- | --- | --- | --- |\n";
  const struct { const char* table; const char* poly; const char* id; } sets[] = {
      {"table9_optimum_soilB_slip50", "eq14_soilB_slip50_polynomials", "table9"},
      {"table10_optimum_soilA_slip60", "eq16_soilA_slip60_polynomials", "table10"}};
  for (const auto& s : sets) {
    const auto& poly = paper.at(s.poly);
    const auto& tab = paper.at(s.table);
    controller::LoadOptimizerParams p;
    for (const char* k : {"front_pass1", "middle_pass2", "rear_pass3"}) {
      p.drawbar_pull_curves.push_back(poly.at(k).get<std::vector<double>>());
    }
    p.total_load_N = paper.at("rover_rcp").at("total_load_N_eq15").get<double>();
    p.wheels_per_curve = 2;
    const controller::LoadOptimum r = controller::optimizeLoad(p);
    const char* wheels[] = {"front_N", "middle_N", "rear_N"};
    for (int i = 0; i < 3; ++i) {
      const double study = tab.at(wheels[i]).get<double>();
      checkAbs(c, std::string(s.id) + "." + std::string(wheels[i]).substr(0, std::string(wheels[i]).size() - 2),
               s.id, std::string(wheels[i]).substr(0, std::string(wheels[i]).size() - 2) + " wheel F_n (N)", study,
               r.normal_forces_N[i], 2.0, "±2 N");
      c.body << "| " << s.id << " | " << wheels[i] << " | " << fmt(study) << " | " << fmt(r.normal_forces_N[i]) << " | "
             << signedFmt(r.normal_forces_N[i] - study) << " |\n";
    }
    c.body << "| " << s.id << " | eta (sample form, info) | " << fmt(tab.at("nfd_N").get<double>()) << " | "
           << fmt(r.nfd_sample_N) << " | " << signedFmt(r.nfd_sample_N - tab.at("nfd_N").get<double>()) << " |\n";
    c.data[s.id] = {{"normal_forces_N", r.normal_forces_N}, {"nfd_N", r.nfd_N}, {"nfd_sample_N", r.nfd_sample_N},
                    {"total_drawbar_pull_N", r.total_drawbar_pull_N}};
  }
}

// ---- Single-wheel quasi-static curves, multipass, and our own optimum vs uniform.
void singleWheel(Context& c) {
  const terrain::WheelParams wheel{0.175, 0.15};
  const terrain::ContactModelParams model;  // c1, c2 defaults (idl/scenario.proto)
  const terrain::MultipassParams mp;
  std::vector<double> loads;
  for (double w = 100.0; w <= 600.0 + 1e-9; w += 25.0) loads.push_back(w);
  c.body << "\n## Single-wheel F_D vs F_n curves (quasi-static, `terrain::solveQuasiStatic`)\n\n"
            "Wheel r = 0.175 m, b = 0.15 m, c1 = " << fmt(model.c1, 2) << ", c2 = " << fmt(model.c2, 2)
         << ". Pass i sees the soil after i - 1 passes at the same slip (eqs. 10–12, Table 7).\n";
  const fs::path dat = c.out / "plots" / "fd_vs_fn.dat";
  std::ofstream out(dat);
  struct Curve { std::string label; std::vector<double> fd; std::vector<double> fit; };
  std::vector<Curve> curves;
  const auto curve = [&](const std::string& soil_name, double slip, int pass) {
    const terrain::SoilParams soil = terrain::soilAfterPasses(loadSoil(soil_name), mp, pass - 1, slip);
    Curve cv;
    cv.label = "soil " + soil_name + ", s = " + fmt(slip, 2) + ", pass " + std::to_string(pass);
    for (double w : loads) cv.fd.push_back(terrain::solveQuasiStatic(soil, wheel, model, w, slip).drawbar_pull_N);
    cv.fit = controller::fitPolynomial(loads, cv.fd, 2);
    out << "# " << cv.label << "\n";
    for (std::size_t i = 0; i < loads.size(); ++i) out << loads[i] << ' ' << cv.fd[i] << '\n';
    out << "\n\n";
    curves.push_back(cv);
    return curves.size() - 1;
  };
  // Soils A and B at several slips.
  std::map<std::string, std::size_t> idx;
  for (const char* s : {"A", "B"}) {
    for (double slip : {0.2, 0.5, 0.6}) idx[std::string(s) + fmt(slip, 1)] = curve(s, slip, 1);
  }
  // Passes 1–3: soil B at 50 %, soil A at 60 %.
  std::array<std::size_t, 3> b50{}, a60{};
  for (int p = 1; p <= 3; ++p) {
    b50[p - 1] = p == 1 ? idx["B0.5"] : curve("B", 0.5, p);
    a60[p - 1] = p == 1 ? idx["A0.6"] : curve("A", 0.6, p);
  }
  out.close();
  c.body << "\n| curve | F_D at 100 N | F_D at 300 N | F_D at 600 N | fit a (1/N) | fit b | fit c (N) |\n"
            "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& cv : curves) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3e", cv.fit[0]);
    c.body << "| " << cv.label << " | " << fmt(cv.fd.front()) << " | " << fmt(cv.fd[8]) << " | " << fmt(cv.fd.back())
           << " | " << buf << " | " << fmt(cv.fit[1], 3) << " | " << fmt(cv.fit[2], 2) << " |\n";
  }
  c.body << "\nStudy eq. 14 (soil B, 50 %): front pass 1 [-2.50e-4, 0.215, 1.73], middle pass 2 [-2.46e-4, 0.252, 2.29], "
            "rear pass 3 [-2.47e-4, 0.259, 2.43]. Eq. 16 (soil A, 60 %): [-1.59e-4, 0.252, 0.219], [-1.63e-4, 0.291, 0.563], "
            "[-1.64e-4, 0.298, 0.666].\n";
  // Pass 2 and 3 above pass 1 at every load.
  const auto above = [&](std::size_t hi, std::size_t lo) {
    double worst = 1e300;
    for (std::size_t i = 0; i < loads.size(); ++i) worst = std::min(worst, curves[hi].fd[i] - curves[lo].fd[i]);
    return worst;
  };
  for (const auto& [label, set] : {std::pair{"soilB.slip50", b50}, std::pair{"soilA.slip60", a60}}) {
    for (int p : {2, 3}) {
      const double m = above(set[p - 1], set[0]);
      checkRelation(c, "single_wheel." + std::string(label) + ".pass" + std::to_string(p) + "_above_pass1", "single wheel",
                    "pass " + std::to_string(p) + " F_D above pass 1 at every load 100–600 N (" + label + ")",
                    "pass " + std::to_string(p) + " > pass 1", "min margin " + signedFmt(m) + " N", m > 0.0);
    }
  }
  // Table 8 soil at 500 N: passes 1–3 at 50 % slip.
  {
    std::array<double, 3> fd{};
    for (int p = 1; p <= 3; ++p) {
      const terrain::SoilParams soil = terrain::soilAfterPasses(loadSoil("table8"), mp, p - 1, 0.5);
      fd[p - 1] = terrain::solveQuasiStatic(soil, wheel, model, 500.0, 0.5).drawbar_pull_N;
    }
    for (int p : {2, 3}) {
      checkRelation(c, "single_wheel.table8.pass" + std::to_string(p) + "_above_pass1", "single wheel",
                    "Table 8 soil, 500 N, 50 % slip: pass " + std::to_string(p) + " F_D above pass 1", "pass " +
                    std::to_string(p) + " > pass 1", fmt(fd[p - 1]) + " N vs " + fmt(fd[0]) + " N", fd[p - 1] > fd[0]);
    }
    c.data["table8_500N_slip50_fd_N"] = fd;
  }
  // Sub-linearity: F_D/F_n at 600 N relative to F_D/F_n at 100 N (1 = linear; smaller = more sub-linear).
  for (double slip : {0.5, 0.6}) {
    const auto ratio = [&](std::size_t i) {
      return (curves[i].fd.back() / loads.back()) / (curves[i].fd.front() / loads.front());
    };
    const double ra = ratio(idx["A" + fmt(slip, 1)]), rb = ratio(idx["B" + fmt(slip, 1)]);
    checkRelation(c, "single_wheel.sublinear_B_vs_A.slip" + fmt(100 * slip, 0), "single wheel",
                  "soil B more sub-linear than A at s = " + fmt(slip, 1) +
                      " ((F_D/F_n at 600 N) / (F_D/F_n at 100 N))",
                  "B < A", "B " + fmt(rb, 3) + ", A " + fmt(ra, 3), rb < ra);
  }
  // Our own multipass optimum vs the uniform distribution (informational).
  c.body << "\n### Multipass optimum vs uniform distribution (our fitted curves)\n\n"
            "| case | optimal F_n front / middle / rear (N) | total F_D optimal (N) | total F_D uniform (N) | gain |\n"
            "| --- | --- | --- | --- | --- |\n";
  for (const auto& [label, set] : {std::pair{"soil B, 50 %", b50}, std::pair{"soil A, 60 %", a60}}) {
    controller::LoadOptimizerParams p;
    for (std::size_t i : set) p.drawbar_pull_curves.push_back(curves[i].fit);
    p.total_load_N = 1424.7;
    const controller::LoadOptimum r = controller::optimizeLoad(p);
    double uniform = 0.0;
    for (const auto& cv : p.drawbar_pull_curves) uniform += 2.0 * controller::evalPolynomial(cv, p.total_load_N / 6.0);
    c.body << "| " << label << " | " << fmt(r.normal_forces_N[0]) << " / " << fmt(r.normal_forces_N[1]) << " / "
           << fmt(r.normal_forces_N[2]) << " | " << fmt(r.total_drawbar_pull_N) << " | " << fmt(uniform) << " | "
           << signedFmt(100.0 * (r.total_drawbar_pull_N / uniform - 1.0)) << " % |\n";
  }
  std::ostringstream gp;
  gp << "set xlabel 'F_n (N)'\nset ylabel 'F_D (N)'\nset key left top\nset title 'Single-wheel drawbar pull vs normal load'\nplot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    gp << (i ? ", " : "") << "'" << dat.string() << "' index " << i << " with lines lw 2 title '" << curves[i].label << "'";
  }
  gp << '\n';
  plot(c, "fd_vs_fn", gp.str());
}

}  // namespace

std::vector<StudyCheck> reproduceStudy(const ReproduceOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Context c;
  c.opt = o;
  c.out = o.out_dir;
  c.runs = c.out / "runs";
  fs::create_directories(c.runs);
  fs::create_directories(c.out / "plots");
  if (o.suite_dir.empty() || !fs::is_directory(o.suite_dir)) {
    throw std::invalid_argument("--suite " + o.suite_dir + ": no such folder (expected scenarios/study)");
  }
  c.gnuplot = o.plots && std::system("command -v gnuplot > /dev/null 2>&1") == 0;
  const fs::path paper_path = fs::path(o.suite_dir) / "paper.json";
  const nlohmann::json paper = nlohmann::json::parse(readTextFile(paper_path.string()));

  // 1. Simulations, all queued at once so the pool stays full.
  const std::vector<int> t3_cases = o.quick ? std::vector<int>{2} : std::vector<int>{1, 2, 3};
  const std::vector<std::string> s6 = o.quick ? std::vector<std::string>{"rear", "front", "front-9Nm"}
                                              : std::vector<std::string>{"rear", "front", "front-9Nm", "front-25Nm", "front-32Nm"};
  const std::vector<double> payload_x = {-0.4, -0.2, 0.2, 0.4, 0.6};
  Batch batch;
  for (int cs : t3_cases) {
    for (int t : {0, 20, 50}) {
      const std::string n = "table3-case" + std::to_string(cs) + "-T" + std::to_string(t);
      batch.run(c, n, scenarioPath(c, n), false);
    }
  }
  for (const auto& s : s6) batch.run(c, "section6-" + s, scenarioPath(c, "section6-" + s), false);
  batch.run(c, "fig9-default", scenarioPath(c, "fig9-default"), false);
  batch.run(c, "fig9-com-forward-60Nm", scenarioPath(c, "fig9-com-forward-60Nm"), false);
  if (!o.quick) {
    batch.maxSlope(c, "fig9-default-max-slope", scenarioPath(c, "fig9-default"));
    batch.maxSlope(c, "fig9-com-forward-60Nm-max-slope", scenarioPath(c, "fig9-com-forward-60Nm"));
    batch.run(c, "section5-torque-step", scenarioPath(c, "section5-torque-step"), true);
    batch.run(c, "section6-online-16-32", scenarioPath(c, "section6-online-16-32"), true);
    for (const char* n : {"table6-slope1", "table6-slope2", "table6-slope3", "payload-22.5kg-soilB-7.5deg",
                          "payload-45kg-soilB-7.5deg", "multipass-passive-soilA-slip60", "multipass-optimal-soilA-slip60",
                          "multipass-passive-soilB-slip50", "multipass-optimal-soilB-slip50"}) {
      batch.run(c, n, scenarioPath(c, n), false);
    }
    for (double x : payload_x) {
      const std::string n = "payload-sweep-x" + fmt(x, 1);
      batch.run(c, n, variant(c, "payload-sweep-10deg", n, "rover.payload_position_m", x), false);
    }
  }
  std::cerr << "reproduce: " << batch.jobs.size() << " simulation jobs on " << o.jobs << " worker processes ("
            << (o.quick ? "quick" : "full") << " set)\n";
  batch.execute(c);

  // 2. Checks and report sections.
  tables9and10(c, paper);
  singleWheel(c);

  // Table 3.
  c.body << "\n## Table 3: slope climbing on the Table 2 slopes, T = 0, 20, 50 N m\n\n"
            "Steady window 4–8 s. Tolerance: eta within ±20 % or ±10 N (whichever is larger); slip within ±15 percentage "
            "points; slip falling as T rises. Our slip is the mean of the six wheel slips.\n\n"
            "| case | T (N m) | study eta (N) | ours eta (N) | study slip (%) | ours slip (%) | rover slip (%) |\n"
            "| --- | --- | --- | --- | --- | --- | --- |\n";
  const std::string t3dat = (c.out / "plots" / "slip_vs_eta.dat").string();
  std::ofstream t3out(t3dat);
  t3out << "# case T study_eta study_slip ours_eta ours_slip\n";
  for (int cs : t3_cases) {
    std::array<double, 3> slips{};
    std::string study_slips;
    int k = 0;
    for (const auto& row : paper.at("table3_slope_climbing").at("rows")) {
      if (row[0].get<int>() != cs) continue;
      const int t = row[1].get<int>();
      const double eta_s = row[2].get<double>(), slip_s = row[3].get<double>();
      const std::string n = "table3-case" + std::to_string(cs) + "-T" + std::to_string(t);
      const RunResult& r = c.results[n];
      const double eta = num(r, "nfd_N"), slip = 100.0 * num(r, "mean_slip");
      const std::string id = "table3.case" + std::to_string(cs) + ".T" + std::to_string(t);
      checkRel(c, id + ".eta", "Table 3", "case " + std::to_string(cs) + ", T = " + std::to_string(t) + " N m: eta (N)",
               eta_s, eta, 0.20, 10.0, "±20 % or ±10 N");
      checkAbs(c, id + ".slip", "Table 3", "case " + std::to_string(cs) + ", T = " + std::to_string(t) + " N m: slip (%)",
               slip_s, slip, 15.0, "±15 pp");
      c.body << "| " << cs << " | " << t << " | " << fmt(eta_s) << " | " << fmt(eta) << " | " << fmt(slip_s, 0) << " | "
             << fmt(slip) << " | " << fmt(100.0 * num(r, "rover_slip")) << " |\n";
      t3out << cs << ' ' << t << ' ' << eta_s << ' ' << slip_s << ' ' << eta << ' ' << slip << '\n';
      slips[k++] = slip;
      study_slips += (study_slips.empty() ? "" : " / ") + fmt(slip_s, 0);
    }
    const bool falling = slips[0] > slips[1] && slips[1] > slips[2];
    checkRelation(c, "table3.case" + std::to_string(cs) + ".slip_falls", "Table 3",
                  "case " + std::to_string(cs) + ": slip falls as T rises (0 > 20 > 50 N m)", "falling: " + study_slips + " %",
                  fmt(slips[0]) + " / " + fmt(slips[1]) + " / " + fmt(slips[2]) + " %", falling);
  }
  t3out.close();
  plot(c, "slip_vs_eta",
       "set xlabel 'eta (N)'\nset ylabel 'steady slip (%)'\nset key left top\nset title 'Table 3: slip vs eta'\n"
       "plot '" + t3dat + "' using 3:4 with points pt 7 ps 1.5 title 'study', '" + t3dat +
           "' using 5:6 with points pt 5 ps 1.5 title 'ours'\n");

  // Section 6.
  c.body << "\n## Section 6: drawbar-pull tests at about 60 % slip (winch 0.027 m/s, soil A)\n\n"
            "Steady window 5–10 s. Check: eta orders as in the study, Rear > Front > Front + torque. The study's values "
            "(section 6.1; Table 5 is a different experiment) are for comparison only.\n\n"
            "| configuration | study eta 6.1 (N) | study eta Table 5 (N) | ours eta (N) | ours slip (%) | drawbar pull = winch tension (N) |\n"
            "| --- | --- | --- | --- | --- | --- |\n";
  const std::map<std::string, std::pair<std::string, std::string>> s6study = {
      {"rear", {"139", "141"}}, {"front", {"113", "125"}}, {"front-9Nm", {"97", "70"}},
      {"front-25Nm", {"69", "-"}}, {"front-32Nm", {"-", "63"}}};
  const std::string s6dat = (c.out / "plots" / "drawbar_vs_eta.dat").string();
  std::ofstream s6out(s6dat);
  for (const auto& s : s6) {
    const RunResult& r = c.results["section6-" + s];
    c.body << "| " << s << " | " << s6study.at(s).first << " | " << s6study.at(s).second << " | " << fmt(num(r, "nfd_N"))
           << " | " << fmt(100.0 * num(r, "mean_slip")) << " | " << fmt(num(r, "winch_tension_N")) << " |\n";
    s6out << num(r, "nfd_N") << ' ' << num(r, "winch_tension_N") << " \"" << s << "\"\n";
  }
  s6out.close();
  const double e_rear = num(c.results["section6-rear"], "nfd_N"), e_front = num(c.results["section6-front"], "nfd_N");
  checkRelation(c, "section6.rear_gt_front", "Section 6", "eta Rear_Config > eta Front_Config", "139 > 113",
                fmt(e_rear) + " vs " + fmt(e_front), e_rear > e_front);
  for (std::size_t i = 2; i < s6.size(); ++i) {
    const double e = num(c.results["section6-" + s6[i]], "nfd_N");
    checkRelation(c, "section6.front_gt_" + s6[i], "Section 6", "eta Front_Config > eta " + s6[i],
                  "Front > Front + torque", fmt(e_front) + " vs " + fmt(e), e_front > e);
  }
  plot(c, "drawbar_vs_eta",
       "set xlabel 'eta (N)'\nset ylabel 'drawbar pull (N)'\nset title 'Section 6: drawbar pull vs eta at 60 % slip'\n"
       "plot '" + s6dat + "' using 1:2 with points pt 7 ps 1.5 notitle, '' using 1:2:3 with labels offset 1,1 notitle\n");

  // Fig. 9.
  c.body << "\n## Fig. 9: eta and maximum slope (soil A, 22.5 kg payload, eta at 10 deg)\n\n"
            "Tolerance: ±20 % of the study's values. Max slope: largest slope with steady slip ≤ 90 %, bisection to 0.1 deg.\n\n"
            "| configuration | study eta (N) | ours eta (N) | study max slope (deg) | ours max slope (deg) |\n"
            "| --- | --- | --- | --- | --- |\n";
  const struct { const char* name; const char* key; } f9[] = {{"fig9-default", "default"},
                                                              {"fig9-com-forward-60Nm", "com_forward_plus_60Nm_each_side_bogie"}};
  for (const auto& f : f9) {
    const auto& st = paper.at("fig9").at(f.key);
    const double eta = num(c.results[f.name], "nfd_N");
    checkRel(c, std::string(f.name) + ".eta", "Fig. 9", std::string(f.name) + ": eta (N)", st.at("nfd_N").get<double>(),
             eta, 0.20, 0.0, "±20 %");
    double ms = NAN;
    if (!o.quick) {
      ms = c.results[std::string(f.name) + "-max-slope"].max_slope_deg;
      // The bisection range ends at 45 deg: a result there means "climbs all of it".
      if (ms >= 45.0) c.body << "\n(" << f.name << ": steady slip stayed <= 90 % up to the 45 deg end of the search range.)\n";
      checkRel(c, std::string(f.name) + ".max_slope", "Fig. 9", std::string(f.name) + ": max slope (deg)",
               st.at("max_slope_deg").get<double>(), ms, 0.20, 0.0, "±20 %");
    }
    c.body << "| " << f.name << " | " << fmt(st.at("nfd_N").get<double>()) << " | " << fmt(eta) << " | "
           << fmt(st.at("max_slope_deg").get<double>()) << " | " << (o.quick ? "not run (--quick)" : fmt(ms)) << " |\n";
  }

  if (!o.quick) {
    // Section 5 and the online test: time histories.
    c.body << "\n## Section 5: torque steps 0 -> 20 -> 50 N m at 3 s / 5 s (Table 2 case 2)\n\n"
              "Study: slip 87 % / 60 % / 53 %, eta 153 N / 100 N at T = 0 / 20.\n";
    for (const char* n : {"section5-torque-step", "section6-online-16-32"}) {
      const fs::path dat = c.out / "plots" / (std::string(n) + ".dat");
      if (writeHistory(fs::path(c.results[n].dir) / "timeseries.csv", dat)) {
        plot(c, std::string(n) + "-history",
             "set xlabel 'time (s)'\nset ylabel 'eta (N)'\nset y2label 'mean slip (%)'\nset y2tics\nset ytics nomirror\n"
             "set title '" + std::string(n) + ": eta and slip'\nplot '" + dat.string() +
                 "' using 1:2 with lines lw 2 title 'eta (N)', '' using 1:3 axes x1y2 with lines lw 2 title 'slip (%)', "
                 "'' using 1:5 with lines dt 2 title 'bogie torque (N m)'\n");
      } else {
        c.body << "\n(no time series for " << n << ": the run failed or wrote no CSV)\n";
      }
      if (std::string(n) == "section6-online-16-32") break;
      c.body << "\n## Section 6.2: online torque steps 0 -> 16 -> 32 N m (Front_Config, steps compressed to 5 s / 9 s)\n";
    }
    // Remaining studies: numbers only.
    c.body << "\n## Section 3 payload sweep, Table 6 slopes, payload study, multipass runs (numbers, no tolerance)\n\n"
              "| run | eta (N) | slip (%) | drawbar pull / winch tension (N) | wheel F_n FL FR ML MR RL RR (N) |\n"
              "| --- | --- | --- | --- | --- |\n";
    std::vector<std::string> rest = {"fig9-default"};
    for (double x : payload_x) rest.push_back("payload-sweep-x" + fmt(x, 1));
    for (const char* n : {"table6-slope1", "table6-slope2", "table6-slope3", "payload-22.5kg-soilB-7.5deg",
                          "payload-45kg-soilB-7.5deg", "multipass-passive-soilA-slip60", "multipass-optimal-soilA-slip60",
                          "multipass-passive-soilB-slip50", "multipass-optimal-soilB-slip50"}) {
      rest.push_back(n);
    }
    for (const auto& n : rest) {
      const RunResult& r = c.results[n];
      std::string fn = "n/a";
      if (r.ok && r.summary.contains("wheel_normal_forces_N")) {
        fn.clear();
        for (const auto& v : r.summary["wheel_normal_forces_N"]) fn += (fn.empty() ? "" : " ") + fmt(v.get<double>(), 0);
      }
      const double pull = r.ok && r.summary.value("winch_tension_N", 0.0) != 0.0 ? num(r, "winch_tension_N")
                                                                                 : num(r, "drawbar_pull_N");
      c.body << "| " << (n == "fig9-default" ? "payload-sweep-x0.0 (= fig9-default)" : n) << " | " << fmt(num(r, "nfd_N"))
             << " | " << fmt(100.0 * num(r, "mean_slip")) << " | " << fmt(pull) << " | " << fn << " |\n";
    }
    c.body << "\nStudy (section 3): lower eta needs lower slip to climb; max slope correlates with eta.\n";
  }

  // 3. Plots, then the report.
  if (c.gnuplot) {
    std::vector<WorkerJob> jobs;
    for (const auto& s : c.plot_scripts) jobs.push_back({{"gnuplot", s}, s + ".log", "", s});
    runWorkers(jobs, o.jobs);
  }
  for (const auto& [name, r] : c.results) {
    if (!r.ok) c.body << "\n**Run " << name << " failed**: see " << r.dir << "/log.txt.\n";
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t passed = 0;
  for (const auto& k : c.checks) passed += k.pass ? 1 : 0;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::ofstream md(c.out / "validation.md");
  md << "# Validation: reproducing the study\n\n"
     << "Generated by `rovercosim reproduce" << (o.quick ? " --quick" : "") << "` from commit `" << o.commit << "` on " << date
     << "; " << c.results.size() << " simulations on " << o.jobs << " worker processes, " << fmt(wall, 0)
     << " s wall time on this machine. Study numbers: shared/reference/paper.json. One parameter set for all studies "
        "(docs/calibration.md).\n\n"
     << "**" << passed << " of " << c.checks.size() << " results inside their tolerance"
     << (passed == c.checks.size() ? ".**" : "; every MISS below is a real miss (tolerances as in issue 7, not loosened).**")
     << "\n\n| result | study value | ours | difference | tolerance | status |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& k : c.checks) {
    md << "| " << k.study << ": " << k.result << " | " << k.study_value << " | " << k.ours << " | " << k.difference << " | "
       << k.tolerance << " | " << (k.pass ? "PASS" : "**MISS**") << " |\n";
  }
  md << c.body.str();
  if (!c.gnuplot) md << "\n(gnuplot not found: plots were not rendered; the .gp scripts are in plots/.)\n";
  md.close();
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& k : c.checks) {
    checks.push_back({{"id", k.id}, {"study", k.study}, {"result", k.result}, {"study_value", k.study_value},
                      {"ours", k.ours}, {"difference", k.difference}, {"tolerance", k.tolerance}, {"pass", k.pass}});
  }
  c.data["checks"] = checks;
  c.data["commit"] = o.commit;
  c.data["date"] = date;
  c.data["wall_time_s"] = wall;
  c.data["quick"] = o.quick;
  std::ofstream(c.out / "results.json") << c.data.dump(1) << '\n';
  std::cerr << "reproduce: " << passed << " of " << c.checks.size() << " results inside tolerance; wrote "
            << (c.out / "validation.md").string() << " in " << fmt(wall, 0) << " s\n";
  return c.checks;
}

}  // namespace rovercosim::services
