// Every analytic Jacobian of the slam module against central numerical differences
// (max-abs difference <= 1e-6 * max(1, max-abs entry)).
#include "horopter/slam.hpp"

#include <gtest/gtest.h>

#include <random>

#include "numdiff.hpp"
#include "so3.hpp"

using namespace horopter::slam;
using slamtest::jacobian_matches;
using slamtest::numdiff;
using slamtest::so3_exp;
using slamtest::so3_left_jacobian;
using slamtest::so3_log;
using slamtest::so3_right_jacobian;
namespace cga = horopter::cga;

namespace {

const Variant kVariants[] = {Variant::Quaternion, Variant::ErrorState, Variant::Motor};

HeadState sample_head(std::mt19937& g) {
  std::normal_distribution<double> n(0, 1);
  HeadState h;
  const Vec3 t = Vec3(n(g), n(g), n(g)) * 0.5;
  const Vec4 q = Vec4(n(g), n(g), n(g), n(g)).normalized();
  h.world_T_head = cga::Motord(rotor_of(q), cga::to_vec3(t));
  h.v = Vec3(n(g), n(g), n(g)) * 0.3;
  h.w = Vec3(n(g), n(g), n(g)) * 0.4;
  return h;
}

// The rotation (w,x,y,z, not normalised) and translation that the nominal
// parameters hold: the ones pose_error_jacobian and the Jacobians differentiate
// (the Motor variant's t = 2 <R' R~>_1 without dividing by R R~).
struct ParamPose {
  Vec4 q;
  Vec3 t;
};
ParamPose pose_of(Variant var, const VecX& x) {
  if (var == Variant::Motor) return {motor_rotor_quat(x.head<8>()), motor_translation(x.head<8>())};
  return {x.segment<4>(3), x.segment<3>(0)};
}

// boxplus / boxminus of the covariance coordinates
VecX boxplus(Variant var, const VecX& x, const VecX& d) {
  if (var == Variant::ErrorState) return head_correct(var, x, d);
  return x + d;
}
VecX boxminus(Variant var, const VecX& x1, const VecX& x0) {
  if (var != Variant::ErrorState) return x1 - x0;
  // right-invariant error: R1 = Exp(th) R0, t1 = Exp(th) t0 + J_l xi_t, v likewise
  const ParamPose a = pose_of(var, x1), b = pose_of(var, x0);
  VecX d(12);
  const Mat3 R0 = rotation_matrix(b.q), R1 = rotation_matrix(a.q);
  const Vec3 th = so3_log(R1 * R0.transpose());
  const Mat3 E = so3_exp(th), Jli = so3_left_jacobian(th).inverse();
  d.segment<3>(0) = Jli * (a.t - E * b.t);
  d.segment<3>(3) = th;
  d.segment<3>(6) = Jli * (Vec3(x1.segment<3>(7)) - E * x0.segment<3>(7));
  d.segment<3>(9) = x1.segment<3>(10) - x0.segment<3>(10);
  return d;
}

horopter::camera::Rigd test_rig() {
  const horopter::camera::PinholeCamerad c(640, 480, {520, 515, 318, 242}, {-0.21, 0.08, 1.2e-3, -8e-4, -0.01});
  const horopter::camera::PinholeCamerad r(640, 480, {524, 515, 318, 242}, {-0.18, 0.08, 1.2e-3, -8e-4, -0.01});
  const Mat3 R = so3_exp(Vec3(0.01, -0.05, 0.004));
  return horopter::camera::Rigd::from_stereo_calibration(c, r, R, Vec3(-0.12, 0.003, 0.002));
}

}  // namespace

