// The step matrix's LU (FixedLu) against Eigen's PartialPivLU, and what it does on a singular matrix.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "rovercosim/plant/fixed_lu.hpp"

namespace rovercosim::plant {
namespace {

using Mat = Eigen::Matrix<double, 15, 15>;
using Vec = Eigen::Matrix<double, 15, 1>;

Mat randomMatrix(std::mt19937& rng, double diagonal) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat a;
  for (int i = 0; i < 15; ++i) {
    for (int j = 0; j < 15; ++j) a(i, j) = u(rng);
  }
  a.diagonal().array() += diagonal;
  return a;
}

TEST(FixedLu, SolvesAsEigenDoesAndPivots) {
  std::mt19937 rng(7);
  FixedLu<15> lu;
  // A diagonal of 0 needs pivoting; 20 is diagonally dominant (as the mass matrix mostly is).
  for (double diagonal : {0.0, 20.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Mat a = randomMatrix(rng, diagonal);
      const Vec b = Vec::Random();
      lu.compute(a);
      const Vec x = lu.solve(b);
      const Vec expected = a.partialPivLu().solve(b);
      EXPECT_LT((x - expected).norm(), 1e-10 * (1.0 + expected.norm())) << "diagonal " << diagonal;
      EXPECT_LT((a * x - b).norm(), 1e-10 * (1.0 + b.norm()));
    }
  }
  // A zero leading entry: only a row swap makes it solvable.
  Mat swap = Mat::Identity();
  swap(0, 0) = 0.0;
  swap(0, 1) = 1.0;
  swap(1, 0) = 1.0;
  swap(1, 1) = 0.0;
  lu.compute(swap);
  const Vec b = Vec::LinSpaced(1.0, 15.0);
  EXPECT_LT((swap * lu.solve(b) - b).norm(), 1e-14);
}

TEST(FixedLu, SingularMatrixGivesNonFiniteSolution) {
  std::mt19937 rng(3);
  Mat a = randomMatrix(rng, 5.0);
  a.col(4).setZero();
  FixedLu<15> lu;
  lu.compute(a);
  EXPECT_FALSE(lu.solve(Vec::Ones()).allFinite());
}

}  // namespace
}  // namespace rovercosim::plant
