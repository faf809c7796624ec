// 3D landmark geometry with covariance: Monte Carlo consistency (NEES) of the
// centre of gravity and the plane normal through the whole first-order chain
// (pixel noise → stereo::triangulate_dlt's covariance → landmark_from_points),
// and the error paths.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "error_of.hpp"
#include "horopter/camera/convert.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/recognition/landmark.hpp"
#include "horopter/recognition/landmark3d.hpp"
#include "horopter/stereo/triangulation.hpp"
#include "recognition_data.hpp"

namespace {

using horopter::InvalidArgument;
using horopter::recognition::landmark_from_points;
using horopter::recognition::LandmarkOptions;
using test_util::error_of;
namespace rt = recognition_test;

/// Wilson–Hilferty quantile of chi-square with k dof (relative error below
/// 1e-4 for the k >= 300 used here).
double chi2_quantile_wh(double z, double k) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1 - a + z * std::sqrt(a), 3);
}
constexpr double kZ975 = 1.959963984540054;

/// Points on a plane patch in H: centre (0.1, −0.05, 2), normal turned 30°
/// about y and 10° about x from −z (toward the head), a w x h rectangle.
struct Patch {
  std::vector<Eigen::Vector3d> pts;
  Eigen::Vector3d normal;
};

Patch make_patch(std::size_t n, double w, double h, std::uint64_t seed) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(30 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(10 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d c(0.1, -0.05, 2.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-0.5 * w, 0.5 * w), uy(-0.5 * h, 0.5 * h);
  Patch p;
  for (std::size_t i = 0; i < n; ++i) p.pts.push_back(c + R * Eigen::Vector3d(ux(rng), uy(rng), 0));
  p.normal = R * Eigen::Vector3d(0, 0, -1);
  return p;
}

// 3000 trials of 150 points on a 0.5 x 0.4 m patch 2 m away, turned 30 deg,
// seen by a verging rig (f = 700 px, B = 0.12 m), sigma = 0.3 px. Measured:
// mean NEES centre 3.084 in [2.913, 3.088], normal 2.057 in [1.929, 2.072],
// plane centroid + normal 5.073 in [4.887, 5.114]. Without the scatter's
// bias correction (landmark3d.cpp) the normal's NEES is 2.88 at 300 trials,
// outside [1.78, 2.23].
TEST(RecognitionLandmark3d, MonteCarloNeesOfCentreAndNormalInThe95PercentBand) {
  const auto rig = rt::verging_rig(std::atan(0.06 / 2.0), 700);
  const Eigen::Matrix3d hRl = horopter::camera::rotation_matrix(rig.left().head_T_camera);
  const Eigen::Vector3d htl = horopter::cga::to_eigen(rig.left().head_T_camera.translation());
  const Eigen::Matrix3d hRr = horopter::camera::rotation_matrix(rig.right().head_T_camera);
  const Eigen::Vector3d htr = horopter::cga::to_eigen(rig.right().head_T_camera.translation());
  const Eigen::Matrix3d K = rig.left().model.K();
  const Eigen::Matrix3d R = hRr.transpose() * hRl;  // right_R_left
  const Eigen::Vector3d t = hRr.transpose() * (htl - htr);
  Eigen::Matrix<double, 3, 4> P1, P2;
  P1 << K, Eigen::Vector3d::Zero();
  P2 << K * R, K * t;

  const Patch patch = make_patch(150, 0.5, 0.4, 7);
  Eigen::Vector3d c_true = Eigen::Vector3d::Zero();
  for (const auto& x : patch.pts) c_true += x;
  c_true /= double(patch.pts.size());

  const double sigma = 0.3;
  LandmarkOptions o;
  o.sigma_px = sigma;
  o.plane_threshold = 1.0;  // every point an inlier: the test is of the propagation, not of RANSAC
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, sigma);
  const int trials = 3000;
  double nees_c = 0, nees_n = 0, nees_cn = 0;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<Eigen::Vector3d> X;
    std::vector<Eigen::Matrix3d> C;
    for (const auto& xh : patch.pts) {
      const Eigen::Vector3d xl = hRl.transpose() * (xh - htl), xr = hRr.transpose() * (xh - htr);
      const Eigen::Vector2d ul = (K * xl).hnormalized() + Eigen::Vector2d(noise(rng), noise(rng));
      const Eigen::Vector2d ur = (K * xr).hnormalized() + Eigen::Vector2d(noise(rng), noise(rng));
      const auto tp = horopter::stereo::triangulate_dlt(P1, P2, ul, ur, sigma);
      ASSERT_TRUE(tp.has_value());
      X.push_back(hRl * tp->X + htl);
      C.push_back(hRl * tp->cov * hRl.transpose());
    }
    const auto e = landmark_from_points(X, C, o);
    ASSERT_EQ(e.inliers.size(), patch.pts.size());
    const Eigen::Vector3d dc = e.centre - c_true;
    nees_c += dc.dot(e.centre_cov.inverse() * dc);
    // Normal: 2 dof, in an orthonormal basis B of the plane orthogonal to the
    // estimate (the range of its covariance).
    Eigen::Matrix<double, 3, 2> B;
    B.col(0) = e.normal.unitOrthogonal();
    B.col(1) = e.normal.cross(B.col(0));
    const Eigen::Vector2d dn = B.transpose() * (e.normal - patch.normal);
    const Eigen::Matrix2d Cn = B.transpose() * e.normal_cov() * B;
    nees_n += dn.dot(Cn.inverse() * dn);
    // The normal's covariance lies in that plane: no component along n.
    EXPECT_LT((e.normal_cov() * e.normal).norm(), 1e-9 * e.normal_cov().norm());
    // Plane centroid and normal jointly (5 dof).
    Eigen::Matrix<double, 5, 1> v;
    v << e.plane_centroid - c_true, dn;
    Eigen::Matrix<double, 5, 5> J = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 6> T = Eigen::Matrix<double, 5, 6>::Zero();
    T.topLeftCorner<3, 3>().setIdentity();
    T.bottomRightCorner<2, 3>() = B.transpose();
    J = T * e.plane_cov * T.transpose();
    nees_cn += v.dot(J.inverse() * v);
  }
  nees_c /= trials;
  nees_n /= trials;
  nees_cn /= trials;
  const auto band = [&](int dof) {
    return std::pair{chi2_quantile_wh(-kZ975, dof * trials) / trials, chi2_quantile_wh(kZ975, dof * trials) / trials};
  };
  const auto [c_lo, c_hi] = band(3);
  const auto [n_lo, n_hi] = band(2);
  const auto [j_lo, j_hi] = band(5);
  std::printf("mean NEES: centre %.3f in [%.3f, %.3f], normal %.3f in [%.3f, %.3f], centroid+normal %.3f in [%.3f, %.3f]\n",
              nees_c, c_lo, c_hi, nees_n, n_lo, n_hi, nees_cn, j_lo, j_hi);
  EXPECT_GT(nees_c, c_lo);
  EXPECT_LT(nees_c, c_hi);
  EXPECT_GT(nees_n, n_lo);
  EXPECT_LT(nees_n, n_hi);
  EXPECT_GT(nees_cn, j_lo);
  EXPECT_LT(nees_cn, j_hi);
}

