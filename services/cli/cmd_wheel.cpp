// `rovercosim wheel`: quasi-static single-wheel study (docs/product.md §2.1, §5). For each pass, slip
// and load it solves F_n(z) = load and reports sinkage, entry angle, drawbar pull and resisting
// torque; with --fit, a least-squares polynomial F_D(F_n) per pass and slip.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "rovercosim/controller/polynomial.hpp"
#include "rovercosim/runtime/files.hpp"
#include "rovercosim/runtime/soil_loader.hpp"
#include "rovercosim/terrain/table_model.hpp"
#include "rovercosim/study/sweep.hpp"
#include "rovercosim/terrain/wong_reece_wheel.hpp"

namespace rovercosim::cli {
namespace {

struct WheelOptions {
  std::string soil = "A";
  std::string slips = "0.5";
  std::string loads = "100:600:50";
  int passes = 1;
  bool fixed_moduli = false;  ///< multipass updates c and K only (MultipassParams::update_moduli)
  int fit_degree = -1;
  bool json = false;
  double radius_m = 0.175;
  double width_m = 0.15;
  double c1 = terrain::ContactModelParams{}.c1;  // the calibrated defaults
  double c2 = terrain::ContactModelParams{}.c2;
  double theta_m_slip_limit = terrain::ContactModelParams{}.theta_m_slip_limit;
  std::string table_out;  ///< also write the rows as a table for terrain.model "table"
};

/// Values of a list or range option (study/sweep.hpp's syntax), each checked with `valid`.
template <class Valid>
std::vector<double> parseValues(const std::string& text, const std::string& option, Valid&& valid) {
  std::vector<double> values;
  try {
    values = study::parseSweepValues(text, option);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  for (double v : values) {
    if (const std::string why = valid(v); !why.empty()) throw UsageError(option + ": " + why);
  }
  return values;
}

struct Row {
  int pass;
  terrain::QuasiStaticResult q;
};

void printJson(const std::string& soil, const std::vector<Row>& rows, const nlohmann::json& fits) {
  nlohmann::json out;
  out["soil"] = soil;
  out["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    out["rows"].push_back({{"pass", r.pass}, {"slip", r.q.slip}, {"load_N", r.q.load_N},
                           {"sinkage_m", r.q.sinkage_m}, {"entry_angle_rad", r.q.entry_angle_rad},
                           {"drawbar_pull_N", r.q.drawbar_pull_N},
                           {"resisting_torque_Nm", r.q.resisting_torque_Nm}});
  }
  out["fits"] = fits;
  std::cout << out.dump(1) << '\n';
}

void printTable(const std::string& soil, const terrain::WheelParams& wheel, const terrain::ContactModelParams& model,
                const std::vector<Row>& rows, const nlohmann::json& fits) {
  std::printf("# soil %s, wheel r = %.4g m, b = %.4g m, c1 = %.3g, c2 = %.3g, theta_m slip limit = %.3g\n",
              soil.c_str(), wheel.radius_m, wheel.width_m, model.c1, model.c2, model.theta_m_slip_limit);
  std::printf("%4s %7s %9s %10s %15s %14s %19s\n", "pass", "slip", "load_N", "sinkage_m",
              "entry_angle_rad", "drawbar_pull_N", "resisting_torque_Nm");
  for (const auto& r : rows) {
    std::printf("%4d %7.3f %9.2f %10.5f %15.5f %14.3f %19.3f\n", r.pass, r.q.slip, r.q.load_N,
                r.q.sinkage_m, r.q.entry_angle_rad, r.q.drawbar_pull_N, r.q.resisting_torque_Nm);
  }
  for (const auto& f : fits) {
    std::printf("# fit pass %d slip %.3f: F_D =", f["pass"].get<int>(), f["slip"].get<double>());
    const auto& c = f["coefficients"];
    for (std::size_t i = 0; i < c.size(); ++i) {
      std::printf(" %+.6g F_n^%zu", c[i].get<double>(), c.size() - 1 - i);
    }
    std::printf("  (N)\n");
  }
}

/// The rows as a table of the `table` soil model (terrain/table_model.hpp, docs/terrain.md).
void writeTable(const WheelOptions& o, const std::string& soil, const terrain::WheelParams& wheel,
                const terrain::ContactModelParams& model, const std::vector<Row>& rows) {
  std::vector<terrain::WheelTableRow> table;
  for (const auto& r : rows) {
    table.push_back({r.q.slip, r.q.load_N, r.pass, r.q.sinkage_m, r.q.drawbar_pull_N, r.q.resisting_torque_Nm});
  }
  std::ostringstream wheel_text;
  wheel_text << "quasi-static single wheel (rovercosim wheel), soil " << soil << ", wheel r = " << wheel.radius_m
             << " m, b = " << wheel.width_m << " m, c1 = " << model.c1 << ", c2 = " << model.c2
             << ", theta_m slip limit = " << model.theta_m_slip_limit;
  const std::string text = terrain::writeWheelTable(
      table, {wheel_text.str(), "pass p: the soil after p - 1 passes at the same slip (multipass update, Table 7)",
              "driving_torque_Nm: the torque that drives the wheel at this steady state (its resisting torque)"});
  try {
    runtime::writeFileAtomic(o.table_out, text);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--table-out: ") + e.what());
  }
  std::cerr << "wheel: wrote " << table.size() << " rows to " << o.table_out << '\n';
}

int runWheel(const WheelOptions& o) {
  terrain::WheelParams wheel{o.radius_m, o.width_m};
  try {
    wheel.validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    throw UsageError((what.find("radius") != std::string::npos ? "--radius: " : "--width: ") + what);
  }
  terrain::ContactModelParams model;
  model.c1 = o.c1;
  model.c2 = o.c2;
  model.theta_m_slip_limit = o.theta_m_slip_limit;
  model.validate();
  const terrain::SoilParams soil = [&] {
    try {
      return runtime::loadSoil(o.soil);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--soil: ") + e.what());
    }
  }();
  const auto number = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  const std::vector<double> slips = parseValues(o.slips, "--slip", [&](double v) {
    return v >= -1.0 && v <= 1.0 ? std::string() : number(v) + " is outside the allowed range [-1, 1]";
  });
  const std::vector<double> loads = parseValues(o.loads, "--load", [&](double v) {
    return v > 0.0 ? std::string() : number(v) + " N must be > 0";
  });
  if (o.fit_degree >= 0 && static_cast<int>(loads.size()) <= o.fit_degree) {
    throw UsageError("--fit: degree " + std::to_string(o.fit_degree) + " needs more than " +
                     std::to_string(o.fit_degree) + " loads");
  }
  terrain::MultipassParams multipass;
  multipass.update_moduli = !o.fixed_moduli;

  // Compute everything before printing anything: an error never leaves a partial table.
  std::vector<Row> rows;
  nlohmann::json fits = nlohmann::json::array();
  for (int pass = 1; pass <= o.passes; ++pass) {
    for (double s : slips) {
      // Pass i sees the soil after i-1 passes at the same slip.
      std::vector<double> fd;
      for (const auto& q : terrain::quasiStaticCurve(soil, multipass, pass - 1, wheel, model, s, loads)) {
        rows.push_back({pass, q});
        fd.push_back(q.drawbar_pull_N);
      }
      if (o.fit_degree >= 0) {
        fits.push_back({{"pass", pass}, {"slip", s}, {"coefficients", controller::fitPolynomial(loads, fd, o.fit_degree)}});
      }
    }
  }

  if (!o.table_out.empty()) writeTable(o, soil.name, wheel, model, rows);
  if (o.json) {
    printJson(soil.name, rows, fits);
  } else {
    printTable(soil.name, wheel, model, rows, fits);
  }
  return kExitOk;
}

}  // namespace

