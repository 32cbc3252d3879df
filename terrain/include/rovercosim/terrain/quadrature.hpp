// Gauss–Legendre quadrature rules.
#pragma once

#include <vector>

namespace rovercosim::terrain {

/// The most points a rule may have.
inline constexpr int kMaxQuadraturePoints = 256;

/// Nodes and weights of an n-point Gauss–Legendre rule on [-1, 1] (Golub–Welsch, Eigen).
struct GaussLegendreRule {
  std::vector<double> nodes;
  std::vector<double> weights;

  /// Builds the n-point rule; n in [1, kMaxQuadraturePoints].
  static GaussLegendreRule make(int n);
  int size() const { return static_cast<int>(nodes.size()); }
};

}  // namespace rovercosim::terrain
