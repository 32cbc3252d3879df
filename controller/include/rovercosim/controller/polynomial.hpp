// Polynomials with coefficients stored highest power first (the study's eq. 14/16 form),
// and their least-squares fit. Used for F_D(F_n) curves (N as a function of N).
#pragma once

#include <string_view>
#include <vector>

namespace rovercosim::controller {

/// Value of the polynomial `coefficients` (highest power first) at x; Horner's scheme.
/// An empty coefficient list is the zero polynomial.
double evalPolynomial(const std::vector<double>& coefficients, double x);

/// First derivative d/dx of the polynomial `coefficients` (highest power first) at x.
double evalPolynomialDerivative(const std::vector<double>& coefficients, double x);

/// Second derivative d²/dx² of the polynomial `coefficients` (highest power first) at x.
double evalPolynomialSecondDerivative(const std::vector<double>& coefficients, double x);

/// Least-squares polynomial of degree `degree` through the samples (x[i], y[i]); returns
/// degree + 1 coefficients, highest power first (units of y / units of x^k).
/// Solved by column-pivoting Householder QR on a Vandermonde matrix with x scaled to [-1, 1]
/// so that loads of hundreds of newtons do not ruin the conditioning.
/// Throws std::invalid_argument when sizes differ, degree < 0, fewer than degree + 1 samples,
/// a sample is not finite, or all x are equal while degree > 0.
std::vector<double> fitPolynomial(const std::vector<double>& x, const std::vector<double>& y,
                                  int degree);

/// Throws std::invalid_argument naming `field` (e.g. "curves[1]") unless `coefficients` is a
/// non-empty list of finite numbers.
void validatePolynomial(const std::vector<double>& coefficients, std::string_view field);

}  // namespace rovercosim::controller
