// Logic of the example external controller, kept free of DDS so it can be unit-tested:
// which samples belong to the run, when to stop, and the torque law. main.cpp only moves
// samples between DDS and these functions.
//
// Deliberately self-contained (STL only): a real rover controller does not link the
// co-simulation's libraries, only the generated topic types.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rovercosim::external_controller {

/// Wheel order on the topics: FL FR ML MR RL RR (front, middle, rear; L = port).
inline constexpr std::size_t kWheels = 6;
/// Bogie order on the topics: starboard, port, rear.
inline constexpr std::size_t kBogies = 3;

/// RunControl.command values (services::RunCommand on the wire, an octet).
enum class RunCommand : std::uint8_t { kNone = 0, kStart = 1, kStop = 2, kAbort = 3 };

/// Constant settings of the torque law; validated by validate().
struct LawParams {
  double wheel_speed_rad_s = 0.4;     ///< speed set-point of all six wheels [rad/s]
  double kp_Nm_per_N = 0.2;           ///< proportional gain on the front/middle load error [N m/N], >= 0
  double ki_Nm_per_N_s = 1.0;         ///< integral gain [N m/(N s)], >= 0
  double torque_limit_Nm = 60.0;      ///< |side-bogie torque| bound [N m], > 0
  double rate_limit_Nm_s = 100.0;     ///< side-bogie torque slew bound [N m/s], > 0
  double filter_time_constant_s = 0.02;  ///< low-pass on the leg normal forces [s], >= 0
  double start_time_s = 1.0;          ///< simulation time from which the loop acts (settling) [s], >= 0
};

/// Throws std::invalid_argument naming the field and the allowed range.
inline void validate(const LawParams& p) {
  auto need = [](bool ok, const char* field, double v, const char* range) {
    if (!ok) throw std::invalid_argument(std::string(field) + " = " + std::to_string(v) + ": allowed " + range);
  };
  need(std::isfinite(p.wheel_speed_rad_s), "wheel_speed_rad_s", p.wheel_speed_rad_s, "finite");
  need(std::isfinite(p.kp_Nm_per_N) && p.kp_Nm_per_N >= 0, "kp_Nm_per_N", p.kp_Nm_per_N, ">= 0");
  need(std::isfinite(p.ki_Nm_per_N_s) && p.ki_Nm_per_N_s >= 0, "ki_Nm_per_N_s", p.ki_Nm_per_N_s, ">= 0");
  need(std::isfinite(p.torque_limit_Nm) && p.torque_limit_Nm > 0, "torque_limit_Nm", p.torque_limit_Nm, "> 0");
  need(std::isfinite(p.rate_limit_Nm_s) && p.rate_limit_Nm_s > 0, "rate_limit_Nm_s", p.rate_limit_Nm_s, "> 0");
  need(std::isfinite(p.filter_time_constant_s) && p.filter_time_constant_s >= 0, "filter_time_constant_s",
       p.filter_time_constant_s, ">= 0");
  need(std::isfinite(p.start_time_s) && p.start_time_s >= 0, "start_time_s", p.start_time_s, ">= 0");
}

/// What the law reads from one SensorReadings sample.
struct LawInput {
  double time_s = 0.0;                        ///< simulation time of the reading [s]
  std::array<double, kWheels> leg_normal_N{}; ///< leg force sensors, ground-normal [N]
};

/// What the law writes into one ActuatorCommands sample.
struct LawOutput {
  std::array<double, kWheels> wheel_speed_rad_s{};  ///< [rad/s]
  std::array<double, kBogies> bogie_torque_Nm{};    ///< starboard, port, rear [N m]
};

/// Carried between calls.
struct LawState {
  bool have_reading = false;                     ///< filtered_N and last_time_s hold data
  double last_time_s = 0.0;                      ///< time of the last reading used [s]
  std::array<double, kWheels> filtered_N{};      ///< low-passed leg normal forces [N]
  double integral_Nm = 0.0;                      ///< PI integrator [N m]
  double torque_Nm = 0.0;                        ///< last commanded side-bogie torque [N m]
};

