// Physics tests of the plant step with the stand-in terrain: free fall, energy, statics,
// bogie torque, payload, slope, winch, implicit coupling, bad input, determinism, sensors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>

#include "rovercosim/plant/plant.hpp"
#include "standin_contact.hpp"

namespace rovercosim::plant {
namespace {

using spatial::Vec3;
using testing::StandInContact;
using testing::StandInSim;

constexpr double kDt = 1e-3;

double sum(const std::array<double, 6>& a) { return std::accumulate(a.begin(), a.end(), 0.0); }

bool bitwiseEqual(const PlantState& a, const PlantState& b) {
  return std::memcmp(a.q.data(), b.q.data(), sizeof(double) * kNq) == 0 &&
         std::memcmp(a.u.data(), b.u.data(), sizeof(double) * kNv) == 0 &&
         std::memcmp(a.bogie_torque_Nm.data(), b.bogie_torque_Nm.data(), sizeof(double) * kBogieCount) == 0 &&
         a.payload_position_m == b.payload_position_m && a.time_s == b.time_s && a.rng == b.rng;
}

TEST(FreeFall, ExactDiscreteParabolaWithoutSpinDrift) {
  PlantParams params;
  params.slope_rad = 0.2;  // gravity with an x component too
  const PlantModel model{params};
  PlantWorkspace ws;
  PlantState s = initialState(model);
  s.q(2) = 100.0;  // far above the ground: no contact
  const Vec3 v0(0.3, -0.1, 1.0);
  s.u.segment<3>(3) = v0;
  const Vec3 p0 = s.q.head<3>();
  const VecQ q_start = s.q;
  std::array<WheelContact, kWheelCount> none{};
  const PlantCommands cmd{};
  const int n = 1000;
  for (int k = 0; k < n; ++k) ASSERT_TRUE(step(model, ws, s, none, cmd, kDt).ok());
  const Vec3 g = model.gravity_G_m_s2;
  const double t = n * kDt;
  EXPECT_LT((s.u.segment<3>(3) - (v0 + g * t)).norm(), 1e-10);
  // Semi-implicit Euler: p_n = p0 + v0 t + g dt^2 n(n+1)/2 exactly ...
  const Vec3 p_discrete = p0 + v0 * t + g * (kDt * kDt * n * (n + 1) / 2.0);
  EXPECT_LT((s.q.head<3>() - p_discrete).norm(), 1e-9);
  // ... which is the parabola up to the O(dt) offset g t dt / 2.
  const Vec3 p_exact = p0 + v0 * t + 0.5 * g * t * t;
  EXPECT_NEAR((s.q.head<3>() - p_exact).norm(), 0.5 * g.norm() * t * kDt, 1e-9);
  EXPECT_LT(s.u.head<3>().norm(), 1e-12);                      // no spin appears (round-off only)
  EXPECT_LT((s.q.segment<4>(3) - q_start.segment<4>(3)).norm(), 1e-12);  // orientation untouched
  EXPECT_LT(s.u.tail<9>().norm(), 1e-12);                     // joints stay at rest
}

// Passive, weightless rover with swinging bogies and spinning wheels: energy and momentum.
double maxEnergyDrift(double dt, double duration) {
  PlantParams params;
  params.gravity_m_s2 = 0.0;
  params.motor.velocity_gain_Nm_s_per_rad = 0.0;  // passive wheels
  params.motor.integral_gain_Nm_per_rad = 0.0;
  const PlantModel model{params};
  PlantWorkspace ws;
  PlantState s = initialState(model);
  s.q(2) = 10.0;
  s.u(kBogieV + 0) = -0.5;
  s.u(kBogieV + 1) = 1.0;
  s.u(kBogieV + 2) = 0.8;
  for (int w = 0; w < kWheelCount; ++w) s.u(kWheelV + w) = 2.0 - 0.5 * w;
  s.u(2) = 0.1;
  const double e0 = kineticEnergy(model, ws, s);
  std::array<WheelContact, kWheelCount> none{};
  const PlantCommands cmd{};
  double drift = 0.0;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < n; ++k) {
    if (!step(model, ws, s, none, cmd, dt).ok()) return 1e9;
    drift = std::max(drift, std::abs(kineticEnergy(model, ws, s) - e0) / e0);
  }
  // The bogies did swing (otherwise the test would be trivial).
  EXPECT_GT(std::abs(s.q(kBogieQ + 1)), 0.5);
  return drift;
}

TEST(Energy, PassiveSwingingBogiesConserveEnergyWithDriftShrinkingWithDt) {
  const double d1 = maxEnergyDrift(1e-3, 2.0);
  const double d2 = maxEnergyDrift(5e-4, 2.0);
  EXPECT_LT(d1, 1e-2);
  EXPECT_LT(d2, 0.7 * d1) << "drift must shrink with dt: " << d1 << " -> " << d2;
  RecordProperty("energy_drift_dt_1ms", std::to_string(d1));
  RecordProperty("energy_drift_dt_0p5ms", std::to_string(d2));
}

// Settles the rover with the stand-in terrain and returns the six normal forces.
std::array<double, 6> settledNormalForces(PlantParams params, double bogie_torque_Nm, double seconds = 3.0) {
  StandInSim sim(params);
  sim.commands.bogie_torque_Nm = {bogie_torque_Nm, bogie_torque_Nm, 0.0};
  sim.commands.payload_position_m = params.rover.payload_initial_x_m;  // hold the payload where it is
  EXPECT_TRUE(sim.run(static_cast<int>(seconds / kDt), kDt).ok());
  return sim.sensors().leg_normal_N;
}

TEST(Statics, SettledNormalForcesMatchHandStatics) {
  const PlantParams params;
  const std::array<double, 6> n = settledNormalForces(params, 0.0);
  const PlantModel model{params};
  const std::array<double, 6> hand = staticNormalForces(model);
  EXPECT_NEAR(sum(n), 1424.7, 0.005 * 1424.7);
  EXPECT_NEAR(sum(hand), 1424.7, 1e-9);
  for (int w = 0; w < kWheelCount; ++w) EXPECT_NEAR(n[w], hand[w], 0.02 * hand[w]) << "wheel " << w;
  // Middle wheels carry more than front ones with the pivot near the middle wheel.
  EXPECT_GT(n[2], n[0]);
}

TEST(Statics, PositiveBogieTorqueMovesLoadFromMiddleToFront) {
  const PlantParams params;
  const PlantModel model{params};
  const double T = 30.0;
  const std::array<double, 6> n0 = settledNormalForces(params, 0.0);
  const std::array<double, 6> n1 = settledNormalForces(params, T);
  const double dNf = n1[0] - n0[0];
  const double dNm = n1[2] - n0[2];
  EXPECT_GT(dNf, 0.0);
  EXPECT_LT(dNm, 0.0);
  // Side-bogie moment balance: dN_f L_b = T + (x_p - x_m) dS, i.e. T / L_b at constant pivot load.
  const RoverParams& r = params.rover;
  const double Lb = r.front_wheel_x_m - r.middle_wheel_x_m;
  const double dS = dNf + dNm;
  EXPECT_NEAR(dNf * Lb, T + (r.side_pivot_x_m - r.middle_wheel_x_m) * dS, 0.05 * T);
  // The nose-down reaction on the body also moves load to the rear wheels (study section 6.1).
  EXPECT_GT(n1[4] - n0[4], 0.0);
  // Against the hand statics' sensitivities.
  const std::array<double, 6> h0 = staticNormalForces(model, 0.0);
  const std::array<double, 6> h1 = staticNormalForces(model, T);
  for (int w = 0; w < kWheelCount; ++w) {
    EXPECT_NEAR(n1[w] - n0[w], h1[w] - h0[w], 0.05 * std::abs(h1[w] - h0[w]) + 0.5) << "wheel " << w;
  }
}

TEST(Statics, FrontMassesOnTheSideBogiesLoadTheFrontWheelsThroughTheBogieLever) {
  PlantParams params;
  params.rover.mass_config = MassConfig::kFront;
  params.rover.front_attachment_mount = FrontMount::kBody;
  const std::array<double, 6> on_body = settledNormalForces(params, 0.0);
  params.rover.front_attachment_mount = FrontMount::kSideBogies;
  const std::array<double, 6> on_bogies = settledNormalForces(params, 0.0);
  const PlantModel model{params};
  const std::array<double, 6> hand = staticNormalForces(model, 0.0);
  for (int w = 0; w < kWheelCount; ++w) EXPECT_NEAR(on_bogies[w], hand[w], 0.02 * hand[w] + 1.0) << "wheel " << w;
  // Same weight. On the body, masses ahead of the side pivots tip it forward about them and
  // unload the rear wheels; on the bogies they load only the bogies' own wheels, the front one
  // more than through the pivot.
  EXPECT_NEAR(sum(on_bogies), sum(on_body), 0.005 * 1424.7);
  const RoverParams& r = params.rover;
  ASSERT_GT(r.front_attachment_x_m, r.side_pivot_x_m);
  EXPECT_GT(on_bogies[4], on_body[4] + 5.0);
  EXPECT_GT(on_bogies[0], on_body[0] + 5.0);
  EXPECT_LT(on_bogies[2], on_body[2] - 5.0);
}

TEST(Statics, PayloadForwardShiftsLoadFromRearToSides) {
  PlantParams params;
  params.rover.mass_config = MassConfig::kSlidingPayload;
  params.rover.payload_initial_x_m = -0.5;
  const std::array<double, 6> back = settledNormalForces(params, 0.0);
  params.rover.payload_initial_x_m = 0.5;
  const std::array<double, 6> fwd = settledNormalForces(params, 0.0);
  EXPECT_LT(fwd[4] + fwd[5], back[4] + back[5] - 50.0);
  EXPECT_GT(fwd[0] + fwd[2], back[0] + back[2] + 25.0);
  const PlantModel model{params};
  const std::array<double, 6> hand = staticNormalForces(model, 0.0, 0.5);
  // The nearly unloaded rear wheels get an absolute allowance: the hand statics ignore the
  // settled nose-down pitch (front springs compress more), which moves the CoM by ~1 mm.
  for (int w = 0; w < kWheelCount; ++w) {
    EXPECT_NEAR(fwd[w], hand[w], 0.02 * hand[w] + 0.003 * 1424.7) << "wheel " << w;
  }
}

TEST(Statics, PositiveRearTorqueMovesLoadFromLeftToRightRearWheel) {
  StandInSim sim{PlantParams{}};
  sim.commands.bogie_torque_Nm = {0.0, 0.0, 20.0};
  ASSERT_TRUE(sim.run(3000, kDt).ok());
  const SensorOutput s = sim.sensors();
  // Roll about +x lifts the left (RL) wheel: moment balance about the rear pivot.
  const double half_track = PlantParams{}.rover.track_half_width_m;
  EXPECT_NEAR((s.leg_normal_N[5] - s.leg_normal_N[4]) * half_track, 20.0, 0.05 * 20.0);
}

TEST(Payload, MovesAtTheRateLimitWithinLimits) {
  PlantParams params;
  params.rover.mass_config = MassConfig::kSlidingPayload;
  StandInSim sim(params);
  sim.commands.payload_position_m = 5.0;  // beyond the limit: clamped to payload_max_x_m
  ASSERT_TRUE(sim.run(1000, kDt).ok());
  EXPECT_NEAR(sim.state.payload_position_m, 0.005 + 0.05, 1e-9);
  ASSERT_TRUE(sim.run(20000, kDt).ok());
  EXPECT_NEAR(sim.sensors().payload_position_m, params.rover.payload_max_x_m, 1e-12);
}

TEST(Slope, RestingOnSlopeBalancesGravityWithTraction) {
  PlantParams params;
  params.slope_rad = 10.0 * M_PI / 180.0;
  StandInSim sim(params);
  ASSERT_TRUE(sim.run(3000, kDt).ok());
  const double vx_before = sim.sensors().body_velocity_m_s[0];
  ASSERT_TRUE(sim.run(500, kDt).ok());
  const SensorOutput s = sim.sensors();
  const double gx = totalMass(sim.model) * sim.model.gravity_G_m_s2.x();
  EXPECT_NEAR(sum(s.leg_tangential_N), -gx, 0.01 * std::abs(gx));
  EXPECT_NEAR(sum(s.leg_normal_N), totalMass(sim.model) * 9.81 * std::cos(params.slope_rad), 0.01 * 1424.7);
  // Steady: the finite-gain velocity servos let the held wheels roll back at omega = T / K_v.
  EXPECT_NEAR(s.body_velocity_m_s[0], vx_before, 1e-4);
  const double hold_torque = sum(s.leg_tangential_N) / 6.0 * params.rover.wheel_radius_m;
  EXPECT_NEAR(s.wheel_speed_rad_s[0], -hold_torque / params.motor.velocity_gain_Nm_s_per_rad, 0.3 * hold_torque / 50.0);
}

TEST(Winch, HoldsSpeedExactlyAndTensionIsDrawbarPull) {
  PlantParams params;
  params.winch.enabled = true;
  StandInSim sim(params);
  sim.commands.wheel_speed_rad_s.fill(0.4);  // free rolling would give 0.07 m/s
  ASSERT_TRUE(sim.run(2000, kDt).ok());
  for (int k = 0; k < 10; ++k) {
    const double x0 = sim.state.q(0);
    ASSERT_TRUE(sim.run(1, kDt).ok());
    EXPECT_NEAR((sim.state.q(0) - x0) / kDt, params.winch.speed_m_s, 1e-12);
  }
  const SensorOutput s = sim.sensors();
  EXPECT_GT(s.winch_tension_N, 100.0);
  EXPECT_NEAR(s.winch_tension_N, sum(s.leg_tangential_N), 0.01 * s.winch_tension_N);
}

TEST(Winch, RopeGoesSlackWhenNotPulled) {
  PlantParams params;
  params.winch.enabled = true;
  StandInSim sim(params);
  sim.commands.wheel_speed_rad_s.fill(-0.4);  // driving backwards: the rope cannot push
  for (int k = 0; k < 1500; ++k) {
    ASSERT_TRUE(sim.run(1, kDt).ok());
    EXPECT_EQ(sim.state.winch_tension_N, 0.0);
  }
  EXPECT_LT(sim.sensors().body_velocity_m_s[0], -0.03);
}

// A stiff linear traction (5e4 N s/m per wheel) on light wheels: explicit coupling at
// dt = 1 ms diverges, the interface Jacobian keeps it stable and rolling.
TEST(Implicit, InterfaceJacobianStabilisesStiffTraction) {
  PlantParams params;
  StandInSim implicit_sim(params);
  implicit_sim.contact.traction = StandInContact::Traction::kLinear;
  implicit_sim.commands.wheel_speed_rad_s.fill(0.4);
  ASSERT_TRUE(implicit_sim.run(2000, kDt).ok());
  EXPECT_LT(implicit_sim.state.u.lpNorm<Eigen::Infinity>(), 10.0);
  EXPECT_NEAR(implicit_sim.sensors().body_velocity_m_s[0], 0.4 * 0.175, 0.05 * 0.07);

  StandInSim explicit_sim(params);
  explicit_sim.contact.traction = StandInContact::Traction::kLinear;
  explicit_sim.contact.provide_jacobian = false;
  explicit_sim.commands.wheel_speed_rad_s.fill(0.4);
  const StepStatus st = explicit_sim.run(2000, kDt);
  const bool diverged = !st.ok() || explicit_sim.state.u.lpNorm<Eigen::Infinity>() > 1e3;
  EXPECT_TRUE(diverged) << "explicit coupling unexpectedly stable";
}

TEST(Implicit, ZeroJacobianIsPlainSemiImplicitEuler) {
  // With J = 0 the step must equal M du = dt tau: check against a hand-made solve.
  PlantParams params;
  params.motor.velocity_gain_Nm_s_per_rad = 0.0;
  const PlantModel model{params};
  PlantWorkspace ws;
  PlantState s = initialState(model);
  s.u(kBogieV + 1) = 0.3;
  std::array<WheelContact, kWheelCount> in{};
  for (int w = 0; w < kWheelCount; ++w) in[w].force_normal_N = 200.0 + 10.0 * w;
  const PlantCommands cmd{};
  // Hand-made: tau = B F - bias.
  computeMassMatrix(model, ws, s);
  const MatV M = ws.M;
  const VecV bias = inverseDynamics(model, ws, s, VecV::Zero());
  VecV tau = -bias;
  PointJacobian J;
  for (int w = 0; w < kWheelCount; ++w) {
    pointJacobian(model, ws, 4 + w, ws.p_G_m[4 + w], J);
    tau += J.topRows<3>().transpose() * Vec3(0.0, 0.0, in[w].force_normal_N);
  }
  const VecV u_expected = s.u + M.lu().solve(kDt * tau);
  ASSERT_TRUE(step(model, ws, s, in, cmd, kDt).ok());
  EXPECT_LT((s.u - u_expected).norm(), 1e-10);
}

// Driving with bogie torque for 1 s: the trajectory converges (first order) as dt shrinks,
// and the quaternion stays unit (reduced coordinates: no joint constraint drift to correct).
TEST(Convergence, TrajectoryConvergesWithDt) {
  auto finalState = [](double dt) {
    StandInSim sim{PlantParams{}};
    sim.commands.wheel_speed_rad_s.fill(0.4);
    sim.commands.bogie_torque_Nm = {30.0, 30.0, 0.0};
    EXPECT_TRUE(sim.run(static_cast<int>(std::lround(1.0 / dt)), dt).ok());
    EXPECT_NEAR(sim.state.q.segment<4>(3).norm(), 1.0, 1e-12);
    return sim.state;
  };
  const PlantState a = finalState(2e-3);
  const PlantState b = finalState(1e-3);
  const PlantState c = finalState(5e-4);
  const double e1 = (a.q.head<3>() - c.q.head<3>()).norm() + std::abs(a.q(kBogieQ) - c.q(kBogieQ));
  const double e2 = (b.q.head<3>() - c.q.head<3>()).norm() + std::abs(b.q(kBogieQ) - c.q(kBogieQ));
  EXPECT_LT(e2, 0.75 * e1) << e1 << " -> " << e2;
  RecordProperty("error_dt_2ms", std::to_string(e1));
  RecordProperty("error_dt_1ms", std::to_string(e2));
  EXPECT_LT(e2, 5e-3);  // metres + radians after 1 s: the PI wheel servo adds fast dynamics
  EXPECT_GT(c.q(0), 0.03);  // it drove forward
}

TEST(BadInput, NonFiniteContactIsRejectedNamingTheWheel) {
  StandInSim sim{PlantParams{}};
  ASSERT_TRUE(sim.run(100, kDt).ok());
  computeWheelKinematics(sim.model, sim.ws, sim.state, sim.kin);
  sim.contact.evaluate(sim.kin, sim.inputs);
  const PlantState before = sim.state;
  auto bad = sim.inputs;
  bad[3].force_normal_N = std::nan("");
  StepStatus st = step(sim.model, sim.ws, sim.state, bad, sim.commands, kDt);
  EXPECT_FALSE(st.ok());
  EXPECT_EQ(st.error, StepError::kNonFiniteContact);
  EXPECT_EQ(st.index, 3);
  EXPECT_STREQ(st.field, "force_normal_N");
  EXPECT_NE(st.describe().find("wheel 3"), std::string::npos);
  EXPECT_TRUE(bitwiseEqual(before, sim.state));

  bad = sim.inputs;
  bad[5].jacobian[7] = INFINITY;
  st = step(sim.model, sim.ws, sim.state, bad, sim.commands, kDt);
  EXPECT_EQ(st.error, StepError::kNonFiniteContact);
  EXPECT_EQ(st.index, 5);
  EXPECT_TRUE(bitwiseEqual(before, sim.state));

  PlantCommands cmd = sim.commands;
  cmd.bogie_torque_Nm[1] = std::nan("");
  st = step(sim.model, sim.ws, sim.state, sim.inputs, cmd, kDt);
  EXPECT_EQ(st.error, StepError::kNonFiniteCommand);
  EXPECT_EQ(st.index, 1);
  st = step(sim.model, sim.ws, sim.state, sim.inputs, sim.commands, -1.0);
  EXPECT_EQ(st.error, StepError::kBadTimeStep);
  EXPECT_TRUE(bitwiseEqual(before, sim.state));
  // And the good input still steps.
  EXPECT_TRUE(step(sim.model, sim.ws, sim.state, sim.inputs, sim.commands, kDt).ok());
  EXPECT_FALSE(bitwiseEqual(before, sim.state));
}

TEST(Determinism, SameInputsGiveBitIdenticalStates) {
  PlantParams params;
  params.noise.enabled = true;
  params.noise.force_std_N = 2.0;
  params.noise.seed = 42;
  auto run = [&params]() {
    StandInSim sim(params);
    sim.commands.wheel_speed_rad_s.fill(0.4);
    sim.commands.bogie_torque_Nm = {20.0, 20.0, 0.0};
    SensorOutput last{};
    for (int k = 0; k < 1500; ++k) {
      EXPECT_TRUE(sim.run(1, kDt).ok());
      last = sim.sensors();
    }
    return std::make_pair(sim.state, last);
  };
  const auto [a, sa] = run();
  const auto [b, sb] = run();
  EXPECT_TRUE(bitwiseEqual(a, b));
  EXPECT_EQ(std::memcmp(sa.leg_normal_N.data(), sb.leg_normal_N.data(), sizeof(double) * 6), 0);
  EXPECT_GT(a.q(0), 0.05);  // it did move
}

TEST(Sensors, NoiseIsSeededAndOffByDefault) {
  PlantParams params;
  StandInSim clean(params);
  ASSERT_TRUE(clean.run(500, kDt).ok());
  params.noise.enabled = true;
  params.noise.force_std_N = 5.0;
  params.noise.force_bias_N = 1.0;
  StandInSim noisy(params);
  ASSERT_TRUE(noisy.run(500, kDt).ok());
  const SensorOutput c = clean.sensors();
  const SensorOutput n = noisy.sensors();
  EXPECT_EQ(c.leg_normal_N, clean.sensors().leg_normal_N);  // clean: repeatable, no rng
  EXPECT_NE(n.leg_normal_N, noisy.sensors().leg_normal_N);  // noisy: rng advances
  for (int w = 0; w < kWheelCount; ++w) EXPECT_NEAR(n.leg_normal_N[w], c.leg_normal_N[w], 40.0);
}

TEST(Actuators, BogieTorqueFollowsFirstOrderLagAndLimit) {
  PlantParams params;
  StandInSim sim(params);
  sim.commands.bogie_torque_Nm = {50.0, 50.0, 100.0};
  const int n = static_cast<int>(std::lround(params.bogie.time_constant_s / kDt));
  ASSERT_TRUE(sim.run(n, kDt).ok());
  EXPECT_NEAR(sim.state.bogie_torque_Nm[0], 50.0 * (1.0 - std::exp(-1.0)), 1e-9);
  ASSERT_TRUE(sim.run(2000, kDt).ok());
  EXPECT_NEAR(sim.sensors().bogie_torque_Nm[2], 60.0, 1e-6);
  // Positive side torque pitches the side bogies nose-down (positive angle).
  EXPECT_GT(sim.sensors().bogie_angle_rad[0], 0.0);
  EXPECT_GT(sim.sensors().bogie_angle_rad[1], 0.0);
}

TEST(Actuators, WheelServoSaturatesAtTorqueLimit) {
  PlantParams params;
  params.motor.torque_limit_Nm = 40.0;
  StandInSim sim(params);
  sim.commands.wheel_speed_rad_s.fill(5.0);  // K_v * 5 = 1000 N m > 40 N m
  ASSERT_TRUE(sim.run(1, kDt).ok());
  for (int w = 0; w < kWheelCount; ++w) EXPECT_LE(std::abs(sim.state.wheel_torque_Nm[w]), 40.0 + 1e-12);
  EXPECT_NEAR(std::abs(sim.state.wheel_torque_Nm[0]), 40.0, 1e-12);
}

TEST(Actuators, ImplicitServoNeverExceedsItsLimitAndLeavesItWhenNotNeeded) {
  // Command steps that the servo meets within one step only by overshooting the limit if the
  // saturation were decided on the old speed: the active set keeps |torque| <= limit every step
  // and the wheels end at the command, unsaturated.
  PlantParams params;
  params.motor.torque_limit_Nm = 5.0;
  StandInSim sim(params);
  sim.commands.wheel_speed_rad_s.fill(0.4);
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(sim.run(1, kDt).ok());
    for (int w = 0; w < kWheelCount; ++w) ASSERT_LE(std::abs(sim.state.wheel_torque_Nm[w]), 5.0 + 1e-12);
  }
  for (int w = 0; w < kWheelCount; ++w) {
    EXPECT_NEAR(sim.state.u(kWheelV + w), 0.4, 0.05) << "wheel " << w;
    EXPECT_EQ(sim.state.wheel_servo_saturation[w], 0) << "wheel " << w;
  }
}

}  // namespace
}  // namespace rovercosim::plant
