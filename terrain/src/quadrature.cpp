#include "rovercosim/terrain/quadrature.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rovercosim::terrain {

GaussLegendreRule GaussLegendreRule::make(int n) {
  if (n < 1 || n > kMaxQuadraturePoints) {
    throw std::invalid_argument("quadrature_points = " + std::to_string(n) +
                                " is outside the allowed range [1, 256]");
  }
  // Golub–Welsch: nodes are the eigenvalues of the symmetric Jacobi matrix of the Legendre
  // recurrence, weights 2 * (first component of the eigenvector)^2.
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) {
    const double beta = k / std::sqrt(4.0 * k * k - 1.0);
    jacobi(k, k - 1) = beta;
    jacobi(k - 1, k) = beta;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jacobi);
  GaussLegendreRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    rule.nodes[i] = eig.eigenvalues()(i);
    const double v0 = eig.eigenvectors()(0, i);
    rule.weights[i] = 2.0 * v0 * v0;
  }
  return rule;
}

}  // namespace rovercosim::terrain
