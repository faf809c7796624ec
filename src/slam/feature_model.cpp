// The feature models and the stereo measurement model (declared and
// documented in horopter/slam/feature_model.hpp). Out of line on purpose: their
// Eigen expressions cost seconds of template instantiation in every
// translation unit that included them.
#include "horopter/slam/feature_model.hpp"

namespace horopter::slam {

void feature_homogeneous(FeatureType type, const Vec6& y, Vec3& b, double& s, Mat3X* J_b_y, Eigen::RowVectorXd* J_s_y) {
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

Vec3 feature_position(FeatureType type, const Vec6& y, Mat3X* J_X_y) {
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

StereoPrediction predict_stereo(Variant var, const VecX& head_x, const StereoView& rig, FeatureType type, const Vec6& y,
                                bool jacobians, double min_depth) {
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

Vec6 feature_from_head_point(Variant var, const VecX& head_x, const Vec3& p, FeatureType type, const Vec3& anchor_head,
                             Eigen::Matrix<double, 6, Eigen::Dynamic>* J_y_head, Eigen::Matrix<double, 6, 3>* J_y_p) {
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
