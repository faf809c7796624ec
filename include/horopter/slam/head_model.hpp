#pragma once
/// @file
/// The head state of the stereo EKF (paper Eq. 8) in its three selectable
/// parameterisations, the constant-velocity motion model with Gaussian
/// velocity impulses (Eq. 13) and every Jacobian the filter needs.
///
/// Nominal parameters x (head_params) and covariance coordinates (head_dim):
///  - Variant::Quaternion  x = [t(3) q(4) v(3) w(3)], covariance on x (13);
///    q is renormalised after each update (MonoSLAM).
///  - Variant::ErrorState  x = [t q v w] as nominal; covariance on the
///    right-invariant error d = [xi_t(3) theta(3) xi_v(3) dw(3)] (12) of the
///    group SE_{2+K}(3) that holds the motor (R, t), v and the K Xyz features
///    (Barrau & Bonnabel's invariant EKF-SLAM): the truth is the estimate
///    perturbed through the exponential from the left,
///    R = Exp(theta) R_est, t = Exp(theta) t_est + J_l(theta) xi_t,
///    v = Exp(theta) v_est + J_l(theta) xi_v, w = w_est + dw, and every Xyz
///    feature X = Exp(theta) X_est + J_l(theta) xi_X. A global rotation or
///    translation of the world is then the constant error direction
///    (theta, 0, ...) / (xi_t = xi_X = tau), independent of the estimate,
///    which is what keeps the filter consistent under its unobservable gauge
///    (Julier & Uhlmann's counter-example breaks the other two variants).
///    The price: the angular-velocity error moves theta and so every Xyz
///    feature's error in the prediction (a rank-6 update of the feature
///    block, see StereoEkf::predict).
///  - Variant::Motor       x = [M(8) v(3) w(3)] with M in the coefficient order
///    of motor.hpp, covariance on x (14); M is orthogonalised after each update
///    (Eqs. 10-12) and P projected through the correction's Jacobian.
/// v is the linear velocity in the world frame, w the angular velocity in the
/// head frame (MonoSLAM's omega^R); t, R are world_T_head.
/// Eq. 13: t+ = t + (v + V) dt, R+ = R q((w + W) dt), v+ = v + V, w+ = w + W,
/// with impulses V = a dt, W = alpha dt, a ~ N(0, sa^2 I), alpha ~ N(0, sw^2 I).

#include "horopter/slam/motor.hpp"

#include <Eigen/Core>

#include <array>
#include <utility>