TEST(RecognitionLandmark3d, ChiSquareBandOfTheTest) {
  // Wilson–Hilferty against tabulated chi-square quantiles: chi2_0.025(300)
  // = 253.9, chi2_0.975(300) = 349.9 (as in the slam module's consistency test).
  EXPECT_NEAR(chi2_quantile_wh(-kZ975, 300) / 50, 5.08, 0.005);
  EXPECT_NEAR(chi2_quantile_wh(kZ975, 300) / 50, 7.00, 0.005);
}

std::vector<Eigen::Matrix3d> iso_covs(std::size_t n, double s = 1e-4) {
  return std::vector<Eigen::Matrix3d>(n, Eigen::Matrix3d::Identity() * s);
}

TEST(RecognitionLandmark3d, ClearErrors) {
  const Patch p = make_patch(60, 0.5, 0.4, 3);
  const auto covs = iso_covs(p.pts.size());
  LandmarkOptions o;
  EXPECT_NO_THROW((void)landmark_from_points(p.pts, covs, o));

  // Too few points.
  std::vector<Eigen::Vector3d> few(p.pts.begin(), p.pts.begin() + 10);
  auto e = error_of<InvalidArgument>([&] { (void)landmark_from_points(few, iso_covs(10), o); });
  EXPECT_NE(e.what.find("too few points"), std::string::npos) << e.what;
  EXPECT_EQ(e.value, "10 < 20");
  // One covariance per point.
  e = error_of<InvalidArgument>([&] { (void)landmark_from_points(p.pts, iso_covs(5), o); });
  EXPECT_NE(e.what.find("one covariance per point"), std::string::npos) << e.what;
  // NaN.
  auto bad = p.pts;
  bad[3].x() = std::numeric_limits<double>::quiet_NaN();
  e = error_of<InvalidArgument>([&] { (void)landmark_from_points(bad, covs, o); });
  EXPECT_NE(e.what.find("not finite"), std::string::npos) << e.what;
  // Behind the head.
  auto behind = p.pts;
  for (auto& x : behind) x.z() = -x.z();
  e = error_of<InvalidArgument>([&] { (void)landmark_from_points(behind, covs, o); });
  EXPECT_NE(e.what.find("behind the head"), std::string::npos) << e.what;
  // Degenerate plane: collinear points ...
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 40; ++i) line.emplace_back(0.01 * i, 0.02 * i, 2.0 + 0.005 * i);
  e = error_of<InvalidArgument>([&] { (void)landmark_from_points(line, iso_covs(40), o); });
  EXPECT_NE(e.what.find("degenerate plane"), std::string::npos) << e.what;
  // ... and a round blob with no preferred normal.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 0.1);
  std::vector<Eigen::Vector3d> blob;
  for (int i = 0; i < 400; ++i) blob.emplace_back(g(rng), g(rng), 2.0 + g(rng));
  o.plane_threshold = 10.0;
  e = error_of<InvalidArgument>([&] { (void)landmark_from_points(blob, iso_covs(400), o); });
  EXPECT_NE(e.what.find("degenerate plane"), std::string::npos) << e.what;
  // Options.
  o = {};
  o.share = 1.5;
  e = error_of<InvalidArgument>([&] { (void)landmark_from_points(p.pts, covs, o); });
  EXPECT_NE(e.what.find("share"), std::string::npos) << e.what;
}

