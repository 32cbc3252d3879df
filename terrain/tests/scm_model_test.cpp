// The SCM grid model: against the closed-form static sinkage, grid convergence, ruts and
// multipass, save and load, its Jacobian, its parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>

#include "soil_fixtures.hpp"

namespace rovercosim::terrain {
namespace {

using fixtures::resting;
using fixtures::soilA;

ScmModel scm(double spacing_m, const TerrainParams& p = soilA()) {
  ScmParams s;
  s.grid_spacing_m = spacing_m;
  return ScmModel(p.soil, p.wheel, s, p.slip_velocity_floor_m_s, 0.001);
}

/// Sinkage at which a wheel at rest, pressed straight down into fresh soil, carries `load_N`.
double staticSinkage(double spacing_m, double load_N) {
  double lo = 1e-5, hi = 0.1;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    ScmModel m = scm(spacing_m);
    (m.contact(resting(mid)).force_normal_N < load_N ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ScmModel, StaticSinkageMatchesTheTwoSidedClosedForm) {
  // A wheel at rest is carried on both halves of the rim: z = (3 W / (2 (3 - n)(k_c + b k_phi) sqrt(D)))^(2/(2n+1)).
  const TerrainParams p = soilA();
  const double W = 175.0, n = p.soil.n, D = 2.0 * p.wheel.radius_m;
  const double closed = std::pow(3.0 * W / (2.0 * (3.0 - n) * (p.soil.k_c + p.wheel.width_m * p.soil.k_phi) * std::sqrt(D)),
                                 2.0 / (2.0 * n + 1.0));
  EXPECT_NEAR(closed, 0.00816, 0.00005);  // the number in docs/terrain.md
  for (double spacing : {0.01, 0.005}) {
    const double z = staticSinkage(spacing, W);
    std::cout << "scm static sinkage, " << W << " N on soil A, spacing " << 1000 * spacing << " mm: " << 1000 * z
              << " mm (two-sided closed form " << 1000 * closed << " mm)\n";
    EXPECT_NEAR(z / closed, 1.0, 0.05) << "spacing " << spacing << ": " << z << " m vs " << closed << " m";
  }
}

/// A wheel rolling at constant sinkage and slip over the model's grid along y = y0 from x0 for
/// `distance_m`; returns the mean wrench of the last third.
WheelContact roll(ScmModel& m, double sinkage_m, double slip, double x0, double distance_m, double y0 = 0.0) {
  const double omega = 0.4, r = 0.175, v = r * omega * (1.0 - slip), dt = 0.001;
  const int steps = static_cast<int>(distance_m / (v * dt));
  WheelContact mean;
  int counted = 0;
  for (int k = 0; k < steps; ++k) {
    WheelState w;
    w.position_x_m = x0 + v * dt * k;
    w.position_y_m = y0;
    w.v_lon_m_s = v;
    w.omega_rad_s = omega;
    w.sinkage_m = sinkage_m;
    const WheelContact o = m.contact(w);
    if (3 * k >= 2 * steps) {
      mean.sinkage_m += o.sinkage_m;
      mean.force_lon_N += o.force_lon_N;
      mean.force_normal_N += o.force_normal_N;
      mean.resisting_torque_Nm += o.resisting_torque_Nm;
      ++counted;
    }
  }
  mean.sinkage_m /= counted;
  mean.force_lon_N /= counted;
  mean.force_normal_N /= counted;
  mean.resisting_torque_Nm /= counted;
  return mean;
}

/// The steady rolling state of a wheel of `load_N` at `slip` over fresh soil (bisection on the
/// sinkage; each trial rolls a fresh grid): {sinkage, drawbar pull}.
std::pair<double, double> steadyRolling(double spacing_m, double load_N, double slip) {
  double lo = 0.002, hi = 0.05;
  WheelContact o;
  for (int it = 0; it < 22; ++it) {
    const double mid = 0.5 * (lo + hi);
    ScmModel m = scm(spacing_m);
    o = roll(m, mid, slip, 0.0, 0.25);
    (o.force_normal_N < load_N ? lo : hi) = mid;
  }
  return {0.5 * (lo + hi), o.force_lon_N};
}

TEST(ScmModel, HalvingTheGridSpacingChangesSinkageAndDrawbarPullByLessThanFivePercent) {
  const auto [z10, fd10] = steadyRolling(0.01, 230.0, 0.5);
  const auto [z5, fd5] = steadyRolling(0.005, 230.0, 0.5);
  std::cout << "scm rolling 230 N at 50 % slip: sinkage " << 1000 * z10 << " / " << 1000 * z5 << " mm, drawbar pull "
            << fd10 << " / " << fd5 << " N at 10 / 5 mm spacing\n";
  EXPECT_NEAR(z5 / z10, 1.0, 0.05) << z10 << " m at 10 mm, " << z5 << " m at 5 mm";
  EXPECT_NEAR(fd5 / fd10, 1.0, 0.05) << fd10 << " N at 10 mm, " << fd5 << " N at 5 mm";
  EXPECT_GT(fd10, 0.0);
}

TEST(ScmModel, ASecondWheelInTheRutSinksLessAndPullsMoreAsInWongReece) {
  // Two wheels of the same load, one after the other on the same track: each bisection trial
  // rolls the first wheel over a fresh grid, then the second at its trial sinkage.
  // The second wheel sits deeper below the undisturbed surface (it rolls in the rut) but sinks
  // less into the soil it meets, and pulls more.
  const double load = 230.0, slip = 0.5;
  const auto [z1, fd1] = steadyRolling(0.01, load, slip);
  double lo = 0.0005, hi = 0.05, fd2 = 0.0, into2 = 0.0;
  for (int it = 0; it < 22; ++it) {
    const double mid = 0.5 * (lo + hi);
    ScmModel m = scm(0.01);
    roll(m, z1, slip, 0.0, 0.6);
    const WheelContact o = roll(m, mid, slip, 0.0, 0.5);
    fd2 = o.force_lon_N;
    into2 = o.sinkage_m;
    (o.force_normal_N < load ? lo : hi) = mid;
  }
  const double z2 = 0.5 * (lo + hi);
  std::cout << "scm 230 N at 50 % slip, first / second pass: below the surface " << 1000 * z1 << " / " << 1000 * z2
            << " mm, into the soil met " << 1000 * z1 << " / " << 1000 * into2 << " mm, drawbar pull " << fd1 << " / "
            << fd2 << " N\n";
  EXPECT_GT(z2, z1) << "second pass below the undisturbed surface " << z2 << " m, first " << z1 << " m";
  EXPECT_LT(into2, 0.5 * z1) << "second pass into the rut " << into2 << " m, first " << z1 << " m";
  EXPECT_GT(fd2, fd1) << "second pass drawbar pull " << fd2 << " N, first " << fd1 << " N";
  // The Wong–Reece model's multipass update at the same load and slip: the same sign.
  const TerrainParams wr = soilA();
  const double wr1 = quasiStaticCurve(wr.soil, wr.multipass, 0, wr.wheel, wr.contact, slip, {load})[0].drawbar_pull_N;
  const double wr2 = quasiStaticCurve(wr.soil, wr.multipass, 1, wr.wheel, wr.contact, slip, {load})[0].drawbar_pull_N;
  std::cout << "wong-reece 230 N at 50 % slip, first / second pass: drawbar pull " << wr1 << " / " << wr2 << " N\n";
  EXPECT_GT(wr2, wr1);
  ScmModel m = scm(0.01);
  roll(m, z1, slip, 0.0, 0.6);
  EXPECT_GT(m.rutDepth(0.3, 0.0), 0.5 * z1);  // the first wheel left a rut
  EXPECT_EQ(m.rutDepth(0.3, 0.5), 0.0);        // beside it, untouched soil
}

TEST(ScmModel, SavedSoilContinuesExactlyAndDiffersFromFreshSoil) {
  ScmModel continued = scm(0.01);
  roll(continued, 0.01, 0.4, 0.0, 0.3);
  ScmModel first = scm(0.01);
  roll(first, 0.01, 0.4, 0.0, 0.3);
  const std::string saved = first.saveSoil();
  ScmModel loaded = scm(0.01);
  loaded.loadSoil(saved);
  EXPECT_EQ(loaded.storedSoilPoints(), first.storedSoilPoints());
  ScmModel fresh = scm(0.01);
  const WheelContact a = roll(continued, 0.012, 0.4, 0.0, 0.3);
  const WheelContact b = roll(loaded, 0.012, 0.4, 0.0, 0.3);
  const WheelContact c = roll(fresh, 0.012, 0.4, 0.0, 0.3);
  EXPECT_EQ(a.force_normal_N, b.force_normal_N);
  EXPECT_EQ(a.force_lon_N, b.force_lon_N);
  EXPECT_EQ(continued.saveSoil(), loaded.saveSoil());
  EXPECT_NE(a.force_normal_N, c.force_normal_N);
  EXPECT_THROW(loaded.loadSoil("not a state"), std::invalid_argument);
  ScmModel other = scm(0.02);
  EXPECT_THROW(other.loadSoil(saved), std::invalid_argument);  // saved with another spacing
}

TEST(ScmModel, JacobianMatchesFiniteDifferencesOfTheWrench) {
  // The model's wrench at one step as a function of the wheel's velocities, on a grid that a
  // wheel already rolled over (each evaluation on a copy of that grid).
  ScmParams s;
  s.grid_spacing_m = 0.01;
  s.damping_Pa_s_m = 2e4;
  const TerrainParams p = soilA();
  ScmModel base(p.soil, p.wheel, s, p.slip_velocity_floor_m_s, 0.001);
  roll(base, 0.012, 0.4, 0.0, 0.2);
  WheelState w;
  w.position_x_m = 0.2;
  w.v_lon_m_s = 0.04;
  w.v_lat_m_s = 0.003;
  w.omega_rad_s = 0.4;
  w.sinkage_m = 0.012;
  w.sinkage_rate_m_s = 0.001;
  const WheelContact o = ScmModel(base).contact(w);
  double* fields[4] = {&w.v_lon_m_s, &w.v_lat_m_s, &w.omega_rad_s, &w.sinkage_rate_m_s};
  for (int col = 0; col < 4; ++col) {
    const double h = 1e-6, keep = *fields[col];
    *fields[col] = keep + h;
    const WheelContact up = ScmModel(base).contact(w);
    *fields[col] = keep - h;
    const WheelContact dn = ScmModel(base).contact(w);
    *fields[col] = keep;
    const double fd[4] = {(up.force_lon_N - dn.force_lon_N) / (2 * h), (up.force_lat_N - dn.force_lat_N) / (2 * h),
                          (up.force_normal_N - dn.force_normal_N) / (2 * h),
                          (up.resisting_torque_Nm - dn.resisting_torque_Nm) / (2 * h)};
    for (int row = 0; row < 4; ++row) {
      EXPECT_NEAR(o.jacobian[row * 4 + col], fd[row], 1e-3 * std::abs(fd[row]) + 1e-3) << "row " << row << " col " << col;
    }
  }
}

TEST(ScmModel, BadParametersNameTheKey) {
  ScmParams s;
  s.grid_spacing_m = 0.5;
  try {
    s.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("terrain.scm.grid_spacing_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rovercosim::terrain
