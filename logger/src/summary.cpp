#include "rovercosim/logger/summary.hpp"

#include <algorithm>
#include <cmath>

namespace rovercosim::logger {

SummaryAccumulator::SummaryAccumulator(const SummaryConfig& config) : config_(config) {
  windows_.push_back({config.steady_start_s, config.steady_end_s});
  for (const SteadyWindow& w : config.windows) windows_.push_back({w.start_s, w.end_s});
}

void SummaryAccumulator::onStep(const StepRecord& r) {
  ++steps_;
  last_time_s_ = r.kinematics.time_s;
  // Half-step margin so a window edge on a step time is inside whatever the rounding.
  for (Window& w : windows_) w.add(r, 0.5 * config_.dt_s);
}

void SummaryAccumulator::Window::add(const StepRecord& r, double margin_s) {
  const double t = r.kinematics.time_s;
  if (t + margin_s < start_s || t - margin_s > end_s) return;
  ++n;
  double step_slip = 0.0, step_drawbar = 0.0, cmd = 0.0;
  for (int i = 0; i < kWheelCount; ++i) {
    normal[i] += r.contacts.force_normal_N[i];
    wheel_slip[i] += r.contacts.slip[i];
    sinkage[i] += r.contacts.sinkage_m[i];
    wheel_drawbar[i] += r.contacts.force_lon_N[i];
    passes[i] = std::max(passes[i], static_cast<int>(r.contacts.passes[i]));
    step_slip += r.contacts.slip[i];
    step_drawbar += r.contacts.force_lon_N[i];
    cmd += r.commands.wheel_speed_rad_s[i];
  }
  slip += step_slip / kWheelCount;
  drawbar += step_drawbar;
  wheel_speed_cmd += cmd / kWheelCount;
  speed += r.sensors.body_velocity_m_s[0];
  tension += r.sensors.winch_tension_N;
  for (int b = 0; b < kBogieCount; ++b) torque[b] += r.sensors.bogie_torque_Nm[b];
}

SteadyStats SummaryAccumulator::Window::stats(double wheel_radius_m) const {
  SteadyStats s;
  s.steady_start_s = start_s;
  s.steady_end_s = end_s;
  s.steady_samples = n;
  if (n == 0) return s;
  const double inv = 1.0 / static_cast<double>(n);
  for (int i = 0; i < kWheelCount; ++i) {
    s.wheel_normal_forces_N[i] = normal[i] * inv;
    s.wheel_slip[i] = wheel_slip[i] * inv;
    s.wheel_sinkage_m[i] = sinkage[i] * inv;
    s.wheel_drawbar_pull_N[i] = wheel_drawbar[i] * inv;
    s.wheel_max_passes[i] = passes[i];
  }
  for (int b = 0; b < kBogieCount; ++b) s.bogie_torque_Nm[b] = torque[b] * inv;
  s.mean_slip = slip * inv;
  s.drawbar_pull_N = drawbar * inv;
  s.winch_tension_N = tension * inv;
  s.body_speed_m_s = speed * inv;
  const double rolling = wheel_radius_m * wheel_speed_cmd * inv;
  s.rover_slip = std::abs(rolling) > 1e-12 ? 1.0 - s.body_speed_m_s / rolling : 0.0;
  s.nfd_N = normalForceDispersion(s.wheel_normal_forces_N, false);
  s.nfd_sample_N = normalForceDispersion(s.wheel_normal_forces_N, true);
  return s;
}

RunSummary SummaryAccumulator::finish() const {
  RunSummary s;
  static_cast<SteadyStats&>(s) = windows_.front().stats(config_.wheel_radius_m);
  s.steps = steps_;
  s.sim_time_s = last_time_s_;
  for (std::size_t i = 1; i < windows_.size(); ++i) {
    s.windows.push_back({config_.windows[i - 1].name, windows_[i].stats(config_.wheel_radius_m)});
  }
  return s;
}

void RecentSteps::add(const StepRecord& r) {
  ++n_;
  last_.step = r.kinematics.step;
  last_.time_s = r.kinematics.time_s;
  double cmd = 0.0;
  for (int i = 0; i < kWheelCount; ++i) {
    normal_[i] += r.contacts.force_normal_N[i];
    slip_ += r.contacts.slip[i] / kWheelCount;
    cmd += r.commands.wheel_speed_rad_s[i];
  }
  wheel_speed_cmd_ += cmd / kWheelCount;
  speed_ += r.sensors.body_velocity_m_s[0];
}

StepGlance RecentSteps::take() {
  StepGlance g = last_;
  g.samples = n_;
  if (n_ > 0) {
    const double inv = 1.0 / static_cast<double>(n_);
    PerWheel<double> mean{};
    for (int i = 0; i < kWheelCount; ++i) mean[i] = normal_[i] * inv;
    g.nfd_N = normalForceDispersion(mean, false);
    g.mean_slip = slip_ * inv;
    const double rolling = wheel_radius_m_ * wheel_speed_cmd_ * inv;
    g.rover_slip = std::abs(rolling) > 1e-12 ? 1.0 - speed_ * inv / rolling : 0.0;
  }
  n_ = 0;
  normal_ = {};
  slip_ = speed_ = wheel_speed_cmd_ = 0.0;
  return g;
}

namespace {

/// The keys of one window's statistics (summary.json top level for the main window).
void statsToJson(const SteadyStats& s, nlohmann::json& j) {
  j["steady_state"] = {{"start_s", s.steady_start_s}, {"end_s", s.steady_end_s}, {"samples", s.steady_samples}};
  // A window the run never reached (an aborted or interrupted run) has no results, not zeros.
  if (s.steady_samples == 0) return;
  // Each key is the member's name (docs/telemetry.md lists them).
#define ROVERCOSIM_STAT_(f) j[#f] = s.f;
  ROVERCOSIM_STAT_(mean_slip) ROVERCOSIM_STAT_(rover_slip) ROVERCOSIM_STAT_(body_speed_m_s) ROVERCOSIM_STAT_(nfd_N)
  ROVERCOSIM_STAT_(nfd_sample_N) ROVERCOSIM_STAT_(drawbar_pull_N) ROVERCOSIM_STAT_(winch_tension_N)
  j["wheel_order"] = std::vector<std::string>(kWheelNames.begin(), kWheelNames.end());
  ROVERCOSIM_STAT_(wheel_normal_forces_N) ROVERCOSIM_STAT_(wheel_slip) ROVERCOSIM_STAT_(wheel_sinkage_m)
  ROVERCOSIM_STAT_(wheel_drawbar_pull_N) ROVERCOSIM_STAT_(wheel_max_passes) ROVERCOSIM_STAT_(bogie_torque_Nm)
#undef ROVERCOSIM_STAT_
}

}  // namespace

nlohmann::json summaryToJson(const RunSummary& s) {
  nlohmann::json j;
  j["steps"] = s.steps;
  j["sim_time_s"] = s.sim_time_s;
  statsToJson(s, j);
  if (!s.windows.empty()) {
    nlohmann::json windows = nlohmann::json::array();
    for (const WindowSummary& w : s.windows) {
      nlohmann::json one{{"name", w.name}};
      statsToJson(w.stats, one);
      windows.push_back(std::move(one));
    }
    j["windows"] = std::move(windows);
  }
  return j;
}

}  // namespace rovercosim::logger
