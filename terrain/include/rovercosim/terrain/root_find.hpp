// Bracketed scalar root finding (Brent's method). Kept here rather than taken from Boost.Math
// because the numerical cores depend on the standard library and Eigen only (docs/product.md §1).
#pragma once

#include <functional>

namespace rovercosim::terrain {

struct RootResult {
  double x = 0.0;
  double f = 0.0;
  int iterations = 0;
  bool converged = false;
};

/// Finds x in [a, b] with f(x) = 0, given f(a) and f(b) of opposite signs (or one zero).
/// Stops when the bracket is below x_tol or |f| <= f_tol. Throws std::invalid_argument if the
/// interval does not bracket a root.
RootResult brentRoot(const std::function<double(double)>& f, double a, double b, double x_tol,
                     double f_tol, int max_iterations = 200);

}  // namespace rovercosim::terrain
