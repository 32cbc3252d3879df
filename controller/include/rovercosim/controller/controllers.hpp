// Load-distribution controllers of the RCP (docs/product.md §2.5): passive, schedule, nfd-feedback and
// optimal. Pure: STL + Eigen (+ NLopt for the optimal target, computed once at construction).
// One seam per step: step(input) reads the sensors of step k and returns the commands for the
// plant's integration from x_k to x_{k+1}; everything carried between steps is ControllerState.
//
// Conventions. Wheel order FL FR ML MR RL RR (front, middle, rear; left = port, right =
// starboard). Bogie torques are starboard, port, rear; a positive side-bogie torque moves load
// from the middle to the front wheel of that bogie. Payload position is measured along the body
// axis, forward positive [m]; moving it forward moves load off the rear wheels.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rovercosim/controller/load_optimizer.hpp"
#include "rovercosim/messages/rover.hpp"

namespace rovercosim::controller {

/// Index of each wheel / leg in the arrays of ControllerInput and ControllerOutput.
enum WheelIndex : std::size_t { kFL = 0, kFR = 1, kML = 2, kMR = 3, kRL = 4, kRR = 5 };

/// Index of each bogie in ControllerInput::bogie_angle_rad and ControllerOutput::bogie_torque_Nm.
enum BogieIndex : std::size_t { kStarboard = 0, kPort = 1, kRear = 2 };

/// What the controller reads at step k (sensor readings of the plant state x_k).
struct ControllerInput {
  double time_s = 0.0;                              ///< simulation time of step k [s]
  PerWheel<double> leg_normal_N{};             ///< leg force sensors, ground-normal [N]
  PerWheel<double> leg_tangential_N{};         ///< leg force sensors, along travel [N]
  PerBogie<double> bogie_angle_rad{};          ///< bogie joint angles [rad]
  double body_pitch_rad = 0.0;                      ///< body pitch, nose up positive [rad]
  PerWheel<double> wheel_speed_rad_s{};        ///< measured wheel speeds [rad/s]
  double winch_tension_N = 0.0;                     ///< winch rope tension [N]
};

/// What the controller commands for the step from x_k to x_{k+1}.
struct ControllerOutput {
  PerWheel<double> wheel_speed_rad_s{};        ///< wheel speed servo set-points [rad/s]
  PerBogie<double> bogie_torque_Nm{};          ///< starboard, port, rear actuator torque [N m]
  double payload_position_m = 0.0;                  ///< payload set-point along body, fwd + [m]
};

/// Controller laws available in this library ("external" is a runtime concept, not here).
enum class ControllerMode { kPassive, kSchedule, kNfdFeedback, kOptimal };

/// Parses "passive" | "schedule" | "nfd-feedback" | "optimal"; throws std::invalid_argument
/// naming `key` otherwise.
ControllerMode parseControllerMode(std::string_view name, std::string_view key = "controller.mode");

/// The name parseControllerMode() accepts for `mode`.
std::string_view controllerModeName(ControllerMode mode);

/// One breakpoint of a piecewise-constant torque schedule.
struct TorqueStep {
  double time_s = 0.0;     ///< from this simulation time on [s], ≥ 0
  double torque_Nm = 0.0;  ///< the side-bogie torque [N m], |torque| ≤ torque_limit_Nm
};

/// Gains and filtering of a PI loop that drives a side-bogie torque from a load error [N].
struct SplitLoopParams {
  double kp_Nm_per_N = 0.05;             ///< proportional gain [N m / N], ≥ 0
  double ki_Nm_per_N_s = 0.5;            ///< integral gain [N m / (N s)], ≥ 0
  double filter_time_constant_s = 0.02;  ///< first-order low-pass on leg normal forces [s], ≥ 0
  double antiwindup_time_s = 0.1;        ///< back-calculation tracking time constant [s], > 0
};

/// Slow PI loop that moves the payload so the rear wheels carry their target share.
struct PayloadLoopParams {
  bool enabled = false;                  ///< track the rear share with the payload at all
  double kp_m_per_N = 1e-3;              ///< proportional gain [m / N], ≥ 0
  double ki_m_per_N_s = 2e-3;            ///< integral gain [m / (N s)], ≥ 0
  double min_position_m = -0.5;          ///< rearmost payload position [m]
  double max_position_m = 0.5;           ///< foremost payload position [m], > min
  double speed_limit_m_s = 0.05;         ///< payload slide speed limit [m/s], > 0
  double antiwindup_time_s = 1.0;        ///< back-calculation tracking time constant [s], > 0
};

/// Parameters of the `optimal` controller.
struct OptimalParams {
  /// F_D(F_n) polynomials [N of N], highest power first: exactly three, front, middle, rear
  /// wheel group (two wheels each), e.g. fitted from the terrain model for passes 1, 2, 3.
  std::vector<std::vector<double>> drawbar_pull_curves;
  double total_load_N = 1424.7;          ///< total normal load w_t the target shares [N], > 0
  SplitLoopParams split{};               ///< front/middle split tracking loop
  PayloadLoopParams payload{};           ///< rear share tracking with the payload
};

/// Everything a controller needs; constant for a run, validated by validateControllerParams().
struct ControllerParams {
  std::string mode = "passive";          ///< passive | schedule | nfd-feedback | optimal
  double step_s = 0.001;                 ///< fixed co-simulation step dt [s], > 0
  double wheel_speed_rad_s = 0.4;        ///< wheel speed command of every wheel [rad/s], finite
  double torque_limit_Nm = 60.0;         ///< |side-bogie torque| bound [N m], > 0
  double torque_rate_limit_Nm_s = 100.0; ///< side-bogie torque slew bound (feedback loops) [N m/s], > 0
  double payload_position_m = 0.0;       ///< held payload set-point (optimal: initial) [m], finite
  std::vector<TorqueStep> schedule;      ///< `schedule`: breakpoints, time strictly increasing
  SplitLoopParams feedback{};            ///< `nfd-feedback` loop
  OptimalParams optimal{};               ///< `optimal` controller
};

/// Throws std::invalid_argument naming the key ("controller.mode", "controller.schedule[2].time_s",
/// "controller.torque_limit_Nm", ...) and the allowed range when a field is out of range.
/// Only the fields of the selected mode beyond the common ones are checked.
void validateControllerParams(const ControllerParams& params);

/// State of a PI loop with saturation, rate limit and back-calculation anti-windup.
struct PiState {
  double integral = 0.0;  ///< integrator, in units of the output
  double output = 0.0;    ///< last applied (saturated, rate-limited) output
};

/// Fixed settings of one PI loop step (derived from the *LoopParams above).
struct PiLimits {
  double kp = 0.0;            ///< proportional gain [output / error]
  double ki = 0.0;            ///< integral gain [output / (error s)]
  double tracking_time_s = 0.1;  ///< back-calculation time constant [s], > 0
  double lower = 0.0;         ///< output lower bound
  double upper = 0.0;         ///< output upper bound
  double rate_limit_per_s = 0.0;  ///< output slew bound [output / s], > 0
};

/// One PI step over dt_s: u = clamp(kp e + I), slew-limited from state.output; the integrator
/// integrates ki e plus (u_applied − u_unsaturated) / tracking_time_s so it never winds up
/// while the output is saturated or slewing. Returns and stores the applied output.
double piStep(const PiLimits& limits, PiState& state, double error, double dt_s);

/// Torque of a piecewise-constant schedule at time_s: the torque of the last breakpoint whose
/// time is ≤ time_s (1 ns tolerance for k·dt rounding), 0 before the first breakpoint [N m].
double scheduledTorque(const std::vector<TorqueStep>& schedule, double time_s);

/// Everything a controller carries between steps (what a checkpoint needs).
struct ControllerState {
  std::uint64_t steps = 0;                   ///< steps taken
  double last_time_s = 0.0;                  ///< time_s of the last step [s]
  bool filter_initialised = false;           ///< filtered_normal_N holds data
  PerWheel<double> filtered_normal_N{}; ///< low-passed leg normal forces [N]
  double nfd_N = 0.0;                        ///< η of filtered_normal_N, population form [N]
  double split_error_N = 0.0;                ///< last front/middle load error [N]
  PiState torque{};                          ///< side-bogie torque loop [N m]
  double rear_error_N = 0.0;                 ///< last rear-share load error [N]
  PiState payload{};                         ///< payload position loop [m]
};

/// A load-distribution controller: fixed params, explicit state, one step per co-sim step.
class Controller {
 public:
  /// Validates params and sets the initial state.
  explicit Controller(ControllerParams params);
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// Commands for step k from the sensors of step k. Throws std::invalid_argument naming the
  /// input field when an input is not finite or time runs backwards.
  ControllerOutput step(const ControllerInput& input);

