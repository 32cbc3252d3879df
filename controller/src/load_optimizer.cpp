#include "rovercosim/controller/load_optimizer.hpp"

#include <Eigen/Dense>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rovercosim/controller/polynomial.hpp"
#include "rovercosim/messages/rover.hpp"

namespace rovercosim::controller {
namespace {

/// Closed range of normal force [N] on which a curve's F_D is positive.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// The problem in the form the solver uses.
struct Problem {
  std::vector<std::vector<double>> curves;  ///< leading zeros trimmed
  double wheels = 2.0;                      ///< K as a double
  double total_N = 0.0;                     ///< w_t
  double upper_N = 0.0;                     ///< w_t / K: no group can carry more per wheel
  double margin_N = 0.0;                    ///< F_D ≥ margin_N enforces F_D > 0
};

// Combinations of positive intervals tried as starts; more than this (only for high-degree
// curves with many sign changes) are not enumerated.
constexpr std::size_t kMaxCombinations = 4096;

std::vector<double> trimLeadingZeros(const std::vector<double>& c) {
  auto first = std::find_if(c.begin(), c.end(), [](double v) { return v != 0.0; });
  if (first == c.end()) return {0.0};
  return {first, c.end()};
}

/// Real roots of c (highest power first) strictly inside (lo, hi), from the eigenvalues of the
/// companion matrix, each refined by a few Newton steps.
std::vector<double> realRootsIn(const std::vector<double>& c, double lo, double hi) {
  std::vector<double> roots;
  const auto degree = static_cast<Eigen::Index>(c.size()) - 1;
  if (degree < 1) return roots;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
  for (Eigen::Index j = 0; j < degree; ++j) {
    companion(0, j) = -c[static_cast<std::size_t>(j) + 1] / c[0];
  }
  for (Eigen::Index i = 1; i < degree; ++i) companion(i, i - 1) = 1.0;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
  for (const auto& z : solver.eigenvalues()) {
    if (std::abs(z.imag()) > 1e-7 * std::max(1.0, std::abs(z))) continue;
    double r = z.real();
    for (int it = 0; it < 5; ++it) {
      const double d = evalPolynomialDerivative(c, r);
      if (d == 0.0) break;
      r -= evalPolynomial(c, r) / d;
    }
    if (r > lo && r < hi) roots.push_back(r);
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

/// Sub-ranges of [0, upper] where F_D = c(F_n) > 0, shrunk by a hair at roots so every point
/// of an interval is strictly feasible.
std::vector<Interval> positiveIntervals(const std::vector<double>& c, double upper) {
  std::vector<double> breaks = realRootsIn(c, 0.0, upper);
  breaks.insert(breaks.begin(), 0.0);
  breaks.push_back(upper);
  const double hair = 1e-9 * std::max(1.0, upper);
  std::vector<Interval> out;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = breaks[k];
    const double b = breaks[k + 1];
    if (!(evalPolynomial(c, 0.5 * (a + b)) > 0.0)) continue;
    if (!out.empty() && out.back().hi >= a - 2.0 * hair) {
      out.back().hi = b;  // a double root touching zero: the two sides join
    } else {
      out.push_back({a, b});
    }
  }
  for (auto& iv : out) {
    if (evalPolynomial(c, iv.lo) <= 0.0) iv.lo += hair;
    if (evalPolynomial(c, iv.hi) <= 0.0) iv.hi -= hair;
  }
  std::erase_if(out, [](const Interval& iv) { return iv.hi < iv.lo; });
  return out;
}

double totalDrawbarPull(const Problem& p, const std::vector<double>& x) {
  double sum = 0.0;
  for (std::size_t c = 0; c < x.size(); ++c) sum += p.wheels * evalPolynomial(p.curves[c], x[c]);
  return sum;
}

bool isFeasible(const Problem& p, const std::vector<double>& x) {
  double load = 0.0;
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (!std::isfinite(x[c]) || x[c] < 0.0 || x[c] > p.upper_N) return false;
    if (!(evalPolynomial(p.curves[c], x[c]) > 0.0)) return false;
    load += p.wheels * x[c];
  }
  return std::abs(load - p.total_N) <= 1e-9 * p.total_N;
}

// NLopt callbacks: data points to the Problem (objective, equality) or to a CurveConstraint.
double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const auto& p = *static_cast<const Problem*>(data);
  if (!grad.empty()) {
    for (std::size_t c = 0; c < x.size(); ++c) {
      grad[c] = p.wheels * evalPolynomialDerivative(p.curves[c], x[c]);
    }
  }
  return totalDrawbarPull(p, x);
}

double loadEquality(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const auto& p = *static_cast<const Problem*>(data);
  double load = 0.0;
  for (std::size_t c = 0; c < x.size(); ++c) {
    load += p.wheels * x[c];
    if (!grad.empty()) grad[c] = p.wheels;
  }
  return load - p.total_N;
}

struct CurveConstraint {
  const Problem* problem = nullptr;
  std::size_t curve = 0;
};

// margin − F_D(x_c) ≤ 0.
double positiveDrawbarPull(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const auto& cc = *static_cast<const CurveConstraint*>(data);
  const auto& curve = cc.problem->curves[cc.curve];
  if (!grad.empty()) {
    std::fill(grad.begin(), grad.end(), 0.0);
    grad[cc.curve] = -evalPolynomialDerivative(curve, x[cc.curve]);
  }
  return cc.problem->margin_N - evalPolynomial(curve, x[cc.curve]);
}

/// One SLSQP run from `start`; returns the end point (may be infeasible if NLopt gave up).
std::vector<double> solveFrom(const Problem& p, std::vector<double> start, int& evaluations) {
  const std::size_t n = p.curves.size();
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  opt.set_max_objective(objective, const_cast<Problem*>(&p));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, p.upper_N));
  opt.add_equality_constraint(loadEquality, const_cast<Problem*>(&p), 1e-10 * p.total_N);
  std::vector<CurveConstraint> constraints(n);
  for (std::size_t c = 0; c < n; ++c) {
    constraints[c] = {&p, c};
    opt.add_inequality_constraint(positiveDrawbarPull, &constraints[c], 1e-12 * p.total_N);
  }
  opt.set_xtol_rel(1e-13);
  opt.set_ftol_rel(1e-15);
  opt.set_maxeval(2000);
  double value = 0.0;
  try {
    opt.optimize(start, value);
  } catch (const nlopt::roundoff_limited&) {
    // SLSQP often stops here at the optimum with these tight tolerances: x is still usable.
  } catch (const std::runtime_error&) {
    // Generic NLopt failure: keep whatever point it reached; the caller checks feasibility.
  }
  evaluations += opt.get_numevals();
  return start;
}

