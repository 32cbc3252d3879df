#include "rovercosim/controller/controllers.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "rovercosim/controller/polynomial.hpp"

namespace rovercosim::controller {
namespace {

// Schedule breakpoints at t = 3 s must fire at step 3000 although 3000 · 0.001 rounds either way.
constexpr double kTimeTolerance_s = 1e-9;

[[noreturn]] void fail(const std::string& key, double value, const std::string& allowed) {
  std::ostringstream os;
  os << key << " = " << value << ": allowed range is " << allowed;
  throw std::invalid_argument(os.str());
}

void requireFinite(const std::string& key, double value) {
  if (!std::isfinite(value)) fail(key, value, "a finite number");
}
void requirePositive(const std::string& key, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) fail(key, value, "> 0 (finite)");
}
void requireNonNegative(const std::string& key, double value) {
  if (!std::isfinite(value) || value < 0.0) fail(key, value, ">= 0 (finite)");
}

void validateSplitLoop(const std::string& prefix, const SplitLoopParams& p) {
  requireNonNegative(prefix + ".kp_Nm_per_N", p.kp_Nm_per_N);
  requireNonNegative(prefix + ".ki_Nm_per_N_s", p.ki_Nm_per_N_s);
  requireNonNegative(prefix + ".filter_time_constant_s", p.filter_time_constant_s);
  requirePositive(prefix + ".antiwindup_time_s", p.antiwindup_time_s);
}

void validatePayloadLoop(const std::string& prefix, const PayloadLoopParams& p,
                         double initial_m) {
  requireNonNegative(prefix + ".kp_m_per_N", p.kp_m_per_N);
  requireNonNegative(prefix + ".ki_m_per_N_s", p.ki_m_per_N_s);
  requireFinite(prefix + ".min_position_m", p.min_position_m);
  requireFinite(prefix + ".max_position_m", p.max_position_m);
  if (!(p.max_position_m > p.min_position_m)) {
    fail(prefix + ".max_position_m", p.max_position_m,
         "> " + prefix + ".min_position_m = " + std::to_string(p.min_position_m));
  }
  requirePositive(prefix + ".speed_limit_m_s", p.speed_limit_m_s);
  requirePositive(prefix + ".antiwindup_time_s", p.antiwindup_time_s);
  if (p.enabled && (initial_m < p.min_position_m || initial_m > p.max_position_m)) {
    fail("controller.payload_position_m", initial_m,
         "[" + std::to_string(p.min_position_m) + ", " + std::to_string(p.max_position_m) +
             "] (" + prefix + " limits)");
  }
}

ControllerParams withMode(ControllerParams params, ControllerMode mode) {
  params.mode = std::string(controllerModeName(mode));
  return params;
}

double mean2(const std::array<double, 6>& f, std::size_t a, std::size_t b) {
  return 0.5 * (f[a] + f[b]);
}

void setSideBogieTorque(ControllerOutput& out, double torque_Nm) {
  out.bogie_torque_Nm[kStarboard] = torque_Nm;
  out.bogie_torque_Nm[kPort] = torque_Nm;
  out.bogie_torque_Nm[kRear] = 0.0;  // the rear bogie is not actuated yet
}

PiLimits torqueLimits(const ControllerParams& params, const SplitLoopParams& loop) {
  return {loop.kp_Nm_per_N, loop.ki_Nm_per_N_s, loop.antiwindup_time_s,
          -params.torque_limit_Nm, params.torque_limit_Nm, params.torque_rate_limit_Nm_s};
}

}  // namespace

ControllerMode parseControllerMode(std::string_view name, std::string_view key) {
  if (name == "passive") return ControllerMode::kPassive;
  if (name == "schedule") return ControllerMode::kSchedule;
  if (name == "nfd-feedback") return ControllerMode::kNfdFeedback;
  if (name == "optimal") return ControllerMode::kOptimal;
  throw std::invalid_argument(std::string(key) + " = \"" + std::string(name) +
                              "\": unknown mode, allowed: passive, schedule, nfd-feedback, "
                              "optimal (external is chosen by the runtime)");
}

std::string_view controllerModeName(ControllerMode mode) {
  switch (mode) {
    case ControllerMode::kPassive: return "passive";
    case ControllerMode::kSchedule: return "schedule";
    case ControllerMode::kNfdFeedback: return "nfd-feedback";
    case ControllerMode::kOptimal: return "optimal";
  }
  return "passive";
}