TEST(SlamJacobians, QuaternionHelpers) {
  std::mt19937 g(1);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec4 q(n(g), n(g), n(g), n(g));
    const Vec3 a(n(g), n(g), n(g));
    EXPECT_TRUE(jacobian_matches(rotation_jacobian(q, a), numdiff([&](const VecX& d) -> VecX {
      return rotation_matrix(q + d) * a;
    }, 4)));
    EXPECT_TRUE(jacobian_matches(rotation_inverse_jacobian(q, a), numdiff([&](const VecX& d) -> VecX {
      return rotation_matrix(q + d).transpose() * a;
    }, 4)));
    // qexp: the core's rotor as a quaternion, its Jacobian slam's own
    for (double s : {1.0, 1e-2, 1e-4}) {
      const Vec3 phi = Vec3(n(g), n(g), n(g)) * s;
      Mat43 Je;
      qexp(phi, &Je);
      EXPECT_TRUE(jacobian_matches(Je, numdiff([&](const VecX& d) -> VecX { return qexp(phi + d); }, 3)));
    }
    // right Jacobian: Exp(phi + d) = Exp(phi) Exp(J_r d)
    const Vec3 phi(n(g), n(g), n(g));
    const Mat3 Jr = so3_right_jacobian(phi);
    EXPECT_TRUE(jacobian_matches(Jr, numdiff([&](const VecX& d) -> VecX {
      return so3_log(so3_exp(phi).transpose() * so3_exp(phi + d));
    }, 3)));
    // rotation error jacobian: theta = log(R(q0)^T R(q)) for unit q near q0
    const Vec4 q0 = q.normalized();
    EXPECT_TRUE(jacobian_matches(rotation_error_jacobian(q0), numdiff([&](const VecX& d) -> VecX {
      const Vec4 qq = q0 + d;
      return so3_log(rotation_matrix(q0).transpose() * rotation_matrix(qq / qq.norm()));
    }, 4)));
  }
  // quaternion <-> rotation matrix agree with Eigen's convention and the core's rotor
  const Vec4 q = Vec4(0.3, -0.2, 0.5, 0.7).normalized();
  EXPECT_LT((rotation_matrix(q) - Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix()).cwiseAbs().maxCoeff(),
            1e-15);
  EXPECT_LT((rotation_matrix(q) - cga::to_eigen(rotor_of(q).matrix())).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_TRUE(quaternion_of(rotor_of(q)) == q);
  // qexp against the closed form (cos(th/2), sin(th/2) axis), at both signs and at every scale
  for (double s : {2.5, -2.5, 1.0, 1e-3, -1e-6, 1e-9}) {
    const Vec3 phi = s * Vec3(0.48, -0.6, 0.64);  // |phi| = |s|
    const double th = std::abs(s);
    const Vec4 truth(std::cos(0.5 * th), std::sin(0.5 * th) / th * phi.x(), std::sin(0.5 * th) / th * phi.y(),
                     std::sin(0.5 * th) / th * phi.z());
    EXPECT_LT((qexp(phi) - truth).cwiseAbs().maxCoeff(), 1e-15) << s;
  }
}

// The projection and its Jacobian are the camera module's
// (CameraPinhole.JacobiansMatchCentralDifferences); StereoMeasurementModel
// below checks them inside the measurement model.

TEST(SlamJacobians, MotionModelStateAndNoise) {
  std::mt19937 g(3);
  for (Variant var : kVariants) {
    for (int trial = 0; trial < 4; ++trial) {
      const HeadState h = sample_head(g);
      const VecX x = head_to_params(var, h);
      const double dt = 1.0 / 30.0 * (1 + trial);
      MatX F, G;
      const VecX xp = head_predict(var, x, dt, &F, &G);
      const int nd = head_dim(var);
      const MatX Fn = numdiff([&](const VecX& d) -> VecX {
        return boxminus(var, head_predict(var, boxplus(var, x, d), dt), xp);
      }, nd);
      EXPECT_TRUE(jacobian_matches(F, Fn)) << to_string(var);
      // noise: Eq. 13 with impulses n = (V, W) added to v and w before the step
      const MatX Gn = numdiff([&](const VecX& n) -> VecX {
        HeadState hh = params_to_head(var, x);
        hh.v += n.head<3>();
        hh.w += n.tail<3>();
        VecX xi = x;
        const int vo = var == Variant::Motor ? 8 : 7;
        xi.segment<3>(vo) = hh.v;
        xi.segment<3>(vo + 3) = hh.w;
        return boxminus(var, head_predict(var, xi, dt), xp);
      }, 6);
      EXPECT_TRUE(jacobian_matches(G, Gn)) << to_string(var);
    }
  }
}

