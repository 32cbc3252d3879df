#include "rovercosim/terrain/soil_params.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace rovercosim::terrain {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

[[noreturn]] void outOfRange(const char* field, double value, const char* range) {
  std::ostringstream msg;
  msg << field << " = " << value << " is outside the allowed range " << range;
  throw std::invalid_argument(msg.str());
}

SoilParams make(const char* name, double n, double c, double phi_deg, double kc, double kphi,
                double K) {
  return SoilParams{name, n, c, phi_deg * kDeg, kc, kphi, K};
}

}  // namespace

void SoilParams::validate() const {
  if (!(n > 0.0 && n <= 2.0)) outOfRange("soil.n", n, "(0, 2]");
  if (!(cohesion_Pa >= 0.0 && std::isfinite(cohesion_Pa))) outOfRange("soil.c_Pa", cohesion_Pa, "[0, inf)");
  if (!(friction_angle_rad >= 0.0 && friction_angle_rad < std::numbers::pi / 2)) {
    outOfRange("soil.phi_deg", friction_angle_rad / kDeg, "[0, 90)");
  }
  if (!(k_c >= 0.0 && std::isfinite(k_c))) outOfRange("soil.k_c", k_c, "[0, inf)");
  if (!(k_phi >= 0.0 && std::isfinite(k_phi))) outOfRange("soil.k_phi", k_phi, "[0, inf)");
  if (!(k_c > 0.0 || k_phi > 0.0)) outOfRange("soil.k_phi", k_phi, "(0, inf) when k_c = 0");
  if (!(shear_modulus_m > 0.0 && std::isfinite(shear_modulus_m))) {
    outOfRange("soil.K_m", shear_modulus_m, "(0, inf)");
  }
}

std::vector<std::string> builtinSoilNames() {
  return {"A", "B", "table2-case1", "table2-case2", "table2-case3", "table8"};
}

SoilParams builtinSoil(std::string_view name) {
  // Study Table 1 (A, B), Table 2 (slope cases), Table 8 (multipass soil); see paper.json.
  if (name == "A") return make("A", 1.0, 220.0, 33.1, 1400.0, 2000e3, 0.015);
  if (name == "B") return make("B", 1.0, 220.0, 33.1, 1400.0, 820e3, 0.015);
  if (name == "table2-case1") return make("table2-case1", 1.0, 220.0, 33.1, 1400.0, 820e3, 0.015);
  if (name == "table2-case2") return make("table2-case2", 1.0, 220.0, 34.1, 1400.0, 1410e3, 0.015);
  if (name == "table2-case3") return make("table2-case3", 1.0, 220.0, 36.1, 1400.0, 2000e3, 0.015);
  if (name == "table8") return make("table8", 0.7, 1150.0, 31.1, 22131.0, 441e3, 0.015);
  std::ostringstream msg;
  msg << "soil: unknown soil '" << name << "' (known:";
  for (const auto& n : builtinSoilNames()) msg << ' ' << n;
  msg << ", or a JSON file)";
  throw std::invalid_argument(msg.str());
}

double table2SlopeRad(std::string_view name) {
  if (name == "table2-case1") return 9.0 * kDeg;
  if (name == "table2-case2") return 12.0 * kDeg;
  if (name == "table2-case3") return 15.0 * kDeg;
  throw std::invalid_argument("soil '" + std::string(name) + "' is not a Table 2 case");
}

void MultipassParams::validate() const {
  if (!(k1 > 0.0 && std::isfinite(k1))) outOfRange("multipass.k1", k1, "(0, inf)");
  if (!(k2 >= 0.0 && k2 < 1.0)) outOfRange("multipass.k2", k2, "[0, 1)");
  if (!(k3 >= 0.0 && k3 < 1.0)) outOfRange("multipass.k3", k3, "[0, 1)");
  if (!(min_shear_modulus_factor > 0.0 && min_shear_modulus_factor <= 1.0)) {
    outOfRange("multipass.min_shear_modulus_factor", min_shear_modulus_factor, "(0, 1]");
  }
}

SoilParams soilAfterPasses(const SoilParams& fresh, const MultipassParams& mp, int passes,
                           double last_slip) {
  if (passes < 0) outOfRange("passes", passes, "[0, inf)");
  if (passes == 0) return fresh;
  const double history = (1.0 - std::exp(-std::abs(last_slip) / mp.k1)) * mp.k2;
  const double f = history + mp.k3 * passes;
  SoilParams soil = fresh;
  soil.cohesion_Pa = fresh.cohesion_Pa * (1.0 + f);
  if (mp.update_moduli) {
    soil.k_c = fresh.k_c * (1.0 + f);      // k_c = c k'_c b^(1-n)
    soil.k_phi = fresh.k_phi * (1.0 + f);  // k_phi = gamma k'_phi b^(1-n)
  }
  soil.shear_modulus_m = fresh.shear_modulus_m * std::max(1.0 - f, mp.min_shear_modulus_factor);
  return soil;
}

}  // namespace rovercosim::terrain
