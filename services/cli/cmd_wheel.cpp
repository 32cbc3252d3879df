// `rovercosim wheel`: quasi-static single-wheel study (SPEC.md §2.1, §5). For each pass, slip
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
#include "rovercosim/services/soil_loader.hpp"
#include "rovercosim/terrain/wheel_soil.hpp"

namespace rovercosim::cli {
namespace {

struct WheelOptions {
  std::string soil = "A";
  std::string slips = "0.5";
  std::string loads = "100:600:50";
  int passes = 1;
  int fit_degree = -1;
  bool json = false;
  double radius_m = 0.175;
  double width_m = 0.15;
  double c1 = terrain::ContactModelParams{}.c1;  // the calibrated defaults
  double c2 = terrain::ContactModelParams{}.c2;
};

std::vector<double> parseSlips(const std::string& text) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) throw UsageError("--slip: '" + item + "' is not a number");
    if (!(v >= -1.0 && v <= 1.0)) {
      throw UsageError("--slip: " + item + " is outside the allowed range [-1, 1]");
    }
    out.push_back(v);
  }
  if (out.empty()) throw UsageError("--slip: give at least one value");
  return out;
}

std::vector<double> parseLoads(const std::string& text) {
  std::vector<double> parts;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ':');) {
    std::size_t used = 0;
    try {
      parts.push_back(std::stod(item, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) {
      throw UsageError("--load: '" + text + "' is not START:STOP:STEP or a single load in N");
    }
  }
  if (parts.size() == 1) parts = {parts[0], parts[0], 1.0};
  if (parts.size() != 3) throw UsageError("--load: '" + text + "' is not START:STOP:STEP (N)");
  const double start = parts[0], stop = parts[1], step = parts[2];
  if (!(start > 0.0)) throw UsageError("--load: START = " + std::to_string(start) + " N must be > 0");
  if (!(stop >= start)) throw UsageError("--load: STOP must be >= START");
  if (!(step > 0.0)) throw UsageError("--load: STEP must be > 0");
  if ((stop - start) / step > 100000) throw UsageError("--load: more than 100000 loads");
  std::vector<double> loads;
  for (int i = 0;; ++i) {
    const double w = start + i * step;
    if (w > stop + 1e-9 * step) break;
    loads.push_back(w);
  }
  return loads;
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
  model.validate();
  const terrain::SoilParams soil = [&] {
    try {
      return services::loadSoil(o.soil);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--soil: ") + e.what());
    }
  }();
  const std::vector<double> slips = parseSlips(o.slips);
  const std::vector<double> loads = parseLoads(o.loads);
  if (o.fit_degree >= 0 && static_cast<int>(loads.size()) <= o.fit_degree) {
    throw UsageError("--fit: degree " + std::to_string(o.fit_degree) + " needs more than " +
                     std::to_string(o.fit_degree) + " loads");
  }
  const terrain::MultipassParams multipass;

  // Compute everything before printing anything: an error never leaves a partial table.
  struct Row { int pass; terrain::QuasiStaticResult q; };
  std::vector<Row> rows;
  nlohmann::json fits = nlohmann::json::array();
  for (int pass = 1; pass <= o.passes; ++pass) {
    for (double s : slips) {
      // Pass i sees the soil after i-1 passes at the same slip.
      const terrain::SoilParams seen = terrain::soilAfterPasses(soil, multipass, pass - 1, s);
      std::vector<double> fn, fd;
      for (double w : loads) {
        rows.push_back({pass, terrain::solveQuasiStatic(seen, wheel, model, w, s)});
        fn.push_back(w);
        fd.push_back(rows.back().q.drawbar_pull_N);
      }
      if (o.fit_degree >= 0) {
        fits.push_back({{"pass", pass}, {"slip", s}, {"coefficients", controller::fitPolynomial(fn, fd, o.fit_degree)}});
      }
    }
  }

  if (o.json) {
    nlohmann::json out;
    out["soil"] = soil.name;
    out["rows"] = nlohmann::json::array();
    for (const auto& r : rows) {
      out["rows"].push_back({{"pass", r.pass}, {"slip", r.q.slip}, {"load_N", r.q.load_N},
                             {"sinkage_m", r.q.sinkage_m}, {"entry_angle_rad", r.q.entry_angle_rad},
                             {"drawbar_pull_N", r.q.drawbar_pull_N},
                             {"resisting_torque_Nm", r.q.resisting_torque_Nm}});
    }
    out["fits"] = fits;
    std::cout << out.dump(1) << '\n';
    return kExitOk;
  }
  std::printf("# soil %s, wheel r = %.4g m, b = %.4g m, c1 = %.3g, c2 = %.3g\n", soil.name.c_str(),
              wheel.radius_m, wheel.width_m, model.c1, model.c2);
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
  cmd->add_option("--slip", opts->slips, "Slip value(s) in [-1, 1], comma separated (s = (r w - v)/(r w))")
      ->capture_default_str();
  cmd->add_option("--load", opts->loads, "Vertical loads in N: START:STOP:STEP or one value")
      ->capture_default_str();
  cmd->add_option("--passes", opts->passes,
                  "Number of passes; pass i sees the soil after i-1 passes at the same slip")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--fit", opts->fit_degree,
                  "Fit F_D(F_n) per pass and slip with a polynomial of this degree "
                  "(coefficients highest power first, N)")
      ->check(CLI::Range(0, 6));
  cmd->add_flag("--json", opts->json, "Print one JSON object {rows, fits} instead of a table");
  cmd->add_option("--radius", opts->radius_m, "Wheel radius in m")->capture_default_str();
  cmd->add_option("--width", opts->width_m, "Wheel width in m")->capture_default_str();
  cmd->add_option("--c1", opts->c1, "Maximum-stress angle coefficient c1 (theta_m = (c1 + c2 s) theta1)")
      ->capture_default_str();
  cmd->add_option("--c2", opts->c2, "Maximum-stress angle coefficient c2")->capture_default_str();
  cmd->callback([opts, &action] { action = [opts] { return runWheel(*opts); }; });
}

}  // namespace rovercosim::cli
