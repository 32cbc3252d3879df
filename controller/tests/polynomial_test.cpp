#include "rovercosim/controller/polynomial.hpp"

#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rc = rovercosim::controller;
using rovercosim::controller::testing::contains;
using rovercosim::controller::testing::invalidMessage;


TEST(Polynomial, EvaluatesHighestPowerFirst) {
  const std::vector<double> p{2.0, -3.0, 0.5, 7.0};  // 2x³ − 3x² + 0.5x + 7
  for (double x : {-2.0, 0.0, 0.3, 5.0}) {
    EXPECT_NEAR(rc::evalPolynomial(p, x), 2 * x * x * x - 3 * x * x + 0.5 * x + 7, 1e-12);
    EXPECT_NEAR(rc::evalPolynomialDerivative(p, x), 6 * x * x - 6 * x + 0.5, 1e-12);
    EXPECT_NEAR(rc::evalPolynomialSecondDerivative(p, x), 12 * x - 6, 1e-12);
  }
  EXPECT_EQ(rc::evalPolynomial({}, 3.0), 0.0);
  EXPECT_EQ(rc::evalPolynomialDerivative({4.0}, 3.0), 0.0);
}

TEST(Polynomial, FitRecoversAQuadraticOnLoadsOfHundredsOfNewtons) {
  const std::vector<double> truth{-2.4631e-4, 0.25213, 2.2917};
  std::vector<double> x;
  std::vector<double> y;
  for (double load = 100.0; load <= 600.0; load += 50.0) {
    x.push_back(load);
    y.push_back(rc::evalPolynomial(truth, load));
  }
  const auto fit = rc::fitPolynomial(x, y, 2);
  ASSERT_EQ(fit.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(fit[k], truth[k], 1e-9 * (1 + std::abs(truth[k])));
}

TEST(Polynomial, FitIsTheLeastSquaresSolution) {
  // A straight line through three non-collinear points: the normal equations by hand.
  const std::vector<double> x{0.0, 1.0, 2.0};
  const std::vector<double> y{1.0, 2.0, 4.0};
  // Σx = 3, Σx² = 5, Σy = 7, Σxy = 10: slope = (3·10 − 3·7)/(3·5 − 9) = 1.5, intercept = (7 − 4.5)/3.
  const auto fit = rc::fitPolynomial(x, y, 1);
  ASSERT_EQ(fit.size(), 2u);
  EXPECT_NEAR(fit[0], 1.5, 1e-12);
  EXPECT_NEAR(fit[1], 2.5 / 3.0, 1e-12);
  const auto constant = rc::fitPolynomial(x, y, 0);
  ASSERT_EQ(constant.size(), 1u);
  EXPECT_NEAR(constant[0], 7.0 / 3.0, 1e-12);
}

TEST(Polynomial, FitRejectsBadInput) {
  EXPECT_NE(invalidMessage([] { rc::fitPolynomial({1, 2}, {1}, 1); }).find("samples"), std::string::npos);
  EXPECT_NE(invalidMessage([] { rc::fitPolynomial({1, 2}, {1, 2}, -1); }).find("degree"), std::string::npos);
  EXPECT_NE(invalidMessage([] { rc::fitPolynomial({1, 2}, {1, 2}, 2); }).find("degree + 1"), std::string::npos);
  EXPECT_NE(invalidMessage([] { rc::fitPolynomial({1, 1, 1}, {1, 2, 3}, 1); }).find("equal"), std::string::npos);
  EXPECT_NE(invalidMessage([] { rc::fitPolynomial({1, NAN, 3}, {1, 2, 3}, 1); }).find("sample 1"), std::string::npos);
  EXPECT_NE(invalidMessage([] { rc::validatePolynomial({1.0, INFINITY}, "curve"); }).find("curve[1]"),
            std::string::npos);
  EXPECT_NE(invalidMessage([] { rc::validatePolynomial({}, "curve"); }).find("curve"), std::string::npos);
}