TEST(RecognitionLandmark3d, ImageErrors) {
  const auto rig = rt::verging_rig(0.03);
  const cv::Mat flat(480, 640, CV_8UC1, cv::Scalar(90)), small(240, 320, CV_8UC1, cv::Scalar(90));
  using horopter::recognition::estimate_landmark;
  auto e = error_of<InvalidArgument>([&] { (void)estimate_landmark(flat, flat, rig, cv::Rect(100, 100, 80, 80), 0, 40); });
  EXPECT_NE(e.what.find("too few matched points"), std::string::npos) << e.what;
  e = error_of<InvalidArgument>([&] { (void)estimate_landmark(flat, small, rig, cv::Rect(100, 100, 80, 80), 0, 40); });
  EXPECT_NE(e.what.find("right image's size"), std::string::npos) << e.what;
  e = error_of<InvalidArgument>([&] { (void)estimate_landmark(cv::Mat(), flat, rig, cv::Rect(100, 100, 80, 80), 0, 40); });
  EXPECT_NE(e.what.find("left image is empty"), std::string::npos) << e.what;
  e = error_of<InvalidArgument>([&] { (void)estimate_landmark(flat, flat, rig, cv::Rect(600, 100, 80, 80), 0, 40); });
  EXPECT_NE(e.what.find("not inside the left image"), std::string::npos) << e.what;
  e = error_of<InvalidArgument>([&] { (void)estimate_landmark(flat, flat, rig, cv::Rect(100, 100, 80, 80), 10, 11); });
  EXPECT_NE(e.what.find("disparity prior"), std::string::npos) << e.what;
}

