#include "rovercosim/terrain/root_find.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace rovercosim::terrain {

RootResult brentRoot(const std::function<double(double)>& f, double a, double b, double x_tol,
                     double f_tol, int max_iterations) {
  double fa = f(a);
  double fb = f(b);
  if (fa == 0.0) return {a, fa, 0, true};
  if (fb == 0.0) return {b, fb, 0, true};
  if ((fa > 0.0) == (fb > 0.0)) {
    std::ostringstream msg;
    msg << "brentRoot: [" << a << ", " << b << "] does not bracket a root (f = " << fa << ", "
        << fb << ")";
    throw std::invalid_argument(msg.str());
  }
  // Classic Brent: b is the best estimate, a the previous one, c the contrapoint.
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 1; it <= max_iterations; ++it) {
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a; fc = fa; d = b - a; e = d;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * 1e-16 * std::abs(b) + 0.5 * x_tol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || std::abs(fb) <= f_tol) return {b, fb, it, true};
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // Inverse quadratic interpolation (secant when only two points are distinct).
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m; e = m;  // interpolation not acceptable: bisect
      }
    } else {
      d = m; e = m;
    }
    a = b; fa = fb;
    b += (std::abs(d) > tol) ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
  }
  return {b, fb, max_iterations, false};
}

}  // namespace rovercosim::terrain
