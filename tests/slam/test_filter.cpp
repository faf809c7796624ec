// Filter mechanics: the block-wise update equals a dense EKF update computed
// here from the full covariance; cross-covariances at initialisation;
// out-of-view features stay; failures delete; bounded map; bad input.
#include "horopter/slam.hpp"

#include <gtest/gtest.h>

#include <random>

#include "error_of.hpp"
#include "poses.hpp"
#include "slam_point_sim.hpp"

using namespace horopter::slam;

namespace {

struct Setup {
  horopter::camera::Rigd rig = slamtest::sim_rig();
  std::vector<Vec3> pts_head;
};

StereoEkf make_filter(Variant var, int nfeat, std::mt19937& g, FilterOptions opt = {}) {
  const horopter::camera::Rigd rig = slamtest::sim_rig();
  opt.variant = var;
  HeadState h;
  h.world_T_head = slamtest::pose_q(qexp(Vec3(0.05, 0.3, -0.02)), Vec3(0.1, -0.05, 0.2));
  h.v = Vec3(0.1, 0, 0.2);
  h.w = Vec3(0, 0.2, 0.05);
  slamtest::SimConfig cfg;
  StereoEkf ekf(rig, opt, h, slamtest::sim_initial_cov(cfg));
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < nfeat; ++i) {
    const Vec3 p(1.2 * u(g), 0.8 * u(g), 3.0 + u(g));
    Mat3 S = Mat3::Identity() * 1e-3;
    S(2, 2) = 2e-2;
    S(0, 2) = S(2, 0) = 1e-3;
    const FeatureType ft = i % 3 == 2 ? FeatureType::InverseDepth : FeatureType::Xyz;
    EXPECT_TRUE(ekf.add_feature(p, S, {}, ft).has_value());
  }
  ekf.predict(1.0 / 30);
  return ekf;
}

}  // namespace

TEST(SlamFilter, BlockwiseUpdateEqualsDenseEkf) {
  for (Variant var : {Variant::Quaternion, Variant::ErrorState, Variant::Motor}) {
    std::mt19937 g(11);
    StereoEkf ekf = make_filter(var, 9, g);
    const MatX P0 = ekf.covariance();
    const VecX head0 = ekf.head_parameters();
    const int n = ekf.state_dim(), nh = head_dim(var);
    // observe features 0, 2, 3, 7 (left+right, right only for 3)
    std::vector<StereoObservation> obs;
    std::vector<int> ids = {0, 2, 3, 7};
    MatX H = MatX::Zero(0, n);
    VecX nu(0);
    std::normal_distribution<double> N(0, 1);
    for (int id : ids) {
      const Feature& f = *ekf.find_feature(id);
      const StereoPrediction p = predict_stereo(var, head0, ekf.rig(), f.type, f.y);
      StereoObservation o;
      o.id = id;
      o.has_left = id != 3;
      o.has_right = true;
      o.left = p.z.head<2>() + Vec2(N(g), N(g));
      o.right = p.z.tail<2>() + Vec2(N(g), N(g));
      obs.push_back(o);
      for (int c = 0; c < 2; ++c) {
        if (c == 0 && !o.has_left) continue;
        const int r = static_cast<int>(H.rows());
        H.conservativeResize(r + 2, n);
        H.middleRows(r, 2).setZero();
        H.block(r, 0, 2, nh) = p.H_head.middleRows(2 * c, 2);
        H.block(r, f.offset, 2, feature_dim(f.type)) = p.H_feat.middleRows(2 * c, 2);
        nu.conservativeResize(r + 2);
        nu.segment<2>(r) = (c == 0 ? o.left : o.right) - p.z.segment<2>(2 * c);
      }
    }
    const MatX S = H * P0 * H.transpose() + MatX::Identity(H.rows(), H.rows());
    const MatX K = P0 * H.transpose() * S.inverse();
    const VecX dx = K * nu;
    MatX P1 = P0 - K * S * K.transpose();
    const UpdateReport rep = ekf.update(obs);
    ASSERT_EQ(rep.accepted, 4);
    ASSERT_EQ(rep.rows, 14);
    EXPECT_NEAR(rep.nis, nu.dot(S.ldlt().solve(nu)), 1e-9);
    // normalisation / orthogonalisation projection of the head block
    MatX J;
    const VecX head1 = head_correct(var, head0, dx.head(nh), &J);
    MatX Jfull = MatX::Identity(n, n);
    Jfull.topLeftCorner(nh, nh) = J;
    P1 = Jfull * P1 * Jfull.transpose();
    EXPECT_LT((ekf.head_parameters() - head1).cwiseAbs().maxCoeff(), 1e-12) << to_string(var);
    const MatX Pf = ekf.covariance();
    EXPECT_LT((Pf - P1).cwiseAbs().maxCoeff(), 1e-12 * P0.cwiseAbs().maxCoeff()) << to_string(var);
    for (const Feature& f : ekf.features()) {
      const int d = feature_dim(f.type);
      (void)d;
    }
  }
}

