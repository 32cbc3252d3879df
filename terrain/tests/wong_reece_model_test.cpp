// Terrain component: multipass emerges from where the wheels go; the interface Jacobian is
// the derivative of the contact outputs with respect to the kinematic inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "rovercosim/terrain/wong_reece_model.hpp"

namespace rovercosim::terrain {
namespace {

TerrainParams soilB() {
  TerrainParams p;
  p.soil = builtinSoil("B");
  return p;
}

// Six wheels on two tracks, driving along +x. Wheel i sits at offset x_offsets[i].
void drive(const WongReeceEngine& model, TerrainState& state, const std::array<double, 6>& x_offsets,
           const std::array<double, 6>& y, double distance_m, double v, std::array<WheelContact, 6>& out) {
  const double dt = 0.01;
  std::array<WheelState, 6> in{};
  for (double x = 0.0; x <= distance_m; x += v * dt) {
    for (int i = 0; i < 6; ++i) {
      in[i] = {.position_x_m = x + x_offsets[i], .position_y_m = y[i], .v_lon_m_s = v, .omega_rad_s = 0.4, .sinkage_m = 0.03};
    }
    model.step(state, in, out);
  }
}

TEST(WongReeceEngine, PassesFollowWhereWheelsRollNotTheirIndex) {
  const WongReeceEngine model(soilB());
  TerrainState state = model.initialState();
  std::array<WheelContact, 6> out{};
  // Deliberately scrambled indices: on each side the leading wheel has the highest index.
  const std::array<double, 6> x{-0.59, -0.59, -0.025, -0.025, 0.379, 0.379};
  const std::array<double, 6> y{0.425, -0.425, 0.425, -0.425, 0.425, -0.425};
  drive(model, state, x, y, 2.0, 0.03, out);
  EXPECT_EQ(out[4].passes, 0);  // leading wheels on fresh soil
  EXPECT_EQ(out[5].passes, 0);
  EXPECT_EQ(out[2].passes, 1);
  EXPECT_EQ(out[3].passes, 1);
  EXPECT_EQ(out[0].passes, 2);  // trailing wheels
  EXPECT_EQ(out[1].passes, 2);
  // Compacted soil pulls more at the same slip and sinkage.
  EXPECT_GT(out[0].force_lon_N, out[4].force_lon_N);
}

TEST(WongReeceEngine, OffsetTracksDoNotInteract) {
  const WongReeceEngine model(soilB());
  TerrainState state = model.initialState();
  std::array<WheelContact, 6> out{};
  const std::array<double, 6> x{0.4, 0.4, 0.0, 0.0, -0.6, -0.6};
  const std::array<double, 6> y{0.4, -0.4, 0.2, -0.2, 0.0, -0.6};  // all on different lines
  drive(model, state, x, y, 1.5, 0.03, out);
  for (const auto& o : out) EXPECT_EQ(o.passes, 0);
}

TEST(WongReeceEngine, StandingStillCountsAtMostOnePass) {
  const WongReeceEngine model(soilB());
  TerrainState state = model.initialState();
  std::array<WheelState, 6> in{};
  for (int i = 0; i < 6; ++i) in[i] = {.position_x_m = 0.01 + i, .sinkage_m = 0.02};
  std::array<WheelContact, 6> out{};
  for (int k = 0; k < 1000; ++k) model.step(state, in, out);
  model.finish(state);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(state.grid.cellAt(0.01 + i, 0.0).passes, 1);
}

TEST(WongReeceEngine, WheelInTheAirLeavesNoPass) {
  const WongReeceEngine model(soilB());
  TerrainState state = model.initialState();
  std::array<WheelState, 6> in{};
  std::array<WheelContact, 6> out{};
  for (double x = 0.0; x < 1.0; x += 0.001) {
    for (int i = 0; i < 6; ++i) in[i] = {.position_x_m = x, .position_y_m = 1.0 * i, .v_lon_m_s = 0.05, .omega_rad_s = 0.4, .sinkage_m = -0.01};
    model.step(state, in, out);
  }
  EXPECT_EQ(state.grid.touchedCells(), 0u);
  for (const auto& o : out) EXPECT_EQ(o.force_normal_N, 0.0);
}

/// The contact of one wheel on fresh soil: all six at the same state, the first one's answer.
WheelContact single(const WongReeceEngine& model, const WheelState& w) {
  TerrainState state = model.initialState();
  std::array<WheelState, 6> in;
  in.fill(w);
  std::array<WheelContact, 6> out{};
  model.step(state, in, out);
  return out[0];
}

TEST(WongReeceEngine, JacobianMatchesFiniteDifferences) {
  TerrainParams p = soilB();
  p.contact.c2 = 0.0;  // the analytic Jacobian leaves out the theta_m shift with slip
  p.multipass_enabled = false;
  const WongReeceEngine model(p);
  const WheelState base{.v_lon_m_s = 0.03, .v_lat_m_s = 0.004, .omega_rad_s = 0.4, .sinkage_m = 0.035, .sinkage_rate_m_s = 0.002};
  const auto eval = [&](const WheelState& w) { return single(model, w); };
  const WheelContact o = eval(base);
  const auto outputs = [](const WheelContact& x) {
    return std::array<double, 4>{x.force_lon_N, x.force_lat_N, x.force_normal_N, x.resisting_torque_Nm};
  };
  const double h = 1e-7;
  for (int col = 0; col < 4; ++col) {
    WheelState plus = base, minus = base;
    double* fields_p[4] = {&plus.v_lon_m_s, &plus.v_lat_m_s, &plus.omega_rad_s, &plus.sinkage_rate_m_s};
    double* fields_m[4] = {&minus.v_lon_m_s, &minus.v_lat_m_s, &minus.omega_rad_s, &minus.sinkage_rate_m_s};
    *fields_p[col] += h;
    *fields_m[col] -= h;
    const auto fp = outputs(eval(plus)), fm = outputs(eval(minus));
    for (int row = 0; row < 4; ++row) {
      const double fd = (fp[row] - fm[row]) / (2 * h);
      const double an = o.jacobian[row * 4 + col];
      // v_lat also enters the lateral slip's reference speed only through |v_lon|: tiny here.
      EXPECT_NEAR(an, fd, 2e-3 * (1.0 + std::abs(fd))) << "row " << row << " col " << col;
    }
  }
}

}  // namespace
}  // namespace rovercosim::terrain

