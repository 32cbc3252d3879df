// Sections made of our simulations: Table 3, section 6, Fig. 9, the time histories of sections
// 5 and 6.2, and the runs reported as numbers only.
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "rovercosim/logger/gnuplot.hpp"
#include "rovercosim/logger/plots.hpp"
#include "rovercosim/messages/rover.hpp"
#include "rovercosim/runtime/run_setup.hpp"
#include "sections.hpp"

namespace rovercosim::study::detail {
namespace {

namespace fs = std::filesystem;

std::vector<int> table3Cases(const Inputs& in) { return in.quick ? std::vector<int>{2} : std::vector<int>{1, 2, 3}; }

/// Section 6's configurations (run name suffix), the reduced set first.
std::vector<std::string> section6Configs(const Inputs& in) {
  std::vector<std::string> s6 = {"rear", "front", "front-9Nm"};
  if (!in.quick) s6.insert(s6.end(), {"front-25Nm", "front-32Nm"});
  return s6;
}

/// The study's eta for a section 6 configuration: section 6.1's simulations and Table 5's
/// experiments ("-" where the study has none).
std::pair<std::string, std::string> section6Study(const nlohmann::json& s6, const std::string& config) {
  const std::string mass = config.rfind("rear", 0) == 0 ? "Rear" : "Front";
  const std::size_t nm = config.find("Nm");
  const int torque = nm == std::string::npos ? 0 : std::stoi(config.substr(config.find('-') + 1));
  const std::string key = mass + "_Config" + (torque ? "+" + std::to_string(torque) + "Nm" : "");
  const auto& sim = s6.at("configs_nfd_N");
  std::string sim_text = sim.contains(key) ? fmt(sim.at(key).get<double>(), 0) : "-";
  std::string exp_text = "-";
  for (const auto& row : s6.at("table5").at("rows")) {
    if (row[1].get<std::string>() == mass && row[2].get<int>() == torque) exp_text = fmt(row[3].get<double>(), 0);
  }
  return {sim_text, exp_text};
}

/// A time history for plotting: the data and the y ranges its curves take after settling.
struct History {
  std::string data;
  double first_time_s = 0.0;
  logger::ValueRange y1;  ///< eta and bogie torque [N, N m]
  logger::ValueRange y2;  ///< mean slip [%]
};

/// Every 20th step of a run's timeseries.csv: time, eta, mean slip (%), winch tension, bogie
/// torque (starboard actuator); the y ranges from the rows at or after `settled_s` (the settling
/// transient would set the axes and flatten the rest). Throws std::invalid_argument naming a
/// column the recording lacks.
History historyData(const std::string& csv_path, double settled_s) {
  std::ifstream in(csv_path);
  if (!in) throw std::invalid_argument(csv_path + ": no time series (the run failed or wrote no CSV)");
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  {
    std::stringstream s(header);
    for (std::string n; std::getline(s, n, ',');) names.push_back(n);
  }
  std::vector<std::size_t> col;
  for (const auto& wanted : historyColumns()) {
    const auto it = std::find(names.begin(), names.end(), wanted);
    if (it == names.end()) throw std::invalid_argument(csv_path + ": no column " + wanted);
    col.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  History h;
  std::ostringstream out;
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
    for (int w = 0; w < kWheelCount; ++w) slip += v[col[2 + w]];
    slip /= kWheelCount;
    out << v[col[0]] << ' ' << v[col[1]] << ' ' << 100.0 * slip << ' ' << v[col[2 + kWheelCount]] << ' '
        << v[col[3 + kWheelCount]] << '\n';
    if (row == 0) h.first_time_s = v[col[0]];
    if (v[col[0]] < settled_s) continue;
    h.y1.add(v[col[1]]);
    h.y1.add(v[col[3 + kWheelCount]]);
    h.y2.add(100.0 * slip);
  }
  h.data = out.str();
  return h;
}

/// The settle_s of a suite run's scenario (the run's own variant file when it has one); none
/// when it cannot be read: then nothing is shaded and the axes take in every step.
std::optional<double> settleOf(const Inputs& in, const std::string& run) {
  for (const StudyRun& r : studyRuns()) {
    if (r.name != run) continue;
    const fs::path scenario = r.set.empty() ? fs::path(in.suite_dir) / (r.scenario + ".json")
                                            : fs::path(in.run(run).dir).parent_path() / (run + ".json");
    try {
      return runtime::setupFromScenarioFile(scenario.string()).settle_s;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

/// Section 5 / 6.2 figure of a run: eta, slip and bogie torque vs time, the settling, the release
/// and the steady window of its summary shaded (as in the run's own plots), the y axes set by
/// the data after them.
PlotSpec historyPlot(const Inputs& in, const std::string& run) {
  const std::string path = in.plots_dir + "/" + run + ".dat";
  logger::RunSpans spans;
  if (const auto settle_s = settleOf(in, run)) {
    spans.settle_s = *settle_s;
    spans.settled_s = *settle_s + logger::kReleaseTransient_s;
  }
  const History h = historyData(in.run(run).dir + "/timeseries.csv", spans.settled_s);
  spans.first_s = h.first_time_s;
  const nlohmann::json& summary = in.run(run).summary;
  if (summary.contains("steady_state")) {
    spans.steady_start_s = summary["steady_state"].value("start_s", 0.0);
    spans.steady_end_s = summary["steady_state"].value("end_s", 0.0);
  }
  for (const auto& w : summary.value("windows", nlohmann::json::array())) {
    const nlohmann::json ss = w.value("steady_state", nlohmann::json::object());
    spans.windows.push_back({w.value("name", std::string()), ss.value("start_s", 0.0), ss.value("end_s", 0.0)});
  }
  const std::string shades = logger::gnuplotRunShading({spans});
  return PlotSpec{run + "-history", {{path, h.data}},
                  "set xlabel 'time (s)'\nset ylabel 'eta (N)'\nset y2label 'mean slip (%)'\nset y2tics\nset ytics nomirror\n"
                  "set key below horizontal\n"
                  "set yrange " + logger::gnuplotRange(h.y1) + "\nset y2range " + logger::gnuplotRange(h.y2) + "\n" +
                      shades + "set title '" + run + ": eta and slip'\nplot '" + path + "' using 1:2 with lines lw 2 " +
                      logger::gnuplotLineStyle(0) + " title 'eta (N)', '' using 1:3 axes x1y2 with lines lw 2 " +
                      logger::gnuplotLineStyle(1) + " title 'slip (%)', '' using 1:5 with lines " +
                      logger::gnuplotLineStyle(2, 2) + " title 'bogie torque (N m)'\n"};
}

}  // namespace

const std::vector<std::string>& historyColumns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c = {"time_s", "nfd_N"};
    for (auto w : kWheelNames) c.push_back(std::string(w) + "_slip");
    c.push_back("winch_tension_N");
    c.push_back(std::string(kBogieNames[0]) + "_torque_Nm");  // both side bogies carry the same torque
    return c;
  }();
  return cols;
}

Section table3(const Inputs& in) {
  Section s;
  std::ostringstream md, dat;
  md << "\n## Table 3: slope climbing on the Table 2 slopes, T = 0, 20, 50 N m\n\n"
        "Steady window 4–8 s. Tolerance: eta within ±20 % or ±10 N (whichever is larger); slip within ±15 percentage "
        "points; slip falling as T rises. Our slip is the mean of the six wheel slips.\n\n"
        "| case | T (N m) | study eta (N) | ours eta (N) | study slip (%) | ours slip (%) | rover slip (%) |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n";
  dat << "# case T study_eta study_slip ours_eta ours_slip\n";
  for (int cs : table3Cases(in)) {
    std::array<double, 3> slips{};
    std::string study_slips;
    int k = 0;
    for (const auto& row : in.paper.at("table3_slope_climbing").at("rows")) {
      if (row[0].get<int>() != cs) continue;
      const int t = row[1].get<int>();
      const double eta_s = row[2].get<double>(), slip_s = row[3].get<double>();
      const std::string n = "table3-case" + std::to_string(cs) + "-T" + std::to_string(t);
      const double eta = in.num(n, "nfd_N"), slip = 100.0 * in.num(n, "mean_slip");
      const std::string id = "table3.case" + std::to_string(cs) + ".T" + std::to_string(t);
      const std::string what = "case " + std::to_string(cs) + ", T = " + std::to_string(t) + " N m: ";
      s.checks.push_back(checkRel(id + ".eta", "Table 3", what + "eta (N)", eta_s, eta, 0.20, 10.0, "±20 % or ±10 N"));
      s.checks.push_back(checkAbs(id + ".slip", "Table 3", what + "slip (%)", slip_s, slip, 15.0, "±15 pp"));
      md << "| " << cs << " | " << t << " | " << fmt(eta_s) << " | " << fmt(eta) << " | " << fmt(slip_s, 0) << " | "
         << fmt(slip) << " | " << fmt(100.0 * in.num(n, "rover_slip")) << " |\n";
      dat << cs << ' ' << t << ' ' << eta_s << ' ' << slip_s << ' ' << eta << ' ' << slip << '\n';
      slips[k++] = slip;
      study_slips += (study_slips.empty() ? "" : " / ") + fmt(slip_s, 0);
    }
    const bool falling = slips[0] > slips[1] && slips[1] > slips[2];
    s.checks.push_back(checkRelation("table3.case" + std::to_string(cs) + ".slip_falls", "Table 3",
                                     "case " + std::to_string(cs) + ": slip falls as T rises (0 > 20 > 50 N m)",
                                     "falling: " + study_slips + " %",
                                     fmt(slips[0]) + " / " + fmt(slips[1]) + " / " + fmt(slips[2]) + " %", falling));
  }
  const std::string path = in.plots_dir + "/slip_vs_eta.dat";
  s.plots.push_back({"slip_vs_eta", {{path, dat.str()}},
                     "set xlabel 'eta (N)'\nset ylabel 'steady slip (%)'\nset key left top\nset title 'Table 3: slip vs eta'\n"
                     "plot '" + path + "' using 3:4 with points pt 7 ps 1.5 title 'study', '" + path +
                         "' using 5:6 with points pt 5 ps 1.5 title 'ours'\n"});
  md << plotImage("slip_vs_eta");
  s.markdown = md.str();
  return s;
}

Section section6(const Inputs& in) {
  Section s;
  const auto& study = in.paper.at("section6_drawbar_pull_tests");
  std::ostringstream md, dat;
  md << "\n## Section 6: drawbar-pull tests at about " << fmt(100.0 * study.at("slip_approx").get<double>(), 0)
     << " % slip (winch " << fmt(study.at("v_t_m_s").get<double>(), 3) << " m/s, soil "
     << study.at("soil_for_simulation").get<std::string>() << ")\n\n"
        "Steady window 5–10 s. Check: eta orders as in the study, Rear > Front > Front + torque. The study's values "
        "(section 6.1; Table 5 is a different experiment) are for comparison only.\n\n"
        "| configuration | study eta 6.1 (N) | study eta Table 5 (N) | ours eta (N) | ours slip (%) | drawbar pull = winch tension (N) |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
  const std::vector<std::string> configs = section6Configs(in);
  for (const auto& c : configs) {
    const std::string n = "section6-" + c;
    const auto [sim, exp] = section6Study(study, c);
    md << "| " << c << " | " << sim << " | " << exp << " | " << fmt(in.num(n, "nfd_N")) << " | "
       << fmt(100.0 * in.num(n, "mean_slip")) << " | " << fmt(in.num(n, "winch_tension_N")) << " |\n";
    dat << in.num(n, "nfd_N") << ' ' << in.num(n, "winch_tension_N") << " \"" << c << "\"\n";
  }
  const double e_rear = in.num("section6-rear", "nfd_N"), e_front = in.num("section6-front", "nfd_N");
  s.checks.push_back(checkRelation("section6.rear_gt_front", "Section 6", "eta Rear_Config > eta Front_Config",
                                   section6Study(study, "rear").first + " > " + section6Study(study, "front").first,
                                   fmt(e_rear) + " vs " + fmt(e_front), e_rear > e_front));
  for (std::size_t i = 2; i < configs.size(); ++i) {
    const double e = in.num("section6-" + configs[i], "nfd_N");
    s.checks.push_back(checkRelation("section6.front_gt_" + configs[i], "Section 6", "eta Front_Config > eta " + configs[i],
                                     "Front > Front + torque", fmt(e_front) + " vs " + fmt(e), e_front > e));
  }
  const std::string path = in.plots_dir + "/drawbar_vs_eta.dat";
  s.plots.push_back({"drawbar_vs_eta", {{path, dat.str()}},
                     "set xlabel 'eta (N)'\nset ylabel 'drawbar pull (N)'\nset title 'Section 6: drawbar pull vs eta at 60 % slip'\n"
                     "plot '" + path + "' using 1:2 with points pt 7 ps 1.5 notitle, '' using 1:2:3 with labels offset 1,1 notitle\n"});
  md << plotImage("drawbar_vs_eta");
  s.markdown = md.str();
  return s;
}

Section fig9(const Inputs& in) {
  Section s;
  std::ostringstream md;
  md << "\n## Fig. 9: eta and maximum slope (soil " << in.paper.at("section3").at("soil").get<std::string>() << ", "
     << fmt(in.paper.at("section3").at("payload_kg").get<double>()) << " kg payload, eta at "
     << fmt(in.paper.at("section3").at("slope_deg").get<double>(), 0) << " deg)\n\n"
        "Tolerance: ±20 % of the study's values. Max slope: largest slope with steady slip ≤ 90 %, bisection to 0.1 deg.\n\n"
        "| configuration | study eta (N) | ours eta (N) | study max slope (deg) | ours max slope (deg) |\n"
        "| --- | --- | --- | --- | --- |\n";
  const struct { const char* name; const char* key; } configs[] = {
      {"fig9-default", "default"}, {"fig9-com-forward-60Nm", "com_forward_plus_60Nm_each_side_bogie"}};
  std::string notes;
  for (const auto& f : configs) {
    const auto& st = in.paper.at("fig9").at(f.key);
    const std::string name = f.name;
    s.checks.push_back(checkRel(name + ".eta", "Fig. 9", name + ": eta (N)", st.at("nfd_N").get<double>(),
                                in.num(name, "nfd_N"), 0.20, 0.0, "±20 %"));
    double ms = NAN;
    if (!in.quick) {
      ms = in.run(name + "-max-slope").max_slope_deg;
      // The bisection range ends at 45 deg: a result there means "climbs all of it".
      if (ms >= 45.0) notes += "\n(" + name + ": steady slip stayed <= 90 % up to the 45 deg end of the search range.)\n";
      s.checks.push_back(checkRel(name + ".max_slope", "Fig. 9", name + ": max slope (deg)",
                                  st.at("max_slope_deg").get<double>(), ms, 0.20, 0.0, "±20 %"));
    }
    md << "| " << name << " | " << fmt(st.at("nfd_N").get<double>()) << " | " << fmt(in.num(name, "nfd_N")) << " | "
       << fmt(st.at("max_slope_deg").get<double>()) << " | " << (in.quick ? "not run (--quick)" : fmt(ms)) << " |\n";
  }
  s.markdown = md.str() + notes;
  return s;
}

Section timeHistories(const Inputs& in) {
  Section s;
  if (in.quick) return s;
  const auto& s5 = in.paper.at("section5_time_history_case2");
  const auto& steps = s5.at("torque_steps");
  std::ostringstream md;
  md << "\n## Section 5: torque steps 0 -> " << fmt(steps[0][1].get<double>(), 0) << " -> "
     << fmt(steps[1][1].get<double>(), 0) << " N m at " << fmt(steps[0][0].get<double>(), 0) << " s / "
     << fmt(steps[1][0].get<double>(), 0) << " s (Table 2 case 2)\n\n"
     << "Study: slip " << fmt(s5.at("slip_pct_T0").get<double>(), 0) << " % / " << fmt(s5.at("slip_pct_T20").get<double>(), 0)
     << " % / " << fmt(s5.at("slip_pct_T50").get<double>(), 0) << " %, eta " << fmt(s5.at("nfd_N_T0").get<double>(), 0)
     << " N / " << fmt(s5.at("nfd_N_T20").get<double>(), 0) << " N at T = 0 / 20.\n";
  const auto history = [&](const std::string& run) {
    try {
      const PlotSpec p = historyPlot(in, run);
      s.plots.push_back(p);
      md << plotImage(p.name);
    } catch (const std::invalid_argument& e) {
      md << "\n(no time series for " << run << ": " << e.what() << ")\n";
    }
  };
  history("section5-torque-step");
  const auto& online = in.paper.at("section6_drawbar_pull_tests").at("online_test").at("torque_steps");
  md << "\n## Section 6.2: online torque steps 0 -> " << fmt(online[0][1].get<double>(), 0) << " -> "
     << fmt(online[1][1].get<double>(), 0) << " N m (Front_Config; the study steps at "
     << fmt(online[0][0].get<double>(), 0) << " s / " << fmt(online[1][0].get<double>(), 0)
     << " s, our run compresses the steps into a shorter run)\n";
  history("section6-online-16-32");
  s.markdown = md.str();
  return s;
}

Section otherRuns(const Inputs& in) {
  Section s;
  if (in.quick) return s;
  std::ostringstream md;
  md << "\n## Section 3 payload sweep, Table 6 slopes, payload study, multipass runs (numbers, no tolerance)\n\n"
        "| run | eta (N) | slip (%) | drawbar pull / winch tension (N) | wheel F_n FL FR ML MR RL RR (N) |\n"
        "| --- | --- | --- | --- | --- |\n";
  std::vector<std::string> rest = {"fig9-default"};
  for (const auto& r : studyRuns()) {
    if (r.kind == JobKind::kRun && !r.quick && !r.csv && r.name.rfind("table3-", 0) != 0 && r.name.rfind("section6-", 0) != 0) {
      rest.push_back(r.name);
    }
  }
  for (const auto& n : rest) {
    const RunResult& r = in.run(n);
    std::string fn = "n/a";
    if (r.ok && r.summary.contains("wheel_normal_forces_N")) {
      fn.clear();
      for (const auto& v : r.summary["wheel_normal_forces_N"]) fn += (fn.empty() ? "" : " ") + fmt(v.get<double>(), 0);
    }
    const double pull = r.ok && r.summary.value("winch_tension_N", 0.0) != 0.0 ? in.num(n, "winch_tension_N")
                                                                               : in.num(n, "drawbar_pull_N");
    md << "| " << (n == "fig9-default" ? "payload-sweep-x0.0 (= fig9-default)" : n) << " | " << fmt(in.num(n, "nfd_N"))
       << " | " << fmt(100.0 * in.num(n, "mean_slip")) << " | " << fmt(pull) << " | " << fn << " |\n";
  }
  md << "\nStudy (section 3): " << in.paper.at("section3").at("finding").get<std::string>() << ".\n";
  s.markdown = md.str();
  return s;
}

}  // namespace rovercosim::study::detail
