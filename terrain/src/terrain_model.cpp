#include "rovercosim/terrain/terrain_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rovercosim::terrain {

SoilGrid::SoilGrid(double cell_size_m) : cell_size_m_(cell_size_m) {
  if (!(cell_size_m > 0.0 && cell_size_m <= 1.0)) {
    std::ostringstream msg;
    msg << "multipass.cell_size_m = " << cell_size_m << " is outside the allowed range (0, 1]";
    throw std::invalid_argument(msg.str());
  }
}

std::int64_t SoilGrid::keyAt(double x_m, double y_m) const {
  // 32 bits per axis: +/- 2^31 cells, i.e. +/- 1e8 m at 5 cm cells.
  const auto ix = static_cast<std::int64_t>(std::floor(x_m / cell_size_m_));
  const auto iy = static_cast<std::int64_t>(std::floor(y_m / cell_size_m_));
  return (ix << 32) ^ (iy & 0xffffffffLL);
}

const SoilCell* SoilGrid::find(std::int64_t key) const {
  const auto it = cells_.find(key);
  return it == cells_.end() ? nullptr : &it->second;
}

SoilCell SoilGrid::cellAt(double x_m, double y_m) const {
  const SoilCell* c = find(keyAt(x_m, y_m));
  return c ? *c : SoilCell{};
}

void TerrainParams::validate() const {
  soil.validate();
  wheel.validate();
  contact.validate();
  multipass.validate();
  if (!(cell_size_m > 0.0 && cell_size_m <= 1.0)) {
    throw std::invalid_argument("multipass.cell_size_m is outside the allowed range (0, 1]");
  }
  if (!(slip_velocity_floor_m_s > 0.0 && slip_velocity_floor_m_s <= 1.0)) {
    throw std::invalid_argument("contact.slip_velocity_floor_m_s is outside the allowed range (0, 1]");
  }
}

TerrainModel::TerrainModel(const TerrainParams& params)
    : params_(params), rule_(GaussLegendreRule::make(params.contact.quadrature_points)) {
  params_.validate();
}

namespace {

/// The wheel leaves its cell: one more pass on it, if the wheel touched the soil there.
void leaveCell(TerrainState& state, WheelTrack& track) {
  if (track.in_cell && track.contact_samples > 0) {
    SoilCell& cell = state.grid.at(track.cell_key);
    cell.passes += 1;
    cell.last_slip = track.slip_sum / track.contact_samples;
    cell.max_sinkage_m = std::max(cell.max_sinkage_m, track.max_sinkage_m);
  }
  track.in_cell = false;
}

}  // namespace

bool followWheel(TerrainState& state, WheelTrack& track, double x_m, double y_m, bool count_passes) {
  const std::int64_t key = state.grid.keyAt(x_m, y_m);
  if (track.in_cell && key == track.cell_key) return false;
  leaveCell(state, track);
  const SoilCell* cell = state.grid.find(key);
  track.in_cell = true;
  track.cell_key = key;
  track.passes_seen = count_passes && cell ? cell->passes : 0;
  track.last_slip_seen = track.passes_seen > 0 ? cell->last_slip : 0.0;
  track.slip_sum = 0.0;
  track.contact_samples = 0;
  track.max_sinkage_m = 0.0;
  return true;
}

void recordContact(WheelTrack& track, double slip, double sinkage_m) {
  if (sinkage_m > 0.0) {
    track.slip_sum += slip;
    track.contact_samples += 1;
    track.max_sinkage_m = std::max(track.max_sinkage_m, sinkage_m);
  }
}

void finishPasses(TerrainState& state) {
  for (auto& track : state.tracks) leaveCell(state, track);
}

RollingContact rollingContact(const TerrainWheelInput& w, double r, double floor) {
  RollingContact c;
  // The contact model is written for a wheel rolling forward. A wheel rolling backward is its
  // mirror image: solve it with v and omega negated and negate the longitudinal results.
  // The rolling sense is the wheel's spin, not its centre's travel: a driven wheel that slides
  // back (slip > 1, e.g. on a slope it cannot climb) keeps digging forward, and its force must
  // stay continuous through v = 0 (pure spinning, s = 1). Deciding by the sign of v instead
  // jumped from the driving branch (s = 1) to the skid branch (s = -1) there, whose traction is
  // about twice as large: it made stick-slip on steep slopes pump the rover uphill.
  // Only a wheel spinning slower than the slip floor is mirrored by its travel (a locked wheel
  // sliding back skids backward).
  const double rw = r * w.omega_rad_s;
  c.backward = std::abs(rw) > floor ? rw < 0.0 : w.v_lon_m_s != 0.0 ? w.v_lon_m_s < 0.0 : rw < 0.0;
  c.dir = c.backward ? -1.0 : 1.0;
  c.slip = longitudinalSlip(c.dir * w.v_lon_m_s, c.dir * w.omega_rad_s, r, floor);
  c.beta = w.v_lat_m_s / c.slip.reference_speed_m_s;
  // The contact is the rolling (asymmetric) one as soon as the wheel travels *or spins*: a
  // driven wheel at high slip digs its own front even when its centre creeps at a few mm/s
  // (the climbing rover travels at 7-10 mm/s at 85-90 % slip; fading by |v| alone removed
  // most of its compaction resistance and doubled its traction, docs/NOTES.md).
  // The spin counts from one floor up (full at two): the few 0.1 mm/s of servo jitter of a
  // held wheel must not reshape its contact, or a rover at rest bounces.
  const double spin = std::clamp((std::abs(rw) - floor) / floor, 0.0, 1.0);
  c.travel_factor = std::min(1.0, std::max(std::abs(w.v_lon_m_s) / floor, spin));
  c.shear_factor = std::min(1.0, std::max({std::abs(rw), std::abs(w.v_lon_m_s), std::abs(w.v_lat_m_s)}) / floor);
  return c;
}

void TerrainModel::step(TerrainState& state, const std::array<TerrainWheelInput, kWheelCount>& in,
                        std::array<TerrainWheelOutput, kWheelCount>& out) const {
  const double r = params_.wheel.radius_m;
  for (int i = 0; i < kWheelCount; ++i) {
    const TerrainWheelInput& w = in[i];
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
    TerrainWheelOutput& o = out[i];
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
