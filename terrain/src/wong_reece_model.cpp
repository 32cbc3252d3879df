#include "rovercosim/terrain/wong_reece_model.hpp"

#include "rovercosim/terrain/rolling_contact.hpp"

namespace rovercosim::terrain {

WongReeceEngine::WongReeceEngine(const TerrainParams& params)
    : params_(params), rule_(GaussLegendreRule::make(params.contact.quadrature_points)) {
  params_.validate();
}

void WongReeceEngine::step(TerrainState& state, const std::array<WheelState, kWheelCount>& in,
                        std::array<WheelContact, kWheelCount>& out) const {
  const double r = params_.wheel.radius_m;
  for (int i = 0; i < kWheelCount; ++i) {
    const WheelState& w = in[i];
    WheelTrack& track = state.tracks[i];
    if (followWheel(state, track, w.position_x_m, w.position_y_m, params_.multipass_enabled)) {
      track.soil_seen = track.passes_seen > 0
                            ? soilAfterPasses(params_.soil, params_.multipass, track.passes_seen, track.last_slip_seen)
                            : params_.soil;
    }
    const RollingContact rc = rollingContact(w, r, params_.slip_velocity_floor_m_s);
    const SlipWithDerivatives& slip = rc.slip;
    const double beta = rc.beta;
    WheelSoilInput ws_in{w.sinkage_m, slip.slip, beta, w.sinkage_rate_m_s};
    ws_in.travel_factor = rc.travel_factor;
    ws_in.shear_factor = rc.shear_factor;
    const WheelSoilForces f = evaluateWheelSoil(track.soil_seen, params_.wheel, params_.contact, rule_, ws_in);
    WheelContact& o = out[i];
    o.force_lon_N = rc.dir * f.drawbar_pull_N;
    o.force_lat_N = f.lateral_force_N;
    o.force_normal_N = f.normal_force_N;
    o.resisting_torque_Nm = rc.dir * f.resisting_torque_Nm;
    o.slip = slip.slip;
    o.sinkage_m = w.sinkage_m;
    o.passes = track.passes_seen;
    // Interface Jacobian: d[F_lon, F_lat, F_n, T_r] / d[v_lon, v_lat, omega, sinkage_rate].
    auto& J = o.jacobian;
    J.fill(0.0);
    J[0] = f.d_drawbar_d_slip * slip.d_slip_d_v;
    J[2] = f.d_drawbar_d_slip * slip.d_slip_d_omega;
    // beta = v_lat / v_ref, with v_ref = max(|r omega|, |v_lon|, floor).
    const double d_beta_d_ref = -beta / slip.reference_speed_m_s;
    J[4] = f.d_lateral_d_beta * d_beta_d_ref * slip.d_reference_d_v;
    J[5] = f.d_lateral_d_beta / slip.reference_speed_m_s;
    J[6] = f.d_lateral_d_beta * d_beta_d_ref * slip.d_reference_d_omega;
    J[8] = f.d_normal_d_slip * slip.d_slip_d_v;
    J[10] = f.d_normal_d_slip * slip.d_slip_d_omega;
    J[11] = f.d_normal_d_sinkage_rate;
    J[12] = f.d_torque_d_slip * slip.d_slip_d_v;
    J[14] = f.d_torque_d_slip * slip.d_slip_d_omega;
    if (rc.backward) {
      // Mirror: F_lon and T_r are odd in (v, omega), so their derivatives keep their sign;
      // F_n and F_lat are even, so theirs flip.
      J[4] = -J[4];
      J[6] = -J[6];
      J[8] = -J[8];
      J[10] = -J[10];
    }
    recordContact(track, slip.slip, w.sinkage_m);
  }
}

}  // namespace rovercosim::terrain
