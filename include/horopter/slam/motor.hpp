#pragma once
/// @file
/// The head pose as a motor M = R + e_inf R' (paper Eqs. 9-12, signs of
/// docs/conventions.md "Motor split": R' = 1/2 t R, t = 2 <R' R~>_1).
///
/// The motor EKF's pose block is the algebra core's cga::Motor coefficient
/// vector, [1, e12, e13, e23, e1inf, e2inf, e3inf, e123inf], whose e_inf
/// slots hold -R' (cga/motor.hpp). Internally both halves map to (w,x,y,z)
/// quaternions: the even part R to r = (s, -b23, b13, -b12) (an algebra
/// isomorphism, reverse = conjugate); the odd part R' = I3 E with E even to
/// o = (p, a1, a2, a3), because in G(3) the pseudoscalar I3 = e123 is central
/// with I3^2 = -1, so that
/// R' = 1/2 t R  <=>  o = 1/2 t (x) r,  t = 2 vec(o (x) r*),
/// <R' R~>_3 = (o . r) e123, and
/// M M~ = R R~ + e_inf (R' R~ - R R~') = |r|^2 + 2 (o . r) e_inf I3.
///
/// The orthogonalisation, its Jacobian and |M M~ - 1| are the core's
/// (cga::orthogonalize, cga::Motor::unit_error), on the same coefficients.

#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/slam/rotation.hpp"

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
/// From the core's e_inf coefficients (e1inf, e2inf, e3inf, e123inf) = -R' to o = (p, a1, a2, a3).
inline Mat4 dual_to_quat_matrix() {
  Mat4 c = Mat4::Zero();
  c(0, 3) = -1;
  c(1, 0) = -1;
  c(2, 1) = -1;
  c(3, 2) = -1;
  return c;
}
}  // namespace detail

/// The motor of a coefficient vector (the same coefficients).
inline cga::Motord motor_of(const Vec8& m) {
  return cga::Motord(cga::Motord::Base({m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7]}));
}
/// The coefficient vector of a motor.
inline Vec8 coefficients_of(const cga::Motord& m) {
  Vec8 v;
  for (int i = 0; i < 8; ++i) v[i] = m[i];
  return v;
}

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

/// |M M~ - 1| (largest absolute coefficient), computed by the core's G(4,1) product.
inline double motor_constraint_error(const Vec8& m) { return motor_of(m).unit_error(); }

/// The orthogonalisation of docs/conventions.md (R <- R/|R|, R' <- R'/|R|, R' <- R' - <R'R~>_3 R)
/// by the core's cga::orthogonalize; optionally its 8x8 Jacobian (used to project P).
inline Vec8 motor_orthogonalise(const Vec8& m, Mat8* J_out_m = nullptr) {
  cga::Mat<double, 8, 8> Jc;
  const cga::Motord out = cga::orthogonalize(motor_of(m), J_out_m ? &Jc : nullptr);
  if (J_out_m) *J_out_m = cga::to_eigen(Jc);
  return coefficients_of(out);
}

}  // namespace horopter::slam