void validateControllerParams(const ControllerParams& params) {
  const ControllerMode mode = parseControllerMode(params.mode);
  requirePositive("controller.step_s", params.step_s);
  requireFinite("controller.wheel_speed_rad_s", params.wheel_speed_rad_s);
  requirePositive("controller.torque_limit_Nm", params.torque_limit_Nm);
  requirePositive("controller.torque_rate_limit_Nm_s", params.torque_rate_limit_Nm_s);
  requireFinite("controller.payload_position_m", params.payload_position_m);
  switch (mode) {
    case ControllerMode::kPassive:
      break;
    case ControllerMode::kSchedule:
      for (std::size_t k = 0; k < params.schedule.size(); ++k) {
        const std::string key = "controller.schedule[" + std::to_string(k) + "]";
        const TorqueStep& s = params.schedule[k];
        requireNonNegative(key + ".time_s", s.time_s);
        if (k > 0 && !(s.time_s > params.schedule[k - 1].time_s)) {
          fail(key + ".time_s", s.time_s,
               "> controller.schedule[" + std::to_string(k - 1) + "].time_s = " +
                   std::to_string(params.schedule[k - 1].time_s) + " (sorted, strictly increasing)");
        }
        requireFinite(key + ".torque_Nm", s.torque_Nm);
        if (std::abs(s.torque_Nm) > params.torque_limit_Nm) {
          fail(key + ".torque_Nm", s.torque_Nm,
               "[-" + std::to_string(params.torque_limit_Nm) + ", " +
                   std::to_string(params.torque_limit_Nm) + "] (controller.torque_limit_Nm)");
        }
      }
      break;
    case ControllerMode::kNfdFeedback:
      validateSplitLoop("controller.feedback", params.feedback);
      break;
    case ControllerMode::kOptimal: {
      const auto& o = params.optimal;
      if (o.drawbar_pull_curves.size() != 3) {
        fail("controller.optimal.drawbar_pull_curves (count)",
             static_cast<double>(o.drawbar_pull_curves.size()),
             "exactly 3 curves: front, middle, rear wheel group");
      }
      for (std::size_t c = 0; c < 3; ++c) {
        validatePolynomial(o.drawbar_pull_curves[c],
                           "controller.optimal.drawbar_pull_curves[" + std::to_string(c) + "]");
      }
      requirePositive("controller.optimal.total_load_N", o.total_load_N);
      validateSplitLoop("controller.optimal.split", o.split);
      validatePayloadLoop("controller.optimal.payload", o.payload, params.payload_position_m);
      break;
    }
  }
}

double piStep(const PiLimits& limits, PiState& state, double error, double dt_s) {
  const double unsaturated = limits.kp * error + state.integral;
  const double saturated = std::clamp(unsaturated, limits.lower, limits.upper);
  const double max_change = limits.rate_limit_per_s * dt_s;
  const double applied =
      std::clamp(saturated, state.output - max_change, state.output + max_change);
  // Back-calculation: what the actuator could not follow bleeds out of the integrator.
  state.integral += dt_s * (limits.ki * error + (applied - unsaturated) / limits.tracking_time_s);
  state.output = applied;
  return applied;
}

double scheduledTorque(const std::vector<TorqueStep>& schedule, double time_s) {
  double torque = 0.0;
  for (const TorqueStep& s : schedule) {
    if (s.time_s > time_s + kTimeTolerance_s) break;
    torque = s.torque_Nm;
  }
  return torque;
}

Controller::Controller(ControllerParams params) : params_(std::move(params)) {
  validateControllerParams(params_);
  state_.payload.output = params_.payload_position_m;
  state_.payload.integral = params_.payload_position_m;
}

ControllerOutput Controller::step(const ControllerInput& input) {
  // Keys are built only on failure: this runs at every 1 kHz step.
  if (!std::isfinite(input.time_s)) fail("controller input time_s", input.time_s, "a finite number");
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    if (!std::isfinite(input.leg_normal_N[i])) {
      fail("controller input leg_normal_N[" + std::to_string(i) + "]", input.leg_normal_N[i],
           "a finite number");
    }
  }
  if (state_.steps > 0 && input.time_s < state_.last_time_s) {
    fail("controller input time_s", input.time_s,
         ">= the previous step's time_s = " + std::to_string(state_.last_time_s));
  }
  ControllerOutput out;
  out.wheel_speed_rad_s.fill(params_.wheel_speed_rad_s);
  out.payload_position_m = params_.payload_position_m;
  law(input, out);
  state_.last_time_s = input.time_s;
  ++state_.steps;
  return out;
}

void Controller::filterNormalForces(const ControllerInput& input, double time_constant_s) {
  if (!state_.filter_initialised) {
    // Start from the first reading rather than from zero: no start-up transient in the loop.
    state_.filtered_normal_N = input.leg_normal_N;
    state_.filter_initialised = true;
  } else {
    const double alpha = params_.step_s / (time_constant_s + params_.step_s);
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      state_.filtered_normal_N[i] += alpha * (input.leg_normal_N[i] - state_.filtered_normal_N[i]);
    }
  }
  double mean = 0.0;
  for (double f : state_.filtered_normal_N) mean += f / static_cast<double>(kWheelCount);
  double ss = 0.0;
  for (double f : state_.filtered_normal_N) ss += (f - mean) * (f - mean);
  state_.nfd_N = std::sqrt(ss / static_cast<double>(kWheelCount));  // population form, eq. 5
}

