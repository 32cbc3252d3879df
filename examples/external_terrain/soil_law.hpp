// Soil law of the example external terrain, kept free of DDS so it can be unit-tested: a soil
// model of its own, not the project's (terrain/): Bekker's closed form for a rolling rigid
// wheel and a saturating traction law.
//
//   normal force    F_n = (3 - n)/3 (k_c + b k_phi) sqrt(D) z^((2n + 1)/2)      (D = 2r)
//   compaction      R_c = b (k_c/b + k_phi) z^(n + 1) / (n + 1), opposing the travel
//   traction        F_t = mu F_n tanh(s / s0)
//   drawbar pull    F_D = F_t - R_c,   resisting torque T_r = r F_t
//   lateral         F_lat = -mu F_n tanh(beta / 0.1)
// with slip s = (r w - v) / max(|r w|, |v|, v_floor), beta = v_lat / max(|r w|, |v|, v_floor), and
// near standstill the traction and compaction fade out as |velocity| / v_floor. The interface
// Jacobian is taken by central differences of the law.
//
// Deliberately self-contained (STL only), like examples/external_controller.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rovercosim::external_terrain {

/// Parameters of the law (defaults: the study's soil A on the RCP's wheel).
struct LawParams {
  double radius_m = 0.175;
  double width_m = 0.15;
  double n = 1.0;
  double k_c = 1400.0;      ///< [N/m^(n+1)]
  double k_phi = 2.0e6;     ///< [N/m^(n+2)]
  double mu = 0.55;         ///< traction coefficient at full slip [-]
  double s0 = 0.25;         ///< slip scale of the traction law [-]
  double v_floor_m_s = 0.01;
};

/// Throws std::invalid_argument naming the first bad parameter.
inline void validate(const LawParams& p) {
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  need(p.radius_m > 0.0, "--radius must be > 0");
  need(p.width_m > 0.0, "--width must be > 0");
  need(p.n > 0.0 && p.n <= 2.0, "--n must be in (0, 2]");
  need(p.k_c >= 0.0 && p.k_phi >= 0.0 && p.k_c + p.k_phi > 0.0, "--kc, --kphi must be >= 0, not both 0");
  need(p.mu > 0.0 && p.mu <= 2.0, "--mu must be in (0, 2]");
  need(p.s0 > 0.0 && p.s0 <= 1.0, "--s0 must be in (0, 1]");
  need(p.v_floor_m_s > 0.0, "--v-floor must be > 0");
}

/// One wheel's kinematics: v_lon, v_lat, omega, sinkage rate (the Jacobian's columns), sinkage.
struct WheelState {
  double v_lon_m_s = 0.0, v_lat_m_s = 0.0, omega_rad_s = 0.0, sinkage_rate_m_s = 0.0;
  double sinkage_m = 0.0;
};

/// The wrench: F_lon, F_lat, F_n, T_r (the Jacobian's rows), and the slip used.
struct Wrench {
  std::array<double, 4> f{};  ///< force_lon_N, force_lat_N, force_normal_N, resisting_torque_Nm
  double slip = 0.0;
};

inline Wrench wrench(const LawParams& p, const WheelState& w) {
  Wrench out;
  const double rw = p.radius_m * w.omega_rad_s;
  const double ref = std::max({std::abs(rw), std::abs(w.v_lon_m_s), p.v_floor_m_s});
  out.slip = std::clamp((rw - w.v_lon_m_s) / ref, -1.0, 1.0);
  if (!(w.sinkage_m > 0.0)) return out;
  const double z = w.sinkage_m, D = 2.0 * p.radius_m;
  const double fn = (3.0 - p.n) / 3.0 * (p.k_c + p.width_m * p.k_phi) * std::sqrt(D) * std::pow(z, (2.0 * p.n + 1.0) / 2.0);
  const double rc = p.width_m * (p.k_c / p.width_m + p.k_phi) * std::pow(z, p.n + 1.0) / (p.n + 1.0);
  const double moving = std::min(1.0, std::max({std::abs(rw), std::abs(w.v_lon_m_s), std::abs(w.v_lat_m_s)}) / p.v_floor_m_s);
  const double travel = std::clamp(w.v_lon_m_s / p.v_floor_m_s, -1.0, 1.0);
  const double traction = moving * p.mu * fn * std::tanh(out.slip / p.s0);
  out.f[0] = traction - travel * rc;
  out.f[1] = -moving * p.mu * fn * std::tanh(w.v_lat_m_s / ref / 0.1);
  out.f[2] = fn;
  out.f[3] = p.radius_m * traction;
  return out;
}

/// Row-major d[F_lon, F_lat, F_n, T_r] / d[v_lon, v_lat, omega, sinkage_rate], central differences.
inline std::array<double, 16> jacobian(const LawParams& p, const WheelState& w) {
  std::array<double, 16> j{};
  const double steps[4] = {1e-5, 1e-5, 1e-5 / p.radius_m, 1e-5};
  for (int col = 0; col < 4; ++col) {
    WheelState a = w, b = w;
    double* va[4] = {&a.v_lon_m_s, &a.v_lat_m_s, &a.omega_rad_s, &a.sinkage_rate_m_s};
    double* vb[4] = {&b.v_lon_m_s, &b.v_lat_m_s, &b.omega_rad_s, &b.sinkage_rate_m_s};
    *va[col] += steps[col];
    *vb[col] -= steps[col];
    const Wrench fa = wrench(p, a), fb = wrench(p, b);
    for (int row = 0; row < 4; ++row) j[row * 4 + col] = (fa.f[row] - fb.f[row]) / (2.0 * steps[col]);
  }
  return j;
}

}  // namespace rovercosim::external_terrain
