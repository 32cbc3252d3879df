// Tests of the wheel–soil contact model (docs/product.md §2.1) and the multipass update (§2.2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rovercosim/terrain/root_find.hpp"
#include "rovercosim/terrain/wong_reece_wheel.hpp"

namespace rovercosim::terrain {
namespace {

const WheelParams kWheel{};             // r = 0.175 m, b = 0.15 m
const ContactModelParams kModel{};      // calibrated c1, c2; 6 points per region

double relDiff(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-12); }

TEST(Quadrature, RuleIntegratesPolynomialsExactly) {
  for (int n : {1, 3, 8, 12}) {
    const auto rule = GaussLegendreRule::make(n);
    for (int p = 0; p <= 2 * n - 1; ++p) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], p);
      const double exact = (p % 2 == 0) ? 2.0 / (p + 1) : 0.0;
      EXPECT_NEAR(sum, exact, 1e-13) << "n=" << n << " p=" << p;
    }
  }
  EXPECT_THROW(GaussLegendreRule::make(0), std::invalid_argument);
}

// The default rule against a converged one (64 points) on every built-in soil: forces within
// 2e-5 of the load (docs/terrain.md; issue 14 allows results to move 0.1 %), torque within
// 2e-5 of itself. Fewer points would not hold it (5 points: 2e-4).
TEST(WheelSoil, DefaultQuadratureIsWithinItsErrorBound) {
  ContactModelParams fine = kModel;
  fine.quadrature_points = 64;
  double worst = 0.0;
  for (const std::string& name : builtinSoilNames()) {
    const SoilParams soil = builtinSoil(name);
    for (double z : {0.002, 0.005, 0.02, 0.06}) {
      for (double s : {-0.5, 0.1, 0.5, 0.9}) {
        for (double beta : {0.0, 0.05, 0.3}) {
          const WheelSoilInput in{z, s, beta, 0.0};
          const auto a = evaluateWheelSoil(soil, kWheel, kModel, in);
          const auto b = evaluateWheelSoil(soil, kWheel, fine, in);
          const double scale = std::abs(b.normal_force_N);  // forces compared on the load's scale
          const std::string where = name + " z " + std::to_string(z) + " s " + std::to_string(s);
          worst = std::max({worst, std::abs(a.normal_force_N - b.normal_force_N) / scale,
                            std::abs(a.drawbar_pull_N - b.drawbar_pull_N) / scale});
          EXPECT_LT(std::abs(a.normal_force_N - b.normal_force_N) / scale, 2e-5) << where;
          EXPECT_LT(std::abs(a.drawbar_pull_N - b.drawbar_pull_N) / scale, 2e-5) << where;
          EXPECT_LT(std::abs(a.lateral_force_N - b.lateral_force_N) / scale, 2e-5) << where;
          EXPECT_LT(relDiff(a.resisting_torque_Nm, b.resisting_torque_Nm), 2e-5) << where;
        }
      }
    }
  }
  std::printf("quadrature: %d points per region, worst force error %.2g of the load\n", kModel.quadrature_points,
              worst);
}

TEST(WheelSoil, PlainBekkerMatchesClosedForm) {
  // c1 = c2 = 0 (no Wong–Reece shift), n = 1, no shear strength: the normal stress alone.
  SoilParams soil = builtinSoil("A");
  soil.cohesion_Pa = 0.0;
  soil.friction_angle_rad = 0.0;
  ContactModelParams model = kModel;
  model.c1 = 0.0;
  model.c2 = 0.0;
  model.quadrature_points = 16;  // the integrand against the closed form (the rule's own error: above)
  const double r = kWheel.radius_m, b = kWheel.width_m;
  const double k = soil.k_c / b + soil.k_phi;
  for (double z : {0.002, 0.01, 0.03, 0.08}) {
    const double t1 = std::acos(1.0 - z / r);
    // F_n = k r^2 b (t1/2 - sin(2 t1)/4),  F_D = -k r^2 b (1 - cos t1)^2 / 2.
    const double fn = k * r * r * b * (0.5 * t1 - 0.25 * std::sin(2.0 * t1));
    const double fd = -k * r * r * b * 0.5 * std::pow(1.0 - std::cos(t1), 2);
    const auto f = evaluateWheelSoil(soil, kWheel, model, {z, 0.4, 0.0, 0.0});
    EXPECT_LT(relDiff(f.normal_force_N, fn), 1e-8) << z;
    EXPECT_LT(relDiff(f.drawbar_pull_N, fd), 1e-8) << z;
    EXPECT_DOUBLE_EQ(f.max_stress_angle_rad, 0.0);
  }
}