enum class Activity { kFree, kAtZero, kAtRoot, kAtZeroAndRoot, kAtUpper };

Activity activity(const Problem& p, std::size_t c, double x) {
  const double tol = 1e-7 * p.upper_N;
  const bool at_zero = x <= tol;
  const bool at_root = evalPolynomial(p.curves[c], x) <= 2.0 * p.margin_N + 1e-9;
  if (at_zero && at_root) return Activity::kAtZeroAndRoot;
  if (at_zero) return Activity::kAtZero;
  if (at_root) return Activity::kAtRoot;
  if (x >= p.upper_N - tol) return Activity::kAtUpper;
  return Activity::kFree;
}

/// Newton on the KKT system of the free groups, F_Dc'(x_c) = λ and Σ K x = w_t, with the
/// active groups held. Returns x unchanged when the system is singular or the result is worse.
std::vector<double> polish(const Problem& p, const std::vector<double>& x0) {
  const std::size_t n = x0.size();
  std::vector<double> x = x0;
  std::vector<std::size_t> free;
  double fixed_load = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    const Activity a = activity(p, c, x[c]);
    if (a == Activity::kFree) {
      free.push_back(c);
    } else {
      if (a == Activity::kAtZero || a == Activity::kAtZeroAndRoot) x[c] = 0.0;
      fixed_load += p.wheels * x[c];
    }
  }
  if (free.empty()) return x0;
  const auto m = static_cast<Eigen::Index>(free.size());
  double lambda = 0.0;
  for (std::size_t c : free) lambda += evalPolynomialDerivative(p.curves[c], x[c]);
  lambda /= static_cast<double>(free.size());
  for (int it = 0; it < 30; ++it) {
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m + 1, m + 1);
    Eigen::VectorXd res(m + 1);
    double load = fixed_load;
    for (Eigen::Index i = 0; i < m; ++i) {
      const auto& curve = p.curves[free[static_cast<std::size_t>(i)]];
      const double xi = x[free[static_cast<std::size_t>(i)]];
      res(i) = evalPolynomialDerivative(curve, xi) - lambda;
      jac(i, i) = evalPolynomialSecondDerivative(curve, xi);
      jac(i, m) = -1.0;
      jac(m, i) = p.wheels;
      load += p.wheels * xi;
    }
    res(m) = load - p.total_N;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(jac);
    if (!lu.isInvertible()) return x0;
    const Eigen::VectorXd step = lu.solve(res);
    for (Eigen::Index i = 0; i < m; ++i) x[free[static_cast<std::size_t>(i)]] -= step(i);
    lambda -= step(m);
    if (step.head(m).lpNorm<Eigen::Infinity>() <= 1e-14 * p.total_N) break;
  }
  if (!isFeasible(p, x)) return x0;
  const double before = totalDrawbarPull(p, x0);
  const double after = totalDrawbarPull(p, x);
  if (after < before - 1e-9 * std::max(1.0, std::abs(before))) return x0;
  return x;
}