namespace horopter::slam {

enum class Variant { Quaternion, ErrorState, Motor };

/// Names of the variants in option files, on command lines and in output.
inline const std::array<std::pair<Variant, const char*>, 3>& enum_names(Variant) {
  static const std::array<std::pair<Variant, const char*>, 3> names = {
      {{Variant::ErrorState, "error_state"}, {Variant::Quaternion, "quaternion"}, {Variant::Motor, "motor"}}};
  return names;
}

inline const char* to_string(Variant v) {
  for (const auto& [e, name] : enum_names(v))
    if (e == v) return name;
  return "?";
}

using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;

/// Number of nominal head parameters.
inline int head_params(Variant v) { return v == Variant::Motor ? 14 : 13; }
/// Size of the head block of the covariance.
inline int head_dim(Variant v) {
  switch (v) {
    case Variant::Quaternion: return 13;
    case Variant::ErrorState: return 12;
    case Variant::Motor: return 14;
  }
  return 0;
}
/// Offsets of v and w inside the covariance head block.
inline int velocity_offset(Variant v) { return head_dim(v) - 6; }

/// Head state in plain form.
struct HeadState {
  Vec3 t = Vec3::Zero();
  Vec4 q = Vec4(1, 0, 0, 0);  ///< world_R_head as (w,x,y,z)
  Vec3 v = Vec3::Zero();      ///< world-frame linear velocity
  Vec3 w = Vec3::Zero();      ///< head-frame angular velocity
};

/// Nominal parameter vector of a head state.
inline VecX head_to_params(Variant var, const HeadState& s) {
  VecX x(head_params(var));
  if (var == Variant::Motor) {
    x.head<8>() = motor_from_pose(s.q, s.t);
    x.segment<3>(8) = s.v;
    x.segment<3>(11) = s.w;
  } else {
    x << s.t, s.q, s.v, s.w;
  }
  return x;
}

/// Head state from nominal parameters.
inline HeadState params_to_head(Variant var, const VecX& x) {
  HeadState s;
  if (var == Variant::Motor) {
    const Vec8 m = x.head<8>();
    s.q = motor_rotor_quat(m);
    s.t = motor_translation(m);
    s.v = x.segment<3>(8);
    s.w = x.segment<3>(11);
  } else {
    s.t = x.segment<3>(0);
    s.q = x.segment<4>(3);
    s.v = x.segment<3>(7);
    s.w = x.segment<3>(10);
  }
  return s;
}

/// Variant::ErrorState: the rotation error moves by B (dw + W) in a step,
/// B = R_est+ J_r(w dt) dt (world frame), so every Xyz feature's error moves by
/// [X]x B (dw + W).
inline Mat3 rotation_error_rate(const Vec4& q_next, const Vec3& w, double dt) {
  return rotation_matrix(q_next) * so3_right_jacobian(w * dt) * dt;
}

/// Constant-velocity prediction of the nominal head parameters (Eq. 13 with
/// zero impulses) and, optionally, the Jacobians of the covariance
/// coordinates with respect to the head covariance coordinates (F) and to the
/// impulses n = (V, W) (G, head_dim x 6).
inline VecX head_predict(Variant var, const VecX& x, double dt, MatX* F = nullptr, MatX* G = nullptr) {
  const int nd = head_dim(var);
  VecX xn = x;
  if (F) F->setIdentity(nd, nd);
  if (G) G->setZero(nd, 6);
  if (var == Variant::Quaternion) {
    const Vec3 v = x.segment<3>(7), w = x.segment<3>(10);
    const Vec4 q = x.segment<4>(3);
    Mat43 dqe;
    const Vec4 qe = qexp(w * dt, &dqe);
    xn.segment<3>(0) = x.segment<3>(0) + v * dt;
    xn.segment<4>(3) = qmul(q, qe);
    const Mat43 dq_dw = qleft(q) * dqe * dt;
    if (F) {
      F->block<3, 3>(0, 7) = dt * Mat3::Identity();
      F->block<4, 4>(3, 3) = qright(qe);
      F->block<4, 3>(3, 10) = dq_dw;
    }
    if (G) {
      G->block<3, 3>(0, 0) = dt * Mat3::Identity();
      G->block<4, 3>(3, 3) = dq_dw;
      G->block<3, 3>(7, 0).setIdentity();
      G->block<3, 3>(10, 3).setIdentity();
    }
  } else if (var == Variant::ErrorState) {
    const Vec3 v = x.segment<3>(7), w = x.segment<3>(10);
    const Vec4 q = x.segment<4>(3);
    const Vec3 phi = w * dt;
    const Vec4 qn = qmul(q, qexp(phi));
    xn.segment<3>(0) = x.segment<3>(0) + v * dt;
    xn.segment<4>(3) = qn;
    const Mat3 B = rotation_error_rate(qn, w, dt);  // theta+ = theta + B (dw + W)
    const Mat3 tB = skew(xn.segment<3>(0)) * B, vB = skew(v) * B;
    if (F) {
      F->block<3, 3>(0, 6) = dt * Mat3::Identity();
      F->block<3, 3>(0, 9) = tB;
      F->block<3, 3>(3, 9) = B;
      F->block<3, 3>(6, 9) = vB;
    }
    if (G) {
      G->block<3, 3>(0, 0) = dt * Mat3::Identity();
      G->block<3, 3>(0, 3) = tB;
      G->block<3, 3>(3, 3) = B;
      G->block<3, 3>(6, 0).setIdentity();
      G->block<3, 3>(6, 3) = vB;
      G->block<3, 3>(9, 3).setIdentity();
    }
  } else {
    const Mat4 cr = detail::rotor_to_quat_matrix(), co = detail::dual_to_quat_matrix();
    const Vec8 m = x.head<8>();
    const Vec3 v = x.segment<3>(8), w = x.segment<3>(11);
    const Vec4 r = cr * m.head<4>(), o = co * m.tail<4>();
    Mat43 dqe;
    const Vec4 qe = qexp(w * dt, &dqe);
    const Vec4 rn = qmul(r, qe);
    const Vec4 hv = qpure(0.5 * dt * v);
    // M+ = T(v dt) M R(w dt): r+ = r qe, o+ = o qe + 1/2 (v dt) r qe
    const Vec4 on = qmul(o, qe) + qmul(hv, rn);
    xn.head<8>() = motor_from_quats(rn, on);
    const Mat4 Rq = qright(qe);
    const Mat43 drn_dw = qleft(r) * dqe * dt;
    const Mat43 don_dw = qleft(o + qmul(hv, r)) * dqe * dt;
    const Mat43 don_dv = 0.5 * dt * qright(rn).rightCols<3>();
    if (F) {
      F->block<4, 4>(0, 0) = cr.transpose() * Rq * cr;
      F->block<4, 3>(0, 11) = cr.transpose() * drn_dw;
      F->block<4, 4>(4, 0) = co.transpose() * qleft(hv) * Rq * cr;
      F->block<4, 4>(4, 4) = co.transpose() * Rq * co;
      F->block<4, 3>(4, 8) = co.transpose() * don_dv;
      F->block<4, 3>(4, 11) = co.transpose() * don_dw;
    }
    if (G) {
      G->block<4, 3>(0, 3) = cr.transpose() * drn_dw;
      G->block<4, 3>(4, 0) = co.transpose() * don_dv;
      G->block<4, 3>(4, 3) = co.transpose() * don_dw;
      G->block<3, 3>(8, 0).setIdentity();
      G->block<3, 3>(11, 3).setIdentity();
    }
  }
  return xn;
}

/// Covariance of the impulses n = (V, W) for a step dt.
inline Eigen::Matrix<double, 6, 6> impulse_covariance(double dt, double sigma_accel, double sigma_alpha) {
  Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Zero();
  q.topLeftCorner<3, 3>().diagonal().setConstant(sigma_accel * sigma_accel * dt * dt);
  q.bottomRightCorner<3, 3>().diagonal().setConstant(sigma_alpha * sigma_alpha * dt * dt);
  return q;
}

/// Rotation (quadratic formula) and translation of world_T_head from the nominal parameters.
inline void head_pose(Variant var, const VecX& x, Mat3& R, Vec3& t) {
  if (var == Variant::Motor) {
    const Vec8 m = x.head<8>();
    R = rotation_matrix(motor_rotor_quat(m));
    t = motor_translation(m);
  } else {
    R = rotation_matrix(x.segment<4>(3));
    t = x.segment<3>(0);
  }
}

/// For a head-frame vector a, the Jacobians with respect to the head
/// covariance coordinates (3 x head_dim, velocity columns zero) of
///   rot = R a            (J_rot)      and
///   h   = R^T (b - s t)  (J_inv, b a world vector held fixed, s a scalar weight),
/// the two forms every measurement / initialisation Jacobian is built from.
/// For J_inv, pass h (= R^T (b - s t)), b and s.
inline void head_rotate_jacobian(Variant var, const VecX& x, const Vec3& a, Eigen::Matrix<double, 3, Eigen::Dynamic>& J) {
  J.setZero(3, head_dim(var));
  if (var == Variant::Quaternion) {
    Mat34 jq;
    rotate(x.segment<4>(3), a, &jq);
    J.block<3, 4>(0, 3) = jq;
  } else if (var == Variant::ErrorState) {
    const Mat3 R = rotation_matrix(x.segment<4>(3));
    J.block<3, 3>(0, 3) = -skew(R * a);  // Exp(theta) R a
  } else {
    Mat34 jq;
    rotate(motor_rotor_quat(x.head<8>()), a, &jq);
    J.block<3, 4>(0, 0) = jq * detail::rotor_to_quat_matrix();
  }
}

/// Jacobian of the world translation t with respect to the head covariance coordinates (3 x head_dim).
inline void head_translation_jacobian(Variant var, const VecX& x, Eigen::Matrix<double, 3, Eigen::Dynamic>& J) {
  J.setZero(3, head_dim(var));
  if (var == Variant::Quaternion) {
    J.block<3, 3>(0, 0).setIdentity();
  } else if (var == Variant::ErrorState) {
    J.block<3, 3>(0, 0).setIdentity();                // Exp(theta) t + xi_t
    J.block<3, 3>(0, 3) = -skew(x.segment<3>(0));
  } else {
    Eigen::Matrix<double, 3, 8> jt;
    motor_translation(x.head<8>(), &jt);
    J.leftCols<8>() = jt;
  }
}

/// h = R^T (b - s t) and its Jacobian with respect to the head covariance coordinates.
inline Vec3 head_inverse_map(Variant var, const VecX& x, const Vec3& b, double s,
                             Eigen::Matrix<double, 3, Eigen::Dynamic>* J = nullptr) {
  if (var == Variant::ErrorState) {
    const Vec4 q = x.segment<4>(3);
    const Vec3 h = rotate_inverse(q, b - s * x.segment<3>(0));
    if (J) {
      const Mat3 RT = rotation_matrix(q).transpose();
      J->setZero(3, 12);
      J->block<3, 3>(0, 0) = -s * RT;
      J->block<3, 3>(0, 3) = RT * skew(b);  // b held fixed (see feature_rotation_coupling)
    }
    return h;
  }
  Vec4 q;
  Vec3 t;
  Eigen::Matrix<double, 3, 8> jt;
  if (var == Variant::Quaternion) {
    q = x.segment<4>(3);
    t = x.segment<3>(0);
  } else {
    q = motor_rotor_quat(x.head<8>());
    t = motor_translation(x.head<8>(), J ? &jt : nullptr);
  }
  Mat34 jq;
  const Vec3 a = b - s * t;
  const Vec3 h = rotate_inverse(q, a, J ? &jq : nullptr);
  if (J) {
    J->setZero(3, head_dim(var));
    const Mat3 RT = rotation_matrix(q).transpose();
    if (var == Variant::Quaternion) {
      J->block<3, 3>(0, 0) = -s * RT;
      J->block<3, 4>(0, 3) = jq;
    } else {
      J->leftCols<8>() = -s * RT * jt;
      J->leftCols<4>() += jq * detail::rotor_to_quat_matrix();
    }
  }
  return h;
}

/// Applies a correction dx (head_dim) to the nominal parameters (additive,
/// or through the exponential for the error state) and then renormalises
/// (quaternion) / orthogonalises (motor). J_out_dx receives the Jacobian of
/// the whole map at dx = 0 composed with the normalisation at the corrected
/// point, i.e. the matrix P must be projected with (head_dim x head_dim;
/// identity for the error state, whose reset Jacobian is I to first order).
inline VecX head_correct(Variant var, const VecX& x, const VecX& dx, MatX* J_norm = nullptr) {
  VecX xn = x;
  const int nd = head_dim(var);
  if (J_norm) J_norm->setIdentity(nd, nd);
  if (var == Variant::Quaternion) {
    xn += dx;
    const Vec4 q = xn.segment<4>(3);
    const double n = q.norm();
    xn.segment<4>(3) = q / n;
    if (J_norm) J_norm->block<4, 4>(3, 3) = (Mat4::Identity() - q * q.transpose() / (n * n)) / n;
  } else if (var == Variant::ErrorState) {
    const Vec3 th = dx.segment<3>(3);
    const Mat3 E = so3_exp(th), Jl = so3_left_jacobian(th);
    xn.segment<3>(0) = E * x.segment<3>(0) + Jl * dx.segment<3>(0);
    const Vec4 qn = qmul(qexp(th), x.segment<4>(3));
    xn.segment<4>(3) = qn / qn.norm();
    xn.segment<3>(7) = E * x.segment<3>(7) + Jl * dx.segment<3>(6);
    xn.segment<3>(10) += dx.segment<3>(9);
  } else {
    xn += dx;
    Mat8 jo;
    xn.head<8>() = motor_orthogonalise(xn.head<8>(), J_norm ? &jo : nullptr);
    if (J_norm) J_norm->topLeftCorner<8, 8>() = jo;
  }
  return xn;
}

/// Jacobian (6 x head_dim) of the pose error e = (log(R_true^T R_est)
/// as a head-frame rotation vector, t_est - t_true) with respect to the
/// estimate's covariance coordinates, at the estimate.
inline Eigen::Matrix<double, 6, Eigen::Dynamic> pose_error_jacobian(Variant var, const VecX& x) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, head_dim(var));
  if (var == Variant::Quaternion) {
    const Vec4 q = x.segment<4>(3);
    J.block<3, 4>(0, 3) = rotation_error_jacobian(q);
    J.block<3, 3>(3, 0).setIdentity();
  } else if (var == Variant::ErrorState) {
    // true = est [+] d: e_theta = -R^T theta, e_t = [t]x theta - xi_t.
    J.block<3, 3>(0, 3) = -rotation_matrix(x.segment<4>(3)).transpose();
    J.block<3, 3>(3, 3) = skew(x.segment<3>(0));
    J.block<3, 3>(3, 0) = -Mat3::Identity();
  } else {
    const Vec8 m = x.head<8>();
    const Vec4 r = motor_rotor_quat(m);
    J.block<3, 4>(0, 0) = rotation_error_jacobian(r) * detail::rotor_to_quat_matrix();
    Eigen::Matrix<double, 3, 8> jt;
    motor_translation(m, &jt);
    J.block<3, 8>(3, 0) = jt;
  }
  return J;
}

