// Unit tests of the example external controller's DDS-free logic (examples/external_controller).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control_law.hpp"

namespace ec = rovercosim::external_controller;

namespace {

ec::LawInput reading(double t, double front_N, double middle_N, double rear_N = 240.0) {
  ec::LawInput in;
  in.time_s = t;
  in.leg_normal_N = {front_N, front_N, middle_N, middle_N, rear_N, rear_N};
  return in;
}

}  // namespace

TEST(ExternalControllerLaw, WheelSpeedAlwaysCommanded) {
  ec::LawParams p;
  p.wheel_speed_rad_s = 0.4;
  ec::LawState s;
  const ec::LawOutput out = ec::lawStep(p, s, reading(0.0, 200, 300));
  for (double w : out.wheel_speed_rad_s) EXPECT_DOUBLE_EQ(w, 0.4);
}

TEST(ExternalControllerLaw, RestsBeforeStartTime) {
  ec::LawParams p;
  p.start_time_s = 1.0;
  ec::LawState s;
  for (int k = 0; k < 100; ++k) {
    const ec::LawOutput out = ec::lawStep(p, s, reading(0.005 * k, 150, 350));
    EXPECT_EQ(out.bogie_torque_Nm[0], 0.0);
  }
  EXPECT_EQ(s.integral_Nm, 0.0);
}

TEST(ExternalControllerLaw, MiddleHeavierGivesPositiveTorqueOnBothSideBogies) {
  ec::LawParams p;
  p.start_time_s = 0.0;
  ec::LawState s;
  ec::LawOutput out;
  for (int k = 0; k < 200; ++k) out = ec::lawStep(p, s, reading(0.005 * k, 200, 300));
  EXPECT_GT(out.bogie_torque_Nm[0], 0.0);
  EXPECT_EQ(out.bogie_torque_Nm[0], out.bogie_torque_Nm[1]);
  EXPECT_EQ(out.bogie_torque_Nm[2], 0.0);
  ec::LawState s2;
  for (int k = 0; k < 200; ++k) out = ec::lawStep(p, s2, reading(0.005 * k, 300, 200));
  EXPECT_LT(out.bogie_torque_Nm[0], 0.0);
}

TEST(ExternalControllerLaw, RateAndTorqueLimitsHoldAndIntegratorDoesNotWindUp) {
  ec::LawParams p;
  p.start_time_s = 0.0;
  p.rate_limit_Nm_s = 100.0;
  p.torque_limit_Nm = 30.0;
  ec::LawState s;
  double previous = 0.0;
  const double dt = 0.005;
  for (int k = 0; k < 400; ++k) {  // 2 s against a plant that never responds
    const ec::LawOutput out = ec::lawStep(p, s, reading(dt * k, 100, 400));
    EXPECT_LE(std::abs(out.bogie_torque_Nm[0] - previous), p.rate_limit_Nm_s * dt + 1e-12);
    EXPECT_LE(std::abs(out.bogie_torque_Nm[0]), p.torque_limit_Nm);
    previous = out.bogie_torque_Nm[0];
  }
  EXPECT_DOUBLE_EQ(previous, 30.0);
  EXPECT_LE(s.integral_Nm, p.torque_limit_Nm);
  // Error reverses: the output leaves the limit at once (no wound-up integrator to unwind).
  ec::LawOutput out = ec::lawStep(p, s, reading(dt * 400, 400, 100));
  for (int k = 401; k < 420; ++k) out = ec::lawStep(p, s, reading(dt * k, 400, 100));
  EXPECT_LT(out.bogie_torque_Nm[0], 30.0 - 100.0 * dt * 10);
}

TEST(ExternalControllerLaw, ConvergesOnAQuasiStaticBogie) {
  // Each N m of torque moves ~2.5 N from the middle to the front wheel (side-bogie wheelbase
  // ~0.4 m): with loads 200/300 the error vanishes at T = 20 N m.
  ec::LawParams p;
  p.start_time_s = 0.0;
  ec::LawState s;
  double torque = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 10 s at 200 Hz
    const double shift = 2.5 * torque;
    torque = ec::lawStep(p, s, reading(0.005 * k, 200 + shift, 300 - shift)).bogie_torque_Nm[0];
  }
  EXPECT_NEAR(torque, 20.0, 0.2);
}

TEST(ExternalControllerLaw, NonFiniteReadingHoldsTheLastCommand) {
  ec::LawParams p;
  p.start_time_s = 0.0;
  ec::LawState s;
  ec::LawOutput out;
  for (int k = 0; k < 50; ++k) out = ec::lawStep(p, s, reading(0.005 * k, 200, 300));
  const double held = out.bogie_torque_Nm[0];
  const double integral = s.integral_Nm;
  ec::LawInput bad = reading(0.3, 200, 300);
  bad.leg_normal_N[3] = std::numeric_limits<double>::quiet_NaN();
  out = ec::lawStep(p, s, bad);
  EXPECT_EQ(out.bogie_torque_Nm[0], held);
  EXPECT_EQ(s.integral_Nm, integral);
  EXPECT_TRUE(std::isfinite(s.filtered_N[3]));
}

