// Small Featherstone-style spatial algebra (6D motion/force vectors, Plücker transforms,
// spatial inertias). Motion vectors are [angular; linear], force vectors [moment; force],
// both expressed in the coordinates of one frame. Header-only, allocation-free.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rovercosim::plant::spatial {

/// 3D vector (SI units of whatever it holds).
using Vec3 = Eigen::Vector3d;
/// 3x3 matrix (rotations: dimensionless; rotational inertia: kg m^2).
using Mat3 = Eigen::Matrix3d;
/// Spatial motion [omega rad/s; v m/s] or force [n N m; f N] vector.
using Vec6 = Eigen::Matrix<double, 6, 1>;
/// Spatial 6x6 matrix (transforms, inertias in kg, kg m, kg m^2 blocks).
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Skew-symmetric cross-product matrix: skew(a) * b == a.cross(b).
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// Rotation matrix of a rotation by angle_rad about coordinate axis `axis` (0 = x, 1 = y, 2 = z).
inline Mat3 axisRotation(int axis, double angle_rad) {
  // The elementary rotation written out (AngleAxis builds the general Rodrigues matrix).
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  Mat3 R = Mat3::Zero();
  R(axis, axis) = 1.0;
  R(a, a) = c;
  R(b, b) = c;
  R(a, b) = -s;
  R(b, a) = s;
  return R;
}

/// Plücker transform from frame A to frame B. E rotates A coordinates into B coordinates;
/// r_m is the origin of B expressed in A coordinates (metres).
struct Transform {
  Mat3 E = Mat3::Identity();  ///< rotation A -> B coordinates
  Vec3 r_m = Vec3::Zero();    ///< origin of B in A coordinates, m

  /// Motion vector in A coordinates -> B coordinates.
  [[nodiscard]] Vec6 applyMotion(const Vec6& v) const {
    Vec6 out;
    out.head<3>() = E * v.head<3>();
    out.tail<3>() = E * (v.tail<3>() - r_m.cross(v.head<3>()));
    return out;
  }
  /// Force vector in B coordinates -> A coordinates (X^T f).
  [[nodiscard]] Vec6 applyTransposeForce(const Vec6& f) const {
    Vec6 out;
    const Vec3 force_a = E.transpose() * f.tail<3>();
    out.head<3>() = E.transpose() * f.head<3>() + r_m.cross(force_a);
    out.tail<3>() = force_a;
    return out;
  }
  /// The 6x6 motion transform matrix [E 0; -E skew(r) E].
  [[nodiscard]] Mat6 matrix() const {
    Mat6 x = Mat6::Zero();
    x.topLeftCorner<3, 3>() = E;
    x.bottomRightCorner<3, 3>() = E;
    x.bottomLeftCorner<3, 3>() = -E * skew(r_m);
    return x;
  }
  /// Composition: (*this is B->C) * (other is A->B) = A->C.
  [[nodiscard]] Transform operator*(const Transform& other) const {
    return Transform{E * other.E, other.r_m + other.E.transpose() * r_m};
  }
};

/// Spatial cross product for motion vectors: v x m.
inline Vec6 crossMotion(const Vec6& v, const Vec6& m) {
  Vec6 out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

/// Spatial cross product for force vectors: v x* f.
inline Vec6 crossForce(const Vec6& v, const Vec6& f) {
  Vec6 out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

/// Spatial inertia (about the frame origin) of a rigid body of mass_kg with centre of mass
/// com_m and rotational inertia about the CoM inertia_com_kg_m2, all in the body frame.
inline Mat6 spatialInertia(double mass_kg, const Vec3& com_m, const Mat3& inertia_com_kg_m2) {
  const Mat3 c = skew(com_m);
  Mat6 out;
  out.topLeftCorner<3, 3>() = inertia_com_kg_m2 + mass_kg * c * c.transpose();
  out.topRightCorner<3, 3>() = mass_kg * c;
  out.bottomLeftCorner<3, 3>() = mass_kg * c.transpose();
  out.bottomRightCorner<3, 3>() = mass_kg * Mat3::Identity();
  return out;
}

/// Spatial inertia stored by parameters: mass, first moment h = m c (kg m) and rotational
/// inertia about the frame origin (kg m^2). Cheaper to transform than the 6x6 form.
struct RigidInertia {
  double mass_kg = 0.0;                          ///< mass
  Vec3 h_kg_m = Vec3::Zero();                    ///< first moment of mass about the origin
  Mat3 inertia_origin_kg_m2 = Mat3::Zero();      ///< rotational inertia about the origin

  /// From mass, CoM and rotational inertia about the CoM (body frame).
  static RigidInertia fromCom(double mass_kg, const Vec3& com_m, const Mat3& inertia_com_kg_m2) {
    const Mat3 c = skew(com_m);
    return RigidInertia{mass_kg, mass_kg * com_m, inertia_com_kg_m2 + mass_kg * c * c.transpose()};
  }
  /// The same inertia expressed in frame A, given X (A -> this frame): X^T I X.
  [[nodiscard]] RigidInertia toParent(const Transform& X) const {
    const Vec3 h_rot = X.E.transpose() * h_kg_m;
    const Mat3 I_rot = X.E.transpose() * inertia_origin_kg_m2 * X.E;
    const Mat3 rx = skew(X.r_m);
    const Mat3 hx = skew(h_rot);
    return RigidInertia{mass_kg, h_rot + mass_kg * X.r_m, I_rot - hx * rx - rx * hx - mass_kg * rx * rx};
  }
  /// Accumulates another inertia expressed in the same frame.
  RigidInertia& operator+=(const RigidInertia& o) {
    mass_kg += o.mass_kg;
    h_kg_m += o.h_kg_m;
    inertia_origin_kg_m2 += o.inertia_origin_kg_m2;
    return *this;
  }
  /// The 6x6 spatial inertia [I_O, skew(h); skew(h)^T, m 1].
  [[nodiscard]] Mat6 matrix() const {
    Mat6 out;
    const Mat3 hx = skew(h_kg_m);
    out.topLeftCorner<3, 3>() = inertia_origin_kg_m2;
    out.topRightCorner<3, 3>() = hx;
    out.bottomLeftCorner<3, 3>() = hx.transpose();
    out.bottomRightCorner<3, 3>() = mass_kg * Mat3::Identity();
    return out;
  }
};

/// Rotational inertia about the CoM of a solid box (kg m^2) with edge lengths along x, y, z.
inline Mat3 boxInertia(double mass_kg, double lx_m, double ly_m, double lz_m) {
  return Eigen::Vector3d(mass_kg * (ly_m * ly_m + lz_m * lz_m) / 12.0,
                         mass_kg * (lx_m * lx_m + lz_m * lz_m) / 12.0,
                         mass_kg * (lx_m * lx_m + ly_m * ly_m) / 12.0)
      .asDiagonal();
}

/// Rotational inertia about the CoM of a solid cylinder (kg m^2) whose axis is y.
inline Mat3 cylinderInertiaY(double mass_kg, double radius_m, double width_m) {
  const double axial = 0.5 * mass_kg * radius_m * radius_m;
  const double radial = mass_kg * (3.0 * radius_m * radius_m + width_m * width_m) / 12.0;
  return Eigen::Vector3d(radial, axial, radial).asDiagonal();
}

}  // namespace rovercosim::plant::spatial
