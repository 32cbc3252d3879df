// The steady-state summary: which steps a window takes (its edges, a half step of margin), the
// means and eta of what they saw, the rover's slip, a window the run never reached, the further
// windows in order, and the glance at the latest steps.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rovercosim/logger/summary.hpp"

namespace rovercosim::logger {
namespace {

/// Step k at t = (k + 1) dt: normal forces 100, 200, ... 600 N, slip 0.3 on every wheel, the
/// body at 0.05 m/s, wheels commanded 0.4 rad/s, a winch at 80 N, bogie torques 1, 2, 3 N m.
StepRecord stepAt(std::uint64_t k, double dt_s) {
  StepRecord r;
  r.kinematics.step = r.contacts.step = r.sensors.step = r.commands.step = k;
  r.kinematics.time_s = static_cast<double>(k + 1) * dt_s;
  for (int i = 0; i < kWheelCount; ++i) {
    r.contacts.force_normal_N[i] = 100.0 * (i + 1);
    r.contacts.force_lon_N[i] = 10.0;
    r.contacts.slip[i] = 0.3;
    r.contacts.sinkage_m[i] = 0.02;
    r.contacts.passes[i] = i / 2;
    r.commands.wheel_speed_rad_s[i] = 0.4;
  }
  r.sensors.body_velocity_m_s = {0.05, 0.0, 0.0};
  r.sensors.winch_tension_N = 80.0;
  r.sensors.bogie_torque_Nm = {1.0, 2.0, 3.0};
  return r;
}

SummaryConfig config() {
  SummaryConfig c;
  c.dt_s = 0.001;
  c.steady_start_s = 0.5;
  c.steady_end_s = 0.6;
  c.wheel_radius_m = 0.175;
  return c;
}

TEST(Summary, AWindowTakesTheStepsFromItsStartToItsEndInclusive) {
  SummaryAccumulator acc(config());
  for (std::uint64_t k = 0; k < 1000; ++k) acc.onStep(stepAt(k, 0.001));
  const RunSummary s = acc.finish();
  EXPECT_EQ(s.steps, 1000u);
  EXPECT_DOUBLE_EQ(s.sim_time_s, 1.0);
  EXPECT_EQ(s.steady_samples, 101u);  // t = 0.500, 0.501, ..., 0.600
}

TEST(Summary, MeansEtaAndRoverSlipOfTheWindow) {
  SummaryAccumulator acc(config());
  for (std::uint64_t k = 0; k < 1000; ++k) acc.onStep(stepAt(k, 0.001));
  const RunSummary s = acc.finish();
  // Forces 100..600 N: mean 350 N, squared deviations 175000 N^2 over 6 (population) or 5.
  EXPECT_NEAR(s.nfd_N, std::sqrt(175000.0 / 6.0), 1e-9);
  EXPECT_NEAR(s.nfd_sample_N, std::sqrt(175000.0 / 5.0), 1e-9);
  EXPECT_NEAR(s.mean_slip, 0.3, 1e-12);
  EXPECT_NEAR(s.rover_slip, 1.0 - 0.05 / (0.175 * 0.4), 1e-12);
  EXPECT_NEAR(s.drawbar_pull_N, 60.0, 1e-9);  // six wheels at 10 N
  EXPECT_NEAR(s.winch_tension_N, 80.0, 1e-9);
  EXPECT_NEAR(s.wheel_normal_forces_N[5], 600.0, 1e-9);
  EXPECT_NEAR(s.wheel_sinkage_m[0], 0.02, 1e-15);
  EXPECT_EQ(s.wheel_max_passes[4], 2);
  EXPECT_NEAR(s.bogie_torque_Nm[2], 3.0, 1e-12);
}

TEST(Summary, AWindowTheRunNeverReachedHasNoResultsInTheJson) {
  SummaryConfig c = config();
  c.windows = {{"early", 0.1, 0.2}, {"late", 5.0, 6.0}};
  SummaryAccumulator acc(c);
  for (std::uint64_t k = 0; k < 1000; ++k) acc.onStep(stepAt(k, 0.001));
  const nlohmann::json j = summaryToJson(acc.finish());
  ASSERT_EQ(j.at("windows").size(), 2u);
  EXPECT_EQ(j["windows"][0]["name"], "early");
  EXPECT_EQ(j["windows"][0]["steady_state"]["samples"], 101u);
  EXPECT_TRUE(j["windows"][0].contains("nfd_N"));
  EXPECT_EQ(j["windows"][1]["name"], "late");
  EXPECT_EQ(j["windows"][1]["steady_state"]["samples"], 0u);
  EXPECT_FALSE(j["windows"][1].contains("nfd_N")) << "a window without samples has no results, not zeros";
  EXPECT_TRUE(j.contains("nfd_N"));
  EXPECT_EQ(j["wheel_order"].size(), static_cast<std::size_t>(kWheelCount));
}

TEST(Summary, RecentStepsGlanceAtTheStepsSinceTheLastTake) {
  RecentSteps recent(0.175);
  EXPECT_EQ(recent.take().samples, 0u);
  for (std::uint64_t k = 0; k < 10; ++k) recent.add(stepAt(k, 0.001));
  const StepGlance g = recent.take();
  EXPECT_EQ(g.samples, 10u);
  EXPECT_EQ(g.step, 9u);
  EXPECT_NEAR(g.nfd_N, std::sqrt(175000.0 / 6.0), 1e-9);
  EXPECT_NEAR(g.mean_slip, 0.3, 1e-12);
  EXPECT_NEAR(g.rover_slip, 1.0 - 0.05 / (0.175 * 0.4), 1e-12);
  const StepGlance again = recent.take();
  EXPECT_EQ(again.samples, 0u);
  EXPECT_EQ(again.nfd_N, 0.0);
}

}  // namespace
}  // namespace rovercosim::logger
