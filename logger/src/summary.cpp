#include "rovercosim/logger/summary.hpp"

#include <cmath>
#include <charconv>

namespace rovercosim::logger {

double normalForceDispersion(const std::array<double, 6>& forces, bool sample) {
  double mean = 0.0;
  for (double f : forces) mean += f;
  mean /= 6.0;
  double ss = 0.0;
  for (double f : forces) ss += (f - mean) * (f - mean);
  return std::sqrt(ss / (sample ? 5.0 : 6.0));
}

void SummaryAccumulator::add(const StepRecord& r) {
  ++steps_;
  last_time_s_ = r.kinematics.time_s;
  const double t = r.kinematics.time_s;
  // Half-step margin so a window edge on a step time is inside whatever the rounding.
  const double margin = 0.5 * config_.dt_s;
  if (t + margin < config_.steady_start_s || t - margin > config_.steady_end_s) return;
  ++n_;
  double slip = 0.0, drawbar = 0.0, cmd = 0.0;
  for (int i = 0; i < 6; ++i) {
    normal_[i] += r.contacts.force_normal_N[i];
    wheel_slip_[i] += r.contacts.slip[i];
    sinkage_[i] += r.contacts.sinkage_m[i];
    wheel_drawbar_[i] += r.contacts.force_lon_N[i];
    passes_[i] = std::max(passes_[i], static_cast<int>(r.contacts.passes[i]));
    slip += r.contacts.slip[i];
    drawbar += r.contacts.force_lon_N[i];
    cmd += r.commands.wheel_speed_rad_s[i];
  }
  slip_ += slip / 6.0;
  drawbar_ += drawbar;
  wheel_speed_cmd_ += cmd / 6.0;
  speed_ += r.sensors.body_velocity_m_s[0];
  tension_ += r.sensors.winch_tension_N;
  for (int b = 0; b < 3; ++b) torque_[b] += r.sensors.bogie_torque_Nm[b];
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
  for (int i = 0; i < 6; ++i) {
    s.wheel_normal_forces_N[i] = normal_[i] * inv;
    s.wheel_slip[i] = wheel_slip_[i] * inv;
    s.wheel_sinkage_m[i] = sinkage_[i] * inv;
    s.wheel_drawbar_pull_N[i] = wheel_drawbar_[i] * inv;
    s.wheel_max_passes[i] = passes_[i];
  }
  for (int b = 0; b < 3; ++b) s.bogie_torque_Nm[b] = torque_[b] * inv;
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
  j["wheel_order"] = {"FL", "FR", "ML", "MR", "RL", "RR"};
  j["wheel_normal_forces_N"] = s.wheel_normal_forces_N;
  j["wheel_slip"] = s.wheel_slip;
  j["wheel_sinkage_m"] = s.wheel_sinkage_m;
  j["wheel_drawbar_pull_N"] = s.wheel_drawbar_pull_N;
  j["wheel_max_passes"] = s.wheel_max_passes;
  j["bogie_torque_Nm"] = s.bogie_torque_Nm;
  return j;
}

namespace {
const char* const kWheel[6] = {"FL", "FR", "ML", "MR", "RL", "RR"};
const char* const kBogie[3] = {"starboard", "port", "rear"};
}  // namespace

void writeCsvHeader(std::ostream& out) {
  out << "step,time_s";
  for (const char* field : {"x_m", "y_m", "v_lon_m_s", "v_lat_m_s", "omega_rad_s", "sinkage_m",
                            "normal_N", "drawbar_N", "lateral_N", "torque_Nm", "slip", "passes",
                            "sensed_normal_N", "speed_cmd_rad_s"}) {
    for (const char* w : kWheel) out << ',' << w << '_' << field;
  }
  for (const char* b : kBogie) out << ',' << b << "_angle_rad," << b << "_torque_Nm," << b << "_torque_cmd_Nm";
  out << ",body_x_m,body_y_m,body_z_m,body_qw,body_qx,body_qy,body_qz,body_vx_m_s,body_vy_m_s,body_vz_m_s"
         ",winch_tension_N,payload_position_m,nfd_N,nfd_sample_N,total_drawbar_N\n";
}

void writeCsvRow(std::ostream& out, const StepRecord& r) {
  char buf[32];
  buf[0] = ',';
  const auto put = [&](double v) {
    // Shortest representation that reads back to the same double (bit-exact round trip).
    const auto res = std::to_chars(buf + 1, buf + sizeof buf, v);
    out.write(buf, res.ptr - buf);
  };
  out << r.kinematics.step;
  put(r.kinematics.time_s);
  const services::WheelArray* arrays[] = {&r.kinematics.position_x_m, &r.kinematics.position_y_m,
                                          &r.kinematics.v_lon_m_s, &r.kinematics.v_lat_m_s,
                                          &r.kinematics.omega_rad_s, &r.kinematics.sinkage_m,
                                          &r.contacts.force_normal_N, &r.contacts.force_lon_N,
                                          &r.contacts.force_lat_N, &r.contacts.resisting_torque_Nm,
                                          &r.contacts.slip};
  for (const auto* a : arrays) {
    for (double v : *a) put(v);
  }
  for (int p : r.contacts.passes) out << ',' << p;
  for (double v : r.sensors.leg_normal_N) put(v);
  for (double v : r.commands.wheel_speed_rad_s) put(v);
  for (int b = 0; b < 3; ++b) {
    put(r.sensors.bogie_angle_rad[b]);
    put(r.sensors.bogie_torque_Nm[b]);
    put(r.commands.bogie_torque_Nm[b]);
  }
  for (double v : r.sensors.body_position_m) put(v);
  for (double v : r.sensors.body_orientation_wxyz) put(v);
  for (double v : r.sensors.body_velocity_m_s) put(v);
  put(r.sensors.winch_tension_N);
  put(r.sensors.payload_position_m);
  put(normalForceDispersion(r.contacts.force_normal_N, false));
  put(normalForceDispersion(r.contacts.force_normal_N, true));
  double total = 0.0;
  for (double v : r.contacts.force_lon_N) total += v;
  put(total);
  out << '\n';
}

}  // namespace rovercosim::logger
