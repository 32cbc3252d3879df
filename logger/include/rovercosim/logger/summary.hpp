// Per-step records joined from the step topics, and the steady-state statistics of a run
// (SPEC.md §2.4, §5). The same accumulator produces summary.json at the end of a run and
// `rovercosim telemetry summary` from a recording, so the two agree by construction.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "rovercosim/services/messages.hpp"

namespace rovercosim::logger {

/// Everything that crossed the step topics for one step k.
struct StepRecord {
  services::WheelKinematics kinematics;
  services::WheelContacts contacts;
  services::SensorReadings sensors;
  services::ActuatorCommands commands;
};

/// What the summary needs to know about the run besides the samples.
struct SummaryConfig {
  double dt_s = 0.001;
  double steady_start_s = 0.0;  ///< steady-state window [start, end] in simulation time
  double steady_end_s = 0.0;
  double wheel_radius_m = 0.175;
};

/// Steady-state statistics. Wheel order FL FR ML MR RL RR.
struct RunSummary {
  std::uint64_t steps = 0;            ///< steps recorded
  double sim_time_s = 0.0;            ///< simulation time covered
  double steady_start_s = 0.0, steady_end_s = 0.0;
  std::uint64_t steady_samples = 0;
  double mean_slip = 0.0;             ///< mean of the six wheel slips over the window
  double rover_slip = 0.0;            ///< 1 - v_body / (r * mean commanded wheel speed)
  double body_speed_m_s = 0.0;        ///< mean forward body speed (ground x)
  double nfd_N = 0.0;                 ///< eta, population form (divide by p), of the mean normal forces
  double nfd_sample_N = 0.0;          ///< eta, sample form (divide by p - 1)
  double drawbar_pull_N = 0.0;        ///< mean of the sum of the wheels' drawbar pulls
  double winch_tension_N = 0.0;       ///< mean winch tension (drawbar-pull test)
  std::array<double, 6> wheel_normal_forces_N{};
  std::array<double, 6> wheel_slip{};
  std::array<double, 6> wheel_sinkage_m{};
  std::array<double, 6> wheel_drawbar_pull_N{};
  std::array<int, 6> wheel_max_passes{};  ///< most previous passes a wheel saw in the window
  std::array<double, 3> bogie_torque_Nm{};  ///< mean actual bogie torque
};

/// Streaming accumulator over StepRecords (order of steps as recorded).
class SummaryAccumulator {
 public:
  explicit SummaryAccumulator(const SummaryConfig& config) : config_(config) {}
  void add(const StepRecord& record);
  RunSummary finish() const;

 private:
  SummaryConfig config_;
  std::uint64_t steps_ = 0;
  double last_time_s_ = 0.0;
  std::uint64_t n_ = 0;
  double slip_ = 0.0, speed_ = 0.0, wheel_speed_cmd_ = 0.0, drawbar_ = 0.0, tension_ = 0.0;
  std::array<double, 6> normal_{}, wheel_slip_{}, sinkage_{}, wheel_drawbar_{};
  std::array<int, 6> passes_{};
  std::array<double, 3> torque_{};
};

/// eta of six normal forces: population (divide by p) or sample (divide by p - 1) form.
double normalForceDispersion(const std::array<double, 6>& forces, bool sample);

/// Summary as JSON with the keys of SPEC.md §5 (plus per-wheel detail).
nlohmann::json summaryToJson(const RunSummary& summary);

/// Header line and one line per step of the wide per-step CSV (columns documented in
/// docs/telemetry.md): time, wheel kinematics, contacts, sensors, commands, eta.
void writeCsvHeader(std::ostream& out);
void writeCsvRow(std::ostream& out, const StepRecord& record);

}  // namespace rovercosim::logger
