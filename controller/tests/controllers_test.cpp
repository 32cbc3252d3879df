#include "rovercosim/controller/controllers.hpp"

#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace rc = rovercosim::controller;
using rovercosim::controller::testing::contains;
using rovercosim::controller::testing::invalidMessage;

namespace {

rc::ControllerInput loads(double time_s, double front, double middle, double rear) {
  rc::ControllerInput in;
  in.time_s = time_s;
  in.leg_normal_N = {front, front, middle, middle, rear, rear};
  return in;
}

/// Quasi-static side bogie: torque T moves T / L_b from the middle to the front wheel.
struct BogiePlant {
  double front0_N = 150.0;
  double middle0_N = 320.0;
  double rear_N = 242.35;
  double wheelbase_m = 0.4;
  rc::ControllerInput sense(double time_s, double torque_Nm) const {
    return loads(time_s, front0_N + torque_Nm / wheelbase_m, middle0_N - torque_Nm / wheelbase_m,
                 rear_N);
  }
};

rc::ControllerParams optimalParams() {
  rc::ControllerParams p;
  p.mode = "optimal";
  // Study eq. 14 (soil B, 50 % slip): front pass 1, middle pass 2, rear pass 3.
  p.optimal.drawbar_pull_curves = {{-2.50e-4, 0.215, 1.73}, {-2.46e-4, 0.252, 2.29},
                                   {-2.47e-4, 0.259, 2.43}};
  return p;
}

}  // namespace

TEST(Controllers, PassiveCommandsWheelSpeedAndNoTorque) {
  rc::ControllerParams p;
  auto c = rc::makeController(p);
  const auto out = c->step(loads(0.0, 100, 300, 200));
  for (double w : out.wheel_speed_rad_s) EXPECT_EQ(w, p.wheel_speed_rad_s);
  EXPECT_EQ(p.wheel_speed_rad_s, 0.4);
  for (double t : out.bogie_torque_Nm) EXPECT_EQ(t, 0.0);
  EXPECT_EQ(out.payload_position_m, 0.0);
}

TEST(Controllers, ScheduleStepsAtTheBreakpointSteps) {
  // Study §5: 0 → 20 N m at 3 s → 50 N m at 5 s, at 1 kHz.
  rc::ControllerParams p;
  p.mode = "schedule";
  p.schedule = {{3.0, 20.0}, {5.0, 50.0}};
  auto c = rc::makeController(p);
  for (long k = 0; k <= 6000; ++k) {
    const double t = static_cast<double>(k) * p.step_s;
    const auto out = c->step(loads(t, 200, 300, 200));
    const double expected = k < 3000 ? 0.0 : (k < 5000 ? 20.0 : 50.0);
    ASSERT_EQ(out.bogie_torque_Nm[rc::kStarboard], expected) << "step " << k;
    ASSERT_EQ(out.bogie_torque_Nm[rc::kPort], expected) << "step " << k;
    ASSERT_EQ(out.bogie_torque_Nm[rc::kRear], 0.0);
  }
  EXPECT_EQ(rc::scheduledTorque(p.schedule, 4.2), 20.0);
  EXPECT_EQ(rc::scheduledTorque({}, 4.2), 0.0);
}

