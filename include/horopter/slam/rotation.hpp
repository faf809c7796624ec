#pragma once
/// @file
/// The coefficient forms of rotations that the slam filter's Jacobians need
/// and the algebra core does not provide. Rotations themselves, their
/// exp/log and the SO(3) Jacobians are the core's (cga::Rotor,
/// cga::exp_rotor, cga::log, cga::so3_left_jacobian, ...; Eigen types through
/// cga/eigen.hpp); what stays here is:
///  - the Hamilton product qmul and its two linear maps qleft / qright (its
///    Jacobians with respect to either factor), qconj, qpure: the Quaternion
///    variant keeps q as four free coefficients (renormalised after each
///    update, MonoSLAM), so its prediction Jacobian is d(q (x) qe)/dq = qright(qe)
///    and d/dqe = qleft(q); the Motor variant's rotor and dual halves are
///    quaternions too (motor.hpp) and use the same maps;
///  - rotation_matrix / rotation_jacobian / rotation_inverse_jacobian: R(q) a
///    by the quadratic formula and its derivative with respect to the four
///    coefficients (the core's Jacobians are with respect to tangent
///    perturbations);
///  - qexp's coefficient Jacobian d q / d phi (its value is the core's);
///  - rotation_error_jacobian: d theta / dq of the body-frame error;
///  - skew, the cross-product matrix on Eigen types (the core's cga::hat is
///    on its own types).
///
/// Quaternions are Eigen::Vector4d in the order (w, x, y, z) so that Jacobians
/// have a fixed column order. A unit quaternion q is isomorphic to the rotor
/// R = s + b12 e12 + b13 e13 + b23 e23 of docs/conventions.md by w = s, x = -b23,
/// y = b13, z = -b12 (cga::Rotor::quaternion).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/cga/rotor.hpp"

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

/// R(q) by the quadratic formula (|q|^2 times a rotation for non-unit q):
/// the rotation of the Quaternion variant's free coefficients, consistent
/// with rotation_jacobian. (For a unit rotor the core's cga::Rotor::matrix
/// gives the same matrix.)
inline Mat3 rotation_matrix(const Vec4& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Mat3 r;
  r << w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),    //
      2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z;
  return r;
}

/// d (R(q) a) / dq (3x4) of the quadratic formula, for the Jacobians of the
/// Quaternion variant (and of the Motor variant's rotor half, whose
/// coefficients are a signed permutation of q): the derivative with respect
/// to the four coefficients, which the core's Jacobians (with respect to a
/// tangent perturbation, cga::transform) are not.
inline Mat34 rotation_jacobian(const Vec4& q, const Vec3& a) {
  const double w = q[0];
  const Vec3 v = q.tail<3>();
  Mat34 J;
  J.col(0) = 2.0 * (w * a + v.cross(a));
  J.rightCols<3>() = -2.0 * a * v.transpose() + 2.0 * v.dot(a) * Mat3::Identity() + 2.0 * v * a.transpose() -
                     2.0 * w * skew(a);
  return J;
}

/// d (R(q)^T a) / dq (3x4) (R(q)^T = R(q*)).
inline Mat34 rotation_inverse_jacobian(const Vec4& q, const Vec3& a) {
  Mat34 J = rotation_jacobian(qconj(q), a);
  J.rightCols<3>() *= -1.0;
  return J;
}

/// The (w,x,y,z) coefficients of a rotor, and the rotor of (w,x,y,z)
/// coefficients (cga::Rotor's quaternion order).
inline Vec4 quaternion_of(const cga::Rotord& r) {
  const auto q = r.quaternion();
  return {q[0], q[1], q[2], q[3]};
}
inline cga::Rotord rotor_of(const Vec4& q) { return cga::Rotord::from_quaternion(q[0], q[1], q[2], q[3]); }

/// Unit quaternion of the rotation vector phi: the core's rotor
/// cga::exp_rotor(phi) as (w,x,y,z); optionally d q / d phi (4x3), the
/// coefficient Jacobian the Quaternion and Motor variants' predictions need.
inline Vec4 qexp(const Vec3& phi, Mat43* J_out_phi = nullptr) {
  const Vec4 q = quaternion_of(cga::exp_rotor(cga::to_vec3(phi)));
  if (J_out_phi) {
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
    J_out_phi->row(0) = -0.5 * s * phi.transpose();
    J_out_phi->bottomRows<3>() = s * Mat3::Identity() + ds_over_th * phi * phi.transpose();
  }
  return q;
}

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