TEST(SlamJacobians, InvariantFeatureCouplingInPrediction) {
  // Error-state: f+ = f + [X]x B (dw + W); check d xi_X+ / d (head error, xi_X).
  std::mt19937 g(8);
  const Variant var = Variant::ErrorState;
  for (int trial = 0; trial < 4; ++trial) {
    const VecX x = head_to_params(var, sample_head(g));
    const Vec3 X(1.0 + trial, -0.5, 2.0);
    const double dt = 0.05;
    const VecX xp = head_predict(var, x, dt);
    const Mat3 B = rotation_error_rate(xp.segment<4>(3), x.segment<3>(10), dt);
    MatX Jan = MatX::Zero(3, 15);
    Jan.block<3, 3>(0, 9) = skew(X) * B;
    Jan.block<3, 3>(0, 12).setIdentity();
    const MatX Jnum = numdiff([&](const VecX& e) -> VecX {
      const VecX xh = boxplus(var, x, e.head(12));
      const Vec3 Xt = so3_exp(e.segment<3>(3)) * X + so3_left_jacobian(e.segment<3>(3)) * e.tail<3>();
      const VecX xph = head_predict(var, xh, dt);
      const Vec3 thp = boxminus(var, xph, xp).segment<3>(3);
      return Xt - so3_exp(thp) * X;  // first order: J_l(thp) ~ I at e = 0
    }, 15);
    EXPECT_TRUE(jacobian_matches(Jan, Jnum));
  }
}

