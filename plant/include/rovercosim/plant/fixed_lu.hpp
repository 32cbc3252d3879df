// LU factorisation with partial pivoting of a small fixed-size matrix (the step matrix, 15 x 15).
// Eigen's PartialPivLU runs its general blocked code through run-time strides at this size:
// about 11k instructions per factorisation, a tenth of a monolithic step. The same algorithm
// with compile-time bounds on row-major storage is a few times cheaper.
#pragma once

#include <array>
#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace rovercosim::plant {

template <int N> class FixedLu {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  using Vector = Eigen::Matrix<double, N, 1>;

  /// Factorises P a = L U (L unit lower). A zero pivot is not special-cased: it makes solve()
  /// return non-finite values, which the caller checks.
  void compute(const Matrix& a) {
    lu_ = a;
    for (int k = 0; k < N; ++k) {
      int p = k;
      for (int i = k + 1; i < N; ++i) {
        if (std::abs(lu_(i, k)) > std::abs(lu_(p, k))) p = i;
      }
      pivot_[k] = p;
      if (p != k) lu_.row(k).swap(lu_.row(p));
      const double inv = 1.0 / lu_(k, k);
      for (int i = k + 1; i < N; ++i) {
        const double l = lu_(i, k) * inv;
        lu_(i, k) = l;
        for (int j = k + 1; j < N; ++j) lu_(i, j) -= l * lu_(k, j);
      }
    }
  }

  /// x with a x = b, for the matrix of the last compute().
  Vector solve(Vector b) const {
    for (int k = 0; k < N; ++k) std::swap(b(k), b(pivot_[k]));
    for (int i = 1; i < N; ++i) {
      for (int j = 0; j < i; ++j) b(i) -= lu_(i, j) * b(j);
    }
    for (int i = N - 1; i >= 0; --i) {
      for (int j = i + 1; j < N; ++j) b(i) -= lu_(i, j) * b(j);
      b(i) /= lu_(i, i);
    }
    return b;
  }

 private:
  Eigen::Matrix<double, N, N, Eigen::RowMajor> lu_ = decltype(lu_)::Zero();
  std::array<int, N> pivot_{};
};

}  // namespace rovercosim::plant