TEST(WheelSoil, ZeroSinkageGivesZeroForces) {
  for (double z : {0.0, -0.01}) {
    const auto f = evaluateWheelSoil(builtinSoil("A"), kWheel, kModel, {z, 0.5, 0.2, 0.1});
    EXPECT_EQ(f.normal_force_N, 0.0);
    EXPECT_EQ(f.drawbar_pull_N, 0.0);
    EXPECT_EQ(f.lateral_force_N, 0.0);
    EXPECT_EQ(f.resisting_torque_Nm, 0.0);
  }
}

TEST(WheelSoil, NormalForceIncreasesWithSinkage) {
  for (const char* name : {"A", "B", "table8"}) {
    for (double s : {-1.0, -0.3, 0.0, 0.3, 0.6, 1.0}) {
      double previous = 0.0;
      for (double z = 0.0005; z < 0.17; z += 0.0005) {
        const auto f = evaluateWheelSoil(builtinSoil(name), kWheel, kModel, {z, s, 0.0, 0.0});
        EXPECT_GT(f.normal_force_N, previous) << name << " s=" << s << " z=" << z;
        previous = f.normal_force_N;
      }
    }
  }
}

TEST(WheelSoil, SinkageDampingAddsToNormalForceAndNeverPulls) {
  const SoilParams soil = builtinSoil("A");
  const auto still = evaluateWheelSoil(soil, kWheel, kModel, {0.02, 0.3, 0.0, 0.0});
  const auto sinking = evaluateWheelSoil(soil, kWheel, kModel, {0.02, 0.3, 0.0, 0.01});
  EXPECT_NEAR(sinking.normal_force_N - still.normal_force_N, kModel.sinkage_damping_Ns_m * 0.01, 1e-9);
  const auto rising = evaluateWheelSoil(soil, kWheel, kModel, {0.02, 0.3, 0.0, -10.0});
  EXPECT_EQ(rising.normal_force_N, 0.0);
}

TEST(QuasiStatic, LoadResidualIsTiny) {
  for (const char* name : {"A", "B", "table8"}) {
    for (double s : {-1.0, -0.2, 0.0, 0.2, 0.5, 0.9}) {
      for (double load = 50.0; load <= 800.0; load += 75.0) {
        const auto q = solveQuasiStatic(builtinSoil(name), kWheel, kModel, load, s);
        EXPECT_LT(std::abs(q.load_residual_N), 1e-6) << name << ' ' << s << ' ' << load;
        EXPECT_GT(q.sinkage_m, 0.0);
        EXPECT_NEAR(q.entry_angle_rad, std::acos(1.0 - q.sinkage_m / kWheel.radius_m), 1e-12);
      }
    }
  }
}

TEST(QuasiStatic, DrawbarPullRisesWithSlipOnSoilA) {
  const SoilParams soil = builtinSoil("A");
  for (double load = 100.0; load <= 400.0; load += 25.0) {
    double previous = -1e9;
    for (double s = 0.1; s <= 0.6 + 1e-9; s += 0.05) {
      const double fd = solveQuasiStatic(soil, kWheel, kModel, load, s).drawbar_pull_N;
      EXPECT_GT(fd, previous) << "load " << load << " slip " << s;
      previous = fd;
    }
  }
}

// Relative curvature of F_D(F_n) over [200, 600] N: negative = sub-linear (concave).
double relativeCurvature(const SoilParams& soil, double slip) {
  const auto fd = [&](double w) { return solveQuasiStatic(soil, kWheel, kModel, w, slip).drawbar_pull_N; };
  const double mid = fd(400.0);
  return (fd(200.0) + fd(600.0) - 2.0 * mid) / mid;
}

TEST(QuasiStatic, HighLoadAndSlipIsSubLinearMoreForSoilB) {
  for (double s : {0.5, 0.6, 0.8}) {
    const double a = relativeCurvature(builtinSoil("A"), s);
    const double b = relativeCurvature(builtinSoil("B"), s);
    EXPECT_LT(a, 0.0) << "soil A, slip " << s;
    EXPECT_LT(b, a) << "soil B must bend more than A at slip " << s;
  }
}

