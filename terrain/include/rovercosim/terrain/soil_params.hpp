// Soil parameters (Bekker pressure–sinkage, Mohr–Coulomb / Janosi–Hanamoto shear), the study's
// built-in soil sets, and the multipass parameter update (Senatore–Sandu, study eqs. 10–12).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rovercosim::terrain {

/// Terramechanics parameters of one soil. Units follow Bekker: with exponent n, k_c is in
/// N/m^(n+1) and k_phi in N/m^(n+2), so that sigma = (k_c/b + k_phi) * z^n is in Pa.
struct SoilParams {
  std::string name;          ///< label for reports
  double n = 1.0;            ///< sinkage exponent [-], (0, 2]
  double cohesion_Pa = 0.0;  ///< c [Pa], >= 0
  double friction_angle_rad = 0.0;  ///< phi [rad], [0, pi/2)
  double k_c = 0.0;          ///< cohesive modulus [N/m^(n+1)], >= 0
  double k_phi = 0.0;        ///< frictional modulus [N/m^(n+2)], >= 0, k_c/b + k_phi > 0
  double shear_modulus_m = 0.015;  ///< Janosi–Hanamoto K [m], > 0 (longitudinal and lateral)

  /// Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

/// Names of the built-in soils: "A", "B" (study Table 1), "table2-case1".."table2-case3"
/// (Table 2 slope soils), "table8" (multipass soil of Table 8).
std::vector<std::string> builtinSoilNames();

/// Built-in soil by name; throws std::invalid_argument listing the known names.
SoilParams builtinSoil(std::string_view name);

/// Slope angle [rad] that goes with a Table 2 soil ("table2-case2" -> 12 deg); throws otherwise.
double table2SlopeRad(std::string_view name);

/// Coefficients of the multipass update (study Table 7 defaults).
struct MultipassParams {
  double k1 = 0.1178;  ///< slip scale of the slip-history term [-], > 0
  double k2 = 0.1672;  ///< weight of the slip-history term [-], >= 0
  double k3 = 0.0348;  ///< weight per previous pass [-], >= 0
  /// Lower bound of the factor that shrinks K, so many passes never give K <= 0 [-], (0, 1].
  double min_shear_modulus_factor = 0.05;
  /// The density update reaches the pressure–sinkage moduli: k_c scales with the cohesion
  /// factor and k_phi with the density factor (the same factor, eq. 11). Off: only c and K
  /// change (the model before issue 20, kept for comparisons).
  bool update_moduli = true;

  void validate() const;
};

/// Soil a wheel sees on a spot already passed `passes` times, the last pass at slip
/// `last_slip` (study eqs. 10–12), with f = (1 - exp(-|s0|/k1)) k2 + k3 n_p:
///   c' = c (1 + f),   gamma' = gamma (1 + f),   K' = K (1 - f).
/// The study's soils come in Reece's form p = (c k'_c + gamma b k'_phi) (z/b)^n; in Bekker's
/// form p = (k_c/b + k_phi) z^n that is k_c = c k'_c b^(1-n) and k_phi = gamma k'_phi b^(1-n),
/// so k_c' = k_c (1 + f) and k_phi' = k_phi (1 + f) (MultipassParams::update_moduli;
/// docs/terrain.md). |s0| is used so a braked pass (s0 < 0) compacts like a driven one.
/// passes == 0 returns the soil unchanged; the friction angle never changes.
SoilParams soilAfterPasses(const SoilParams& fresh, const MultipassParams& mp, int passes,
                           double last_slip);

}  // namespace rovercosim::terrain