/// Map T (head_dim x 12) from a perturbation (theta_head, dt_world, dv, dw)
/// of the head to the covariance coordinates, used to express an initial
/// covariance given in those physical coordinates.
inline MatX head_perturbation_map(Variant var, const VecX& x) {
  MatX T = MatX::Zero(head_dim(var), 12);
  Mat43 half = Mat43::Zero();
  half.bottomRows<3>() = 0.5 * Mat3::Identity();
  if (var == Variant::Quaternion) {
    T.block<4, 3>(3, 0) = qleft(x.segment<4>(3)) * half;
    T.block<3, 3>(0, 3).setIdentity();
    T.block<6, 6>(7, 6).setIdentity();
  } else if (var == Variant::ErrorState) {
    // R_est Exp(theta_h) = Exp(R theta_h) R_est; xi = d - [R theta_h]x est
    const Mat3 R = rotation_matrix(x.segment<4>(3));
    T.block<3, 3>(3, 0) = R;
    T.block<3, 3>(0, 0) = skew(x.segment<3>(0)) * R;
    T.block<3, 3>(0, 3).setIdentity();
    T.block<3, 3>(6, 0) = skew(x.segment<3>(7)) * R;
    T.block<6, 6>(6, 6).setIdentity();
  } else {
    const Vec8 m = x.head<8>();
    const Vec4 r = motor_rotor_quat(m);
    const Vec3 t = motor_translation(m);
    const Mat43 dr = qleft(r) * half;  // r = r0 q(theta)
    T.block<4, 3>(0, 0) = detail::rotor_to_quat_matrix().transpose() * dr;
    // o = 1/2 t r
    T.block<4, 3>(4, 0) = detail::dual_to_quat_matrix().transpose() * (0.5 * qleft(qpure(t)) * dr);
    T.block<4, 3>(4, 3) = detail::dual_to_quat_matrix().transpose() * (0.5 * qright(r).rightCols<3>());
    T.block<6, 6>(8, 6).setIdentity();
  }
  return T;
}

}  // namespace horopter::slam