TEST(SlamFilter, BlockwisePredictionEqualsDenseProduct) {
  for (Variant var : {Variant::Quaternion, Variant::ErrorState, Variant::Motor}) {
    std::mt19937 g(12);
    FilterOptions opt;
    StereoEkf ekf = make_filter(var, 7, g, opt);
    const MatX P0 = ekf.covariance();
    const VecX x0 = ekf.head_parameters();
    const int n = ekf.state_dim(), nh = head_dim(var);
    const double dt = 0.04;
    MatX F, G;
    const VecX xp = head_predict(var, x0, dt, &F, &G);
    MatX Ff = MatX::Identity(n, n), Gf = MatX::Zero(n, 6);
    Ff.topLeftCorner(nh, nh) = F;
    Gf.topRows(nh) = G;
    if (var == Variant::ErrorState) {
      const Mat3 B = rotation_error_rate(xp.segment<4>(3), x0.segment<3>(10), dt);
      for (const Feature& f : ekf.features())
        if (feature_is_invariant(var, f.type)) {
          Ff.block<3, 3>(f.offset, 9) = skew(f.y.head<3>()) * B;
          Gf.block<3, 3>(f.offset, 3) = skew(f.y.head<3>()) * B;
        }
    }
    const MatX Pd = Ff * P0 * Ff.transpose() + Gf * impulse_covariance(dt, opt.sigma_accel, opt.sigma_alpha) * Gf.transpose();
    ekf.predict(dt);
    EXPECT_LT((ekf.covariance() - Pd).cwiseAbs().maxCoeff(), 1e-12 * Pd.cwiseAbs().maxCoeff()) << to_string(var);
    EXPECT_LT((ekf.head_parameters() - xp).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(SlamFilter, MotorCoefficientsAgreeWithTheCore) {
  // the filter's motor coefficients of M = T R are the core's Motor(Rotor, t), e_inf slots = -R
  std::mt19937 g(13);
  std::normal_distribution<double> N(0, 1);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec4 q = Vec4(N(g), N(g), N(g), N(g)).normalized();
    const Vec3 t(N(g), N(g), N(g));
    const horopter::cga::Motor<double> c(horopter::cga::Rotor<double>::from_quaternion(q[0], q[1], q[2], q[3]),
                                         horopter::cga::Vec3<double>{t.x(), t.y(), t.z()});
    HeadState h;
    h.world_T_head = c;
    const Vec8 m = head_to_params(Variant::Motor, h).head<8>();
    for (int i = 0; i < 8; ++i) EXPECT_EQ(m[i], c[i]) << i;
    // the other variants hold t and the rotor's quaternion
    const VecX xq = head_to_params(Variant::Quaternion, h);
    EXPECT_LT((xq.segment<3>(0) - t).norm(), 1e-14);
    EXPECT_LT((xq.segment<4>(3) - q).norm(), 1e-15);
    // and back: the same motor
    for (Variant var : {Variant::Quaternion, Variant::ErrorState, Variant::Motor}) {
      const horopter::cga::Motord back = params_to_head(var, head_to_params(var, h)).world_T_head;
      for (int i = 0; i < 8; ++i) EXPECT_NEAR(back[i], c[i], 1e-14) << to_string(var) << " " << i;
    }
    // the motor's quaternion halves (motor.hpp): r = q, o = 1/2 t (x) q
    EXPECT_LT((motor_rotor_quat(m) - q).norm(), 1e-15);
    EXPECT_LT((motor_dual_quat(m) - 0.5 * qmul(qpure(t), q)).norm(), 1e-14);
    EXPECT_LT((motor_translation(m) - t).norm(), 1e-14);
    EXPECT_LE(motor_constraint_error(m), 1e-14);
    // rotation of the core's motor equals our quaternion rotation
    const auto x = c.transform(horopter::cga::Vec3<double>{0.3, -0.7, 1.1});
    const Vec3 y = rotation_matrix(q) * Vec3(0.3, -0.7, 1.1) + t;
    EXPECT_NEAR(x.x, y.x(), 1e-13);
    EXPECT_NEAR(x.y, y.y(), 1e-13);
    EXPECT_NEAR(x.z, y.z(), 1e-13);
  }
}

TEST(SlamFilter, InitialisationCrossCovariances) {
  // P_y* = J_h P_h*, P_yy = J_h P_hh J_h^T + J_p Sigma J_p^T, exactly.
  for (Variant var : {Variant::Quaternion, Variant::ErrorState, Variant::Motor}) {
    std::mt19937 g(14);
    StereoEkf ekf = make_filter(var, 4, g);
    const MatX P0 = ekf.covariance();
    const int n = ekf.state_dim(), nh = head_dim(var);
    const Vec3 p(0.2, -0.1, 2.7);
    Mat3 S;
    S << 2e-3, 1e-4, 3e-4, 1e-4, 1e-3, 2e-4, 3e-4, 2e-4, 5e-2;
    Eigen::Matrix<double, 6, Eigen::Dynamic> Jh;
    Eigen::Matrix<double, 6, 3> Jp;
    feature_from_head_point(var, ekf.head_parameters(), p, FeatureType::Xyz, translation_of(ekf.rig().left().head_T_camera), &Jh, &Jp);
    const auto id = ekf.add_feature(p, S, {}, FeatureType::Xyz);
    ASSERT_TRUE(id);
    const MatX P1 = ekf.covariance();
    ASSERT_EQ(P1.rows(), n + 3);
    EXPECT_LT((P1.topLeftCorner(n, n) - P0).cwiseAbs().maxCoeff(), 1e-15);
    const MatX Jh3 = Jh.topRows(3), Jp3 = Jp.topRows(3);
    const MatX cross = Jh3 * P0.topRows(nh);
    EXPECT_LT((P1.block(n, 0, 3, n) - cross).cwiseAbs().maxCoeff(), 1e-15);
    const MatX Pyy = Jh3 * P0.topLeftCorner(nh, nh) * Jh3.transpose() + Jp3 * S * Jp3.transpose();
    EXPECT_LT((P1.block(n, n, 3, 3) - Pyy).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(SlamFilter, InitialPoseMustBeAFiniteUnitMotor) {
  const horopter::camera::Rigd rig = slamtest::sim_rig();
  const Eigen::Matrix<double, 12, 12> P0 = Eigen::Matrix<double, 12, 12>::Identity() * 1e-4;
  HeadState h;
  h.world_T_head = slamtest::pose_q(qexp(Vec3(0.2, -0.1, 0.3)), Vec3(40, -25, 12));
  for (Variant var : {Variant::Quaternion, Variant::ErrorState, Variant::Motor}) {
    FilterOptions opt;
    opt.variant = var;
    // twice the motor: the same motion, not a unit motor
    HeadState twice = h;
    twice.world_T_head = horopter::cga::Motord(horopter::cga::Motord::Base(h.world_T_head * 2.0));
    const auto e = test_util::error_of<horopter::InvalidArgument>([&] { StereoEkf(rig, opt, twice, P0); });
    EXPECT_NE(e.what.find("not a unit motor"), std::string::npos) << e.what;
    EXPECT_EQ(e.value.substr(0, 3), "3.0") << e.value;  // |(2M)(2M)~ - 1| = 3
    HeadState nan = h;
    nan.world_T_head = horopter::cga::Motord(horopter::cga::Motord::Base(h.world_T_head * std::nan("")));
    EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([&] { StereoEkf(rig, opt, nan, P0); }).what.find("non-finite"),
              std::string::npos);
    // a motor off by 1e-9 is accepted and orthogonalised: the filter's pose is the unit motor
    HeadState near = h;
    near.world_T_head = horopter::cga::Motord(horopter::cga::Motord::Base(h.world_T_head * (1.0 + 1e-9)));
    const StereoEkf ekf(rig, opt, near, P0);
    EXPECT_LE(ekf.world_T_head().unit_error(), 1e-13) << to_string(var);  // rounding of 50 m translations
    EXPECT_LT((translation_of(ekf.world_T_head()) - Vec3(40, -25, 12)).norm(), 1e-12) << to_string(var);
  }
}

TEST(SlamFilter, BadInputThrowsAndLeavesTheFilterUnchanged) {
  std::mt19937 g(15);
  StereoEkf ekf = make_filter(Variant::ErrorState, 5, g);
  const MatX P0 = ekf.covariance();
  const VecX x0 = ekf.head_parameters();
  const int nf = ekf.feature_count();
  auto unchanged = [&] {
    EXPECT_EQ(ekf.feature_count(), nf);
    EXPECT_EQ((ekf.covariance() - P0).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((ekf.head_parameters() - x0).cwiseAbs().maxCoeff(), 0.0);
  };
  const auto pred = ekf.predict_measurement(1);
  ASSERT_TRUE(pred);
  StereoObservation good;
  good.id = 1;
  good.has_left = good.has_right = true;
  good.left = pred->z.head<2>();
  good.right = pred->z.tail<2>();
  StereoObservation nan = good;
  nan.right.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ekf.update({good, nan}), horopter::InvalidArgument);  // one NaN spoils the frame, nothing applied
  unchanged();
  StereoObservation unknown = good;
  unknown.id = 999;
  EXPECT_THROW(ekf.update({unknown}), horopter::InvalidArgument);
  EXPECT_THROW(ekf.update({good, good}), horopter::InvalidArgument);
  StereoObservation none = good;
  none.has_left = none.has_right = false;
  EXPECT_THROW(ekf.update({none}), horopter::InvalidArgument);
  unchanged();
  EXPECT_THROW(ekf.add_feature(Vec3(0, 0, std::nan("")), Mat3::Identity()), horopter::InvalidArgument);
  EXPECT_THROW(ekf.add_feature(Vec3(0, 0, 2), -Mat3::Identity()), horopter::InvalidArgument);
  Patch bad;
  bad.size = 5;
  bad.pixels.resize(24);  // wrong size
  EXPECT_THROW(ekf.add_feature(Vec3(0, 0, 2), Mat3::Identity() * 1e-3, bad), horopter::InvalidArgument);
  EXPECT_THROW(ekf.predict(std::nan("")), horopter::InvalidArgument);
  EXPECT_THROW(ekf.predict(-0.1), horopter::InvalidArgument);
  // A per-frame rig with a pose that is not rigid never reaches the filter:
  // camera::Rig refuses it (and stays as it was).
  horopter::camera::Rigd r = ekf.rig();
  const horopter::cga::Motord not_rigid(horopter::cga::Motord::Base({2, 0, 0, 0, 0, 0, 0, 0}));  // |M M~ - 1| = 3
  EXPECT_THROW(r.set_head_T_camera(r.left_index(), not_rigid), horopter::InvalidArgument);
  ekf.set_rig(r);
  unchanged();
  // and a good update still works afterwards
  EXPECT_EQ(ekf.update({good}).accepted, 1);
}

TEST(SlamFilter, OutOfViewKeptFailuresDeletedMapBoundedTooFew) {
  std::mt19937 g(16);
  FilterOptions opt;
  opt.max_failures = 3;
  opt.max_features = 6;
  opt.min_matched = 2;
  StereoEkf ekf = make_filter(Variant::Quaternion, 5, g, opt);
  // a feature behind the head: out of view, never counted as a failure
  const auto behind = ekf.add_feature(Vec3(0, 0, 0.5), Mat3::Identity() * 1e-4);
  ASSERT_TRUE(behind);
  ekf.remove_feature(*behind);
  // bounded map
  ASSERT_TRUE(ekf.add_feature(Vec3(0.1, 0.1, 3), Mat3::Identity() * 1e-3));
  EXPECT_EQ(ekf.feature_count(), 6);
  EXPECT_FALSE(ekf.add_feature(Vec3(0.2, 0.1, 3), Mat3::Identity() * 1e-3));
  // observe only feature 0: the others in view fail; after 3 frames they are deleted
  const auto in_view = ekf.features_in_view();
  EXPECT_EQ(static_cast<int>(in_view.size()), 6);
  UpdateReport rep;
  for (int k = 0; k < 3; ++k) {
    ekf.predict(1.0 / 30);
    const auto p = ekf.predict_measurement(0);
    StereoObservation o;
    o.id = 0;
    o.has_left = o.has_right = true;
    o.left = p->z.head<2>();
    o.right = p->z.tail<2>();
    rep = ekf.update({o});
    EXPECT_TRUE(rep.too_few_features);  // 1 < min_matched: says so, keeps going
  }
  EXPECT_EQ(rep.deleted, 5);
  EXPECT_EQ(ekf.feature_count(), 1);
  EXPECT_EQ(ekf.state_dim(), head_dim(Variant::Quaternion) + 3);
}

TEST(SlamFilter, BlackoutKeepsPredictingAndRecovers) {
  // no measurements for 30 frames: too_few_features every frame, covariance
  // grows, then features re-initialised from stereo bring it back down.
  slamtest::SimConfig cfg;
  cfg.frames = 120;
  cfg.blackout_begin = 40;
  cfg.blackout_end = 70;
  const auto st = slamtest::run_point_sim(Variant::ErrorState, cfg, 77);
  for (int k = 40; k < 70; ++k) EXPECT_TRUE(st[k].too_few) << k;
  EXPECT_FALSE(st[30].too_few);
  EXPECT_GT(st[69].cov_trace, 2 * st[39].cov_trace);
  EXPECT_LT(st[119].nees, 30.0);
  EXPECT_LT(st[119].cov_trace, st[69].cov_trace);
}

TEST(SlamFilter, ReobservingOldFeaturesAtTheLoopShrinksThePoseCovariance) {
  // The head turns a full circle (0.7 rad/s, ~270 frames); the features of the
  // start stay in the map out of view (Sec. 4.4) and, when matched again, pull
  // the pose covariance back down. Initial pose known (gauge fixed by frame 0).
  slamtest::SimConfig cfg;
  cfg.frames = 330;
  cfg.w0 = Vec3(0, 0.7, 0);
  cfg.v0 = Vec3(0.02, 0, 0.02);
  cfg.max_map = 120;
  cfg.sigma_accel = cfg.sigma_alpha = 0.1;
  cfg.sig_theta0 = cfg.sig_t0 = 1e-6;
  for (unsigned seed : {77u, 78u}) {
    const auto st = slamtest::run_point_sim(Variant::ErrorState, cfg, seed);
    double before = 0, after = 1e9;
    for (int k = 150; k <= 200; ++k) before = std::max(before, st[k].cov_trace);
    for (int k = 260; k <= 320; ++k) after = std::min(after, st[k].cov_trace);
    EXPECT_GT(before, 3.0 * after) << "seed " << seed;  // measured ~7x and ~6x
  }
}
