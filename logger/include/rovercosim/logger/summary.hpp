// Steady-state statistics of a run (docs/telemetry.md, "summary.json"). The same accumulator
// produces summary.json at the end of a run and `rovercosim telemetry summary` from a
// recording, so the two agree by construction.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rovercosim/logger/step_record.hpp"

namespace rovercosim::logger {

/// A further steady-state window, named (e.g. one per torque level of a schedule).
struct SteadyWindow {
  std::string name;
  double start_s = 0.0, end_s = 0.0;  ///< [start, end] in simulation time
};

/// What the summary needs to know about the run besides the samples.
struct SummaryConfig {
  double dt_s = 0.001;
  double steady_start_s = 0.0;  ///< main steady-state window [start, end] in simulation time
  double steady_end_s = 0.0;
  double wheel_radius_m = 0.175;
  std::vector<SteadyWindow> windows;  ///< further windows, reported beside the main one
};

/// Statistics over one steady-state window. Wheel order FL FR ML MR RL RR.
struct SteadyStats {
  double steady_start_s = 0.0, steady_end_s = 0.0;
  std::uint64_t steady_samples = 0;
  double mean_slip = 0.0;             ///< mean of the six wheel slips over the window
  double rover_slip = 0.0;            ///< 1 - v_body / (r * mean commanded wheel speed)
  double body_speed_m_s = 0.0;        ///< mean forward body speed (ground x)
  double nfd_N = 0.0;                 ///< eta, population form (divide by p), of the mean normal forces
  double nfd_sample_N = 0.0;          ///< eta, sample form (divide by p - 1)
  double drawbar_pull_N = 0.0;        ///< mean of the sum of the wheels' drawbar pulls
  double winch_tension_N = 0.0;       ///< mean winch tension (drawbar-pull test)
  PerWheel<double> wheel_normal_forces_N{};
  PerWheel<double> wheel_slip{};
  PerWheel<double> wheel_sinkage_m{};
  PerWheel<double> wheel_drawbar_pull_N{};
  PerWheel<int> wheel_max_passes{};  ///< most previous passes a wheel saw in the window
  PerBogie<double> bogie_torque_Nm{};  ///< mean actual bogie torque
};

/// The statistics of one named window.
struct WindowSummary {
  std::string name;
  SteadyStats stats;
};

/// Steady-state statistics of a run: the main window's, and the further windows'.
struct RunSummary : SteadyStats {
  std::uint64_t steps = 0;            ///< steps recorded
  double sim_time_s = 0.0;            ///< simulation time covered
  std::vector<WindowSummary> windows;  ///< in the order of SummaryConfig::windows
};

/// Streaming accumulator over StepRecords (order of steps as recorded).
class SummaryAccumulator final : public StepSink {
 public:
  explicit SummaryAccumulator(const SummaryConfig& config);
  void onStep(const StepRecord& record) override;
  /// The statistics of the steps so far.
  RunSummary finish() const;

 private:
  /// Sums over one window.
  struct Window {
    double start_s = 0.0, end_s = 0.0;
    std::uint64_t n = 0;
    double slip = 0.0, speed = 0.0, wheel_speed_cmd = 0.0, drawbar = 0.0, tension = 0.0;
    PerWheel<double> normal{}, wheel_slip{}, sinkage{}, wheel_drawbar{};
    PerWheel<int> passes{};
    PerBogie<double> torque{};
    void add(const StepRecord& r, double margin_s);
    SteadyStats stats(double wheel_radius_m) const;
  };

  SummaryConfig config_;
  std::uint64_t steps_ = 0;
  double last_time_s_ = 0.0;
  std::vector<Window> windows_;  ///< the main window first, then config_.windows
};

/// What the latest steps show, for people watching a run (progress lines, live observers): the
/// means over the steps since the last take(), computed as the summary computes a window's.
struct StepGlance {
  std::uint64_t step = 0;    ///< index of the last step added
  double time_s = 0.0;       ///< its simulation time [s]
  std::uint64_t samples = 0; ///< steps the means are over (0: nothing since the last take)
  double nfd_N = 0.0;        ///< eta (population form) of the mean wheel normal forces [N]
  double rover_slip = 0.0;   ///< 1 - v_body / (r * mean commanded wheel speed)
  double mean_slip = 0.0;    ///< mean of the six wheel slips
};

/// Sums over the latest steps; take() returns their means and starts again.
class RecentSteps {
 public:
  explicit RecentSteps(double wheel_radius_m) : wheel_radius_m_(wheel_radius_m) {}
  void add(const StepRecord& record);
  /// Means over the steps added since the last take() (samples = 0 when none), then reset.
  StepGlance take();

 private:
  double wheel_radius_m_;
  StepGlance last_;
  std::uint64_t n_ = 0;
  PerWheel<double> normal_{};
  double slip_ = 0.0, speed_ = 0.0, wheel_speed_cmd_ = 0.0;
};

/// Summary as JSON: the keys of summary.json (docs/telemetry.md), per-wheel detail included.
nlohmann::json summaryToJson(const RunSummary& summary);

}  // namespace rovercosim::logger
