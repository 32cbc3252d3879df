// Optimal wheel normal-force distribution (study eq. 13):
//   maximise  Σ_c K · F_Dc(F_nc)   subject to   Σ_c K · F_nc = w_t,  F_Dc(F_nc) > 0,  F_nc ≥ 0,
// where c runs over wheel groups (e.g. front / middle / rear: passes 1, 2, 3 on the same ruts),
// each group has K identical wheels and one F_D(F_n) curve (a polynomial, highest power first).
#pragma once

#include <string>
#include <vector>

namespace rovercosim::controller {

/// Inputs of the load optimiser; validated by validateLoadOptimizerParams().
struct LoadOptimizerParams {
  /// One drawbar-pull curve per wheel group: F_D [N] as a polynomial of the wheel normal force
  /// F_n [N], coefficients highest power first. At least one curve.
  std::vector<std::vector<double>> drawbar_pull_curves;
  /// Total normal load w_t shared by all wheels [N], > 0 (study eq. 15: 1424.7 N).
  double total_load_N = 1424.7;
  /// Number of wheels K that follow each curve (the RCP: 2 per group), ≥ 1.
  int wheels_per_curve = 2;
};

/// Result of the load optimiser.
struct LoadOptimum {
  /// Optimal normal force of one wheel of each group [N], one entry per curve.
  std::vector<double> normal_forces_N;
  /// Drawbar pull of one wheel of each group at the optimum [N], one entry per curve.
  std::vector<double> drawbar_pull_N;
  /// Normal force dispersion over all p = K · curves wheels, population form (divide by p) [N].
  double nfd_N = 0.0;
  /// Normal force dispersion, sample form (divide by p − 1; Tables 9–10 use this) [N].
  double nfd_sample_N = 0.0;
  /// Σ over all wheels of F_D at the optimum [N].
  double total_drawbar_pull_N = 0.0;
  /// Lagrange multiplier of the load constraint: dF_D/dF_n shared by the free groups [N/N].
  double load_multiplier = 0.0;
  /// Largest violation of the first-order (KKT) conditions found at the result [N/N]; the
  /// optimiser throws if it exceeds its tolerance, so this documents how well it converged.
  double kkt_residual = 0.0;
  /// Number of objective evaluations spent by NLopt (all starts).
  int evaluations = 0;
};

/// Throws std::invalid_argument naming the field ("drawbar_pull_curves[1][0]", "total_load_N",
/// "wheels_per_curve") unless every curve is a non-empty list of finite numbers, total_load_N is
/// finite and > 0 and wheels_per_curve ≥ 1.
void validateLoadOptimizerParams(const LoadOptimizerParams& params);

/// Solves eq. 13 with NLopt SLSQP (analytic gradients, equality constraint on the total load,
/// inequality F_D ≥ 0 per group), started from the uniform distribution and from one feasible
/// point per combination of positive-F_D intervals, polished by Newton on the KKT system and
/// checked against the KKT conditions.
/// Throws std::invalid_argument (message contains "infeasible" and names the curve) when no
/// distribution keeps every F_D > 0, and std::runtime_error when the optimiser fails to reach a
/// KKT point.
LoadOptimum optimizeLoad(const LoadOptimizerParams& params);

}  // namespace rovercosim::controller