TEST(SlamJacobians, MotorOrthogonalisationAndTranslation) {
  std::mt19937 g(4);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    const HeadState h = sample_head(g);
    Vec8 m = coefficients_of(h.world_T_head);
    for (int i = 0; i < 8; ++i) m[i] += 0.05 * n(g);  // not a motor any more
    Mat8 J;
    const Vec8 mo = motor_orthogonalise(m, &J);
    EXPECT_LE(motor_constraint_error(mo), 1e-14);
    EXPECT_TRUE(jacobian_matches(J, numdiff([&](const VecX& d) -> VecX { return motor_orthogonalise(m + d); }, 8)));
    Eigen::Matrix<double, 3, 8> Jt;
    motor_translation(m, &Jt);
    EXPECT_TRUE(jacobian_matches(Jt, numdiff([&](const VecX& d) -> VecX { return motor_translation(m + d); }, 8)));
    // idempotent on motors
    EXPECT_LT((motor_orthogonalise(mo) - mo).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(SlamJacobians, StereoMeasurementModel) {
  const horopter::camera::Rigd rig = test_rig();
  std::mt19937 g(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Variant var : kVariants) {
    for (FeatureType ft : {FeatureType::Xyz, FeatureType::InverseDepth}) {
      for (int trial = 0; trial < 4; ++trial) {
        HeadState h = sample_head(g);
        const VecX x = head_to_params(var, h);
        const Vec3 ph(0.4 * u(g), 0.3 * u(g), 2.5 + u(g));  // in front of both cameras
        const Vec6 y = feature_from_head_point(var, x, ph, ft, translation_of(rig.left().head_T_camera));
        const StereoPrediction p = predict_stereo(var, x, rig, ft, y);
        ASSERT_TRUE(p.front[0] && p.front[1]);
        const MatX Hh = numdiff([&](const VecX& d) -> VecX {
          Vec6 yy = y;  // invariant features are carried by the rotation error
          if (feature_is_invariant(var, ft)) yy.head<3>() = so3_exp(d.segment<3>(3)) * y.head<3>();
          return predict_stereo(var, boxplus(var, x, d), rig, ft, yy, false).z;
        }, head_dim(var));
        EXPECT_TRUE(jacobian_matches(p.H_head, Hh)) << to_string(var);
        const int fd = feature_dim(ft);
        const MatX Hf = numdiff([&](const VecX& d) -> VecX {
          Vec6 yy = y;
          yy.head(fd) += d;
          return predict_stereo(var, x, rig, ft, yy, false).z;
        }, fd);
        EXPECT_TRUE(jacobian_matches(p.H_feat, Hf)) << to_string(var);
        // the prediction reproduces the point: project p_h directly
        const Vec3 pl = apply(rig.left().head_T_camera.inverse(), ph);
        EXPECT_LT((p.z.head<2>() - rig.left().model.project(pl)).norm(), 1e-8);
      }
    }
  }
}

TEST(SlamJacobians, FeatureInitialisation) {
  const horopter::camera::Rigd rig = test_rig();
  std::mt19937 g(6);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Variant var : kVariants) {
    for (FeatureType ft : {FeatureType::Xyz, FeatureType::InverseDepth}) {
      const VecX x = head_to_params(var, sample_head(g));
      const Vec3 ph(0.5 * u(g), 0.5 * u(g), 3 + u(g));
      Eigen::Matrix<double, 6, Eigen::Dynamic> Jh;
      Eigen::Matrix<double, 6, 3> Jp;
      const Vec6 y = feature_from_head_point(var, x, ph, ft, translation_of(rig.left().head_T_camera), &Jh, &Jp);
      const int fd = feature_dim(ft);
      const MatX Jhn = numdiff([&](const VecX& d) -> VecX {
        Vec6 yn = feature_from_head_point(var, boxplus(var, x, d), ph, ft, translation_of(rig.left().head_T_camera));
        // error coordinate of an invariant feature: X - Exp(theta) X_est
        if (feature_is_invariant(var, ft)) yn.head<3>() -= so3_exp(d.segment<3>(3)) * y.head<3>();
        else yn -= y;
        return yn.head(fd);
      }, head_dim(var));
      EXPECT_TRUE(jacobian_matches(Jh.topRows(fd), Jhn)) << to_string(var);
      const MatX Jpn = numdiff([&](const VecX& d) -> VecX {
        return feature_from_head_point(var, x, ph + d, ft, translation_of(rig.left().head_T_camera)).head(fd);
      }, 3);
      EXPECT_TRUE(jacobian_matches(Jp.topRows(fd), Jpn)) << to_string(var);
      // Euclidean position round trip and its Jacobian
      Mat3 R;
      Vec3 t;
      head_pose(var, x, R, t);
      Mat3X JX;
      EXPECT_LT((feature_position(ft, y, &JX) - (R * ph + t)).norm(), 1e-12);
      EXPECT_TRUE(jacobian_matches(JX, numdiff([&](const VecX& d) -> VecX {
        Vec6 yy = y;
        yy.head(fd) += d;
        return feature_position(ft, yy);
      }, fd)));
    }
  }
}

TEST(SlamJacobians, PoseErrorAndPerturbationMaps) {
  std::mt19937 g(7);
  for (Variant var : kVariants) {
    const HeadState h = sample_head(g);
    const VecX x = head_to_params(var, h);
    // Quaternion / motor: est = true + d (additive covariance coordinates);
    // error state: true = est [+] d. e = (log(R_true^T R_est), t_est - t_true).
    const auto Je = pose_error_jacobian(var, x);
    const MatX Jen = numdiff([&](const VecX& d) -> VecX {
      const bool es = var == Variant::ErrorState;
      const ParamPose est = pose_of(var, es ? x : VecX(x + d));
      const ParamPose tru = pose_of(var, es ? head_correct(var, x, d) : x);
      Eigen::VectorXd out(6);
      out.head<3>() = so3_log(rotation_matrix(tru.q / tru.q.norm()).transpose() * rotation_matrix(est.q / est.q.norm()));
      out.tail<3>() = est.t - tru.t;
      return out;
    }, head_dim(var));
    EXPECT_TRUE(jacobian_matches(Je, Jen)) << to_string(var);
    // physical perturbation (theta_head, dt, dv, dw) -> covariance coordinates
    const MatX T = head_perturbation_map(var, x);
    const MatX Tn = numdiff([&](const VecX& p) -> VecX {
      HeadState hh = h;
      const Vec4 q = qmul(quaternion_of(h.world_T_head.rotor()), qexp(p.segment<3>(0)));
      hh.world_T_head = cga::Motord(rotor_of(q), cga::to_vec3(translation_of(h.world_T_head) + p.segment<3>(3)));
      hh.v += p.segment<3>(6);
      hh.w += p.segment<3>(9);
      return boxminus(var, head_to_params(var, hh), x);
    }, 12);
    EXPECT_TRUE(jacobian_matches(T, Tn)) << to_string(var);
    // normalisation / orthogonalisation Jacobian of the correction at dx = 0
    MatX Jn;
    const VecX xc = head_correct(var, x, VecX::Zero(head_dim(var)), &Jn);
    const MatX Jnn = numdiff([&](const VecX& d) -> VecX { return boxminus(var, head_correct(var, xc + (var == Variant::ErrorState ? VecX::Zero(13) : VecX(d)), VecX::Zero(head_dim(var))), xc); }, head_dim(var));
    if (var != Variant::ErrorState) {
      EXPECT_TRUE(jacobian_matches(Jn, Jnn)) << to_string(var);
    }
  }
}
