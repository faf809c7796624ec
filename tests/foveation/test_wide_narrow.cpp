// The wide/narrow geometry (Eqs. 1–8 generalised) against brute-force
// reprojection through camera::PinholeCamera, against cv::projectPoints, and
// the narrow depth from the wide stereo pair against the true depth.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include "error_of.hpp"
#include "horopter/camera/convert.hpp"
#include "horopter/foveation.hpp"

namespace {

using horopter::InvalidArgument;
using horopter::camera::Distortion;
using horopter::camera::Intrinsics;
using horopter::camera::PinholeCamera;
using horopter::foveation::ideal_wide_position;
using horopter::foveation::WideFromNarrow;
using horopter::foveation::wide_position;
using horopter::foveation::WideNarrowPair;
using test_util::error_of;

/// |a − b| / max(1, |b|), NaN-safe: a NaN anywhere gives +inf.
template <class A, class B>
double rel_error(const A& a, const B& b) {
  if (!a.allFinite() || !b.allFinite()) return std::numeric_limits<double>::infinity();
  return static_cast<double>((a - b).norm()) / std::max(1.0, static_cast<double>(b.norm()));
}
template <class A, class B>
double abs_error(const A& a, const B& b) {
  if (!a.allFinite() || !b.allFinite()) return std::numeric_limits<double>::infinity();
  return static_cast<double>((a - b).norm());
}

struct RandomRig {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  double Z;
  Intrinsics<double> wide;
};

/// angle(R) ≤ 10°, |t| ≤ 0.1 m, Z ∈ [0.2, 10] m (log-uniform), intrinsics with skew and off-centre principal points.
RandomRig random_rig(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  if (axis.norm() < 1e-3) axis = Eigen::Vector3d::UnitY();
  const double angle = std::abs(u(rng)) * 10.0 * std::numbers::pi / 180.0;
  RandomRig r;
  r.R = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  Eigen::Vector3d dir(u(rng), u(rng), u(rng));
  r.t = dir.normalized() * 0.1 * std::abs(u(rng));
  r.Z = 0.2 * std::pow(50.0, 0.5 * (u(rng) + 1));
  r.wide = Intrinsics<double>{400 + 300 * u(rng), 400 + 300 * u(rng), 320 + 60 * u(rng), 240 + 50 * u(rng),
                              5 * u(rng)};
  return r;
}

PinholeCamera<double> camera_of(const Intrinsics<double>& k, const Distortion<double>& d = {}) {
  return PinholeCamera<double>(640, 480, k, d);
}

TEST(WideNarrow, PaperCaseWideCameraBelowTheNarrowOne) {
  // R = I, the wide centre 5 cm below the narrow one (y down: +0.05): the axis
  // point (0, 0, Z) is at y = −0.05 / Z in the wide camera. Eq. 8:
  // y_w = β r2·t / (r3·t − r33 Z) = β 0.05 / (−Z).
  const WideFromNarrow<double> xf = WideFromNarrow<double>::from_rt(Eigen::Matrix3d::Identity(), {0, 0.05, 0});
  const Intrinsics<double> k{500, 520, 0, 0, 0};
  for (const double Z : {0.2, 1.0, 1.5, 10.0}) {
    const Eigen::Vector2d uv = ideal_wide_position(k, xf, Z);
    EXPECT_NEAR(uv.x(), 0.0, 1e-12);
    EXPECT_NEAR(uv.y(), -520 * 0.05 / Z, 1e-12) << Z;
  }
  // Away from the principal point and with skew: x_w = x0 + γ y, y_w = y0 + β y.
  const Intrinsics<double> ks{500, 520, 321.5, 239.25, 3};
  const Eigen::Vector2d uv = ideal_wide_position(ks, xf, 1.25);
  EXPECT_NEAR(uv.x(), 321.5 + 3 * (-0.04), 1e-12);
  EXPECT_NEAR(uv.y(), 239.25 + 520 * (-0.04), 1e-12);
}

template <class T>
void check_against_reprojection(double tol, int n) {
  std::mt19937 rng(17);
  double worst_forward = 0, worst_back = 0;
  for (int i = 0; i < n; ++i) {
    const RandomRig r = random_rig(rng);
    const auto xf = WideFromNarrow<T>::from_rt(r.R.cast<T>(), r.t.cast<T>());
    const Intrinsics<T> k{T(r.wide.fx), T(r.wide.fy), T(r.wide.cx), T(r.wide.cy), T(r.wide.skew)};
    const Eigen::Vector2d uv = ideal_wide_position(k, xf, T(r.Z)).template cast<double>();
    // Forward (double reference): project M_w = R (Z e3 − t) with the wide model.
    const Eigen::Vector3d M_w = r.R * (Eigen::Vector3d(0, 0, r.Z) - r.t);
    const Eigen::Vector2d ref = camera_of(r.wide).project(M_w);
    worst_forward = std::max(worst_forward, rel_error(uv, ref));
    // Backward: the wide pixel at the point's wide depth, taken back to the
    // narrow frame, lies on the narrow axis at depth Z and projects onto the
    // principal point of a narrow camera with any intrinsics and distortion.
    const auto X_w = camera_of(r.wide).backproject(uv, M_w.z());
    ASSERT_TRUE(X_w.has_value());
    const Eigen::Vector3d M_n = r.R.transpose() * *X_w + r.t;
    const PinholeCamera<double> narrow(640, 480, {1600, 1580, 300.5, 250.25, 2}, {-0.2, 0.1, 0.001, -0.002, 0});
    worst_back = std::max(worst_back, rel_error(narrow.project(M_n), Eigen::Vector2d(300.5, 250.25)));
    EXPECT_NEAR(M_n.z(), r.Z, tol * r.Z * 10);
  }
  EXPECT_LE(worst_forward, tol);
  EXPECT_LE(worst_back, 10 * tol);
  std::cout << "worst relative error, closed form vs reprojection: " << worst_forward << " (forward), " << worst_back
            << " (back to the narrow principal point)\n";
}

TEST(WideNarrow, ClosedFormMatchesBruteForceReprojectionDouble) { check_against_reprojection<double>(1e-9, 2000); }
// float: the closed form in float against the double reference.
TEST(WideNarrow, ClosedFormMatchesBruteForceReprojectionFloat) { check_against_reprojection<float>(2e-5, 2000); }

TEST(WideNarrow, DistortedPositionMatchesCvProjectPoints) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    RandomRig r = random_rig(rng);
    r.wide.skew = 0;  // OpenCV's model has no skew
    const Distortion<double> d{-0.3 + 0.1 * u(rng), 0.1 * u(rng), 0.002 * u(rng), 0.002 * u(rng), 0.01 * u(rng)};
    const PinholeCamera<double> wide = camera_of(r.wide, d);
    const auto xf = WideFromNarrow<double>::from_rt(r.R, r.t);
    const Eigen::Vector2d uv = wide_position(wide, xf, r.Z);
    const Eigen::Vector3d M_w = r.R * (Eigen::Vector3d(0, 0, r.Z) - r.t);
    std::vector<cv::Point3d> obj{{M_w.x(), M_w.y(), M_w.z()}};
    std::vector<cv::Point2d> img;
    cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), horopter::camera::camera_matrix(wide),
                      horopter::camera::distortion_coefficients(wide), img);
    worst = std::max(worst, abs_error(uv, Eigen::Vector2d(img[0].x, img[0].y)));
  }
  EXPECT_LE(worst, 1e-6);
  std::cout << "worst |wide_position - cv::projectPoints| = " << worst << " px\n";
}

