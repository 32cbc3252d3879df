#include "rovercosim/logger/summary.hpp"

#include <cmath>

namespace rovercosim::logger {

void SummaryAccumulator::onStep(const StepRecord& r) {
  ++steps_;
  last_time_s_ = r.kinematics.time_s;
  const double t = r.kinematics.time_s;
  // Half-step margin so a window edge on a step time is inside whatever the rounding.
  const double margin = 0.5 * config_.dt_s;
  if (t + margin < config_.steady_start_s || t - margin > config_.steady_end_s) return;
  ++n_;
  double slip = 0.0, drawbar = 0.0, cmd = 0.0;
  for (int i = 0; i < kWheelCount; ++i) {
    normal_[i] += r.contacts.force_normal_N[i];
    wheel_slip_[i] += r.contacts.slip[i];
    sinkage_[i] += r.contacts.sinkage_m[i];
    wheel_drawbar_[i] += r.contacts.force_lon_N[i];
    passes_[i] = std::max(passes_[i], static_cast<int>(r.contacts.passes[i]));
    slip += r.contacts.slip[i];
    drawbar += r.contacts.force_lon_N[i];
    cmd += r.commands.wheel_speed_rad_s[i];
  }
  slip_ += slip / kWheelCount;
  drawbar_ += drawbar;
  wheel_speed_cmd_ += cmd / kWheelCount;
  speed_ += r.sensors.body_velocity_m_s[0];
  tension_ += r.sensors.winch_tension_N;
  for (int b = 0; b < kBogieCount; ++b) torque_[b] += r.sensors.bogie_torque_Nm[b];
}

RunSummary SummaryAccumulator::finish() const {
  RunSummary s;
  s.steps = steps_;
  s.sim_time_s = last_time_s_;
  s.steady_start_s = config_.steady_start_s;
  s.steady_end_s = config_.steady_end_s;
  s.steady_samples = n_;
  if (n_ == 0) return s;
  const double inv = 1.0 / static_cast<double>(n_);
  for (int i = 0; i < kWheelCount; ++i) {
    s.wheel_normal_forces_N[i] = normal_[i] * inv;
    s.wheel_slip[i] = wheel_slip_[i] * inv;
    s.wheel_sinkage_m[i] = sinkage_[i] * inv;
    s.wheel_drawbar_pull_N[i] = wheel_drawbar_[i] * inv;
    s.wheel_max_passes[i] = passes_[i];
  }
  for (int b = 0; b < kBogieCount; ++b) s.bogie_torque_Nm[b] = torque_[b] * inv;
  s.mean_slip = slip_ * inv;
  s.drawbar_pull_N = drawbar_ * inv;
  s.winch_tension_N = tension_ * inv;
  s.body_speed_m_s = speed_ * inv;
  const double rolling = config_.wheel_radius_m * wheel_speed_cmd_ * inv;
  s.rover_slip = std::abs(rolling) > 1e-12 ? 1.0 - s.body_speed_m_s / rolling : 0.0;
  s.nfd_N = normalForceDispersion(s.wheel_normal_forces_N, false);
  s.nfd_sample_N = normalForceDispersion(s.wheel_normal_forces_N, true);
  return s;
}

nlohmann::json summaryToJson(const RunSummary& s) {
  nlohmann::json j;
  j["steps"] = s.steps;
  j["sim_time_s"] = s.sim_time_s;
  j["steady_state"] = {{"start_s", s.steady_start_s}, {"end_s", s.steady_end_s}, {"samples", s.steady_samples}};
  j["mean_slip"] = s.mean_slip;
  j["rover_slip"] = s.rover_slip;
  j["body_speed_m_s"] = s.body_speed_m_s;
  j["nfd_N"] = s.nfd_N;
  j["nfd_sample_N"] = s.nfd_sample_N;
  j["drawbar_pull_N"] = s.drawbar_pull_N;
  j["winch_tension_N"] = s.winch_tension_N;
  j["wheel_order"] = std::vector<std::string>(kWheelNames.begin(), kWheelNames.end());
  j["wheel_normal_forces_N"] = s.wheel_normal_forces_N;
  j["wheel_slip"] = s.wheel_slip;
  j["wheel_sinkage_m"] = s.wheel_sinkage_m;
  j["wheel_drawbar_pull_N"] = s.wheel_drawbar_pull_N;
  j["wheel_max_passes"] = s.wheel_max_passes;
  j["bogie_torque_Nm"] = s.bogie_torque_Nm;
  return j;
}

}  // namespace rovercosim::logger