namespace rovercosim::terrain {
namespace {

TEST(WongReeceEngine, BackwardTravelMirrorsForwardTravel) {
  TerrainParams p = soilB();
  p.multipass_enabled = false;
  const WongReeceEngine model(p);
  for (auto [v, w] : {std::pair{0.03, 0.4}, {0.1, 0.2}, {0.05, 0.0}}) {
    const auto fwd = single(model, {.v_lon_m_s = v, .v_lat_m_s = 0.01, .omega_rad_s = w, .sinkage_m = 0.03, .sinkage_rate_m_s = 0.001});
    const auto bwd = single(model, {.v_lon_m_s = -v, .v_lat_m_s = 0.01, .omega_rad_s = -w, .sinkage_m = 0.03, .sinkage_rate_m_s = 0.001});
    EXPECT_DOUBLE_EQ(bwd.force_lon_N, -fwd.force_lon_N);
    EXPECT_DOUBLE_EQ(bwd.resisting_torque_Nm, -fwd.resisting_torque_Nm);
    EXPECT_DOUBLE_EQ(bwd.force_normal_N, fwd.force_normal_N);
    EXPECT_DOUBLE_EQ(bwd.force_lat_N, fwd.force_lat_N);
  }
}

TEST(WongReeceEngine, DrivenWheelSlidingBackKeepsItsDrivingForce) {
  // A driven wheel spinning forward (faster than the standstill fade) while its centre creeps
  // forward (slip just below 1) or slides back (slip above 1): the same digging contact, so
  // nearly the same force. Mirroring the one sliding back by its travel put it on the skid
  // branch (s = -1) instead, with about twice the traction.
  TerrainParams p = soilB();
  p.multipass_enabled = false;
  const WongReeceEngine model(p);
  const double w = 0.4;
  const double v = 0.5 * p.slip_velocity_floor_m_s;  // slip 0.93 ahead, 1 (clamped) back
  const auto ahead = single(model, {.v_lon_m_s = v, .omega_rad_s = w, .sinkage_m = 0.03});
  const auto back = single(model, {.v_lon_m_s = -v, .omega_rad_s = w, .sinkage_m = 0.03});
  ASSERT_GT(ahead.force_lon_N, 0.0);
  EXPECT_GT(back.slip, 0.99);
  EXPECT_NEAR(back.force_lon_N, ahead.force_lon_N, 0.05 * ahead.force_lon_N);
  EXPECT_NEAR(back.force_normal_N, ahead.force_normal_N, 0.05 * ahead.force_normal_N);
  EXPECT_NEAR(back.resisting_torque_Nm, ahead.resisting_torque_Nm, 0.05 * ahead.resisting_torque_Nm);
}

TEST(WongReeceEngine, WheelAtRestFeelsNoHorizontalForceOrTorque) {
  const WongReeceEngine model(soilB());
  const auto rest = single(model, {.sinkage_m = 0.03});
  EXPECT_GT(rest.force_normal_N, 0.0);
  EXPECT_NEAR(rest.force_lon_N, 0.0, 1e-9 * rest.force_normal_N);
  EXPECT_NEAR(rest.resisting_torque_Nm, 0.0, 1e-12);
  // Rolling at the same sinkage: the Wong–Reece front contact and rolling resistance apply.
  const auto rolling = single(model, {.v_lon_m_s = 0.07, .omega_rad_s = 0.4, .sinkage_m = 0.03});
  EXPECT_LT(rolling.force_lon_N, 0.0);  // zero slip: compaction resistance
}

}  // namespace
}  // namespace rovercosim::terrain