TEST(WideNarrow, DistortedPositionWithSkewMatchesCameraModel) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0, worst_f = 0;
  for (int i = 0; i < 500; ++i) {
    const RandomRig r = random_rig(rng);
    ASSERT_NE(r.wide.skew, 0.0);
    const Distortion<double> d{-0.3 + 0.1 * u(rng), 0.1 * u(rng), 0.002 * u(rng), 0.002 * u(rng), 0.01 * u(rng)};
    const PinholeCamera<double> wide = camera_of(r.wide, d);
    const auto xf = WideFromNarrow<double>::from_rt(r.R, r.t);
    const Eigen::Vector3d M_w = r.R * (Eigen::Vector3d(0, 0, r.Z) - r.t);
    worst = std::max(worst, abs_error(wide_position(wide, xf, r.Z), wide.project(M_w)));
    const auto xff = WideFromNarrow<float>::from_rt(r.R.cast<float>(), r.t.cast<float>());
    worst_f = std::max(worst_f, rel_error(wide_position(wide.cast<float>(), xff, float(r.Z)).cast<double>(),
                                          wide.project(M_w)));
  }
  EXPECT_LE(worst, 1e-6);
  EXPECT_LE(worst_f, 2e-5);
}

/// A rig: wide cameras on both eyes (verged a little), and two narrow cameras
/// with different intrinsics and mounts on the left eye.
horopter::camera::Rigd test_rig() {
  using horopter::camera::Eye;
  using horopter::camera::motor_from_rotation;
  using horopter::camera::RigCamera;
  const auto pose = [](double yaw_deg, double pitch_deg, const Eigen::Vector3d& c) {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(pitch_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    return motor_from_rotation<double>(R, c);
  };
  const PinholeCamera<double> wl(640, 480, {420, 425, 318.2, 243.7, 1.5}, {-0.25, 0.08, 0.001, -0.0005, 0});
  const PinholeCamera<double> wr(640, 480, {415, 418, 322.9, 236.1, -1.0}, {-0.22, 0.05, -0.001, 0.0004, 0});
  const PinholeCamera<double> na(640, 480, {1500, 1510, 330.0, 230.0, 0}, {-0.05, 0.01, 0, 0, 0});
  const PinholeCamera<double> nb(800, 600, {2100, 2080, 390.5, 310.25, 4.0});
  std::vector<RigCamera<double>> cams{
      {"left", Eye::Left, wl, pose(2, 0, {-0.035, 0, 0})},
      {"right", Eye::Right, wr, pose(-2, 0, {0.035, 0, 0})},
      {"left_narrow", Eye::Left, na, pose(1.2, -1.5, {-0.036, -0.04, 0.004})},
      {"left_narrow_b", Eye::Left, nb, pose(3.0, 0.8, {-0.030, -0.045, -0.003})},
  };
  return horopter::camera::Rigd(std::move(cams));
}

TEST(WideNarrow, EachNarrowCameraOfARigGetsItsOwnPrincipalPoint) {
  const auto rig = test_rig();
  for (const char* name : {"left_narrow", "left_narrow_b"}) {
    const std::size_t n = rig.index(name), w = rig.index("left");
    const auto pair = WideNarrowPair<double>::from_rig(rig, w, n);
    const auto narrow_T_wide = rig.camera_T_camera(n, w);  // the rig's own path, not Eq. 2
    for (const double Z : {0.25, 0.6, 1.5, 4.0, 9.0}) {
      const Eigen::Vector2d uv = pair.wide_target(Z);
      const double wide_depth = pair.wide_from_narrow().wide_depth_on_axis(Z);
      const auto X_w = rig.camera(w).model.backproject(uv, wide_depth);
      ASSERT_TRUE(X_w.has_value());
      const auto X_n = narrow_T_wide.transform(horopter::cga::to_vec3(*X_w));
      const Eigen::Vector2d pp = rig.camera(n).model.project(horopter::cga::to_eigen(X_n));
      EXPECT_LE(abs_error(pp, pair.narrow_principal_point()), 1e-9) << name << " Z " << Z;
      EXPECT_NEAR(X_n.z, Z, 1e-9 * Z);
    }
  }
  // The two narrow cameras need different wide-view targets.
  const auto a = WideNarrowPair<double>::from_rig(rig, 0, 2).wide_target(1.0);
  const auto b = WideNarrowPair<double>::from_rig(rig, 0, 3).wide_target(1.0);
  EXPECT_GT((a - b).norm(), 5.0);
}

TEST(WideNarrow, MotorAndEq2Agree) {
  const auto rig = test_rig();
  const auto xf = WideFromNarrow<double>::from_rig(rig, 0, 2);
  const Eigen::Vector3d M_n(0.1, -0.2, 1.3);
  const auto M_w = rig.camera_T_camera(0, 2).transform(horopter::cga::to_vec3(M_n));
  EXPECT_LE(abs_error(xf.wide_from_narrow(M_n), horopter::cga::to_eigen(M_w)), 1e-14);
  EXPECT_LE(abs_error(xf.narrow_from_wide(xf.wide_from_narrow(M_n)), M_n), 1e-14);
  EXPECT_NEAR(xf.narrow_depth(horopter::cga::to_eigen(M_w)), 1.3, 1e-14);
  const auto back = WideFromNarrow<double>::from_motor(xf.wide_T_narrow());
  EXPECT_LE((back.R - xf.R).norm(), 1e-14);
  EXPECT_LE(abs_error(back.t, xf.t), 1e-14);
}

template <class T>
void check_bad_depths() {
  const auto xf = WideFromNarrow<T>::from_rt(Eigen::Matrix<T, 3, 3>::Identity(), Eigen::Matrix<T, 3, 1>(0, 0, T(0.5)));
  const Intrinsics<T> k{T(500), T(500), T(320), T(240), T(0)};
  for (const T Z : {T(0), T(-1), std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
    const auto e = error_of<InvalidArgument>([&] { (void)ideal_wide_position(k, xf, Z); });
    EXPECT_NE(e.what.find("foveation::ideal_wide_position: the narrow-camera depth Z must be finite and > 0"),
              std::string::npos)
        << e.what;
  }
  // The wide centre is 0.5 m ahead on the narrow axis: Z = 0.5 lies in its
  // focal plane (r3·t − r33 Z = 0.5 − 0.5 = 0) ...
  const auto zero = error_of<InvalidArgument>([&] { (void)ideal_wide_position(k, xf, T(0.5)); });
  EXPECT_NE(zero.what.find("zero denominator r3·t − r33 Z = 0"), std::string::npos) << zero.what;
  // ... and Z = 0.3 behind it.
  const auto behind = error_of<InvalidArgument>([&] { (void)ideal_wide_position(k, xf, T(0.3)); });
  EXPECT_NE(behind.what.find("behind the wide camera"), std::string::npos) << behind.what;
  const PinholeCamera<T> wide(640, 480, k, {T(-0.2), T(0), T(0), T(0), T(0)});
  const auto behind_d = error_of<InvalidArgument>([&] { (void)wide_position(wide, xf, T(0.3)); });
  EXPECT_NE(behind_d.what.find("behind the wide camera"), std::string::npos) << behind_d.what;
  // Z = 0.6 is fine: the point is 0.1 m in front of the wide camera, at its principal point.
  const auto uv = ideal_wide_position(k, xf, T(0.6));
  EXPECT_NEAR(uv.x(), 320, 1e-4);
  EXPECT_NEAR(uv.y(), 240, 1e-4);
}
TEST(WideNarrow, BadDepthsAreErrorsDouble) { check_bad_depths<double>(); }
TEST(WideNarrow, BadDepthsAreErrorsFloat) { check_bad_depths<float>(); }

TEST(WideNarrow, NotARotationIsAnError) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R(0, 0) = 1.1;
  const auto e = error_of<InvalidArgument>([&] { (void)WideFromNarrow<double>::from_rt(R, Eigen::Vector3d::Zero()); });
  EXPECT_NE(e.what.find("foveation::WideFromNarrow::from_rt: R is not a rotation matrix"), std::string::npos) << e.what;
}

TEST(WideNarrow, CamerasThatDoNotOverlapAreAnError) {
  const PinholeCamera<double> wide(640, 480, {420, 420, 320, 240, 0}), narrow(640, 480, {1500, 1500, 320, 240, 0});
  // Narrow camera turned 40° to the side of the wide one: its axis leaves the
  // wide image (half field of view 37°) at every depth but the smallest.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(40 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto side = WideFromNarrow<double>::from_rt(R, {0, 0.04, 0});
  const auto e = error_of<InvalidArgument>([&] { WideNarrowPair<double>(wide, narrow, side); });
  EXPECT_NE(e.what.find("foveation::WideNarrowPair: the cameras do not overlap: the narrow optical axis leaves the wide image"),
            std::string::npos)
      << e.what;
  // Narrow camera looking backwards.
  const Eigen::Matrix3d back = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto e2 = error_of<InvalidArgument>(
      [&] { WideNarrowPair<double>(wide, narrow, WideFromNarrow<double>::from_rt(back, {0, 0.04, 0})); });
  EXPECT_NE(e2.what.find("behind the wide camera"), std::string::npos) << e2.what;
  // A good pair (5 cm apart, 1° apart) over 0.2..10 m is accepted; a bad range is not.
  const Eigen::Matrix3d small = Eigen::AngleAxisd(std::numbers::pi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NO_THROW(WideNarrowPair<double>(wide, narrow, WideFromNarrow<double>::from_rt(small, {0, 0.05, 0})));
  const auto e3 = error_of<InvalidArgument>(
      [&] { WideNarrowPair<double>(wide, narrow, WideFromNarrow<double>::from_rt(small, {0, 0.05, 0}), 2.0, 1.0); });
  EXPECT_NE(e3.what.find("depth range"), std::string::npos) << e3.what;
  // The wide and narrow cameras of a rig must be on one eye.
  const auto rig = test_rig();
  const auto e4 = error_of<InvalidArgument>([&] { (void)WideNarrowPair<double>::from_rig(rig, 1, 2); });
  EXPECT_NE(e4.what.find("different eyes"), std::string::npos) << e4.what;
}

TEST(StereoDepth, NarrowDepthFromTheWidePairMatchesTheTruth) {
  const auto rig = test_rig();
  const std::size_t wl = rig.index("left"), wr = rig.index("right");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const double z = 0.3 * std::pow(30.0, 0.5 * (u(rng) + 1));
    const Eigen::Vector3d X(0.15 * z * u(rng), 0.1 * z * u(rng), z);  // head frame, in both wide views
    const auto in = [&](std::size_t c) {
      return horopter::cga::to_eigen(rig.camera(c).head_T_camera.inverse().transform(horopter::cga::to_vec3(X)));
    };
    const Eigen::Vector2d ul = rig.camera(wl).model.project(in(wl)), ur = rig.camera(wr).model.project(in(wr));
    for (const std::size_t n : {rig.index("left_narrow"), rig.index("left_narrow_b")}) {
      const double Z = horopter::foveation::narrow_depth_from_stereo(rig, wl, wr, ul, ur, wl, n);
      worst = std::max(worst, std::abs(Z - in(n).z()) / in(n).z());
    }
  }
  EXPECT_LE(worst, 1e-9);
}

TEST(StereoDepth, BadInputIsAnError) {
  const auto rig = test_rig();
  const std::size_t wl = 0, wr = 1, n = 2;
  // Both rays along the (nearly parallel, 4° apart) axes' mean direction: a
  // point at infinity. The rays through each camera's principal point with the
  // toe-in undone are parallel.
  const Eigen::Vector3d dir(0, 0, 1);  // head-frame direction
  const auto pix = [&](std::size_t c) {
    const auto d = rig.camera(c).head_T_camera.inverse().rotate(horopter::cga::to_vec3(dir));
    return rig.camera(c).model.project(horopter::cga::to_eigen(d));
  };
  const auto e = error_of<InvalidArgument>(
      [&] { (void)horopter::foveation::narrow_depth_from_stereo(rig, wl, wr, pix(wl), pix(wr), wl, n); });
  EXPECT_FALSE(e.what.empty());
  EXPECT_TRUE(e.what.find("do not meet") != std::string::npos || e.what.find("behind") != std::string::npos) << e.what;
  // Rays that cross behind the cameras (diverging).
  const auto e2 = error_of<InvalidArgument>([&] {
    (void)horopter::foveation::narrow_depth_from_stereo(rig, wl, wr, {200, 240}, {440, 240}, wl, n);
  });
  EXPECT_NE(e2.what.find("behind wide camera"), std::string::npos) << e2.what;
  const auto e3 = error_of<InvalidArgument>([&] {
    (void)horopter::foveation::narrow_depth_from_stereo(rig, wl, wr, {std::nan(""), 240}, {300, 240}, wl, n);
  });
  EXPECT_NE(e3.what.find("not finite"), std::string::npos) << e3.what;
  // The narrow camera of the other eye is not behind this wide camera.
  const auto e4 = error_of<InvalidArgument>(
      [&] { (void)horopter::foveation::narrow_depth(rig, wr, n, Eigen::Vector3d(0, 0, 1)); });
  EXPECT_NE(e4.what.find("different eyes"), std::string::npos) << e4.what;
  // A point behind the narrow camera.
  const auto e5 = error_of<InvalidArgument>(
      [&] { (void)horopter::foveation::narrow_depth(rig, wl, n, Eigen::Vector3d(0, 0, -1)); });
  EXPECT_NE(e5.what.find("behind narrow camera 'left_narrow' (Z <= 0)"), std::string::npos) << e5.what;
}

}  // namespace