void registerWheel(CLI::App& app, Action& action) {
  auto opts = std::make_shared<WheelOptions>();
  auto* cmd = app.add_subcommand(
      "wheel", "Quasi-static single wheel on soil: sinkage, entry angle, drawbar pull and "
               "resisting torque for given loads and slips (optionally over several passes)");
  cmd->add_option("--soil", opts->soil,
                  "Soil: built-in A, B, table2-case1..3, table8, or a JSON file with keys "
                  "n, c_Pa, phi_deg, k_c, k_phi, K_m")
      ->capture_default_str();
  cmd->add_option("--slip", opts->slips, "Slip values in [-1, 1]: a,b,c or START:STOP:STEP (s = (r w - v)/(r w))")
      ->capture_default_str();
  cmd->add_option("--load", opts->loads, "Vertical loads in N: START:STOP:STEP (STOP included), a,b,c or one value")
      ->capture_default_str();
  cmd->add_option("--passes", opts->passes,
                  "Number of passes; pass i sees the soil after i-1 passes at the same slip")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_flag("--fixed-moduli", opts->fixed_moduli,
                "Multipass: update c and K only, keep k_c and k_phi (scenario key multipass.update_moduli = false)");
  cmd->add_option("--fit", opts->fit_degree,
                  "Fit F_D(F_n) per pass and slip with a polynomial of this degree "
                  "(coefficients highest power first, N)")
      ->check(CLI::Range(0, 6));
  cmd->add_flag("--json", opts->json, "Print one JSON object {rows, fits} instead of a table");
  cmd->add_option("--table-out", opts->table_out,
                  "Also write the rows to FILE as a table for terrain.model \"table\" (CSV, docs/terrain.md)");
  cmd->add_option("--radius", opts->radius_m, "Wheel radius in m")->capture_default_str();
  cmd->add_option("--width", opts->width_m, "Wheel width in m")->capture_default_str();
  cmd->add_option("--c1", opts->c1, "Maximum-stress angle coefficient c1 (theta_m = (c1 + c2 min(s, limit)) theta1)")
      ->capture_default_str();
  cmd->add_option("--c2", opts->c2, "Maximum-stress angle coefficient c2")->capture_default_str();
  cmd->add_option("--theta-m-slip-limit", opts->theta_m_slip_limit,
                  "Slip beyond which theta_m stops moving: theta_m = (c1 + c2 min(s, limit)) theta1")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  cmd->callback([opts, &action] { action = [opts] { return runWheel(*opts); }; });
}

}  // namespace rovercosim::cli