  /// The parameters this controller was built with.
  const ControllerParams& params() const { return params_; }
  /// Carried state (for checkpoints and diagnostics).
  const ControllerState& state() const { return state_; }
  /// Restores a checkpointed state.
  void setState(const ControllerState& state) { state_ = state; }

 protected:
  /// The law proper: fills the bogie torques and payload of `out` (wheel speeds are set).
  virtual void law(const ControllerInput& input, ControllerOutput& out) = 0;
  /// Low-pass the leg normal forces into state_.filtered_normal_N and update state_.nfd_N.
  void filterNormalForces(const ControllerInput& input, double time_constant_s);

  ControllerParams params_;
  ControllerState state_{};
};

/// `passive`: wheel speed command, zero bogie torque, payload held.
class PassiveController final : public Controller {
 public:
  /// Builds a passive controller (params.mode is not consulted).
  explicit PassiveController(ControllerParams params);

 private:
  void law(const ControllerInput& input, ControllerOutput& out) override;
};

/// `schedule`: piecewise-constant torque vs time on both side bogies, rear bogie 0.
class ScheduleController final : public Controller {
 public:
  /// Builds a schedule controller; validates the schedule.
  explicit ScheduleController(ControllerParams params);

 private:
  void law(const ControllerInput& input, ControllerOutput& out) override;
};

/// `nfd-feedback`: PI on the filtered front/middle load error e = mean(ML, MR) − mean(FL, FR)
/// [N]; e → 0 brings front and middle loads to their mean, which lowers η. Same torque on both
/// side bogies, limited to ±torque_limit_Nm and torque_rate_limit_Nm_s, back-calculation
/// anti-windup.
class NfdFeedbackController final : public Controller {
 public:
  /// Builds an nfd-feedback controller.
  explicit NfdFeedbackController(ControllerParams params);

 private:
  void law(const ControllerInput& input, ControllerOutput& out) override;
};

/// `optimal`: target per-wheel normal forces from optimizeLoad() (once, at construction); a
/// PI loop tracks the target front share of the side-bogie load with the side-bogie torque and,
/// if enabled, a slow PI loop tracks the target rear share with the payload position.
class OptimalController final : public Controller {
 public:
  /// Builds an optimal controller; runs the optimiser (throws what optimizeLoad throws).
  explicit OptimalController(ControllerParams params);
  /// The target distribution (per-wheel normal force of front, middle, rear groups) [N].
  const LoadOptimum& target() const { return target_; }

 private:
  void law(const ControllerInput& input, ControllerOutput& out) override;
  LoadOptimum target_;
};

/// Builds the controller named by params.mode; throws std::invalid_argument naming the key.
std::unique_ptr<Controller> makeController(const ControllerParams& params);

}  // namespace rovercosim::controller
