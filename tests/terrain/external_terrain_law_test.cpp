// Unit tests of the example external terrain's DDS-free soil law (examples/external_terrain).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "soil_law.hpp"

namespace et = rovercosim::external_terrain;

namespace {

et::WheelState rolling(double v_m_s, double slip, double sinkage_m, const et::LawParams& p) {
  et::WheelState w;
  w.v_lon_m_s = v_m_s;
  w.omega_rad_s = v_m_s / (1.0 - slip) / p.radius_m;
  w.sinkage_m = sinkage_m;
  return w;
}

}  // namespace

// Bekker's rolling-wheel sinkage for a load W, z0 = (3W / ((3 - n)(k_c + b k_phi) sqrt(D)))^(2/(2n+1)),
// written out here on its own: the law's normal force at that sinkage is W.
TEST(ExternalTerrainLaw, NormalForceInvertsBekkersRollingSinkage) {
  const et::LawParams p;
  for (double load_N : {60.0, 175.0, 400.0}) {
    const double D = 2.0 * p.radius_m;
    const double z0 = std::pow(3.0 * load_N / ((3.0 - p.n) * (p.k_c + p.width_m * p.k_phi) * std::sqrt(D)),
                               2.0 / (2.0 * p.n + 1.0));
    const et::Wrench f = et::wrench(p, rolling(0.05, 0.2, z0, p));
    EXPECT_NEAR(f.f[2], load_N, 1e-9 * load_N) << "load " << load_N;
  }
  EXPECT_NEAR(std::pow(3.0 * 175.0 / (2.0 * 1400.0 + 2.0 * 0.15 * 2e6) / std::sqrt(0.35), 2.0 / 3.0), 0.01295, 5e-5);
}

TEST(ExternalTerrainLaw, NoContactNoForce) {
  const et::LawParams p;
  for (double z : {0.0, -0.01}) {
    const et::Wrench f = et::wrench(p, rolling(0.05, 0.3, z, p));
    for (double v : f.f) EXPECT_EQ(v, 0.0);
  }
}

TEST(ExternalTerrainLaw, TractionFollowsSlipAndSaturates) {
  const et::LawParams p;
  const double z = 0.012;
  const et::Wrench free = et::wrench(p, rolling(0.05, 0.0, z, p));
  const et::Wrench some = et::wrench(p, rolling(0.05, 0.2, z, p));
  const et::Wrench much = et::wrench(p, rolling(0.05, 0.9, z, p));
  const et::Wrench braked = et::wrench(p, rolling(0.05, -0.3, z, p));
  EXPECT_NEAR(some.slip, 0.2, 1e-12);
  // Free rolling: only the compaction resistance, against the travel.
  EXPECT_LT(free.f[0], 0.0);
  EXPECT_NEAR(free.f[3], 0.0, 1e-9);
  EXPECT_GT(some.f[0], free.f[0]);
  EXPECT_GT(much.f[0], some.f[0]);
  EXPECT_LT(braked.f[0], free.f[0]);
  // Never more traction than mu F_n.
  EXPECT_LT(much.f[3] / p.radius_m, p.mu * much.f[2]);
  EXPECT_GT(much.f[3] / p.radius_m, 0.95 * p.mu * much.f[2] * std::tanh(1.0 / p.s0));
  // Sideways velocity is resisted.
  et::WheelState side = rolling(0.05, 0.2, z, p);
  side.v_lat_m_s = 0.01;
  EXPECT_LT(et::wrench(p, side).f[1], 0.0);
}

TEST(ExternalTerrainLaw, JacobianHasTheSignsOfTheLaw) {
  const et::LawParams p;
  const auto j = et::jacobian(p, rolling(0.05, 0.2, 0.012, p));
  EXPECT_LT(j[0 * 4 + 0], 0.0);  // dF_lon / dv_lon: faster travel, less slip
  EXPECT_GT(j[0 * 4 + 2], 0.0);  // dF_lon / domega
  EXPECT_LT(j[1 * 4 + 1], 0.0);  // dF_lat / dv_lat
  EXPECT_EQ(j[2 * 4 + 3], 0.0);  // F_n depends on the sinkage, not its rate
  EXPECT_GT(j[3 * 4 + 2], 0.0);  // dT_r / domega
  for (double v : j) EXPECT_TRUE(std::isfinite(v));
}

TEST(ExternalTerrainLaw, StandstillIsFiniteAndFadesTraction) {
  const et::LawParams p;
  et::WheelState w;
  w.sinkage_m = 0.012;
  const et::Wrench f = et::wrench(p, w);
  EXPECT_GT(f.f[2], 0.0);
  EXPECT_EQ(f.f[0], 0.0);
  EXPECT_EQ(f.f[3], 0.0);
  for (double v : et::jacobian(p, w)) EXPECT_TRUE(std::isfinite(v));
}

TEST(ExternalTerrainLaw, ValidateNamesTheOption) {
  et::LawParams p;
  p.s0 = 0.0;
  EXPECT_THAT([&] { et::validate(p); }, testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("--s0")));
  p = et::LawParams{};
  p.k_c = 0.0;
  p.k_phi = 0.0;
  EXPECT_THROW(et::validate(p), std::invalid_argument);
  EXPECT_NO_THROW(et::validate(et::LawParams{}));
}
