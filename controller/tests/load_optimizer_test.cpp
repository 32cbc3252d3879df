#include "rovercosim/controller/load_optimizer.hpp"

#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "rovercosim/controller/polynomial.hpp"
#include "rovercosim/messages/rover.hpp"

namespace rc = rovercosim::controller;
using rovercosim::controller::testing::contains;
using rovercosim::controller::testing::invalidMessage;

namespace {

/// Optimum of concave quadratics a x² + b x + c with every group free (x_i > 0): the KKT
/// conditions 2 a_i x_i + b_i = λ for all i and Σ K x_i = W give x_i = (λ − b_i)/(2 a_i) and
/// λ = (W/K + Σ b_i/(2 a_i)) / Σ 1/(2 a_i).
std::vector<double> analyticOptimum(const std::vector<std::vector<double>>& q, double total_N,
                                    double wheels) {
  double sum_inv = 0.0;
  double sum_b = 0.0;
  for (const auto& c : q) {
    sum_inv += 1.0 / (2.0 * c[0]);
    sum_b += c[1] / (2.0 * c[0]);
  }
  const double lambda = (total_N / wheels + sum_b) / sum_inv;
  std::vector<double> x;
  for (const auto& c : q) x.push_back((lambda - c[1]) / (2.0 * c[0]));
  return x;
}

}  // namespace

TEST(LoadOptimizer, MatchesTheAnalyticOptimumOfUnroundedConcaveQuadratics) {
  const std::vector<std::vector<double>> q{{-3.1415926e-4, 0.2236068, 1.4142136},
                                           {-1.7320508e-4, 0.2718282, 0.5772157},
                                           {-2.6457513e-4, 0.3010300, 2.3025851},
                                           {-1.1892071e-4, 0.1912931, 0.6931472}};
  for (int wheels : {1, 2, 3}) {
    rc::LoadOptimizerParams p{q, 1733.3, wheels};
    const auto r = rc::optimizeLoad(p);
    const auto x = analyticOptimum(q, p.total_load_N, wheels);
    ASSERT_EQ(r.normal_forces_N.size(), q.size());
    double expected_total = 0.0;
    std::vector<double> all;
    for (std::size_t i = 0; i < q.size(); ++i) {
      ASSERT_GT(x[i], 0.0) << "test curves must keep every group free";
      EXPECT_NEAR(r.normal_forces_N[i], x[i], 0.01) << "group " << i << ", K = " << wheels;
      EXPECT_NEAR(r.drawbar_pull_N[i], rc::evalPolynomial(q[i], x[i]), 1e-4);
      expected_total += wheels * rc::evalPolynomial(q[i], x[i]);
      for (int k = 0; k < wheels; ++k) all.push_back(x[i]);
    }
    EXPECT_NEAR(r.total_drawbar_pull_N, expected_total, 1e-4);
    // η by hand: population and sample standard deviation over all K·4 wheels.
    const double mean = std::accumulate(all.begin(), all.end(), 0.0) / static_cast<double>(all.size());
    double ss = 0.0;
    for (double f : all) ss += (f - mean) * (f - mean);
    EXPECT_NEAR(r.nfd_N, std::sqrt(ss / static_cast<double>(all.size())), 1e-3);
    EXPECT_NEAR(r.nfd_sample_N, std::sqrt(ss / static_cast<double>(all.size() - 1)), 1e-3);
    EXPECT_NEAR(r.load_multiplier, 2 * q[0][0] * x[0] + q[0][1], 1e-8);
  }
}

TEST(LoadOptimizer, GroupWithPoorTractionGetsNoLoad) {
  // Group 2 gains less per newton at zero load (0.05) than the others give at the optimum of
  // groups 0 and 1 alone, so the KKT point has x_2 = 0 and the rest shared analytically.
  const std::vector<std::vector<double>> q{{-2.0e-4, 0.25, 1.0}, {-2.5e-4, 0.27, 1.0},
                                           {-1.0e-4, 0.05, 10.0}};
  rc::LoadOptimizerParams p{q, 800.0, 2};
  const auto r = rc::optimizeLoad(p);
  const auto x = analyticOptimum({q[0], q[1]}, p.total_load_N, 2.0);
  const double lambda = 2 * q[0][0] * x[0] + q[0][1];
  ASSERT_LT(q[2][1], lambda) << "test premise: group 2 must be worse at zero load";
  EXPECT_NEAR(r.normal_forces_N[0], x[0], 0.01);
  EXPECT_NEAR(r.normal_forces_N[1], x[1], 0.01);
  EXPECT_NEAR(r.normal_forces_N[2], 0.0, 0.01);
  EXPECT_LT(r.kkt_residual, 1e-8);
}

