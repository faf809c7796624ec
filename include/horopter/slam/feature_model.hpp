#pragma once
/// @file
/// Map features and the stereo measurement model (Sec. 4.1, 4.4).
///
/// Both feature kinds are written as a world vector b and a weight s such that
/// the head-frame point is a positive multiple of h = R^T (b - s t):
///  - FeatureType::Xyz:          y = X (3);            b = X, s = 1.
///  - FeatureType::InverseDepth: y = (x0, theta, phi, rho) (6), Civera et al.:
///    X = x0 + m(theta, phi) / rho, m = (cos phi sin theta, -sin phi, cos phi cos theta);
///    b = rho x0 + m, s = rho (homogeneous: valid for points at infinity, rho -> 0).
/// A camera c with head_T_c = (Rc, tc) sees p_c = Rc^T (h - s tc), projected
/// by the camera module's model (camera::PinholeCamerad::project).

#include "horopter/slam/camera.hpp"
#include "horopter/slam/head_model.hpp"

namespace horopter::slam {

enum class FeatureType { Xyz, InverseDepth };

inline int feature_dim(FeatureType t) { return t == FeatureType::Xyz ? 3 : 6; }

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// b, s of a feature and their Jacobians with respect to y.
inline void feature_homogeneous(FeatureType type, const Vec6& y, Vec3& b, double& s, Mat3X* J_b_y = nullptr,
                                Eigen::RowVectorXd* J_s_y = nullptr) {
  if (type == FeatureType::Xyz) {
    b = y.head<3>();
    s = 1.0;
    if (J_b_y) *J_b_y = Mat3::Identity();
    if (J_s_y) J_s_y->setZero(3);
    return;
  }
  const double th = y[3], ph = y[4], rho = y[5];
  const double ct = std::cos(th), st = std::sin(th), cp = std::cos(ph), sp = std::sin(ph);
  const Vec3 m(cp * st, -sp, cp * ct);
  b = rho * y.head<3>() + m;
  s = rho;
  if (J_b_y) {
    J_b_y->setZero(3, 6);
    J_b_y->leftCols<3>() = rho * Mat3::Identity();
    J_b_y->col(3) = Vec3(cp * ct, 0, -cp * st);
    J_b_y->col(4) = Vec3(-sp * st, -cp, -sp * ct);
    J_b_y->col(5) = y.head<3>();
  }
  if (J_s_y) {
    J_s_y->setZero(6);
    (*J_s_y)[5] = 1.0;
  }
}

/// Euclidean world position of a feature (inverse depth: x0 + m / rho).
inline Vec3 feature_position(FeatureType type, const Vec6& y, Mat3X* J_X_y = nullptr) {
  if (type == FeatureType::Xyz) {
    if (J_X_y) *J_X_y = Mat3::Identity();
    return y.head<3>();
  }
  const double th = y[3], ph = y[4], rho = y[5];
  const double ct = std::cos(th), st = std::sin(th), cp = std::cos(ph), sp = std::sin(ph);
  const Vec3 m(cp * st, -sp, cp * ct);
  if (J_X_y) {
    J_X_y->setZero(3, 6);
    J_X_y->leftCols<3>().setIdentity();
    J_X_y->col(3) = Vec3(cp * ct, 0, -cp * st) / rho;
    J_X_y->col(4) = Vec3(-sp * st, -cp, -sp * ct) / rho;
    J_X_y->col(5) = -m / (rho * rho);
  }
  return y.head<3>() + m / rho;
}

/// True when the feature's error is carried by the head's rotation error
/// (Variant::ErrorState with an Xyz feature: X = Exp(theta) X_est + xi_X).
inline bool feature_is_invariant(Variant var, FeatureType type) {
  return var == Variant::ErrorState && type == FeatureType::Xyz;
}
/// d y / d theta at fixed feature error, -[X]x for invariant features (else 0).
inline Mat3 feature_rotation_coupling(const Vec6& y) { return -skew(y.head<3>()); }

/// Predicted stereo measurement of one feature: z = (u_l, v_l, u_r, v_r).
struct StereoPrediction {
  Eigen::Vector4d z = Eigen::Vector4d::Zero();
  bool front[2] = {false, false};    ///< point in front of camera (left, right)
  bool in_image[2] = {false, false};  ///< projection inside the image
  Eigen::Matrix<double, 4, Eigen::Dynamic> H_head;  ///< 4 x head_dim
  Eigen::Matrix<double, 4, Eigen::Dynamic> H_feat;  ///< 4 x feature_dim
};

/// Measurement model of both cameras with analytic Jacobians.
/// Rows of a camera whose point is behind it (z <= min_depth) are zero.
inline StereoPrediction predict_stereo(Variant var, const VecX& head_x, const StereoView& rig, FeatureType type,
                                       const Vec6& y, bool jacobians = true, double min_depth = 1e-6) {
  StereoPrediction p;
  Vec3 b;
  double s;
  Mat3X Jb;
  Eigen::RowVectorXd Js;
  feature_homogeneous(type, y, b, s, jacobians ? &Jb : nullptr, jacobians ? &Js : nullptr);
  Mat3X Jh_head;
  const Vec3 h = head_inverse_map(var, head_x, b, s, jacobians ? &Jh_head : nullptr);
  Mat3 R;
  Vec3 t;
  Mat3X Jh_y;
  if (jacobians) {
    head_pose(var, head_x, R, t);
    Jh_y = R.transpose() * (Jb - t * Js);
    if (feature_is_invariant(var, type)) Jh_head.middleCols<3>(3) += Jh_y * feature_rotation_coupling(y);
    p.H_head.setZero(4, head_dim(var));
    p.H_feat.setZero(4, feature_dim(type));
  }
  for (int c = 0; c < 2; ++c) {
    const Mat3& Rc = rig.R[c];
    const Vec3& tc = rig.t[c];
    const camera::PinholeCamerad& cam = rig.camera[c];
    const Vec3 pc = Rc.transpose() * (h - s * tc);
    // scale-invariant depth test: s > 0 for a point in front (inverse depth rho > 0)
    if (!(s > 0) || pc.z() <= min_depth * s) continue;
    p.front[c] = true;
    Mat23 Jp;
    p.z.segment<2>(2 * c) = cam.project(pc, jacobians ? &Jp : nullptr);
    p.in_image[c] = cam.in_image(p.z.segment<2>(2 * c));
    if (jacobians) {
      const Mat23 JpR = Jp * Rc.transpose();
      p.H_head.middleRows<2>(2 * c) = JpR * Jh_head;
      p.H_feat.middleRows<2>(2 * c) = JpR * Jh_y - (JpR * tc) * Js;
    }
  }
  return p;
}

/// New feature parameters from a head-frame point p (e.g. triangulated) and
/// the Jacobians with respect to the head covariance coordinates and to p,
/// so that P_yy = Jh P_hh Jh^T + Jp Sigma_p Jp^T and P_y* = Jh P_h*.
/// For inverse depth the anchor x0 is the left optical centre (head_T_left.t).
inline Vec6 feature_from_head_point(Variant var, const VecX& head_x, const Vec3& p, FeatureType type,
                                    const Vec3& anchor_head, Eigen::Matrix<double, 6, Eigen::Dynamic>* J_y_head = nullptr,
                                    Eigen::Matrix<double, 6, 3>* J_y_p = nullptr) {
  Mat3 R;
  Vec3 t;
  head_pose(var, head_x, R, t);
  Vec6 y = Vec6::Zero();
  const int nd = head_dim(var);
  Mat3X Jt, Jr;
  if (J_y_head) head_translation_jacobian(var, head_x, Jt);
  if (type == FeatureType::Xyz) {
    y.head<3>() = R * p + t;
    if (J_y_head) {
      head_rotate_jacobian(var, head_x, p, Jr);
      J_y_head->setZero(6, nd);
      J_y_head->topRows<3>() = Jr + Jt;
      if (feature_is_invariant(var, type)) J_y_head->block<3, 3>(0, 3) -= feature_rotation_coupling(y);
    }
    if (J_y_p) {
      J_y_p->setZero();
      J_y_p->topRows<3>() = R;
    }
    return y;
  }
  const Vec3 x0 = R * anchor_head + t;
  const Vec3 d = R * (p - anchor_head);
  const double rxz2 = d.x() * d.x() + d.z() * d.z();
  const double rxz = std::sqrt(rxz2);
  const double n2 = d.squaredNorm();
  const double n = std::sqrt(n2);
  y.head<3>() = x0;
  y[3] = std::atan2(d.x(), d.z());
  y[4] = std::atan2(-d.y(), rxz);
  y[5] = 1.0 / n;
  Eigen::Matrix3d Jd;  // d(theta, phi, rho)/dd
  Jd.row(0) << d.z() / rxz2, 0, -d.x() / rxz2;
  Jd.row(1) << d.x() * d.y() / (n2 * rxz), -rxz / n2, d.z() * d.y() / (n2 * rxz);
  Jd.row(2) = -d.transpose() / (n2 * n);
  if (J_y_head) {
    Mat3X Ja;
    head_rotate_jacobian(var, head_x, anchor_head, Ja);
    head_rotate_jacobian(var, head_x, p - anchor_head, Jr);
    J_y_head->setZero(6, nd);
    J_y_head->topRows<3>() = Ja + Jt;
    J_y_head->bottomRows<3>() = Jd * Jr;
  }
  if (J_y_p) {
    J_y_p->topRows<3>().setZero();
    J_y_p->bottomRows<3>() = Jd * R;
  }
  return y;
}

}  // namespace horopter::slam