TEST(WheelSoil, TowedAndBrakedWheelsResist) {
  const SoilParams soil = builtinSoil("A");
  for (double s : {-1.0, -0.5, -0.1}) {
    const auto f = evaluateWheelSoil(soil, kWheel, kModel, {0.02, s, 0.0, 0.0});
    EXPECT_TRUE(std::isfinite(f.drawbar_pull_N) && std::isfinite(f.resisting_torque_Nm));
    EXPECT_LT(f.drawbar_pull_N, 0.0) << s;       // the soil holds the wheel back
    EXPECT_LT(f.resisting_torque_Nm, 0.0) << s;  // and spins it forward (towed)
  }
  // Locking the wheel resists more than towing it with a small skid.
  const auto locked = evaluateWheelSoil(soil, kWheel, kModel, {0.02, -1.0, 0.0, 0.0});
  const auto towed = evaluateWheelSoil(soil, kWheel, kModel, {0.02, -0.05, 0.0, 0.0});
  EXPECT_LT(locked.drawbar_pull_N, towed.drawbar_pull_N);
}

TEST(WheelSoil, LateralForceOpposesLateralSlipAndIsOdd) {
  const SoilParams soil = builtinSoil("A");
  const auto left = evaluateWheelSoil(soil, kWheel, kModel, {0.02, 0.3, 0.2, 0.0});
  const auto right = evaluateWheelSoil(soil, kWheel, kModel, {0.02, 0.3, -0.2, 0.0});
  EXPECT_LT(left.lateral_force_N, 0.0);
  EXPECT_DOUBLE_EQ(left.lateral_force_N, -right.lateral_force_N);
  // Bounded by the shear strength over the contact area.
  const auto big = evaluateWheelSoil(soil, kWheel, kModel, {0.02, 0.3, 1e3, 0.0});
  const double bound = big.normal_force_N * std::tan(soil.friction_angle_rad) * 1.5 + 50.0;
  EXPECT_LT(std::abs(big.lateral_force_N), bound);
}

/// Central differences in slip of drawbar pull, resisting torque and normal force.
struct SlipDifferences {
  double drawbar, torque, normal;
};
SlipDifferences slipDifferences(const SoilParams& soil, const ContactModelParams& model, const WheelSoilInput& in) {
  const double h = 1e-6;
  auto plus = in, minus = in;
  plus.slip += h;
  minus.slip -= h;
  const auto fp = evaluateWheelSoil(soil, kWheel, model, plus);
  const auto fm = evaluateWheelSoil(soil, kWheel, model, minus);
  return {(fp.drawbar_pull_N - fm.drawbar_pull_N) / (2 * h), (fp.resisting_torque_Nm - fm.resisting_torque_Nm) / (2 * h),
          (fp.normal_force_N - fm.normal_force_N) / (2 * h)};
}

TEST(WheelSoil, SlipDerivativesMatchFiniteDifferences) {
  ContactModelParams model = kModel;
  model.c2 = 0.0;  // theta_m fixed: the shear and stress share alone (the next test adds its shift)
  const SoilParams soil = builtinSoil("B");
  for (double s : {-0.6, 0.05, 0.3, 0.7}) {
    for (double beta : {-0.3, 0.0, 0.4}) {
      const WheelSoilInput in{0.03, s, beta, 0.0};
      const auto f = evaluateWheelSoil(soil, kWheel, model, in);
      const SlipDifferences fd = slipDifferences(soil, model, in);
      EXPECT_NEAR(f.d_drawbar_d_slip, fd.drawbar, 1e-3 * (1 + std::abs(f.d_drawbar_d_slip)));
      EXPECT_NEAR(f.d_torque_d_slip, fd.torque, 1e-3 * (1 + std::abs(f.d_torque_d_slip)));
      EXPECT_NEAR(f.d_normal_d_slip, fd.normal, 1e-3 * (1 + std::abs(f.d_normal_d_slip)));
      if (beta != 0.0) {
        const double h = 1e-6;
        auto bp = in, bm = in;
        bp.lateral_slip += h;
        bm.lateral_slip -= h;
        const double fd_beta = (evaluateWheelSoil(soil, kWheel, model, bp).lateral_force_N -
                                evaluateWheelSoil(soil, kWheel, model, bm).lateral_force_N) / (2 * h);
        EXPECT_NEAR(f.d_lateral_d_beta, fd_beta, 1e-3 * (1 + std::abs(fd_beta)));
      }
    }
  }
}

