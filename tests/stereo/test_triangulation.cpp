// Triangulation with covariance: Jacobians against central differences and
// the predicted covariance against Monte-Carlo (10000 draws, fixed seed).
#include <random>

#include <Eigen/Dense>

#include "horopter/error.hpp"
#include "stereo_data.hpp"

using namespace horopter::stereo;

namespace {

// A rectified stereo rig like the OpenCV chessboard pair: f = 535 px,
// principal point (320, 240), baseline 0.0835 m (right camera at +x).
struct Rig {
  double f = 535.0, cx = 320.0, cy = 240.0, B = 0.0835;
  Eigen::Matrix<double, 3, 4> P1() const {
    Eigen::Matrix<double, 3, 4> P;
    P << f, 0, cx, 0, 0, f, cy, 0, 0, 0, 1, 0;
    return P;
  }
  Eigen::Matrix<double, 3, 4> P2() const {
    Eigen::Matrix<double, 3, 4> P = P1();
    P(0, 3) = -f * B;
    return P;
  }
  // cv::stereoRectify's Q for this rig (Tx = -B).
  Eigen::Matrix4d Q() const {
    Eigen::Matrix4d q;
    q << 1, 0, 0, -cx, 0, 1, 0, -cy, 0, 0, 0, f, 0, 0, 1.0 / B, 0;
    return q;
  }
  Eigen::Vector2d project(const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector3d& X) const {
    const Eigen::Vector3d x = P * X.homogeneous();
    return x.hnormalized();
  }
};

Eigen::Matrix3d empirical_cov(const std::vector<Eigen::Vector3d>& s) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& x : s) m += x;
  m /= static_cast<double>(s.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& x : s) C += (x - m) * (x - m).transpose();
  return C / static_cast<double>(s.size() - 1);
}

}  // namespace

TEST(Triangulation, DltRecoversTheTruePointAndItsJacobianMatchesCentralDifferences) {
  const Rig rig;
  // A general (non-rectified) second camera: rotated 5 deg about y and 2 deg about x.
  Eigen::Matrix<double, 3, 4> P2;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.087, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.035, Eigen::Vector3d::UnitX())).toRotationMatrix();
  Eigen::Matrix3d K;
  K << rig.f, 0, rig.cx, 0, rig.f, rig.cy, 0, 0, 1;
  P2.leftCols<3>() = K * R;
  P2.col(3) = K * Eigen::Vector3d(-0.0835, 0.004, 0.01);
  const Eigen::Vector3d X(0.12, -0.05, 0.9);
  const Eigen::Vector2d x1 = rig.project(rig.P1(), X), x2 = rig.project(P2, X);
  Eigen::Matrix<double, 3, 4> J;
  const auto t = triangulate_dlt(rig.P1(), P2, x1, x2, 0.5, &J);
  ASSERT_TRUE(t);
  EXPECT_LT((t->X - X).norm(), 1e-9);
  // Jacobian at a perturbed (inconsistent) observation, where the residual is not zero.
  const Eigen::Vector4d obs(x1.x() + 0.7, x1.y() - 0.4, x2.x() - 0.3, x2.y() + 0.6);
  const auto at = [&](const Eigen::Vector4d& o) {
    return triangulate_dlt(rig.P1(), P2, o.head<2>(), o.tail<2>(), 1.0)->X;
  };
  Eigen::Matrix<double, 3, 4> Ja, Jn;
  (void)triangulate_dlt(rig.P1(), P2, obs.head<2>(), obs.tail<2>(), 1.0, &Ja);
  const double h = 1e-4;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector4d a = obs, b = obs;
    a(i) += h;
    b(i) -= h;
    Jn.col(i) = (at(a) - at(b)) / (2 * h);
  }
  EXPECT_LT((Ja - Jn).norm(), 1e-7 * Jn.norm()) << Ja << "\n" << Jn;
  // Parallel rays (identical cameras): no point.
  EXPECT_FALSE(triangulate_dlt(rig.P1(), rig.P1(), x1, x1, 1.0).has_value());
}

TEST(Triangulation, DisparityJacobianMatchesCentralDifferences) {
  const Rig rig;
  const Eigen::Matrix4d Q = rig.Q();
  const Eigen::Vector3d X(-0.2, 0.1, 1.4);
  const Eigen::Vector2d xl = rig.project(rig.P1(), X), xr = rig.project(rig.P2(), X);
  Eigen::Matrix3d J;
  const auto t = triangulate_disparity(Q, xl.x(), xl.y(), xl.x() - xr.x(), 1.0, &J);
  ASSERT_TRUE(t);
  EXPECT_LT((t->X - X).norm(), 1e-9);
  const auto at = [&](const Eigen::Vector3d& o) { return triangulate_disparity(Q, o(0), o(1), o(0) - o(2), 1.0)->X; };
  const Eigen::Vector3d o(xl.x(), xl.y(), xr.x());
  Eigen::Matrix3d Jn;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d a = o, b = o;
    a(i) += 1e-4;
    b(i) -= 1e-4;
    Jn.col(i) = (at(a) - at(b)) / 2e-4;
  }
  EXPECT_LT((J - Jn).norm(), 1e-7 * Jn.norm());
  EXPECT_FALSE(triangulate_disparity(Q, 100, 100, 0.0, 1.0).has_value());
  EXPECT_THROW((void)triangulate_disparity(Q, std::nan(""), 1, 1, 1.0), horopter::InvalidArgument);
}

TEST(Triangulation, CovarianceMatchesMonteCarlo) {
  const Rig rig;
  const double sigma = 0.5;  // px
  const Eigen::Vector3d X(0.15, -0.08, 1.2);
  const Eigen::Vector2d xl = rig.project(rig.P1(), X), xr = rig.project(rig.P2(), X);
  const auto pd = triangulate_disparity(rig.Q(), xl.x(), xl.y(), xl.x() - xr.x(), sigma);
  const auto pl = triangulate_dlt(rig.P1(), rig.P2(), xl, xr, sigma);
  ASSERT_TRUE(pd && pl);
  std::mt19937_64 rng(20261212);
  std::normal_distribution<double> n(0.0, sigma);
  std::vector<Eigen::Vector3d> sd, sl;
  for (int k = 0; k < 10000; ++k) {
    const double ul = xl.x() + n(rng), vl = xl.y() + n(rng), ur = xr.x() + n(rng), vr = xr.y() + n(rng);
    sd.push_back(triangulate_disparity(rig.Q(), ul, vl, ul - ur, sigma)->X);
    sl.push_back(triangulate_dlt(rig.P1(), rig.P2(), {ul, vl}, {ur, vr}, sigma)->X);
  }
  const Eigen::Matrix3d Cd = empirical_cov(sd), Cl = empirical_cov(sl);
  std::printf("[stereo] Monte-Carlo (10000, sigma %.1f px, Z %.1f m): disparity trace predicted %.4g empirical %.4g (%.2f%%); DLT trace predicted %.4g empirical %.4g (%.2f%%)\n",
              sigma, X.z(), pd->cov.trace(), Cd.trace(), 100 * (Cd.trace() / pd->cov.trace() - 1), pl->cov.trace(), Cl.trace(),
              100 * (Cl.trace() / pl->cov.trace() - 1));
  EXPECT_NEAR(Cd.trace() / pd->cov.trace(), 1.0, 0.10);
  EXPECT_NEAR(Cl.trace() / pl->cov.trace(), 1.0, 0.10);
  // The depth variance dominates and the two methods agree on it.
  EXPECT_NEAR(pd->cov(2, 2) / pl->cov(2, 2), 1.0, 0.05);
}