PassiveController::PassiveController(ControllerParams params)
    : Controller(withMode(std::move(params), ControllerMode::kPassive)) {}

void PassiveController::law(const ControllerInput& input, ControllerOutput& out) {
  (void)input;
  setSideBogieTorque(out, 0.0);
}

ScheduleController::ScheduleController(ControllerParams params)
    : Controller(withMode(std::move(params), ControllerMode::kSchedule)) {}

void ScheduleController::law(const ControllerInput& input, ControllerOutput& out) {
  // The study steps the torque; the plant's actuator model supplies the lag, so no rate limit.
  const double torque = scheduledTorque(params_.schedule, input.time_s);
  state_.torque.output = torque;
  setSideBogieTorque(out, torque);
}

NfdFeedbackController::NfdFeedbackController(ControllerParams params)
    : Controller(withMode(std::move(params), ControllerMode::kNfdFeedback)) {}

void NfdFeedbackController::law(const ControllerInput& input, ControllerOutput& out) {
  filterNormalForces(input, params_.feedback.filter_time_constant_s);
  const auto& f = state_.filtered_normal_N;
  // Excess middle load → positive torque, which moves load from the middle to the front wheel.
  state_.split_error_N = mean2(f, kML, kMR) - mean2(f, kFL, kFR);
  const double torque = piStep(torqueLimits(params_, params_.feedback), state_.torque,
                               state_.split_error_N, params_.step_s);
  setSideBogieTorque(out, torque);
}

OptimalController::OptimalController(ControllerParams params)
    : Controller(withMode(std::move(params), ControllerMode::kOptimal)) {
  LoadOptimizerParams lp;
  lp.drawbar_pull_curves = params_.optimal.drawbar_pull_curves;
  lp.total_load_N = params_.optimal.total_load_N;
  lp.wheels_per_curve = 2;
  try {
    target_ = optimizeLoad(lp);
  } catch (const std::invalid_argument& e) {
    // Name the scenario key, not the optimiser's field.
    std::string msg = e.what();
    const std::string field = "drawbar_pull_curves";
    for (auto pos = msg.find(field); pos != std::string::npos; pos = msg.find(field, pos)) {
      msg.insert(pos, "controller.optimal.");
      pos += field.size() + 19;
    }
    throw std::invalid_argument(msg);
  }
}

void OptimalController::law(const ControllerInput& input, ControllerOutput& out) {
  filterNormalForces(input, params_.optimal.split.filter_time_constant_s);
  const auto& f = state_.filtered_normal_N;
  const double front = mean2(f, kFL, kFR);
  const double middle = mean2(f, kML, kMR);
  const double rear = mean2(f, kRL, kRR);
  const double front_target = target_.normal_forces_N[0];
  const double middle_target = target_.normal_forces_N[1];
  const double rear_target = target_.normal_forces_N[2];
  // Track the target split of whatever the side bogies carry now (slopes and dynamics change
  // the total): e = (M − F) − (M* − F*)·(F + M)/(F* + M*); e = M − F when M* = F*.
  const double side = front + middle;
  state_.split_error_N =
      (middle - front) - (middle_target - front_target) * side / (front_target + middle_target);
  const double torque = piStep(torqueLimits(params_, params_.optimal.split), state_.torque,
                               state_.split_error_N, params_.step_s);
  setSideBogieTorque(out, torque);

  const auto& pay = params_.optimal.payload;
  if (pay.enabled) {
    // Rear wheels above their target share → slide the payload forward (positive).
    const double all = front + middle + rear;
    const double share_target = rear_target / (front_target + middle_target + rear_target);
    state_.rear_error_N = rear - share_target * all;
    const PiLimits limits{pay.kp_m_per_N, pay.ki_m_per_N_s, pay.antiwindup_time_s,
                          pay.min_position_m, pay.max_position_m, pay.speed_limit_m_s};
    out.payload_position_m = piStep(limits, state_.payload, state_.rear_error_N, params_.step_s);
  }
}

std::unique_ptr<Controller> makeController(const ControllerParams& params) {
  switch (parseControllerMode(params.mode)) {
    case ControllerMode::kPassive: return std::make_unique<PassiveController>(params);
    case ControllerMode::kSchedule: return std::make_unique<ScheduleController>(params);
    case ControllerMode::kNfdFeedback: return std::make_unique<NfdFeedbackController>(params);
    case ControllerMode::kOptimal: return std::make_unique<OptimalController>(params);
  }
  throw std::invalid_argument("controller.mode: unknown mode");
}

}  // namespace rovercosim::controller
