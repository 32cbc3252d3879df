// `rovercosim optimize-load`: optimal wheel normal forces (study eq. 13, Tables 9–10).
// Parse and validate here; the solving is rovercosim::controller::optimizeLoad.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rovercosim/controller/load_optimizer.hpp"
#include "rovercosim/study/sweep.hpp"

namespace rovercosim::cli {
namespace {

struct OptimizeLoadOptions {
  std::vector<std::string> curves;
  double total_load_N = 1424.7;
  int wheels_per_curve = 2;
  bool json = false;
};

/// "a,b,c" → {a, b, c}: the coefficients of one curve.
std::vector<double> parseCurve(const std::string& text, std::size_t index) {
  const std::string option = "--curve #" + std::to_string(index + 1);
  std::vector<double> out;
  try {
    out = study::parseNumberList(text, option, "coefficients a,b,c,... of F_D(F_n) in N, highest power first");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (out.empty()) throw UsageError(option + " \"" + text + "\": expected comma-separated coefficients a,b,c");
  return out;
}

int run(const OptimizeLoadOptions& o) {
  if (o.curves.empty()) throw UsageError("--curve: give at least one curve (one per wheel group)");
  if (!std::isfinite(o.total_load_N) || !(o.total_load_N > 0.0)) {
    std::ostringstream os;
    os << "--total-load " << o.total_load_N << ": must be a finite load > 0 N";
    throw UsageError(os.str());
  }
  if (o.wheels_per_curve < 1) {
    throw UsageError("--wheels-per-curve " + std::to_string(o.wheels_per_curve) +
                     ": must be an integer >= 1");
  }
  controller::LoadOptimizerParams params;
  for (std::size_t i = 0; i < o.curves.size(); ++i) {
    params.drawbar_pull_curves.push_back(parseCurve(o.curves[i], i));
  }
  params.total_load_N = o.total_load_N;
  params.wheels_per_curve = o.wheels_per_curve;
  controller::LoadOptimum r;
  try {
    r = controller::optimizeLoad(params);
  } catch (const std::invalid_argument& e) {
    // The library names curves by index from 0; on the command line they are --curve #1, #2...
    std::string msg = e.what();
    for (std::size_t i = o.curves.size(); i-- > 0;) {
      const std::string from = "drawbar_pull_curves[" + std::to_string(i) + "]";
      const std::string to = "--curve #" + std::to_string(i + 1);
      for (auto pos = msg.find(from); pos != std::string::npos; pos = msg.find(from, pos)) {
        msg.replace(pos, from.size(), to);
      }
    }
    throw UsageError(msg);
  }
  if (o.json) {
    nlohmann::json j;
    j["normal_forces_N"] = r.normal_forces_N;
    j["nfd_N"] = r.nfd_N;
    j["nfd_sample_N"] = r.nfd_sample_N;
    j["total_drawbar_pull_N"] = r.total_drawbar_pull_N;
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  std::printf("Optimal load distribution (eq. 13): total load %.2f N, %d wheels per curve\n",
              o.total_load_N, o.wheels_per_curve);
  std::printf("%-7s %22s %22s\n", "curve", "normal force/wheel [N]", "drawbar pull/wheel [N]");
  for (std::size_t i = 0; i < r.normal_forces_N.size(); ++i) {
    std::printf("%-7zu %22.2f %22.2f\n", i + 1, r.normal_forces_N[i], r.drawbar_pull_N[i]);
  }
  std::printf("total drawbar pull          %10.2f N\n", r.total_drawbar_pull_N);
  std::printf("NFD eta, population (/p)    %10.2f N\n", r.nfd_N);
  std::printf("NFD eta, sample (/(p-1))    %10.2f N   (the form of the study's Tables 9-10)\n",
              r.nfd_sample_N);
  std::printf("dF_D/dF_n at the optimum    %10.5f N/N (KKT residual %.1e)\n", r.load_multiplier,
              r.kkt_residual);
  return kExitOk;
}

}  // namespace

void registerOptimizeLoad(CLI::App& app, Action& action) {
  auto opts = std::make_shared<OptimizeLoadOptions>();
  auto* cmd = app.add_subcommand(
      "optimize-load",
      "Optimal wheel normal forces maximising the total drawbar pull (study eq. 13): "
      "max sum F_D(F_n) s.t. sum F_n = total load, F_D > 0, F_n >= 0");
  cmd->add_option("--curve", opts->curves,
                  "Drawbar pull F_D [N] of one wheel of a group as a polynomial of its normal "
                  "force F_n [N]: coefficients a,b,c,... highest power first (F_D = a F_n^2 + "
                  "b F_n + c). Repeat once per wheel group (front, middle, rear), "
                  "e.g. --curve=-2.5e-4,0.215,1.73 (a space instead of = also works).")
      ->required()
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--total-load", opts->total_load_N,
                  "Total normal load shared by all wheels [N], > 0")
      ->capture_default_str();
  cmd->add_option("--wheels-per-curve", opts->wheels_per_curve,
                  "Wheels K following each curve (RCP: 2 per group), >= 1")
      ->capture_default_str();
  cmd->add_flag("--json", opts->json,
                "Print {\"normal_forces_N\":[per curve, N],\"nfd_N\":population eta N,"
                "\"nfd_sample_N\":sample eta N,\"total_drawbar_pull_N\":N}");
  cmd->footer(
      "eta (normal force dispersion) is the standard deviation of all p = K x curves wheel "
      "normal forces: nfd_N divides by p (study eq. 5), nfd_sample_N by p - 1 (Tables 9-10).\n"
      "Example (Table 9): rovercosim optimize-load --curve=-2.50e-4,0.215,1.73 "
      "--curve=-2.46e-4,0.252,2.29 --curve=-2.47e-4,0.259,2.43");
  cmd->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace rovercosim::cli
