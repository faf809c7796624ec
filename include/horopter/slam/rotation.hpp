#pragma once
/// @file
/// Quaternion and SO(3) helpers of the slam module, with analytic Jacobians.
///
/// Quaternions are Eigen::Vector4d in the order (w, x, y, z) so that Jacobians
/// have a fixed column order. A unit quaternion q is isomorphic to the rotor
/// R = s + b12 e12 + b13 e13 + b23 e23 of docs/conventions.md by w = s, x = -b23,
/// y = b13, z = -b12 (see motor.hpp). rotate(q, a) = R(q) a uses the
/// quadratic formula, which for a non-unit q equals |q|^2 times a rotation
/// (MonoSLAM's convention; the filter renormalises after each update).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"

namespace horopter::slam {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Mat34 = Eigen::Matrix<double, 3, 4>;
using Mat43 = Eigen::Matrix<double, 4, 3>;

/// [a]x, the cross-product matrix: skew(a) b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

/// Hamilton product a (x) b of (w,x,y,z) quaternions.
inline Vec4 qmul(const Vec4& a, const Vec4& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
/// Left-multiplication matrix: a (x) b = qleft(a) b.
inline Mat4 qleft(const Vec4& a) {
  Mat4 m;
  m << a[0], -a[1], -a[2], -a[3],  //
      a[1], a[0], -a[3], a[2],     //
      a[2], a[3], a[0], -a[1],     //
      a[3], -a[2], a[1], a[0];
  return m;
}
/// Right-multiplication matrix: a (x) b = qright(b) a.
inline Mat4 qright(const Vec4& b) {
  Mat4 m;
  m << b[0], -b[1], -b[2], -b[3],  //
      b[1], b[0], b[3], -b[2],     //
      b[2], -b[3], b[0], b[1],     //
      b[3], b[2], -b[1], b[0];
  return m;
}
/// Conjugate (the rotor's reverse).
inline Vec4 qconj(const Vec4& q) { return {q[0], -q[1], -q[2], -q[3]}; }
/// Pure quaternion (0, a).
inline Vec4 qpure(const Vec3& a) { return {0.0, a.x(), a.y(), a.z()}; }

inline Vec4 to_wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline Eigen::Quaterniond from_wxyz(const Vec4& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

/// R(q) by the quadratic formula (|q|^2 times a rotation for non-unit q).
inline Mat3 rotation_matrix(const Vec4& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Mat3 r;
  r << w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),    //
      2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z;
  return r;
}

/// R(q) a and, optionally, its Jacobian with respect to q (3x4).
inline Vec3 rotate(const Vec4& q, const Vec3& a, Mat34* J_out_q = nullptr) {
  const double w = q[0];
  const Vec3 v = q.tail<3>();
  if (J_out_q) {
    J_out_q->col(0) = 2.0 * (w * a + v.cross(a));
    J_out_q->rightCols<3>() = -2.0 * a * v.transpose() + 2.0 * v.dot(a) * Mat3::Identity() +
                              2.0 * v * a.transpose() - 2.0 * w * skew(a);
  }
  return (w * w - v.dot(v)) * a + 2.0 * v.dot(a) * v + 2.0 * w * v.cross(a);
}

/// R(q)^T a (= R(q*) a) and, optionally, its Jacobian with respect to q.
inline Vec3 rotate_inverse(const Vec4& q, const Vec3& a, Mat34* J_out_q = nullptr) {
  const Vec3 r = rotate(qconj(q), a, J_out_q);
  if (J_out_q) J_out_q->rightCols<3>() *= -1.0;
  return r;
}

/// Unit quaternion of the rotation vector phi (angle |phi| about phi/|phi|),
/// optionally with its Jacobian (4x3).
inline Vec4 qexp(const Vec3& phi, Mat43* J_out_phi = nullptr) {
  const double th2 = phi.squaredNorm();
  const double th = std::sqrt(th2);
  double s, ds_over_th;  // s = sin(th/2)/th, (ds/dth)/th
  if (th < 1e-3) {
    s = 0.5 - th2 / 48.0;
    ds_over_th = -1.0 / 24.0 + th2 / 960.0;
  } else {
    s = std::sin(0.5 * th) / th;
    ds_over_th = (0.5 * std::cos(0.5 * th) * th - std::sin(0.5 * th)) / (th2 * th);
  }
  const double c = std::cos(0.5 * th);
  if (J_out_phi) {
    J_out_phi->row(0) = -0.5 * s * phi.transpose();
    J_out_phi->bottomRows<3>() = s * Mat3::Identity() + ds_over_th * phi * phi.transpose();
  }
  return {c, s * phi.x(), s * phi.y(), s * phi.z()};
}

/// SO(3) exponential: the algebra core's rotor of the rotation vector
/// (cga::exp_rotor) as a matrix.
inline Mat3 so3_exp(const Vec3& phi) { return cga::to_eigen(cga::exp_rotor(cga::to_vec3(phi)).matrix()); }

/// SO(3) logarithm as a rotation vector (|phi| in [0, pi]): the core's log of
/// the rotor of r.
inline Vec3 so3_log(const Mat3& r) {
  return cga::to_eigen(cga::log(cga::Motord::from_matrix(cga::from_eigen(r), {}).rotor()));
}

/// Left Jacobian of SO(3) (the V matrix of the SE(3) exponential): the core's
/// cga::so3_left_jacobian on Eigen types.
inline Mat3 so3_left_jacobian(const Vec3& phi) { return cga::to_eigen(cga::so3_left_jacobian(cga::to_vec3(phi))); }

/// Right Jacobian of SO(3): Exp(phi + d) ~ Exp(phi) Exp(J_r(phi) d); the
/// core's cga::so3_right_jacobian (J_r(phi) = J_l(-phi)).
inline Mat3 so3_right_jacobian(const Vec3& phi) { return cga::to_eigen(cga::so3_right_jacobian(cga::to_vec3(phi))); }

/// Derivative of the body-frame rotation error theta = 2 vec(q0* (x) q) with
/// respect to q at q = q0 (3x4): the map from a quaternion perturbation to the
/// rotation vector of R(q0)^T R(q).
inline Mat34 rotation_error_jacobian(const Vec4& q0) {
  Mat34 j;
  const Vec3 v = q0.tail<3>();
  j.col(0) = -v;
  j.rightCols<3>() = q0[0] * Mat3::Identity() - skew(v);
  return 2.0 * j;
}

}  // namespace horopter::slam
