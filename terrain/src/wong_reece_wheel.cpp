#include "rovercosim/terrain/wong_reece_wheel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "rovercosim/terrain/root_find.hpp"

namespace rovercosim::terrain {
namespace {

[[noreturn]] void outOfRange(const char* field, double value, const char* range) {
  std::ostringstream msg;
  msg << field << " = " << value << " is outside the allowed range " << range;
  throw std::invalid_argument(msg.str());
}

// Accumulated quadrature sums, before the r*b (or r^2*b) factors.
struct Sums {
  double drawbar = 0.0, normal = 0.0, torque = 0.0, lateral = 0.0;
  double d_drawbar = 0.0, d_normal = 0.0, d_torque = 0.0, d_lateral = 0.0;
};

// Everything the integrand needs that does not change along the rim.
struct Integrand {
  double r, kz, n, cos1, sin1, theta1, slip_factor, cohesion, tan_phi, inv_K, abs_beta, mu;
  bool unit_exponent;

  /// Normal stress at the front-region angle whose cosine is `cos_eq`; `base` gets cos_eq - cos1.
  double pressure(double cos_eq, double& base) const {
    base = std::max(cos_eq - cos1, 0.0);
    return kz * (unit_exponent ? base : std::pow(base, n));
  }

  /// Adds the contribution of one rim point at angle theta (sine and cosine given) with normal
  /// stress sigma; returns d(drawbar, normal, torque integrand)/d sigma in `ds` when asked.
  void add(double theta, double sin_t, double cos_t, double sigma, double weight, Sums& s,
           double* ds = nullptr) const {
    const double dj_ds = mu * r * (sin1 - sin_t);
    const double j = mu * (r * (theta1 - theta) - slip_factor * (sin1 - sin_t));
    const double strength = cohesion + sigma * tan_phi;
    const double e = std::exp(-std::abs(j) * inv_K);
    const double tau = std::copysign(strength * (1.0 - e), j);
    const double dtau_ds = strength * e * inv_K * dj_ds;
    if (ds != nullptr) {  // the shear strength grows with sigma: c + sigma tan(phi)
      const double dtau_dsigma = std::copysign(tan_phi * (1.0 - e), j);
      ds[0] = dtau_dsigma * cos_t - sin_t;
      ds[1] = dtau_dsigma * sin_t + cos_t;
      ds[2] = dtau_dsigma;
    }
    s.drawbar += weight * (tau * cos_t - sigma * sin_t);
    s.normal += weight * (tau * sin_t + sigma * cos_t);
    s.torque += weight * tau;
    s.d_drawbar += weight * dtau_ds * cos_t;
    s.d_normal += weight * dtau_ds * sin_t;
    s.d_torque += weight * dtau_ds;
    if (abs_beta > 0.0) {
      // Lateral shear: the lateral displacement grows with the arc travelled in contact.
      const double arc = mu * r * (theta1 - theta);
      const double ey = std::exp(-arc * abs_beta * inv_K);
      s.lateral += weight * strength * (1.0 - ey);
      s.d_lateral += weight * strength * ey * arc * inv_K;
    } else {
      s.d_lateral += weight * strength * mu * r * (theta1 - theta) * inv_K;
    }
  }
};

/// The quadrature over the contact arc [theta2, theta1], split at theta_m. The slip derivatives
/// include theta_m's share when it moves with slip (dtm_ds = d theta_m / d slip, 0: fixed).
Sums integrateRim(const Integrand& f, const GaussLegendreRule& rule, double theta1, double theta2, double theta_m,
                  double dtm_ds) {
  // Both regions are integrated in u in [0, 1] with theta quadratic in u, clustered at the end
  // where sigma -> 0 like (distance)^n: for n < 1 this removes the endpoint singularity of the
  // integrand, so the rule converges fast for every exponent (see the convergence test).
  Sums sums;
  const int np = rule.size();
  const bool tm_moves = dtm_ds != 0.0;
  double dm_drawbar = 0.0, dm_normal = 0.0, dm_torque = 0.0;  // d/d theta_m (rear region only)
  // Front-region stress and sin(theta) per node: the rear region's equivalent angle at node i,
  // theta1 - (theta - theta2) map, is the front region's angle at node i, so its stress is too.
  std::array<double, kMaxQuadraturePoints> sigma_front, base_front, sin_front;
  // Front region [theta_m, theta1]: theta = theta1 - (theta1 - theta_m) u^2.
  {
    const double span = theta1 - theta_m;
    for (int i = 0; i < np; ++i) {
      const double u = 0.5 * (1.0 + rule.nodes[i]);
      const double theta = theta1 - span * u * u;
      const double sin_t = std::sin(theta), cos_t = std::cos(theta);
      sigma_front[i] = f.pressure(cos_t, base_front[i]);
      sin_front[i] = sin_t;
      f.add(theta, sin_t, cos_t, sigma_front[i], span * u * rule.weights[i], sums);
    }
  }
  // Rear region [theta2, theta_m]: Wong–Reece mapping onto an equivalent front angle,
  // theta = theta2 + (theta_m - theta2) u^2, theta_eq = theta1 - (theta1 - theta_m) u^2.
  if (theta_m > theta2) {
    const double span = theta_m - theta2;
    // d theta_eq / d theta_m = (theta - theta2) (theta1 - theta2) / span^2 = u^2 (theta1 - theta2) / span.
    const double d_map = (theta1 - theta2) / span;
    for (int i = 0; i < np; ++i) {
      const double u = 0.5 * (1.0 + rule.nodes[i]);
      const double theta = theta2 + span * u * u;
      const double sin_t = std::sin(theta), cos_t = std::cos(theta);
      const double weight = span * u * rule.weights[i];
      const double sigma = sigma_front[i];
      double ds[3];
      f.add(theta, sin_t, cos_t, sigma, weight, sums, tm_moves ? ds : nullptr);
      if (tm_moves && base_front[i] > 0.0) {
        // sigma = kz base^n: d sigma / d theta_eq = -n sigma sin(theta_eq) / base.
        const double dsigma = -f.n * sigma * sin_front[i] / base_front[i] * u * u * d_map;
        dm_drawbar += weight * ds[0] * dsigma;
        dm_normal += weight * ds[1] * dsigma;
        dm_torque += weight * ds[2] * dsigma;
      }
    }
  }
  if (tm_moves) {
    sums.d_drawbar += dm_drawbar * dtm_ds;
    sums.d_normal += dm_normal * dtm_ds;
    sums.d_torque += dm_torque * dtm_ds;
  }
  return sums;
}

}  // namespace

void WheelParams::validate() const {
  if (!(radius_m > 0.0 && radius_m < 10.0)) outOfRange("wheel.radius_m", radius_m, "(0, 10)");
  if (!(width_m > 0.0 && width_m < 10.0)) outOfRange("wheel.width_m", width_m, "(0, 10)");
}

void ContactModelParams::validate() const {
  if (!(c1 >= 0.0 && c1 < 1.0)) outOfRange("contact.c1", c1, "[0, 1)");
  if (!(c1 - std::abs(c2) >= 0.0 && c1 + std::abs(c2) < 1.0)) {
    outOfRange("contact.c2", c2, "such that c1 +/- c2 stays in [0, 1)");
  }
  if (!(theta_m_slip_limit > 0.0 && theta_m_slip_limit <= 1.0)) {
    outOfRange("contact.theta_m_slip_limit", theta_m_slip_limit, "(0, 1]");
  }
  if (!(rebound_ratio >= 0.0 && rebound_ratio <= 1.0)) {
    outOfRange("contact.rebound_ratio", rebound_ratio, "[0, 1]");
  }
  if (!(sinkage_damping_Ns_m >= 0.0 && std::isfinite(sinkage_damping_Ns_m))) {
    outOfRange("contact.sinkage_damping_Ns_m", sinkage_damping_Ns_m, "[0, inf)");
  }
  if (quadrature_points < 1 || quadrature_points > kMaxQuadraturePoints) {
    outOfRange("contact.quadrature_points", quadrature_points, "[1, 256]");
  }
}

double shearDisplacement(double radius_m, double theta1, double theta, double slip) {
  return radius_m * ((theta1 - theta) - (1.0 - slip) * (std::sin(theta1) - std::sin(theta)));
}

double entryAngle(double sinkage_m, double radius_m) {
  const double z = std::clamp(sinkage_m, 0.0, radius_m);
  return std::acos(1.0 - z / radius_m);
}

WheelSoilForces evaluateWheelSoil(const SoilParams& soil, const WheelParams& wheel,
                                  const ContactModelParams& model, const GaussLegendreRule& rule,
                                  const WheelSoilInput& input) {
  WheelSoilForces out;
  if (!(input.sinkage_m > 0.0)) return out;  // no contact (also catches NaN)
  const double r = wheel.radius_m, b = wheel.width_m;
  // Deeper than the radius is outside the model's validity: the contact arc is capped at 90 deg.
  const double z = std::min(input.sinkage_m, r);
  const double s = std::clamp(input.slip, -1.0, 1.0);
  const double theta1 = entryAngle(z, r);
  const double travel = std::clamp(input.travel_factor, 0.0, 1.0);
  const double mu = std::clamp(input.shear_factor, 0.0, 1.0);
  const double theta2_rolling =
      model.rebound_ratio > 0.0 ? -std::acos(1.0 - model.rebound_ratio * z / r) : 0.0;
  const double theta2 = travel * theta2_rolling - (1.0 - travel) * theta1;
  const double s_m = std::clamp(s, -model.theta_m_slip_limit, model.theta_m_slip_limit);  // slip theta_m follows
  const double theta_m_law = (model.c1 + model.c2 * s_m) * theta1;  // before the clamp to the contact arc
  const double theta_m = travel * std::clamp(theta_m_law, theta2_rolling, theta1);
  out.entry_angle_rad = theta1;
  out.exit_angle_rad = theta2;
  out.max_stress_angle_rad = theta_m;

  const Integrand f{r,
                    (soil.k_c / b + soil.k_phi) * std::pow(r, soil.n),
                    soil.n,
                    std::cos(theta1),
                    std::sin(theta1),
                    theta1,
                    r * (1.0 - s),
                    soil.cohesion_Pa,
                    std::tan(soil.friction_angle_rad),
                    1.0 / soil.shear_modulus_m,
                    std::abs(input.lateral_slip),
                    mu,
                    soil.n == 1.0};
  // The maximum-stress angle moves with slip (theta_m = (c1 + c2 s) theta1): at fixed sinkage
  // this is what makes F_n and, at high slip, F_D fall as slip rises, and the interface
  // Jacobian needs that share of the slip derivatives (without it dF_n/ds came out positive
  // where the true value is strongly negative, and the slope runs chattered). Its derivative in
  // theta_m is exact and costs no extra rim evaluation: the stress is continuous at theta_m, so
  // the two moving limits cancel (Leibniz) and what is left is the rear region's stress mapping,
  // d sigma_rear / d theta_m, integrated with the same nodes.
  const bool tm_free = std::abs(s) < model.theta_m_slip_limit && theta_m_law > theta2_rolling && theta_m_law < theta1;
  const Sums sums = integrateRim(f, rule, theta1, theta2, theta_m, tm_free ? travel * model.c2 * theta1 : 0.0);
  const double rb = r * b;
  out.drawbar_pull_N = rb * sums.drawbar;
  out.resisting_torque_Nm = r * rb * sums.torque;
  out.lateral_force_N = -std::copysign(rb * sums.lateral, input.lateral_slip);
  if (input.lateral_slip == 0.0) out.lateral_force_N = 0.0;
  out.d_drawbar_d_slip = rb * sums.d_drawbar;
  out.d_normal_d_slip = rb * sums.d_normal;
  out.d_torque_d_slip = r * rb * sums.d_torque;
  out.d_lateral_d_beta = -rb * sums.d_lateral;
  const double normal = rb * sums.normal + model.sinkage_damping_Ns_m * input.sinkage_rate_m_s;
  // Soil pushes, never pulls: a wheel rising fast loses contact force, it is not held down.
  if (normal > 0.0) {
    out.normal_force_N = normal;
    out.d_normal_d_sinkage_rate = model.sinkage_damping_Ns_m;
  } else {
    out.normal_force_N = 0.0;
    out.d_normal_d_slip = 0.0;
  }
  return out;
}

WheelSoilForces evaluateWheelSoil(const SoilParams& soil, const WheelParams& wheel,
                                  const ContactModelParams& model, const WheelSoilInput& input) {
  return evaluateWheelSoil(soil, wheel, model, GaussLegendreRule::make(model.quadrature_points),
                           input);
}

SlipWithDerivatives longitudinalSlip(double v_lon_m_s, double omega_rad_s, double radius_m,
                                     double velocity_floor_m_s) {
  SlipWithDerivatives out;
  const double rw = radius_m * omega_rad_s;
  const double diff = rw - v_lon_m_s;
  // Denominator: the larger of the two speeds (driven: r w, towed/braked: v), floored.
  double ref = velocity_floor_m_s, d_ref_d_v = 0.0, d_ref_d_w = 0.0;
  if (std::abs(rw) >= std::abs(v_lon_m_s) && std::abs(rw) > ref) {
    ref = std::abs(rw);
    d_ref_d_w = std::copysign(radius_m, rw);
  } else if (std::abs(v_lon_m_s) > ref) {
    ref = std::abs(v_lon_m_s);
    d_ref_d_v = std::copysign(1.0, v_lon_m_s);
  }
  out.reference_speed_m_s = ref;
  out.d_reference_d_v = d_ref_d_v;
  out.d_reference_d_omega = d_ref_d_w;
  const double s = diff / ref;
  if (s >= 1.0 || s <= -1.0) {
    out.slip = std::clamp(s, -1.0, 1.0);
    return out;  // saturated: derivatives zero
  }
  out.slip = s;
  out.d_slip_d_v = (-1.0 - s * d_ref_d_v) / ref;
  out.d_slip_d_omega = (radius_m - s * d_ref_d_w) / ref;
  return out;
}

QuasiStaticResult solveQuasiStatic(const SoilParams& soil, const WheelParams& wheel,
                                   const ContactModelParams& model, double load_N, double slip) {
  if (!(load_N > 0.0 && std::isfinite(load_N))) outOfRange("load_N", load_N, "(0, inf)");
  if (!(slip >= -1.0 && slip <= 1.0)) outOfRange("slip", slip, "[-1, 1]");
  const GaussLegendreRule rule = GaussLegendreRule::make(model.quadrature_points);
  ContactModelParams quasi = model;
  quasi.sinkage_damping_Ns_m = 0.0;
  const auto residual = [&](double z) {
    return evaluateWheelSoil(soil, wheel, quasi, rule, {z, slip, 0.0, 0.0}).normal_force_N - load_N;
  };
  const double r = wheel.radius_m;
  double hi = 1e-4 * r;
  while (residual(hi) < 0.0) {
    if (hi >= r) {
      std::ostringstream msg;
      msg << "load_N = " << load_N << " cannot be carried by soil '" << soil.name
          << "' with sinkage <= wheel radius (" << r << " m)";
      throw std::invalid_argument(msg.str());
    }
    hi = std::min(2.0 * hi, r);
  }
  const RootResult root = brentRoot(residual, 0.0, hi, 1e-15, 1e-9);
  const WheelSoilForces f = evaluateWheelSoil(soil, wheel, quasi, rule, {root.x, slip, 0.0, 0.0});
  QuasiStaticResult out;
  out.load_N = load_N;
  out.slip = slip;
  out.sinkage_m = root.x;
  out.entry_angle_rad = f.entry_angle_rad;
  out.drawbar_pull_N = f.drawbar_pull_N;
  out.resisting_torque_Nm = f.resisting_torque_Nm;
  out.load_residual_N = f.normal_force_N - load_N;
  out.iterations = root.iterations;
  return out;
}

std::vector<QuasiStaticResult> quasiStaticCurve(const SoilParams& fresh_soil, const MultipassParams& multipass,
                                                int previous_passes, const WheelParams& wheel,
                                                const ContactModelParams& model, double slip,
                                                const std::vector<double>& loads_N) {
  const SoilParams soil = soilAfterPasses(fresh_soil, multipass, previous_passes, slip);
  std::vector<QuasiStaticResult> curve;
  curve.reserve(loads_N.size());
  for (double w : loads_N) curve.push_back(solveQuasiStatic(soil, wheel, model, w, slip));
  return curve;
}

}  // namespace rovercosim::terrain