TEST(RecognitionLandmark3d, SphereAndPlaneAgreeWithStereoAndCga) {
  // Far from the origin of H (the covariance code must not lose precision there).
  Patch p = make_patch(80, 0.6, 0.3, 9);
  for (auto& x : p.pts) x += Eigen::Vector3d(300, -200, 500);
  const auto e = landmark_from_points(p.pts, iso_covs(p.pts.size()), {});
  EXPECT_LT(std::abs(e.normal.dot(p.normal)) - 1, 1e-12);
  EXPECT_LT(e.normal.dot(e.plane_centroid), 0);  // toward the egocentre
  EXPECT_NEAR(e.d, e.normal.dot(e.plane_centroid), 1e-9);
  EXPECT_EQ(e.inside, std::size_t(std::ceil(0.9 * 80)));
  const auto s = e.cga_sphere();
  EXPECT_NEAR(horopter::cga::to_eigen(s.centre()).x(), e.centre.x(), 1e-9);
  EXPECT_NEAR(s.radius(), e.radius, 1e-9);
  // Isotropic point covariance σ² I: centre covariance σ² I / n.
  EXPECT_NEAR(e.centre_cov(0, 0), 1e-4 / 80, 1e-15);
  EXPECT_NEAR(e.centre_cov(0, 1), 0, 1e-18);
}

TEST(RecognitionLandmark, LabelledLandmarkIsEquivariantUnderRigidMotions) {
  // A landmark made in frame a and moved to b equals the landmark made from
  // the points (and covariances) moved to b: sphere, plane and covariances.
  const Patch p = make_patch(120, 0.5, 0.4, 21);
  std::vector<Eigen::Matrix3d> covs;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < p.pts.size(); ++i) {
    Eigen::Matrix3d A;
    for (int k = 0; k < 9; ++k) A(k / 3, k % 3) = 0.01 * u(rng);
    covs.push_back(A * A.transpose() + 1e-6 * Eigen::Matrix3d::Identity());
  }
  const auto la = horopter::recognition::make_landmark("poster A", landmark_from_points(p.pts, covs));
  EXPECT_EQ(la.label, "poster A");
  EXPECT_EQ(la.points, 120u);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  const Eigen::Vector3d t(0.4, -1.2, 6.0);
  const auto b_T_a = horopter::camera::motor_from_rotation(R, t);
  std::vector<Eigen::Vector3d> pb;
  std::vector<Eigen::Matrix3d> cb;
  for (std::size_t i = 0; i < p.pts.size(); ++i) {
    pb.push_back(R * p.pts[i] + t);
    cb.push_back(R * covs[i] * R.transpose());
  }
  const auto direct = horopter::recognition::make_landmark("poster A", landmark_from_points(pb, cb));
  const auto moved = la.transformed(b_T_a);
  const auto close = [](const auto& a, const auto& b, double tol) {
    const double err = (a - b).cwiseAbs().maxCoeff();
    return std::isfinite(err) && err <= tol;  // fails on NaN
  };
  EXPECT_TRUE(close(moved.centre(), direct.centre(), 1e-9));
  EXPECT_NEAR(moved.radius(), direct.radius(), 1e-9);
  // The plane's normal is oriented toward the frame's origin when made, so
  // it may flip between the two frames: compare up to the common sign.
  const double s = moved.normal().dot(direct.normal()) > 0 ? 1.0 : -1.0;
  EXPECT_TRUE(close(moved.normal(), s * direct.normal(), 1e-9));
  EXPECT_NEAR(moved.distance(), s * direct.distance(), 1e-9);
  EXPECT_TRUE(close(moved.plane_centroid, direct.plane_centroid, 1e-9));
  EXPECT_TRUE(close(moved.sphere_cov, direct.sphere_cov, 1e-12));
  EXPECT_TRUE(close(moved.centroid_normal_cov, direct.centroid_normal_cov, 1e-12));
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity() * s;  // (n, d) -> s (n, d)
  EXPECT_TRUE(close(moved.plane_cov, S * direct.plane_cov * S, 1e-12));

  using horopter::recognition::make_landmark;
  const auto e = landmark_from_points(p.pts, covs);
  auto err = error_of<InvalidArgument>([&] { (void)make_landmark("", e); });
  EXPECT_NE(err.what.find("label is empty"), std::string::npos) << err.what;
  err = error_of<InvalidArgument>([&] { (void)make_landmark("a\nb", e); });
  EXPECT_NE(err.what.find("control character"), std::string::npos) << err.what;
}

}  // namespace
