// The head state's motion model, measurement building blocks and
// corrections (declared and documented in horopter/slam/head_model.hpp).
// Out of line on purpose: their Eigen expressions cost about 15 s of
// template instantiation in every translation unit that included them.
#include "horopter/slam/head_model.hpp"

namespace horopter::slam {

VecX head_to_params(Variant var, const HeadState& s) {
  VecX x(head_params(var));
  if (var == Variant::Motor) {
    x.head<8>() = coefficients_of(s.world_T_head);
    x.segment<3>(8) = s.v;
    x.segment<3>(11) = s.w;
  } else {
    x << cga::to_eigen(s.world_T_head.translation()), quaternion_of(s.world_T_head.rotor()), s.v, s.w;
  }
  return x;
}

HeadState params_to_head(Variant var, const VecX& x) {
  HeadState s;
  if (var == Variant::Motor) {
    s.world_T_head = motor_of(x.head<8>());
    s.v = x.segment<3>(8);
    s.w = x.segment<3>(11);
  } else {
    const Vec4 q = x.segment<4>(3);
    s.world_T_head = cga::Motord(rotor_of(q.normalized()), cga::to_vec3(x.segment<3>(0)));
    s.v = x.segment<3>(7);
    s.w = x.segment<3>(10);
  }
  return s;
}

Mat3 rotation_error_rate(const Vec4& q_next, const Vec3& w, double dt) {
  return rotation_matrix(q_next) * cga::to_eigen(cga::so3_right_jacobian(cga::to_vec3(Vec3(w * dt)))) * dt;
}

VecX head_predict(Variant var, const VecX& x, double dt, MatX* F, MatX* G) {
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

Eigen::Matrix<double, 6, 6> impulse_covariance(double dt, double sigma_accel, double sigma_alpha) {
  Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Zero();
  q.topLeftCorner<3, 3>().diagonal().setConstant(sigma_accel * sigma_accel * dt * dt);
  q.bottomRightCorner<3, 3>().diagonal().setConstant(sigma_alpha * sigma_alpha * dt * dt);
  return q;
}

void head_pose(Variant var, const VecX& x, Mat3& R, Vec3& t) {
  if (var == Variant::Motor) {
    const Vec8 m = x.head<8>();
    R = rotation_matrix(motor_rotor_quat(m));
    t = motor_translation(m);
  } else {
    R = rotation_matrix(x.segment<4>(3));
    t = x.segment<3>(0);
  }
}

void head_rotate_jacobian(Variant var, const VecX& x, const Vec3& a, Eigen::Matrix<double, 3, Eigen::Dynamic>& J) {
  J.setZero(3, head_dim(var));
  if (var == Variant::Quaternion) {
    J.block<3, 4>(0, 3) = rotation_jacobian(x.segment<4>(3), a);
  } else if (var == Variant::ErrorState) {
    const Mat3 R = rotation_matrix(x.segment<4>(3));
    J.block<3, 3>(0, 3) = -skew(R * a);  // Exp(theta) R a
  } else {
    J.block<3, 4>(0, 0) = rotation_jacobian(motor_rotor_quat(x.head<8>()), a) * detail::rotor_to_quat_matrix();
  }
}

void head_translation_jacobian(Variant var, const VecX& x, Eigen::Matrix<double, 3, Eigen::Dynamic>& J) {
  J.setZero(3, head_dim(var));
  if (var == Variant::Quaternion) {
    J.block<3, 3>(0, 0).setIdentity();
  } else if (var == Variant::ErrorState) {
    J.block<3, 3>(0, 0).setIdentity();  // Exp(theta) t + xi_t
    J.block<3, 3>(0, 3) = -skew(x.segment<3>(0));
  } else {
    Eigen::Matrix<double, 3, 8> jt;
    motor_translation(x.head<8>(), &jt);
    J.leftCols<8>() = jt;
  }
}

Vec3 head_inverse_map(Variant var, const VecX& x, const Vec3& b, double s,
                      Eigen::Matrix<double, 3, Eigen::Dynamic>* J) {
  if (var == Variant::ErrorState) {
    const Mat3 RT = rotation_matrix(x.segment<4>(3)).transpose();
    const Vec3 h = RT * (b - s * x.segment<3>(0));
    if (J) {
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
  const Vec3 a = b - s * t;
  const Mat3 RT = rotation_matrix(q).transpose();
  const Vec3 h = RT * a;
  if (J) {
    const Mat34 jq = rotation_inverse_jacobian(q, a);
    J->setZero(3, head_dim(var));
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

VecX head_correct(Variant var, const VecX& x, const VecX& dx, MatX* J_norm) {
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
    const Mat3 E = cga::to_eigen(cga::exp_rotor(cga::to_vec3(th)).matrix());
    const Mat3 Jl = cga::to_eigen(cga::so3_left_jacobian(cga::to_vec3(th)));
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

Eigen::Matrix<double, 6, Eigen::Dynamic> pose_error_jacobian(Variant var, const VecX& x) {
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

MatX head_perturbation_map(Variant var, const VecX& x) {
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