// With c2 != 0 the maximum-stress angle moves with slip: the slip derivatives include that
// share (computed in closed form, not by differences), for sinkage exponents at, below and
// above 1 and for a wheel that travels fully or only partly (travel factor).
TEST(WheelSoil, SlipDerivativesIncludeTheMovingMaximumStressAngle) {
  ASSERT_NE(kModel.c2, 0.0);
  for (double exponent : {1.0, 0.7, 1.3}) {
    SoilParams soil = builtinSoil("A");
    soil.n = exponent;
    for (double travel : {1.0, 0.6}) {
      for (double s : {-0.4, 0.1, 0.35, 0.55}) {
        WheelSoilInput in{0.025, s, 0.0, 0.0};
        in.travel_factor = travel;
        const auto f = evaluateWheelSoil(soil, kWheel, kModel, in);
        const SlipDifferences fd = slipDifferences(soil, kModel, in);
        const std::string where = "n " + std::to_string(exponent) + " travel " + std::to_string(travel) +
                                  " slip " + std::to_string(s);
        EXPECT_NEAR(f.d_drawbar_d_slip, fd.drawbar, 1e-4 * (1 + std::abs(fd.drawbar))) << where;
        EXPECT_NEAR(f.d_torque_d_slip, fd.torque, 1e-4 * (1 + std::abs(fd.torque))) << where;
        EXPECT_NEAR(f.d_normal_d_slip, fd.normal, 1e-4 * (1 + std::abs(fd.normal))) << where;
      }
    }
  }
}

TEST(Slip, DefinitionAndDerivatives) {
  const double r = 0.175, floor = 0.01;
  EXPECT_NEAR(longitudinalSlip(0.027, 0.4, r, floor).slip, 1.0 - 0.027 / 0.07, 1e-12);  // driven
  EXPECT_NEAR(longitudinalSlip(0.1, 0.4, r, floor).slip, (0.07 - 0.1) / 0.1, 1e-12);    // towed/braked
  EXPECT_DOUBLE_EQ(longitudinalSlip(0.05, 0.0, r, floor).slip, -1.0);                    // locked
  EXPECT_DOUBLE_EQ(longitudinalSlip(0.0, 0.4, r, floor).slip, 1.0);                      // spinning in place
  EXPECT_DOUBLE_EQ(longitudinalSlip(0.0, 0.0, r, floor).slip, 0.0);                      // at rest
  for (auto [v, w] : {std::pair{0.03, 0.4}, {0.09, 0.4}, {0.004, 0.01}, {-0.02, 0.3}}) {
    const auto s = longitudinalSlip(v, w, r, floor);
    const double h = 1e-8;
    EXPECT_NEAR(s.d_slip_d_v, (longitudinalSlip(v + h, w, r, floor).slip - longitudinalSlip(v - h, w, r, floor).slip) / (2 * h), 1e-4 * (1 + std::abs(s.d_slip_d_v)));
    EXPECT_NEAR(s.d_slip_d_omega, (longitudinalSlip(v, w + h, r, floor).slip - longitudinalSlip(v, w - h, r, floor).slip) / (2 * h), 1e-4 * (1 + std::abs(s.d_slip_d_omega)));
  }
}

TEST(Multipass, ZeroPassesLeavesSoilUnchanged) {
  const SoilParams soil = builtinSoil("B");
  const SoilParams same = soilAfterPasses(soil, MultipassParams{}, 0, 0.9);
  EXPECT_EQ(same.cohesion_Pa, soil.cohesion_Pa);
  EXPECT_EQ(same.shear_modulus_m, soil.shear_modulus_m);
  EXPECT_EQ(same.k_phi, soil.k_phi);
}

TEST(Multipass, UpdateFollowsStudyEquations) {
  const SoilParams soil = builtinSoil("B");
  const MultipassParams mp;
  const SoilParams two = soilAfterPasses(soil, mp, 2, 0.5);
  const double h = (1.0 - std::exp(-0.5 / mp.k1)) * mp.k2;
  EXPECT_NEAR(two.cohesion_Pa, soil.cohesion_Pa * (1.0 + h + 2 * mp.k3), 1e-9);
  EXPECT_NEAR(two.shear_modulus_m, soil.shear_modulus_m * (1.0 - h - 2 * mp.k3), 1e-12);
  // The density update reaches the moduli: k_c with c, k_phi with gamma (the same factor).
  EXPECT_NEAR(two.k_c, soil.k_c * (1.0 + h + 2 * mp.k3), 1e-9 * soil.k_c);
  EXPECT_NEAR(two.k_phi, soil.k_phi * (1.0 + h + 2 * mp.k3), 1e-9 * soil.k_phi);
  EXPECT_EQ(two.friction_angle_rad, soil.friction_angle_rad);
  EXPECT_EQ(two.n, soil.n);
  // Many passes never drive K to zero or below.
  EXPECT_GT(soilAfterPasses(soil, mp, 100, 1.0).shear_modulus_m, 0.0);
}

