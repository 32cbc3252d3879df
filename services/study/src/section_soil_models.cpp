// Section "soil models side by side": Table 3 case 2 (T = 0 / 20 / 50 N m) and the section 6
// drawbar-pull tests with each built-in soil model (docs/terrain.md). Numbers only: the study
// used the Wong–Reece model, so neither `scm` nor `table` has a study value to meet.
#include <sstream>

#include "rovercosim/terrain/soil_model.hpp"
#include "sections.hpp"

namespace rovercosim::study::detail {
namespace {

/// The runs of the section: the study's test (its Wong–Reece run of the suite) and the variant
/// name for another model.
struct Test {
  std::string base;   ///< the suite's run (Wong–Reece)
  std::string label;  ///< in the report
};

const std::vector<Test>& tests() {
  static const std::vector<Test> t = {{"table3-case2-T0", "Table 3 case 2, T = 0 N m"},
                                      {"table3-case2-T20", "Table 3 case 2, T = 20 N m"},
                                      {"table3-case2-T50", "Table 3 case 2, T = 50 N m"},
                                      {"section6-rear", "section 6, Rear_Config"},
                                      {"section6-front", "section 6, Front_Config"}};
  return t;
}

/// The soil a test's table is measured on (the scenario's soil).
std::string soilOf(const std::string& base) { return base.rfind("table3-case2", 0) == 0 ? "table2-case2" : "A"; }

}  // namespace

const std::vector<std::string>& soilModelNames() {
  static const std::vector<std::string> m = [] {
    std::vector<std::string> names;
    for (const auto& [kind, name] : terrain::kSoilModelNames) names.emplace_back(name);
    return names;
  }();
  return m;
}

std::string soilModelRun(const std::string& model, const std::string& base) {
  return model == terrain::soilModelName(terrain::SoilModelKind::kWongReece) ? base : "soil-models-" + model + "-" + base;
}

std::string wheelTableJob(const std::string& soil) { return "wheel-table-" + soil; }

void addSoilModelRuns(std::vector<StudyRun>& runs) {
  for (const char* soil : {"table2-case2", "A"}) {
    StudyRun t;
    t.name = wheelTableJob(soil);
    t.kind = JobKind::kWheelTable;
    t.soil = soil;
    t.quick = true;
    runs.push_back(t);
  }
  for (const Test& t : tests()) {
    StudyRun scm{soilModelRun("scm", t.base), t.base, JobKind::kRun, true, false, {{"terrain.model", "scm"}}, ""};
    runs.push_back(scm);
    // The table the `wheel` job wrote (runs/NAME/table.csv), relative to the variant in runs/.
    StudyRun table{soilModelRun("table", t.base), t.base, JobKind::kRun, true, false,
                   {{"terrain.model", "table"}, {"terrain.table.file", wheelTableJob(soilOf(t.base)) + "/table.csv"}}, ""};
    runs.push_back(table);
  }
}

Section soilModels(const Inputs& in) {
  Section s;
  std::ostringstream md, slope, pull;
  md << "\n## Soil models side by side (numbers, no tolerance)\n\n"
        "The same rover, controller and scenarios on each built-in soil model (docs/terrain.md): `wong-reece` (the "
        "study's model, the runs above), `scm` (a deformable grid at its default 10 mm spacing, plain Bekker–Janosi "
        "parameters of the scenario's soil, not calibrated), `table` (a table written by `rovercosim wheel "
        "--table-out` from the Wong–Reece single wheel, slips -1..1, loads 25..700 N, 3 passes). Sinkage: front / "
        "middle / rear left wheel, as each model reports it (scm: below the soil surface ahead of the wheel, so a "
        "wheel in a rut reports less).\n\n"
        "| test | model | eta (N) | slip (%) | drawbar pull (N) | sinkage FL / ML / RL (mm) |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
  slope << "# T_Nm";
  for (const auto& m : soilModelNames()) slope << ' ' << m << "_slip_pct " << m << "_eta_N";
  slope << '\n';
  pull << "# config, then the winch tension (N) per model:";
  for (const auto& m : soilModelNames()) pull << ' ' << m;
  pull << '\n';
  nlohmann::json data = nlohmann::json::object();
  for (const Test& t : tests()) {
    const bool winch = t.base.rfind("section6-", 0) == 0;
    if (!winch) slope << t.base.substr(t.base.find("-T") + 2);
    if (winch) pull << t.base.substr(9);
    for (const auto& m : soilModelNames()) {
      const std::string n = soilModelRun(m, t.base);
      const double eta = in.num(n, "nfd_N"), slip = 100.0 * in.num(n, "mean_slip");
      const double dp = in.num(n, winch ? "winch_tension_N" : "drawbar_pull_N");
      std::string sink = "n/a";
      const RunResult& r = in.run(n);
      if (r.ok && r.summary.contains("wheel_sinkage_m")) {
        const auto& z = r.summary["wheel_sinkage_m"];
        sink = fmt(1000.0 * z[0].get<double>()) + " / " + fmt(1000.0 * z[2].get<double>()) + " / " +
               fmt(1000.0 * z[4].get<double>());
      }
      md << "| " << t.label << " | " << m << " | " << fmt(eta) << " | " << fmt(slip) << " | " << fmt(dp) << " | " << sink
         << " |\n";
      data["soil_models"][t.base][m] = {{"nfd_N", eta}, {"slip_pct", slip}, {"drawbar_pull_N", dp}, {"run", n}};
      (winch ? pull : slope) << ' ' << (winch ? dp : slip);
      if (!winch) slope << ' ' << eta;
    }
    (winch ? pull : slope) << '\n';
  }
  md << "\nDrawbar pull: of the section 6 tests the winch tension; of the slope runs the sum of the wheels' drawbar "
        "pulls, which on a steady climb balances the slope's pull on the rover whatever the model.\n";
  const std::string slope_path = in.plots_dir + "/soil_models_slope.dat", pull_path = in.plots_dir + "/soil_models_drawbar.dat";
  std::string plot = "set xlabel 'bogie torque T (N m)'\nset ylabel 'steady slip (%)'\nset y2label 'eta (N)'\nset y2tics\n"
                     "set ytics nomirror\nset key outside right\nset title 'Table 3 case 2 by soil model'\nplot ";
  for (std::size_t i = 0; i < soilModelNames().size(); ++i) {
    const std::string& m = soilModelNames()[i];
    plot += (i ? ", " : "") + std::string("'") + slope_path + "' using 1:" + std::to_string(2 + 2 * i) +
            " with linespoints lw 2 lc " + std::to_string(i + 1) + " title '" + m + " slip', '' using 1:" +
            std::to_string(3 + 2 * i) + " axes x1y2 with linespoints dt 2 lc " + std::to_string(i + 1) + " title '" + m +
            " eta'";
  }
  s.plots.push_back({"soil_models_slope", {{slope_path, slope.str()}}, plot + "\n"});
  std::string bars = "set ylabel 'drawbar pull = winch tension (N)'\nset title 'Section 6 drawbar-pull tests by soil model'\n"
                     "set style data histograms\nset style histogram clustered\nset style fill solid 0.8\nset yrange [0:*]\n"
                     "set key left top\nplot ";
  for (std::size_t i = 0; i < soilModelNames().size(); ++i) {
    bars += (i ? ", " : "") + std::string("'") + pull_path + "' using " + std::to_string(2 + i) +
            (i ? "" : ":xtic(1)") + " title '" + soilModelNames()[i] + "'";
  }
  s.plots.push_back({"soil_models_drawbar", {{pull_path, pull.str()}}, bars + "\n"});
  md << plotImage("soil_models_slope") << plotImage("soil_models_drawbar");
  s.markdown = md.str();
  s.data = data;
  return s;
}

}  // namespace rovercosim::study::detail
