// Rigid wheel on deformable soil: Bekker pressure–sinkage with the Wong–Reece maximum-stress
// angle and rear-region mapping, Janosi–Hanamoto shear with slip-dependent shear displacement,
// and a lateral shear model. Stresses are integrated over [theta2, theta1] by Gauss–Legendre
// quadrature, split at the maximum-stress angle theta_m (the stress has a kink there).
//
// Angles are measured from the vertical through the wheel centre, positive toward the direction
// of travel. Slip s = (r*omega - v) / max(|r*omega|, |v|) in [-1, 1]: 0 < s <= 1 driven,
// s < 0 towed or braked (s = -1: locked wheel sliding forward).
#pragma once

#include <vector>

#include "rovercosim/terrain/quadrature.hpp"
#include "rovercosim/terrain/soil_params.hpp"

namespace rovercosim::terrain {

/// Rigid wheel geometry.
struct WheelParams {
  double radius_m = 0.175;  ///< r, > 0
  double width_m = 0.15;    ///< b, > 0
  void validate() const;
};

/// Parameters of the contact model that are not soil properties.
struct ContactModelParams {
  /// theta_m = (c1 + c2 min(s, theta_m_slip_limit)) * theta1 [-], c1 in [0, 1). Calibrated
  /// (docs/calibration.md, fourth pass): the study's single-wheel curves at two slips, eq. 14
  /// (soil B, 50 %) and eq. 16 (soil A, 60 %), fix c1 = 0.40, c2 = 0.30 (every pass within
  /// 2.5 %; the Wong–Reece literature values are 0.43 / 0.32); the limit keeps theta_m from
  /// moving on above 63 % slip, where the linear law makes F_D fall with slip and the rover
  /// could not climb the Table 2 slopes at the study's 84–89 % slip.
  double c1 = 0.40;
  double c2 = 0.30;  ///< [-], c1 + c2*s must stay in [0, 1) for |s| <= 1
  /// Beyond this |s| the maximum-stress angle stops moving with slip: theta_m = (c1 + c2
  /// clamp(s, -limit, limit)) theta1 [-], (0, 1]; 1 is the linear law.
  double theta_m_slip_limit = 0.63;
  double rebound_ratio = 0.0;   ///< exit angle theta2 = -acos(1 - ratio*z/r), [0, 1]
  double sinkage_damping_Ns_m = 1000.0;  ///< c_z: F_n += c_z * dz/dt [N s/m], >= 0
  int quadrature_points = 6;    ///< Gauss–Legendre points per region (front, rear), [1, 256]
  void validate() const;
};

/// Kinematic state of the wheel relative to the soil.
struct WheelSoilInput {
  double sinkage_m = 0.0;         ///< z, depth of the lowest rim point below the surface
  double slip = 0.0;              ///< longitudinal slip s in [-1, 1]
  double lateral_slip = 0.0;      ///< beta = v_lat / v_ref (see lateralSlip), any real
  double sinkage_rate_m_s = 0.0;  ///< dz/dt (> 0 sinking)
  /// Near standstill the steady-rolling stresses do not apply. Both factors are in [0, 1];
  /// 1 (default) is steady rolling.
  /// travel_factor -> 0 (the wheel centre hardly moves): the contact turns symmetric
  /// (theta2 -> -theta1, theta_m -> 0), so the compaction resistance, which opposes the
  /// direction of travel, fades out instead of jumping when the travel reverses.
  double travel_factor = 1.0;
  /// shear_factor -> 0 (neither the rim nor the centre moves): the shear displacement
  /// vanishes, so a wheel at rest feels no shear force or torque.
  double shear_factor = 1.0;
};

/// Resultants of the contact stresses on the wheel, in the wheel's ground frame.
struct WheelSoilForces {
  double drawbar_pull_N = 0.0;      ///< F_D, along the direction of travel
  double normal_force_N = 0.0;      ///< F_n, along the ground normal (incl. damping), >= 0
  double lateral_force_N = 0.0;     ///< along the axle, opposing lateral sliding
  double resisting_torque_Nm = 0.0; ///< T_r about the axle, opposing forward spin
  double entry_angle_rad = 0.0;     ///< theta1
  double exit_angle_rad = 0.0;      ///< theta2 (<= 0)
  double max_stress_angle_rad = 0.0;///< theta_m
  // Partial derivatives used as the co-simulation interface Jacobian. The slip derivatives are
  // total at fixed sinkage: they include the shift of theta_m with slip (which gives dF_n/ds < 0).
  double d_drawbar_d_slip = 0.0;    ///< dF_D/ds [N]
  double d_normal_d_slip = 0.0;     ///< dF_n/ds [N]
  double d_torque_d_slip = 0.0;     ///< dT_r/ds [N m]
  double d_lateral_d_beta = 0.0;    ///< dF_lat/dbeta [N]
  double d_normal_d_sinkage_rate = 0.0;  ///< dF_n/d(dz/dt) [N s/m]
};

/// Shear displacement j(theta) [m] of the Janosi–Hanamoto law (study eq.):
/// j = r [(theta1 - theta) - (1 - s)(sin theta1 - sin theta)].
double shearDisplacement(double radius_m, double theta1, double theta, double slip);

/// Entry angle theta1 = acos(1 - z/r) for 0 <= z <= r.
double entryAngle(double sinkage_m, double radius_m);

/// Evaluates the contact forces. Zero (or negative) sinkage gives zero forces.
/// `rule` must have model.quadrature_points points (see makeRule).
WheelSoilForces evaluateWheelSoil(const SoilParams& soil, const WheelParams& wheel,
                                  const ContactModelParams& model, const GaussLegendreRule& rule,
                                  const WheelSoilInput& input);

/// Convenience overload building the rule on each call (slow; for tools and tests).
WheelSoilForces evaluateWheelSoil(const SoilParams& soil, const WheelParams& wheel,
                                  const ContactModelParams& model, const WheelSoilInput& input);

/// Longitudinal slip from wheel-centre speed and spin, regularised near standstill:
/// s = (r w - v) / max(|r w|, |v|, v_floor), clamped to [-1, 1]. Derivatives are optional.
struct SlipWithDerivatives {
  double slip = 0.0;
  double d_slip_d_v = 0.0;      ///< ds/dv [s/m]
  double d_slip_d_omega = 0.0;  ///< ds/domega [s/rad]
  double reference_speed_m_s = 0.0;  ///< the denominator used
  double d_reference_d_v = 0.0;      ///< d(denominator)/dv [-]
  double d_reference_d_omega = 0.0;  ///< d(denominator)/domega [m/rad]
};
SlipWithDerivatives longitudinalSlip(double v_lon_m_s, double omega_rad_s, double radius_m,
                                     double velocity_floor_m_s);

/// Result of the quasi-static single-wheel problem.
struct QuasiStaticResult {
  double load_N = 0.0;
  double slip = 0.0;
  double sinkage_m = 0.0;
  double entry_angle_rad = 0.0;
  double drawbar_pull_N = 0.0;
  double resisting_torque_Nm = 0.0;
  double load_residual_N = 0.0;  ///< F_n(z) - load
  int iterations = 0;
};

/// Finds the sinkage z with F_n(z, s) = load (no damping) by bracketed root finding on
/// (0, r]. Throws std::invalid_argument if load <= 0 or the soil cannot carry the load with
/// z <= r.
QuasiStaticResult solveQuasiStatic(const SoilParams& soil, const WheelParams& wheel,
                                   const ContactModelParams& model, double load_N, double slip);

/// One single-wheel curve: solveQuasiStatic at each of `loads_N` for a wheel at `slip` on the
/// soil left by `previous_passes` earlier passes at the same slip (eqs. 10-12; 0: fresh soil).
/// The loop behind `rovercosim wheel`, the study's curves and the optimal controller's fits.
std::vector<QuasiStaticResult> quasiStaticCurve(const SoilParams& fresh_soil, const MultipassParams& multipass,
                                                int previous_passes, const WheelParams& wheel,
                                                const ContactModelParams& model, double slip,
                                                const std::vector<double>& loads_N);

}  // namespace rovercosim::terrain