TEST(Multipass, FixedModuliUpdateCohesionAndShearModulusOnly) {
  const SoilParams soil = builtinSoil("A");
  MultipassParams mp;
  mp.update_moduli = false;
  const SoilParams two = soilAfterPasses(soil, mp, 2, 0.6);
  EXPECT_EQ(two.k_c, soil.k_c);
  EXPECT_EQ(two.k_phi, soil.k_phi);
  EXPECT_GT(two.cohesion_Pa, soil.cohesion_Pa);
  EXPECT_LT(two.shear_modulus_m, soil.shear_modulus_m);
  EXPECT_EQ(two.cohesion_Pa, soilAfterPasses(soil, MultipassParams{}, 2, 0.6).cohesion_Pa);
}

// Above the slip limit the maximum-stress angle stays where the limit put it; below it, it
// follows c1 + c2 s. The slip derivatives stay consistent with finite differences on both sides.
TEST(WheelSoil, MaximumStressAngleStopsMovingAboveTheSlipLimit) {
  const SoilParams soil = builtinSoil("A");
  ContactModelParams model;
  ASSERT_LT(model.theta_m_slip_limit, 0.9);
  WheelSoilInput in;
  in.sinkage_m = 0.03;
  const auto at = [&](double slip) {
    in.slip = slip;
    return evaluateWheelSoil(soil, kWheel, model, in);
  };
  const double theta1 = at(0.5).entry_angle_rad;
  EXPECT_NEAR(at(0.5).max_stress_angle_rad, (model.c1 + 0.5 * model.c2) * theta1, 1e-12);
  const double at_limit = (model.c1 + model.theta_m_slip_limit * model.c2) * theta1;
  EXPECT_NEAR(at(0.8).max_stress_angle_rad, at_limit, 1e-12);
  EXPECT_NEAR(at(1.0).max_stress_angle_rad, at_limit, 1e-12);
  EXPECT_NEAR(at(-0.8).max_stress_angle_rad, (model.c1 - model.theta_m_slip_limit * model.c2) * theta1, 1e-12);
  for (double s : {0.4, 0.8}) {
    const double h = 1e-6;
    const double fd = (at(s + h).drawbar_pull_N - at(s - h).drawbar_pull_N) / (2 * h);
    EXPECT_NEAR(at(s).d_drawbar_d_slip, fd, 1e-3 * (1.0 + std::abs(fd))) << "slip " << s;
  }
}

TEST(Multipass, LaterPassesPullMoreOnSoilB) {
  const SoilParams fresh = builtinSoil("B");
  const MultipassParams mp;
  for (double load = 150.0; load <= 450.0; load += 50.0) {
    const double p1 = solveQuasiStatic(soilAfterPasses(fresh, mp, 0, 0.5), kWheel, kModel, load, 0.5).drawbar_pull_N;
    const double p2 = solveQuasiStatic(soilAfterPasses(fresh, mp, 1, 0.5), kWheel, kModel, load, 0.5).drawbar_pull_N;
    const double p3 = solveQuasiStatic(soilAfterPasses(fresh, mp, 2, 0.5), kWheel, kModel, load, 0.5).drawbar_pull_N;
    EXPECT_GT(p2, p1) << load;
    EXPECT_GT(p3, p1) << load;
  }
}

TEST(Validation, BadParametersNameTheField) {
  auto expectMessage = [](auto&& fn, const std::string& field) {
    try {
      fn();
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expectMessage([] { WheelParams{-0.1, 0.15}.validate(); }, "wheel.radius_m");
  expectMessage([] { WheelParams{0.175, 0.0}.validate(); }, "wheel.width_m");
  expectMessage([] { auto s = builtinSoil("A"); s.shear_modulus_m = 0; s.validate(); }, "soil.K_m");
  expectMessage([] { auto s = builtinSoil("A"); s.n = 3; s.validate(); }, "soil.n");
  expectMessage([] { builtinSoil("C"); }, "unknown soil 'C'");
  expectMessage([] { solveQuasiStatic(builtinSoil("A"), kWheel, kModel, 0.0, 0.5); }, "load_N");
  expectMessage([] { solveQuasiStatic(builtinSoil("A"), kWheel, kModel, 100.0, 1.5); }, "slip");
  expectMessage([] { ContactModelParams m; m.c1 = 0.9; m.c2 = 0.2; m.validate(); }, "contact.c2");
  for (const auto& name : builtinSoilNames()) EXPECT_NO_THROW(builtinSoil(name).validate()) << name;
}

TEST(RootFind, BrentFindsRootsAndRejectsNonBrackets) {
  const auto r = brentRoot([](double x) { return x * x * x - 2.0; }, 0.0, 2.0, 1e-15, 0.0);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, std::cbrt(2.0), 1e-14);
  EXPECT_LT(r.iterations, 60);
  EXPECT_THROW(brentRoot([](double x) { return x * x + 1.0; }, -1.0, 1.0, 1e-12, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rovercosim::terrain