TEST(Controllers, ValidationNamesTheKey) {
  rc::ControllerParams p;
  p.mode = "schedule";
  p.schedule = {{0.0, 0.0}, {3.0, 20.0}, {2.0, 50.0}};
  std::string m = invalidMessage([&] { rc::makeController(p); });
  EXPECT_TRUE(contains(m, "controller.schedule[2].time_s")) << m;
  p.schedule = {{0.0, 0.0}, {3.0, 61.0}};
  m = invalidMessage([&] { rc::makeController(p); });
  EXPECT_TRUE(contains(m, "controller.schedule[1].torque_Nm")) << m;
  p.schedule = {{-1.0, 0.0}};
  m = invalidMessage([&] { rc::makeController(p); });
  EXPECT_TRUE(contains(m, "controller.schedule[0].time_s")) << m;

  rc::ControllerParams q;
  q.mode = "bang-bang";
  m = invalidMessage([&] { rc::makeController(q); });
  EXPECT_TRUE(contains(m, "controller.mode")) << m;
  EXPECT_TRUE(contains(m, "bang-bang")) << m;
  q.mode = "nfd-feedback";
  q.torque_limit_Nm = 0.0;
  m = invalidMessage([&] { rc::makeController(q); });
  EXPECT_TRUE(contains(m, "controller.torque_limit_Nm")) << m;
  q.torque_limit_Nm = 60.0;
  q.torque_rate_limit_Nm_s = -1.0;
  m = invalidMessage([&] { rc::makeController(q); });
  EXPECT_TRUE(contains(m, "controller.torque_rate_limit_Nm_s")) << m;
  q.torque_rate_limit_Nm_s = 100.0;
  q.feedback.antiwindup_time_s = 0.0;
  m = invalidMessage([&] { rc::makeController(q); });
  EXPECT_TRUE(contains(m, "controller.feedback.antiwindup_time_s")) << m;

  auto o = optimalParams();
  o.optimal.drawbar_pull_curves.pop_back();
  m = invalidMessage([&] { rc::makeController(o); });
  EXPECT_TRUE(contains(m, "controller.optimal.drawbar_pull_curves")) << m;
}

TEST(Controllers, StepRejectsNonFiniteInputAndTimeGoingBack) {
  auto c = rc::makeController(rc::ControllerParams{});
  auto in = loads(1.0, 100, 200, 300);
  in.leg_normal_N[3] = NAN;
  std::string m = invalidMessage([&] { c->step(in); });
  EXPECT_TRUE(contains(m, "leg_normal_N[3]")) << m;
  c->step(loads(1.0, 100, 200, 300));
  m = invalidMessage([&] { c->step(loads(0.5, 100, 200, 300)); });
  EXPECT_TRUE(contains(m, "time_s")) << m;
}

TEST(Controllers, FeedbackSignExcessMiddleLoadGivesPositiveTorque) {
  rc::ControllerParams p;
  p.mode = "nfd-feedback";
  auto middle_heavy = rc::makeController(p);
  auto front_heavy = rc::makeController(p);
  rc::ControllerOutput a;
  rc::ControllerOutput b;
  for (int k = 0; k < 50; ++k) {
    a = middle_heavy->step(loads(k * p.step_s, 150, 320, 240));
    b = front_heavy->step(loads(k * p.step_s, 320, 150, 240));
  }
  EXPECT_GT(a.bogie_torque_Nm[rc::kStarboard], 0.0);
  EXPECT_EQ(a.bogie_torque_Nm[rc::kStarboard], a.bogie_torque_Nm[rc::kPort]);
  EXPECT_LT(b.bogie_torque_Nm[rc::kStarboard], 0.0);
  EXPECT_EQ(a.bogie_torque_Nm[rc::kRear], 0.0);
  EXPECT_GT(middle_heavy->state().nfd_N, 0.0);
}

TEST(Controllers, FeedbackRespectsTheRateAndTorqueLimits) {
  rc::ControllerParams p;
  p.mode = "nfd-feedback";
  p.torque_rate_limit_Nm_s = 40.0;
  p.feedback.kp_Nm_per_N = 10.0;  // a huge error demand: only the limits shape the output
  auto c = rc::makeController(p);
  double previous = 0.0;
  int first_at_limit = -1;
  for (int k = 0; k < 3000; ++k) {
    const double t = c->step(loads(k * p.step_s, 100, 400, 240)).bogie_torque_Nm[rc::kPort];
    ASSERT_LE(std::abs(t - previous), p.torque_rate_limit_Nm_s * p.step_s * (1 + 1e-9)) << k;
    ASSERT_LE(std::abs(t), p.torque_limit_Nm);
    if (first_at_limit < 0 && t == p.torque_limit_Nm) first_at_limit = k;
    previous = t;
  }
  // 60 N m at 40 N m/s: the limit is reached after 1.5 s = 1500 steps, not before.
  EXPECT_NEAR(first_at_limit, 1500, 2);
}