/// One law step on the newest reading. The controller is free-running, so the step is the
/// simulation time since the last reading it used (several plant steps when it runs slower
/// than the plant; 0 for a repeated reading). Law: PI on e = mean(ML, MR) − mean(FL, FR);
/// a positive torque moves load from the middle to the front wheel of each side bogie, so
/// e → 0 evens the front/middle loads. Saturated to ±torque_limit, slew-limited, and the
/// integrator only runs while the output is not clamped (conditional integration).
/// Non-finite leg forces hold the last command rather than integrating a NaN.
inline LawOutput lawStep(const LawParams& p, LawState& s, const LawInput& in) {
  LawOutput out;
  out.wheel_speed_rad_s.fill(p.wheel_speed_rad_s);
  bool finite = std::isfinite(in.time_s);
  for (double f : in.leg_normal_N) finite = finite && std::isfinite(f);
  if (!finite) {
    out.bogie_torque_Nm = {s.torque_Nm, s.torque_Nm, 0.0};
    return out;
  }
  const double dt = s.have_reading ? std::max(0.0, in.time_s - s.last_time_s) : 0.0;
  if (!s.have_reading) {
    s.filtered_N = in.leg_normal_N;
    s.have_reading = true;
  } else if (dt > 0.0) {
    const double alpha = dt / (p.filter_time_constant_s + dt);
    for (std::size_t i = 0; i < kWheels; ++i) s.filtered_N[i] += alpha * (in.leg_normal_N[i] - s.filtered_N[i]);
  }
  s.last_time_s = in.time_s;
  if (in.time_s < p.start_time_s) {
    // Settling: the plant ignores actuator commands; keep the loop at rest.
    s.integral_Nm = 0.0;
    s.torque_Nm = 0.0;
    out.bogie_torque_Nm = {0.0, 0.0, 0.0};
    return out;
  }
  const auto& f = s.filtered_N;
  const double error_N = 0.5 * (f[2] + f[3]) - 0.5 * (f[0] + f[1]);
  const double wanted = p.kp_Nm_per_N * error_N + s.integral_Nm;
  const double clamped = std::clamp(wanted, -p.torque_limit_Nm, p.torque_limit_Nm);
  const double step = p.rate_limit_Nm_s * dt;
  const double applied = std::clamp(clamped, s.torque_Nm - step, s.torque_Nm + step);
  if (applied == wanted) s.integral_Nm += p.ki_Nm_per_N_s * error_N * dt;
  s.integral_Nm = std::clamp(s.integral_Nm, -p.torque_limit_Nm, p.torque_limit_Nm);
  s.torque_Nm = applied;
  out.bogie_torque_Nm = {applied, applied, 0.0};  // the rear bogie is not actuated
  return out;
}

/// Why the controller stopped (or kRunning while it should go on).
enum class StopReason { kRunning, kStopCommand, kAbortCommand, kRunFinished, kIdleTimeout, kTimeout };

/// Process exit status for a stop reason: 0 clean stop, 1 run aborted, 3 timed out.
inline int exitCode(StopReason r) {
  switch (r) {
    case StopReason::kRunning:
    case StopReason::kStopCommand:
    case StopReason::kRunFinished: return 0;
    case StopReason::kAbortCommand: return 1;
    case StopReason::kIdleTimeout:
    case StopReason::kTimeout: return 3;
  }
  return 3;
}

/// Short text for a stop reason (for the log line).
inline const char* describe(StopReason r) {
  switch (r) {
    case StopReason::kRunning: return "running";
    case StopReason::kStopCommand: return "RunControl STOP";
    case StopReason::kAbortCommand: return "RunControl ABORT";
    case StopReason::kRunFinished: return "RunResult received";
    case StopReason::kIdleTimeout: return "no sensor readings within the idle timeout";
    case StopReason::kTimeout: return "overall timeout";
  }
  return "?";
}

/// Which run this controller serves and whether to keep going. The run id comes from the
/// durable RunConfig if one is seen, otherwise (or when fixed on the command line) from the
/// first SensorReadings; samples of any other run are ignored (a stale run on the same domain
/// must not drive this one).
struct RunTracker {
  std::uint64_t run_id = 0;        ///< 0 until known
  bool fixed = false;              ///< run id given on the command line: never adopt another
  bool saw_readings = false;       ///< at least one reading of this run arrived
  std::uint64_t newest_step = 0;   ///< newest step of a reading of this run
  StopReason stop = StopReason::kRunning;  ///< set once; never reset

  /// A RunConfig arrived: adopt its run id unless fixed or already serving readings of a run.
  void onRunConfig(std::uint64_t id) {
    if (!fixed && !saw_readings && id != 0) run_id = id;
  }
  /// A RunControl arrived: STOP / ABORT of this run (or of any run before one is known) end it.
  void onRunControl(std::uint64_t id, std::uint8_t command) {
    if (run_id != 0 && id != run_id) return;
    if (command == static_cast<std::uint8_t>(RunCommand::kStop)) stop = StopReason::kStopCommand;
    if (command == static_cast<std::uint8_t>(RunCommand::kAbort)) stop = StopReason::kAbortCommand;
  }
  /// A RunResult of this run arrived: the run is over.
  void onRunResult(std::uint64_t id) {
    if (run_id != 0 && id == run_id && stop == StopReason::kRunning) stop = StopReason::kRunFinished;
  }
  /// A SensorReadings arrived: true if it is of this run and newer than what was used.
  bool acceptReading(std::uint64_t id, std::uint64_t step) {
    if (id == 0) return false;
    if (run_id == 0) run_id = id;
    if (id != run_id) return false;
    if (saw_readings && step <= newest_step) return false;  // duplicate or out of order
    saw_readings = true;
    newest_step = step;
    return true;
  }
  /// Timeouts, given how long since the last accepted reading and since start [s].
  void checkTimeouts(double since_reading_s, double since_start_s, double idle_timeout_s, double timeout_s) {
    if (stop != StopReason::kRunning) return;
    if (saw_readings && since_reading_s > idle_timeout_s) stop = StopReason::kIdleTimeout;
    else if (since_start_s > timeout_s) stop = StopReason::kTimeout;
  }
};

}  // namespace rovercosim::external_controller
