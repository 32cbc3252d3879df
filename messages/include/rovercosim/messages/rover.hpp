// The rover's layout as every component and every file format sees it: how many wheels and
// bogies, in which order, under which names. The one place these are written down; the numerical
// cores (plant/, terrain/, controller/) include this header and wheel.hpp, nothing else of messages/.
#pragma once

#include <array>
#include <cmath>
#include <span>
#include <string_view>

namespace rovercosim {

/// Number of wheels. Order everywhere: FL FR ML MR RL RR (front-left = port front,
/// front-right = starboard front, middle left/right, rear left/right).
inline constexpr int kWheelCount = 6;
/// Number of bogies. Order everywhere: starboard (right), port (left), rear.
inline constexpr int kBogieCount = 3;
/// Short names of the wheels, in wheel order (CSV columns, summary.json "wheel_order", plots).
inline constexpr std::array<std::string_view, kWheelCount> kWheelNames = {"FL", "FR", "ML", "MR", "RL", "RR"};
/// Names of the bogies, in bogie order.
inline constexpr std::array<std::string_view, kBogieCount> kBogieNames = {"starboard", "port", "rear"};

/// Entries of one wheel's interface Jacobian: 4 outputs x 4 inputs, row-major.
/// Rows: force_lon_N, force_lat_N, force_normal_N, resisting_torque_Nm.
/// Columns: v_lon_m_s, v_lat_m_s, omega_rad_s, sinkage_rate_m_s.
inline constexpr int kInterfaceJacobianSize = 16;

/// One value per wheel, in wheel order.
template <class T> using PerWheel = std::array<T, kWheelCount>;
/// One value per bogie, in bogie order.
template <class T> using PerBogie = std::array<T, kBogieCount>;

/// Normal Force Dispersion eta of wheel normal forces [N]: their standard deviation, population
/// form (divide by p, the study's eq. 5) or sample form (divide by p - 1, what the study's
/// Tables 9-10 print). Fewer than two forces: 0.
inline double normalForceDispersion(std::span<const double> forces_N, bool sample) {
  const std::size_t p = forces_N.size();
  if (p < 2) return 0.0;
  double mean = 0.0;
  for (double f : forces_N) mean += f;
  mean /= static_cast<double>(p);
  double ss = 0.0;
  for (double f : forces_N) ss += (f - mean) * (f - mean);
  return std::sqrt(ss / static_cast<double>(sample ? p - 1 : p));
}

}  // namespace rovercosim
