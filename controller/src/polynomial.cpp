#include "rovercosim/controller/polynomial.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rovercosim::controller {

double evalPolynomial(const std::vector<double>& coefficients, double x) {
  double value = 0.0;
  for (double c : coefficients) value = value * x + c;
  return value;
}

double evalPolynomialDerivative(const std::vector<double>& coefficients, double x) {
  // d/dx Σ c_k x^(n-k): Horner on the coefficients times their powers.
  const std::size_t n = coefficients.size();
  double value = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    value = value * x + static_cast<double>(n - 1 - k) * coefficients[k];
  }
  return value;
}

double evalPolynomialSecondDerivative(const std::vector<double>& coefficients, double x) {
  const std::size_t n = coefficients.size();
  double value = 0.0;
  for (std::size_t k = 0; k + 2 < n; ++k) {
    const auto power = static_cast<double>(n - 1 - k);
    value = value * x + power * (power - 1.0) * coefficients[k];
  }
  return value;
}

void validatePolynomial(const std::vector<double>& coefficients, std::string_view field) {
  if (coefficients.empty()) {
    throw std::invalid_argument(std::string(field) +
                                ": polynomial has no coefficients (need at least one)");
  }
  for (std::size_t k = 0; k < coefficients.size(); ++k) {
    if (!std::isfinite(coefficients[k])) {
      std::ostringstream os;
      os << field << '[' << k << "] = " << coefficients[k] << ": coefficient must be finite";
      throw std::invalid_argument(os.str());
    }
  }
}

std::vector<double> fitPolynomial(const std::vector<double>& x, const std::vector<double>& y,
                                  int degree) {
  if (degree < 0) {
    throw std::invalid_argument("fitPolynomial: degree = " + std::to_string(degree) +
                                ", allowed range is >= 0");
  }
  if (x.size() != y.size()) {
    throw std::invalid_argument("fitPolynomial: x has " + std::to_string(x.size()) +
                                " samples but y has " + std::to_string(y.size()));
  }
  const auto terms = static_cast<std::size_t>(degree) + 1;
  if (x.size() < terms) {
    throw std::invalid_argument("fitPolynomial: " + std::to_string(x.size()) +
                                " samples, need at least degree + 1 = " + std::to_string(terms));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      std::ostringstream os;
      os << "fitPolynomial: sample " << i << " (x = " << x[i] << ", y = " << y[i]
         << ") must be finite";
      throw std::invalid_argument(os.str());
    }
  }
  // Scale x into [-1, 1] around its centre: the Vandermonde matrix of loads ~ 500 N squared is
  // otherwise badly conditioned. Fit q(u) with u = (x - centre) / half, then expand back.
  const auto [min_it, max_it] = std::minmax_element(x.begin(), x.end());
  const double centre = 0.5 * (*min_it + *max_it);
  const double half = 0.5 * (*max_it - *min_it);
  if (degree > 0 && !(half > 0.0)) {
    throw std::invalid_argument("fitPolynomial: all x are equal, cannot fit degree " +
                                std::to_string(degree));
  }
  const double scale = half > 0.0 ? half : 1.0;
  const auto rows = static_cast<Eigen::Index>(x.size());
  const auto cols = static_cast<Eigen::Index>(terms);
  Eigen::MatrixXd vander(rows, cols);
  Eigen::VectorXd rhs(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const double u = (x[static_cast<std::size_t>(i)] - centre) / scale;
    double power = 1.0;
    for (Eigen::Index j = cols - 1; j >= 0; --j) {  // column 0 holds the highest power
      vander(i, j) = power;
      power *= u;
    }
    rhs(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(vander);
  if (qr.rank() < cols) {
    throw std::invalid_argument("fitPolynomial: only " + std::to_string(qr.rank()) +
                                " distinct x values, cannot fit degree " + std::to_string(degree));
  }
  const Eigen::VectorXd q = qr.solve(rhs);  // coefficients of u, highest power first

  // Expand q((x - centre) / scale) into powers of x by Horner on polynomials:
  // p <- p * (x - centre) / scale + q_k.
  std::vector<double> p;  // highest power first
  for (Eigen::Index k = 0; k < cols; ++k) {
    std::vector<double> next(p.size() + 1, 0.0);
    for (std::size_t j = 0; j < p.size(); ++j) {
      next[j] += p[j] / scale;                 // times x / scale
      next[j + 1] -= p[j] * centre / scale;    // times -centre / scale
    }
    next.back() += q(k);
    p = std::move(next);
  }
  return p;
}

}  // namespace rovercosim::controller
