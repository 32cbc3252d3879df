// Unit-quaternion arithmetic of the 3D scene (scene.cpp builds it, scene_render.cpp draws it).
#pragma once

#include <array>
#include <cmath>

namespace rovercosim::logger::detail {

using Vec = std::array<double, 3>;
/// Unit quaternion w x y z.
using Quat = std::array<double, 4>;

inline Quat multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

/// Rotation by `angle_rad` about axis 0 (x), 1 (y) or 2 (z).
inline Quat aboutAxis(int axis, double angle_rad) {
  Quat q{std::cos(0.5 * angle_rad), 0.0, 0.0, 0.0};
  q[1 + axis] = std::sin(0.5 * angle_rad);
  return q;
}

/// q v q*.
inline Vec rotate(const Quat& q, const Vec& v) {
  const Quat p = multiply(multiply(q, {0.0, v[0], v[1], v[2]}), {q[0], -q[1], -q[2], -q[3]});
  return {p[1], p[2], p[3]};
}

}  // namespace rovercosim::logger::detail