TEST(Controllers, FeedbackDoesNotWindUpAgainstASaturatedPlant) {
  rc::ControllerParams p;
  p.mode = "nfd-feedback";
  auto c = rc::makeController(p);
  int k = 0;
  // 10 s of a plant that does not respond: the middle wheels stay 400 N heavier.
  for (; k < 10000; ++k) c->step(loads(k * p.step_s, 100, 500, 240));
  EXPECT_EQ(c->state().torque.output, p.torque_limit_Nm);
  // Without anti-windup the integrator would hold ki · 400 N · 10 s = 2000 N m.
  EXPECT_LT(std::abs(c->state().torque.integral), 2.0 * p.torque_limit_Nm);
  // The error reverses (front now 100 N heavier): the torque must leave the limit at once and
  // cross zero after about (60 N m) / (ki · 100 N) = 1.2 s, not after the 40 s a wound-up
  // integrator would need.
  const int flip = k;
  int left_limit = -1;
  int crossed_zero = -1;
  for (; k < flip + 3000; ++k) {
    const double t = c->step(loads(k * p.step_s, 350, 250, 240)).bogie_torque_Nm[rc::kPort];
    if (left_limit < 0 && t < p.torque_limit_Nm) left_limit = k - flip;
    if (crossed_zero < 0 && t < 0.0) crossed_zero = k - flip;
  }
  EXPECT_GE(left_limit, 0);
  EXPECT_LT(left_limit, 100);
  EXPECT_GE(crossed_zero, 0);
  EXPECT_LT(crossed_zero, 2000);
}

TEST(Controllers, FeedbackBalancesFrontAndMiddleOnAStaticBogie) {
  rc::ControllerParams p;
  p.mode = "nfd-feedback";
  auto c = rc::makeController(p);
  const BogiePlant plant;
  double torque = c->step(plant.sense(0.0, 0.0)).bogie_torque_Nm[rc::kStarboard];
  const double nfd_start = c->state().nfd_N;
  for (int k = 1; k < 8000; ++k) torque = c->step(plant.sense(k * p.step_s, torque)).bogie_torque_Nm[0];
  // Balance needs T = L_b (M0 − F0) / 2 = 34 N m (inside the limit).
  const double expected = plant.wheelbase_m * (plant.middle0_N - plant.front0_N) / 2.0;
  EXPECT_NEAR(torque, expected, 0.05);
  EXPECT_LT(c->state().nfd_N, nfd_start);
  EXPECT_NEAR(c->state().split_error_N, 0.0, 0.5);
}

TEST(Controllers, OptimalTargetEqualsTheOptimiserResult) {
  const auto p = optimalParams();
  rc::OptimalController c(p);
  rc::LoadOptimizerParams lp{p.optimal.drawbar_pull_curves, p.optimal.total_load_N, 2};
  const auto expected = rc::optimizeLoad(lp);
  ASSERT_EQ(c.target().normal_forces_N.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(c.target().normal_forces_N[i], expected.normal_forces_N[i]);
  }
  EXPECT_DOUBLE_EQ(c.target().nfd_sample_N, expected.nfd_sample_N);
}

