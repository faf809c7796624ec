#pragma once
/// @file
/// The head pose as a motor M = R + e_inf R' (paper Eqs. 9-12, signs of
/// DESIGN.md "Motor split": R' = 1/2 t R, t = 2 <R' R~>_1).
///
/// Coefficient order of the 8-vector (the motor EKF's pose block):
///   [ R: scalar, e12, e13, e23 | R': e1, e2, e3, e123 ].
/// Internally both halves map to (w,x,y,z) quaternions: the even part R to
/// r = (s, -b23, b13, -b12) (an algebra isomorphism, reverse = conjugate);
/// the odd part R' = I3 E with E even to o = (p, a1, a2, a3), because in G(3)
/// the pseudoscalar I3 = e123 is central with I3^2 = -1, so that
/// R' = 1/2 t R  <=>  o = 1/2 t (x) r,  t = 2 vec(o (x) r*),
/// <R' R~>_3 = (o . r) e123, and
/// M M~ = R R~ + e_inf (R' R~ - R R~') = |r|^2 + 2 (o . r) e_inf I3.
///
/// LOCAL IMPLEMENTATION: the lead's core horopter::cga was not available
/// when this was written (include/horopter/cga/READY absent); the functions
/// below implement exactly the orthogonalisation rule of DESIGN.md
/// (R <- R/|R|, R' <- R'/|R|, R' <- R' - <R' R~>_3 R) and its analytic
/// Jacobian. tests/slam checks them against a dense G(4,1)-free numerical
/// reference (finite differences and the constraint identities).

#include <horopter/slam/rotation.hpp>

namespace horopter::slam {

using Vec8 = Eigen::Matrix<double, 8, 1>;
using Mat8 = Eigen::Matrix<double, 8, 8>;

namespace detail {
/// Signed permutation from rotor coefficients (s, e12, e13, e23) to (w,x,y,z); its own inverse up to transpose.
inline Mat4 rotor_to_quat_matrix() {
  Mat4 c = Mat4::Zero();
  c(0, 0) = 1;   // w = s
  c(1, 3) = -1;  // x = -b23
  c(2, 2) = 1;   // y = b13
  c(3, 1) = -1;  // z = -b12
  return c;
}
/// From dual-rotor coefficients (e1, e2, e3, e123) to o = (p, a1, a2, a3).
inline Mat4 dual_to_quat_matrix() {
  Mat4 c = Mat4::Zero();
  c(0, 3) = 1;
  c(1, 0) = 1;
  c(2, 1) = 1;
  c(3, 2) = 1;
  return c;
}
}  // namespace detail

/// Quaternion r of the rotor part of M.
inline Vec4 motor_rotor_quat(const Vec8& m) { return detail::rotor_to_quat_matrix() * m.head<4>(); }
/// Quaternion o of the dual part R' of M.
inline Vec4 motor_dual_quat(const Vec8& m) { return detail::dual_to_quat_matrix() * m.tail<4>(); }

/// Motor coefficients from the rotor quaternion r and dual quaternion o.
inline Vec8 motor_from_quats(const Vec4& r, const Vec4& o) {
  Vec8 m;
  m.head<4>() = detail::rotor_to_quat_matrix().transpose() * r;
  m.tail<4>() = detail::dual_to_quat_matrix().transpose() * o;
  return m;
}

/// M = T R for the pose (rotation q as (w,x,y,z), translation t): R' = 1/2 t R.
inline Vec8 motor_from_pose(const Vec4& q, const Vec3& t) { return motor_from_quats(q, 0.5 * qmul(qpure(t), q)); }

/// t = 2 <R' R~>_1 and, optionally, its Jacobian with respect to the 8 coefficients (3x8).
inline Vec3 motor_translation(const Vec8& m, Eigen::Matrix<double, 3, 8>* J_out_m = nullptr) {
  const Vec4 r = motor_rotor_quat(m), o = motor_dual_quat(m);
  const Vec4 p = qmul(o, qconj(r));
  if (J_out_m) {
    Mat4 dr = qleft(o);
    dr.rightCols<3>() *= -1.0;  // d/dr of o (x) r*
    const Mat4 dq = qright(qconj(r));
    J_out_m->leftCols<4>() = 2.0 * dr.bottomRows<3>() * detail::rotor_to_quat_matrix();
    J_out_m->rightCols<4>() = 2.0 * dq.bottomRows<3>() * detail::dual_to_quat_matrix();
  }
  return 2.0 * p.tail<3>();
}

/// |M M~ - 1| as the largest absolute coefficient of M M~ - 1 (scalar |r|^2 - 1 and e_inf e123 part 2 o.r;
/// all other coefficients of M M~ vanish identically for this parameterisation).
inline double motor_constraint_error(const Vec8& m) {
  const Vec4 r = motor_rotor_quat(m), o = motor_dual_quat(m);
  return std::max(std::abs(r.squaredNorm() - 1.0), std::abs(2.0 * o.dot(r)));
}

/// DESIGN.md orthogonalisation: R <- R/|R|, R' <- R'/|R|, R' <- R' - <R'R~>_3 R.
/// Optionally returns the 8x8 Jacobian of the correction (used to project P).
inline Vec8 motor_orthogonalise(const Vec8& m, Mat8* J_out_m = nullptr) {
  const Mat4 cr = detail::rotor_to_quat_matrix(), co = detail::dual_to_quat_matrix();
  const Vec4 r = cr * m.head<4>(), o = co * m.tail<4>();
  const double n = r.norm();
  const Vec4 rh = r / n, oh = o / n;
  const double c = oh.dot(rh);
  const Vec4 o2 = oh - c * rh;
  if (J_out_m) {
    const Mat4 I = Mat4::Identity();
    const Mat4 drh_dr = (I - rh * rh.transpose()) / n;
    const Mat4 doh_dr = -o * rh.transpose() / (n * n);
    const Mat4 doh_do = I / n;
    // c = oh . rh
    const Eigen::RowVector4d dc_dr = rh.transpose() * doh_dr + oh.transpose() * drh_dr;
    const Eigen::RowVector4d dc_do = rh.transpose() * doh_do;
    const Mat4 do2_dr = doh_dr - rh * dc_dr - c * drh_dr;
    const Mat4 do2_do = doh_do - rh * dc_do;
    J_out_m->topLeftCorner<4, 4>() = cr.transpose() * drh_dr * cr;
    J_out_m->topRightCorner<4, 4>().setZero();
    J_out_m->bottomLeftCorner<4, 4>() = co.transpose() * do2_dr * cr;
    J_out_m->bottomRightCorner<4, 4>() = co.transpose() * do2_do * co;
  }
  Vec8 out;
  out.head<4>() = cr.transpose() * rh;
  out.tail<4>() = co.transpose() * o2;
  return out;
}

}  // namespace horopter::slam