TEST(LoadOptimizer, LinearCurvesPutTheLoadOnTheSteepestGroup) {
  const std::vector<std::vector<double>> q{{0.20, 1.0}, {0.30, 0.5}, {0.25, 2.0}};
  rc::LoadOptimizerParams p{q, 1000.0, 2};
  const auto r = rc::optimizeLoad(p);
  EXPECT_NEAR(r.normal_forces_N[0], 0.0, 0.01);
  EXPECT_NEAR(r.normal_forces_N[1], 500.0, 0.01);
  EXPECT_NEAR(r.normal_forces_N[2], 0.0, 0.01);
}

TEST(LoadOptimizer, NonConcaveCurvesFindTheBetterBasin) {
  // A cubic with an inflection: the result must beat the uniform split and be a KKT point.
  const std::vector<std::vector<double>> q{{1.0e-6, -8.0e-4, 0.30, 1.0}, {-2.0e-4, 0.22, 1.0}};
  rc::LoadOptimizerParams p{q, 900.0, 2};
  const auto r = rc::optimizeLoad(p);
  const double uniform = 2 * (rc::evalPolynomial(q[0], 225.0) + rc::evalPolynomial(q[1], 225.0));
  EXPECT_GE(r.total_drawbar_pull_N, uniform);
  EXPECT_LT(r.kkt_residual, 1e-6);
  // Brute force over the one free parameter x0 (x1 = 450 − x0) to 0.5 N.
  double best_x0 = 0.0;
  double best = -1e300;
  for (double x0 = 0.0; x0 <= 450.0; x0 += 0.01) {
    const double v = rc::evalPolynomial(q[0], x0) + rc::evalPolynomial(q[1], 450.0 - x0);
    if (v > best) {
      best = v;
      best_x0 = x0;
    }
  }
  EXPECT_NEAR(r.normal_forces_N[0], best_x0, 0.5);
}

TEST(LoadOptimizer, InfeasibleInputNamesTheCurveOrField) {
  const std::vector<double> good{-2.5e-4, 0.215, 1.73};
  std::string m = invalidMessage([&] { rc::optimizeLoad({{good, {-1e-4, -0.1, -5.0}}, 1424.7, 2}); });
  EXPECT_TRUE(contains(m, "infeasible")) << m;
  EXPECT_TRUE(contains(m, "drawbar_pull_curves[1]")) << m;

  // Each curve is positive only above 500 N per wheel; two wheels each cannot share 1424.7 N.
  m = invalidMessage([] { rc::optimizeLoad({{{1e-3, -0.5}, {1e-3, -0.5}}, 1424.7, 2}); });
  EXPECT_TRUE(contains(m, "infeasible")) << m;
  EXPECT_TRUE(contains(m, "drawbar_pull_curves[0]")) << m;

  m = invalidMessage([&] { rc::optimizeLoad({{good}, 0.0, 2}); });
  EXPECT_TRUE(contains(m, "total_load_N")) << m;
  EXPECT_TRUE(contains(m, "infeasible")) << m;
  m = invalidMessage([&] { rc::optimizeLoad({{good}, NAN, 2}); });
  EXPECT_TRUE(contains(m, "total_load_N")) << m;
  m = invalidMessage([&] { rc::optimizeLoad({{good}, 1000.0, 0}); });
  EXPECT_TRUE(contains(m, "wheels_per_curve")) << m;
  m = invalidMessage([&] { rc::optimizeLoad({{good, {1.0, NAN}}, 1000.0, 2}); });
  EXPECT_TRUE(contains(m, "drawbar_pull_curves[1][1]")) << m;
  m = invalidMessage([&] { rc::optimizeLoad({{good, {}}, 1000.0, 2}); });
  EXPECT_TRUE(contains(m, "drawbar_pull_curves[1]")) << m;
  m = invalidMessage([] { rc::optimizeLoad({{}, 1000.0, 2}); });
  EXPECT_TRUE(contains(m, "drawbar_pull_curves")) << m;
}

TEST(LoadOptimizer, CurvePositiveOnlyAboveAThresholdIsHonoured) {
  // Group 1 only pulls above ≈ 367.5 N per wheel and would get 250 N unconstrained: the optimum
  // sits on its F_D = 0 boundary (kept strictly positive by the solver margin).
  const std::vector<std::vector<double>> q{{-2.0e-4, 0.25, 1.0}, {-1.0e-4, 0.2, -60.0}};
  const auto r = rc::optimizeLoad({q, 1000.0, 2});
  EXPECT_GT(r.drawbar_pull_N[1], 0.0);
  EXPECT_GT(r.drawbar_pull_N[0], 0.0);
  EXPECT_NEAR(2 * (r.normal_forces_N[0] + r.normal_forces_N[1]), 1000.0, 1e-6);
}

TEST(NormalForceDispersion, BothForms) {
  const std::vector<double> f{1.0, 2.0, 3.0, 4.0};
  EXPECT_NEAR(rovercosim::normalForceDispersion(f, false), std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(rovercosim::normalForceDispersion(f, true), std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_EQ(rovercosim::normalForceDispersion(std::vector<double>{5.0}, true), 0.0);
}