TEST(Controllers, OptimalTracksTheTargetSplitAndRearShare) {
  auto p = optimalParams();
  p.optimal.payload.enabled = true;
  rc::OptimalController c(p);
  const auto& target = c.target().normal_forces_N;
  BogiePlant plant;
  plant.front0_N = 120.0;
  plant.middle0_N = 330.0;
  double torque = 0.0;
  rc::ControllerOutput out;
  for (int k = 0; k < 10000; ++k) {
    out = c.step(plant.sense(k * p.step_s, torque));
    torque = out.bogie_torque_Nm[rc::kStarboard];
  }
  const auto in = plant.sense(10.0, torque);
  const double front = in.leg_normal_N[rc::kFL];
  const double middle = in.leg_normal_N[rc::kML];
  EXPECT_NEAR(front / (front + middle), target[0] / (target[0] + target[1]), 1e-3);
  // The rear (242.35 N) is below its target share (≈ 264 N of this plant's load): the payload
  // slides rearward (this plant does not respond to it), within its limits.
  EXPECT_LT(out.payload_position_m, 0.0);
  EXPECT_GE(out.payload_position_m, p.optimal.payload.min_position_m);
}

TEST(Controllers, RestoredStateContinuesBitForBit) {
  // Checkpoint/replay: a controller restored from another's state produces identical commands.
  auto p = optimalParams();
  p.optimal.payload.enabled = true;
  rc::OptimalController a(p);
  rc::OptimalController b(p);
  const BogiePlant plant;
  double torque = 0.0;
  for (int k = 0; k < 1500; ++k) torque = a.step(plant.sense(k * p.step_s, torque)).bogie_torque_Nm[0];
  b.setState(a.state());
  for (int k = 1500; k < 3000; ++k) {
    const auto in = plant.sense(k * p.step_s, torque);
    const auto oa = a.step(in);
    const auto ob = b.step(in);
    ASSERT_EQ(oa.bogie_torque_Nm, ob.bogie_torque_Nm) << k;
    ASSERT_EQ(oa.payload_position_m, ob.payload_position_m) << k;
    torque = oa.bogie_torque_Nm[0];
  }
  EXPECT_EQ(a.state().steps, 3000u);
}

TEST(Controllers, FeedbackFilterHasItsTimeConstant) {
  rc::ControllerParams p;
  p.mode = "nfd-feedback";
  p.feedback.filter_time_constant_s = 0.05;
  rc::NfdFeedbackController c(p);
  c.step(loads(0.0, 200, 200, 200));  // the filter starts at the first reading
  EXPECT_EQ(c.state().filtered_normal_N[rc::kML], 200.0);
  const int steps = static_cast<int>(std::lround(p.feedback.filter_time_constant_s / p.step_s));
  for (int k = 1; k <= steps; ++k) c.step(loads(k * p.step_s, 200, 300, 200));
  // After one time constant a first-order filter has covered 1 − 1/e of a 100 N step.
  EXPECT_NEAR(c.state().filtered_normal_N[rc::kML], 200.0 + 100.0 * (1.0 - std::exp(-1.0)), 0.5);
  EXPECT_EQ(c.state().filtered_normal_N[rc::kFL], 200.0);
}

TEST(Controllers, PayloadLimitsAreValidated) {
  auto p = optimalParams();
  p.optimal.payload.enabled = true;
  p.optimal.payload.min_position_m = 0.2;
  p.optimal.payload.max_position_m = 0.1;
  std::string m = invalidMessage([&] { rc::makeController(p); });
  EXPECT_TRUE(contains(m, "controller.optimal.payload.max_position_m")) << m;
  p.optimal.payload.max_position_m = 0.5;
  m = invalidMessage([&] { rc::makeController(p); });  // initial 0 m is outside [0.2, 0.5]
  EXPECT_TRUE(contains(m, "controller.payload_position_m")) << m;
  p = optimalParams();
  p.optimal.drawbar_pull_curves[1] = {-1e-4, -0.1, -5.0};  // F_D < 0 everywhere
  m = invalidMessage([&] { rc::makeController(p); });
  EXPECT_TRUE(contains(m, "infeasible")) << m;
  EXPECT_TRUE(contains(m, "controller.optimal.drawbar_pull_curves[1]")) << m;
}