/// First-order optimality of x: each group restricts the multiplier λ to an interval (free:
/// λ = F_D'; at zero load: λ ≥ F_D'(0); at a root of F_D: the side the load may move to).
/// Returns the gap of the intersection (0 at a KKT point) and a λ from it.
double kktResidual(const Problem& p, const std::vector<double>& x, double& lambda) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  double scale = 1.0;
  for (std::size_t c = 0; c < x.size(); ++c) {
    const double d = evalPolynomialDerivative(p.curves[c], x[c]);
    scale = std::max(scale, std::abs(d));
    switch (activity(p, c, x[c])) {
      case Activity::kFree:
        lo = std::max(lo, d);
        hi = std::min(hi, d);
        break;
      case Activity::kAtZero:
        lo = std::max(lo, d);  // could take load: must not gain more than λ
        break;
      case Activity::kAtRoot:
        if (d > 0.0) lo = std::max(lo, d);  // may only take load
        if (d < 0.0) hi = std::min(hi, d);  // may only give load
        break;
      case Activity::kAtZeroAndRoot:
        if (d > 0.0) lo = std::max(lo, d);
        break;
      case Activity::kAtUpper:
        hi = std::min(hi, d);  // may only give load
        break;
    }
  }
  if (std::isfinite(lo) && std::isfinite(hi)) {
    lambda = 0.5 * (lo + hi);
  } else if (std::isfinite(lo)) {
    lambda = lo;
  } else if (std::isfinite(hi)) {
    lambda = hi;
  } else {
    lambda = 0.0;
  }
  return std::max(0.0, lo - hi) / scale;
}

std::string describe(const std::vector<Interval>& ivs) {
  std::ostringstream os;
  if (ivs.empty()) os << "none";
  for (std::size_t k = 0; k < ivs.size(); ++k) {
    os << (k ? ", " : "") << '[' << ivs[k].lo << ", " << ivs[k].hi << ']';
  }
  return os.str();
}

/// Feasible starting points of the search: the uniform split if feasible, and per choice of one
/// positive interval per group the point that spreads the load over them evenly. Throws naming
/// the curves when a group has no load with F_D > 0 or no choice can add up to the total.
std::vector<std::vector<double>> startingPoints(const Problem& p, int wheels_per_curve) {
  const std::size_t n = p.curves.size();
  // Where can each group carry load with F_D > 0? Each must have somewhere, and some choice of
  // one interval per group must be able to add up to the total (a sum of intervals is one).
  std::vector<std::vector<Interval>> intervals(n);
  for (std::size_t c = 0; c < n; ++c) {
    intervals[c] = positiveIntervals(p.curves[c], p.upper_N);
    if (intervals[c].empty()) {
      std::ostringstream os;
      os << "infeasible: drawbar_pull_curves[" << c << "] has F_D <= 0 for every normal force in "
         << "[0, " << p.upper_N << "] N (total_load_N / wheels_per_curve)";
      throw std::invalid_argument(os.str());
    }
  }
  std::vector<std::vector<double>> starts;
  const std::vector<double> uniform(n, p.total_N / (p.wheels * static_cast<double>(n)));
  if (isFeasible(p, uniform)) starts.push_back(uniform);
  std::vector<std::size_t> pick(n, 0);
  for (std::size_t combo = 0; combo < kMaxCombinations; ++combo) {
    double lo = 0.0;
    double width = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
      lo += intervals[c][pick[c]].lo;
      width += intervals[c][pick[c]].hi - intervals[c][pick[c]].lo;
    }
    const double need = p.upper_N - lo;  // per-wheel load still to place
    if (need >= 0.0 && need <= width) {
      const double t = width > 0.0 ? need / width : 0.0;
      std::vector<double> x(n);
      for (std::size_t c = 0; c < n; ++c) {
        const auto& iv = intervals[c][pick[c]];
        x[c] = iv.lo + t * (iv.hi - iv.lo);
      }
      starts.push_back(std::move(x));
    }
    std::size_t c = 0;  // odometer over the interval choices
    while (c < n && ++pick[c] == intervals[c].size()) pick[c++] = 0;
    if (c == n) break;
  }
  if (starts.empty()) {
    std::ostringstream os;
    os << "infeasible: no distribution of total_load_N = " << p.total_N << " N over "
       << wheels_per_curve << " wheels per curve keeps every F_D > 0; per-wheel loads "
       << "with F_D > 0:";
    for (std::size_t c = 0; c < n; ++c) {
      os << " drawbar_pull_curves[" << c << "] " << describe(intervals[c]) << " N;";
    }
    throw std::invalid_argument(os.str());
  }
  return starts;
}