TEST(ExternalControllerLaw, ValidateNamesTheField) {
  ec::LawParams p;
  p.torque_limit_Nm = 0.0;
  try {
    ec::validate(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("torque_limit_Nm"), std::string::npos) << e.what();
  }
  p = {};
  p.kp_Nm_per_N = -1.0;
  EXPECT_THROW(ec::validate(p), std::invalid_argument);
  EXPECT_NO_THROW(ec::validate(ec::LawParams{}));
}

TEST(ExternalControllerRun, AdoptsRunIdFromConfigAndIgnoresOtherRuns) {
  ec::RunTracker t;
  t.onRunConfig(42);
  EXPECT_EQ(t.run_id, 42u);
  EXPECT_FALSE(t.acceptReading(7, 0));  // a stale run on the same domain
  EXPECT_TRUE(t.acceptReading(42, 0));
  EXPECT_TRUE(t.acceptReading(42, 5));
  EXPECT_FALSE(t.acceptReading(42, 5));  // duplicate
  EXPECT_FALSE(t.acceptReading(42, 3));  // out of order
  EXPECT_EQ(t.newest_step, 5u);
  t.onRunConfig(43);  // a new config while serving readings does not switch runs
  EXPECT_EQ(t.run_id, 42u);
}

TEST(ExternalControllerRun, AdoptsRunIdFromFirstReadingWithoutConfig) {
  ec::RunTracker t;
  EXPECT_FALSE(t.acceptReading(0, 0));  // run id 0 is never valid
  EXPECT_TRUE(t.acceptReading(9, 10));
  EXPECT_EQ(t.run_id, 9u);
  EXPECT_FALSE(t.acceptReading(8, 11));
}

TEST(ExternalControllerRun, FixedRunIdIsKept) {
  ec::RunTracker t;
  t.run_id = 5;
  t.fixed = true;
  t.onRunConfig(6);
  EXPECT_EQ(t.run_id, 5u);
  EXPECT_FALSE(t.acceptReading(6, 0));
  EXPECT_TRUE(t.acceptReading(5, 0));
}

TEST(ExternalControllerRun, StopsOnStopAbortAndResultOfItsRunOnly) {
  ec::RunTracker t;
  t.onRunConfig(42);
  t.onRunControl(41, static_cast<std::uint8_t>(ec::RunCommand::kStop));
  EXPECT_EQ(t.stop, ec::StopReason::kRunning);
  t.onRunControl(42, static_cast<std::uint8_t>(ec::RunCommand::kStart));
  EXPECT_EQ(t.stop, ec::StopReason::kRunning);
  t.onRunControl(42, static_cast<std::uint8_t>(ec::RunCommand::kStop));
  EXPECT_EQ(t.stop, ec::StopReason::kStopCommand);
  EXPECT_EQ(ec::exitCode(t.stop), 0);

  ec::RunTracker a;
  a.onRunConfig(42);
  a.onRunControl(42, static_cast<std::uint8_t>(ec::RunCommand::kAbort));
  EXPECT_EQ(a.stop, ec::StopReason::kAbortCommand);
  EXPECT_EQ(ec::exitCode(a.stop), 1);

  ec::RunTracker r;
  r.onRunConfig(42);
  r.onRunResult(41);
  EXPECT_EQ(r.stop, ec::StopReason::kRunning);
  r.onRunResult(42);
  EXPECT_EQ(r.stop, ec::StopReason::kRunFinished);
  EXPECT_EQ(ec::exitCode(r.stop), 0);
}

TEST(ExternalControllerRun, Timeouts) {
  ec::RunTracker t;
  t.checkTimeouts(100.0, 1.0, 2.0, 600.0);  // no reading yet: idle timeout does not apply
  EXPECT_EQ(t.stop, ec::StopReason::kRunning);
  t.checkTimeouts(0.0, 601.0, 2.0, 600.0);
  EXPECT_EQ(t.stop, ec::StopReason::kTimeout);
  EXPECT_EQ(ec::exitCode(t.stop), 3);

  ec::RunTracker i;
  EXPECT_TRUE(i.acceptReading(3, 0));
  i.checkTimeouts(1.0, 5.0, 2.0, 600.0);
  EXPECT_EQ(i.stop, ec::StopReason::kRunning);
  i.checkTimeouts(2.5, 5.0, 2.0, 600.0);
  EXPECT_EQ(i.stop, ec::StopReason::kIdleTimeout);
}