/// The best feasible point SLSQP reaches from the starts (polished onto the active set), and its
/// total drawbar pull in `best_value`; counts the objective's evaluations in `evaluations`.
std::vector<double> bestOptimum(const Problem& p, const std::vector<std::vector<double>>& starts, int& evaluations,
                                double& best_value) {
  std::vector<double> best;
  best_value = -std::numeric_limits<double>::infinity();
  for (const auto& start : starts) {
    std::vector<double> x = solveFrom(p, start, evaluations);
    for (auto& xc : x) xc = std::clamp(xc, 0.0, p.upper_N);
    x = polish(p, x);
    if (!isFeasible(p, x)) x = polish(p, start);  // NLopt lost its way: keep the start's basin
    if (!isFeasible(p, x)) continue;
    const double value = totalDrawbarPull(p, x);
    if (value > best_value) {
      best_value = value;
      best = std::move(x);
    }
  }
  if (best.empty()) {
    throw std::runtime_error("optimizeLoad: SLSQP found no feasible point from " +
                             std::to_string(starts.size()) + " feasible starts");
  }
  return best;
}

}  // namespace

void validateLoadOptimizerParams(const LoadOptimizerParams& params) {
  if (params.drawbar_pull_curves.empty()) {
    throw std::invalid_argument("drawbar_pull_curves: no curve given (need at least one)");
  }
  for (std::size_t c = 0; c < params.drawbar_pull_curves.size(); ++c) {
    validatePolynomial(params.drawbar_pull_curves[c],
                       "drawbar_pull_curves[" + std::to_string(c) + "]");
  }
  if (!std::isfinite(params.total_load_N) || !(params.total_load_N > 0.0)) {
    std::ostringstream os;
    os << "total_load_N = " << params.total_load_N
       << ": infeasible, the total load must be finite and > 0 N";
    throw std::invalid_argument(os.str());
  }
  if (params.wheels_per_curve < 1) {
    throw std::invalid_argument("wheels_per_curve = " + std::to_string(params.wheels_per_curve) +
                                ": allowed range is >= 1");
  }
}

LoadOptimum optimizeLoad(const LoadOptimizerParams& params) {
  validateLoadOptimizerParams(params);
  Problem p;
  for (const auto& c : params.drawbar_pull_curves) p.curves.push_back(trimLeadingZeros(c));
  p.wheels = static_cast<double>(params.wheels_per_curve);
  p.total_N = params.total_load_N;
  p.upper_N = p.total_N / p.wheels;
  p.margin_N = 1e-9 * p.total_N;
  const std::size_t n = p.curves.size();

  LoadOptimum out;
  double best_value = 0.0;
  const std::vector<double> best = bestOptimum(p, startingPoints(p, params.wheels_per_curve), out.evaluations, best_value);
  out.kkt_residual = kktResidual(p, best, out.load_multiplier);
  if (out.kkt_residual > 1e-6) {
    std::ostringstream os;
    os << "optimizeLoad: result is not a KKT point (relative residual " << out.kkt_residual
       << ")";
    throw std::runtime_error(os.str());
  }
  out.normal_forces_N = best;
  std::vector<double> all;
  for (std::size_t c = 0; c < n; ++c) {
    out.drawbar_pull_N.push_back(evalPolynomial(p.curves[c], best[c]));
    for (int k = 0; k < params.wheels_per_curve; ++k) all.push_back(best[c]);
  }
  out.nfd_N = normalForceDispersion(all, false);
  out.nfd_sample_N = normalForceDispersion(all, true);
  out.total_drawbar_pull_N = best_value;
  return out;
}

}  // namespace rovercosim::controller
