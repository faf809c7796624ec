// PinholeCamera against independent truth: cv::projectPoints and
// cv::undistortPoints (OpenCV's own implementation of the same model), a
// hand-derived formula for the skew, central differences for every Jacobian.
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "check.hpp"
#include "horopter/camera.hpp"

using namespace horopter;
using namespace horopter::camera;
using namespace horopter::camera::test;

namespace {

cv::Mat K_of(const PinholeCamerad& c) {
  cv::Mat K, D;
  to_opencv(c, K, D);
  return K;
}
cv::Mat D_of(const PinholeCamerad& c) {
  cv::Mat K, D;
  to_opencv(c, K, D);
  return D;
}

/// Monotone over the image: the radial map r ↦ r (1 + k1 r² + k2 r⁴ + k3 r⁶) increases up to
/// 1.5 × the largest normalised radius of the image (a calibrated lens does).
bool monotone_over_image(const PinholeCamerad& c) {
  const double rx = std::fmax(c.cx(), c.width() - 1 - c.cx()) / c.fx();
  const double ry = std::fmax(c.cy(), c.height() - 1 - c.cy()) / c.fy();
  const double rmax = 1.5 * std::hypot(rx, ry);
  const auto& d = c.distortion();
  for (double r = 0; r <= rmax; r += rmax / 2000) {
    const double r2 = r * r;
    if (1 + 3 * d.k1 * r2 + 5 * d.k2 * r2 * r2 + 7 * d.k3 * r2 * r2 * r2 <= 0.05) return false;
  }
  return true;
}

}  // namespace

// cv::projectPoints of points with random poses (rvec, tvec) against project() of the
// point moved by motor_from_opencv(rvec, tvec): 300 cameras x 50 points, depths 0.05..1000 m;
// the first 100 with the identity pose, the next 100 with |t| ≤ 1 m: the model itself, bar
// 1e-9 px. The last 100 with |t| ≤ 500 m and depths ≥ 1 m (far from the origin): there both
// implementations round the pose transformation itself (≈ eps |t| in the camera point, fx/z
// times that in pixels), so the bar is 1e-9 px + 16 eps fx |t| / z (≤ 6e-9 px).
TEST(CameraPinhole, ProjectionEqualsOpenCvProjectPoints) {
  Rng rng(11);
  double worst_model = 0, worst_far = 0;
  for (int c = 0; c < 300; ++c) {
    const PinholeCamerad cam = rng.camera(c % 4 != 0);
    const cga::Motord camera_T_object = c < 100 ? cga::Motord() : rng.motor(c < 200 ? 1.0 : 500.0);
    const double t = cga::norm(camera_T_object.translation());
    std::vector<cv::Point3d> obj;
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector3d Xc = rng.point(0.7, i < 25 && c < 200 ? 0.05 : 1.0, i < 25 ? 3.0 : 1000.0);
      const cga::Vec3d Xo = camera_T_object.inverse().transform(cga::to_vec3(Xc));
      obj.emplace_back(Xo.x, Xo.y, Xo.z);
    }
    const OpenCvPose p = to_opencv(camera_T_object);
    cv::Vec3d rvec;
    cv::Rodrigues(p.R, rvec);
    std::vector<cv::Point2d> px;
    cv::projectPoints(obj, rvec, p.t, K_of(cam), D_of(cam), px);
    const cga::Motord m = motor_from_opencv(cv::Mat(rvec), cv::Mat(p.t));
    for (std::size_t i = 0; i < obj.size(); ++i) {
      const Eigen::Vector3d Xc = cga::to_eigen(m.transform(cga::Vec3d{obj[i].x, obj[i].y, obj[i].z}));
      const Eigen::Vector2d uv = cam.project(Xc);
      const double e = max_abs_diff(uv, Eigen::Vector2d(px[i].x, px[i].y));
      const bool far = c >= 200;
      const double bar = 1e-9 + (far ? 16 * std::numeric_limits<double>::epsilon() * cam.fx() * t / Xc.z() : 0.0);
      (far ? worst_far : worst_model) = std::fmax(far ? worst_far : worst_model, e);
      ASSERT_LE(e, bar) << "camera " << c << " point " << i;
    }
  }
  std::cout << "[figures] project vs cv::projectPoints: max " << worst_model << " px over 10000 points (|t| <= 1 m), "
            << worst_far << " px over 5000 points with |t| <= 500 m\n";
}

// The same model in float: within 2e-3 px of double (float carries ~7 digits of a ~1000 px value).
TEST(CameraPinhole, FloatProjectionFollowsDouble) {
  Rng rng(12);
  double worst = 0;
  for (int c = 0; c < 50; ++c) {
    const PinholeCamerad cam = rng.camera(true, rng.uniform(-2, 2));
    const PinholeCameraf camf = cam.cast<float>();
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector3d X = rng.point(0.7, 0.1, 50);
      const Eigen::Vector2d a = cam.project(X);
      const Eigen::Vector2d b = camf.project(X.cast<float>()).cast<double>();
      worst = std::fmax(worst, max_abs_diff(a, b));
    }
  }
  std::cout << "[figures] float vs double projection: max " << worst << " px\n";
  EXPECT_LE(worst, 2e-3);
}

// γ ≠ 0 (Eq. 1 of Ude & Asfour): u = fx x_d + γ y_d + cx. Independent truth: OpenCV's
// projection without skew gives (u0, v0), and y_d = (v0 − cy)/fy, so u = u0 + γ (v0 − cy)/fy.
TEST(CameraPinhole, SkewAgainstHandDerivedFormula) {
  // Worked example: fx 500, fy 480, γ 2.5, (cx, cy) = (320, 240), k1 = 0.1, X = (0.1, 0.2, 1):
  // r² = 0.05, 1 + k1 r² = 1.005, x_d = 0.1005, y_d = 0.201,
  // u = 500·0.1005 + 2.5·0.201 + 320 = 370.7525, v = 480·0.201 + 240 = 336.48.
  const PinholeCamerad ex(640, 480, {500, 480, 320, 240, 2.5}, {0.1, 0, 0, 0, 0});
  EXPECT_TRUE(near(ex.project({0.1, 0.2, 1}), Eigen::Vector2d(370.7525, 336.48), 1e-12));
  EXPECT_TRUE(near(ex.K(), (Eigen::Matrix3d() << 500, 2.5, 320, 0, 480, 240, 0, 0, 1).finished(), 0));

  Rng rng(13);
  for (int c = 0; c < 50; ++c) {
    const double skew = rng.uniform(-5, 5);
    const PinholeCamerad cam = rng.camera(true, skew);
    const PinholeCamerad unskewed(cam.width(), cam.height(),
                                  {cam.fx(), cam.fy(), cam.cx(), cam.cy(), 0.0}, cam.distortion());
    std::vector<cv::Point3d> X;
    for (int i = 0; i < 30; ++i) {
      const Eigen::Vector3d p = rng.point(0.6, 0.2, 20);
      X.emplace_back(p.x(), p.y(), p.z());
    }
    std::vector<cv::Point2d> px;
    cv::projectPoints(X, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_of(unskewed), D_of(unskewed), px);
    for (std::size_t i = 0; i < X.size(); ++i) {
      const Eigen::Vector2d want(px[i].x + skew * (px[i].y - cam.cy()) / cam.fy(), px[i].y);
      ASSERT_TRUE(near(cam.project({X[i].x, X[i].y, X[i].z}), want, 1e-9)) << "camera " << c;
    }
  }
}

// Every analytic Jacobian against central differences, with and without skew and
// distortion, near and far (the bar: max |Δ| ≤ 1e-6 · max(1, max |J|)).
TEST(CameraPinhole, JacobiansMatchCentralDifferences) {
  Rng rng(14);
  for (int c = 0; c < 40; ++c) {
    const PinholeCamerad cam = rng.camera(c % 3 != 0, c % 2 == 0 ? rng.uniform(-3, 3) : 0.0);
    for (int i = 0; i < 10; ++i) {
      Eigen::Vector3d X;
      Eigen::Matrix2d J_fold;
      do {  // on the first sheet of the distortion, away from its fold (det ∂x_d/∂x > 0.2)
        X = rng.point(0.6, i < 5 ? 0.2 : 10.0, i < 5 ? 3.0 : 300.0);
        (void)cam.distort(X.head<2>() / X.z(), &J_fold);
      } while (!(cam.visible(X, -1e9) && J_fold.determinant() > 0.2));
      // d pixel / d point
      PinholeCamerad::Matrix23 J_uv_X;
      PinholeCamerad::ParameterJacobian J_uv_p;
      (void)cam.project(X, &J_uv_X, &J_uv_p);
      const auto f_X = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return cam.project(x.head<3>()); };
      EXPECT_TRUE(jacobian_matches(J_uv_X, numdiff(f_X, X, 1e-7))) << "J_uv_X, camera " << c;
      // d pixel / d parameters [fx, fy, cx, cy, skew, k1, k2, p1, p2, k3]
      const auto f_p = [&](const Eigen::VectorXd& p) -> Eigen::VectorXd {
        return PinholeCamerad::from_parameters(cam.width(), cam.height(), p).project(X);
      };
      EXPECT_TRUE(jacobian_matches(J_uv_p, numdiff(f_p, cam.parameters(), 1e-7))) << "J_uv_params, camera " << c;
      // d distorted / d undistorted normalised coordinates
      const Eigen::Vector2d xn(X.x() / X.z(), X.y() / X.z());
      Eigen::Matrix2d J_xd_x;
      (void)cam.distort(xn, &J_xd_x);
      const auto f_d = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return cam.distort(x.head<2>()); };
      EXPECT_TRUE(jacobian_matches(J_xd_x, numdiff(f_d, xn, 1e-7))) << "J_xd_x, camera " << c;
      // d point / d (u, v, depth) of the back-projection
      const Eigen::Vector2d uv = cam.project(X);
      Eigen::Matrix3d J_X_uvd;
      const auto back = cam.backproject(uv, X.z(), &J_X_uvd);
      ASSERT_TRUE(back.has_value());
      EXPECT_TRUE(near(*back, X, 1e-9 * X.z()));
      const auto f_b = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
        return cam.backproject(q.head<2>(), q[2]).value();
      };
      EXPECT_TRUE(jacobian_matches(J_X_uvd, numdiff(f_b, Eigen::Vector3d(uv.x(), uv.y(), X.z()), 1e-6), 1e-5))
          << "J_X_uvd, camera " << c;
    }
  }
}

// undistort ∘ distort over the whole image (every 4th pixel) of cameras whose distortion is
// monotone over the image: the ray of every pixel projects back onto it, to 1e-9 px. And
// cv::undistortPoints (an independent fixed-point iteration, 200 steps) gives the same ideal
// pixel wherever its own answer is a preimage of the pixel (it does not converge everywhere
// for strong distortion: the share where it does is printed).
TEST(CameraPinhole, UndistortRoundTripOverTheImage) {
  Rng rng(15);
  int cams = 0;
  double worst = 0, worst_cv = 0;
  long pixels = 0, cv_converged = 0, cv_compared = 0;
  while (cams < 12) {
    const PinholeCamerad cam = rng.camera(true, cams % 3 == 0 ? rng.uniform(-2, 2) : 0.0);
    if (!monotone_over_image(cam)) continue;
    ++cams;
    std::vector<cv::Point2d> grid, ideal_cv;
    for (int v = 0; v < cam.height(); v += 4)
      for (int u = 0; u < cam.width(); u += 4) grid.emplace_back(u, v);
    if (cam.skew() == 0)
      cv::undistortPoints(grid, ideal_cv, K_of(cam), D_of(cam), cv::noArray(), K_of(cam),
                          cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-15));
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const Eigen::Vector2d uv(grid[i].x, grid[i].y);
      const auto ray = cam.ray(uv);
      ASSERT_TRUE(ray.has_value()) << "camera " << cams << " pixel " << uv.transpose();
      EXPECT_EQ((*ray)(2), 1.0);
      const double e = max_abs_diff(cam.project(*ray), uv);
      worst = std::fmax(worst, e);
      ASSERT_LE(e, 1e-9) << "camera " << cams << " pixel " << uv.transpose();
      ++pixels;
      if (cam.skew() != 0) continue;
      ++cv_compared;
      const Eigen::Vector2d ocv(ideal_cv[i].x, ideal_cv[i].y);
      const Eigen::Vector3d ocv_ray((ocv.x() - cam.cx()) / cam.fx(), (ocv.y() - cam.cy()) / cam.fy(), 1);
      if (!(max_abs_diff(cam.project(ocv_ray), uv) <= 1e-6)) continue;  // OpenCV did not converge here
      ++cv_converged;
      const auto ideal = cam.undistort_pixel(uv);
      ASSERT_TRUE(ideal.has_value());
      worst_cv = std::fmax(worst_cv, max_abs_diff(*ideal, ocv));
    }
  }
  std::cout << "[figures] undistort round trip over " << pixels << " pixels of 12 cameras: max " << worst
            << " px; vs cv::undistortPoints where it converged (" << cv_converged << " of " << cv_compared
            << " pixels): max " << worst_cv << " px\n";
  EXPECT_LE(worst_cv, 1e-6);
  EXPECT_GT(cv_converged, cv_compared / 2);
}

// Beyond the fold of a strong barrel distortion (k1 = −0.5: r (1 − 0.5 r²) peaks at r = 0.816)
// a point is mapped back into the image: project() gives a pixel there, visible() refuses it,
// and undistort() of that pixel returns the ray on the monotone side, not the folded one.
TEST(CameraPinhole, InImageVisibilityAndTheDistortionFold) {
  const PinholeCamerad cam(640, 480, {400, 400, 319.5, 239.5}, {-0.5, 0, 0, 0, 0});
  const Eigen::Vector3d folded(1.3, 0, 1);  // r = 1.3 -> r_d = 1.3 (1 - 0.845) = 0.2015
  const Eigen::Vector2d uv = cam.project(folded);
  EXPECT_NEAR(uv.x(), 319.5 + 400 * 1.3 * (1 - 0.5 * 1.69), 1e-9);
  EXPECT_TRUE(cam.in_image(uv));
  EXPECT_FALSE(cam.visible(folded));
  const auto ray = cam.ray(uv);
  ASSERT_TRUE(ray.has_value());
  EXPECT_LT((*ray)(0), 0.816);  // the preimage on the monotone side
  EXPECT_TRUE(near(cam.project(*ray), uv, 1e-9));
  // distorted radius beyond the peak r_d = 0.544: no ray at all
  EXPECT_FALSE(cam.ray(cam.pixel_from_normalised({0.6, 0})).has_value());
  // in front, in the image
  EXPECT_TRUE(cam.visible({0.1, -0.1, 2}));
  EXPECT_FALSE(cam.visible({0.1, -0.1, -2}));  // behind
  EXPECT_FALSE(cam.visible({0.1, 0, 0}));       // in the camera plane
  // in_image: the pixel centres' extent, shrunk by the border
  EXPECT_TRUE(cam.in_image({0, 0}));
  EXPECT_TRUE(cam.in_image({639, 479}));
  EXPECT_FALSE(cam.in_image({639.01, 100}));
  EXPECT_FALSE(cam.in_image({-0.01, 100}));
  EXPECT_TRUE(cam.in_image({-0.5, -0.5}, -0.5));
  EXPECT_FALSE(cam.in_image({5, 5}, 6));
  EXPECT_FALSE(cam.in_image({std::nan(""), 5}));
  // OpenCV's pixel convention: the principal ray hits (cx, cy) exactly
  EXPECT_TRUE(near(cam.project({0, 0, 3}), Eigen::Vector2d(319.5, 239.5), 0));
  // no distortion: undistort is the identity, and NaN has no ray
  const PinholeCamerad plain(640, 480, {400, 400, 319.5, 239.5});
  EXPECT_TRUE(near(*plain.undistort({0.3, -0.2}), Eigen::Vector2d(0.3, -0.2), 0));
  EXPECT_FALSE(cam.undistort({std::nan(""), 0}).has_value());
}

TEST(CameraPinhole, BadInputThrowsWithAClearMessage) {
  const Intrinsics<double> k{500, 500, 319.5, 239.5};
  EXPECT_EQ(message_of([&] { return PinholeCamerad(640, 480, {-500, 500, 319.5, 239.5}); }),
            "camera::PinholeCamera: focal length fx must be finite and > 0 (-500.000000)");
  EXPECT_EQ(message_of([&] { return PinholeCamerad(640, 480, {500, 0, 319.5, 239.5}); }),
            "camera::PinholeCamera: focal length fy must be finite and > 0 (0.000000)");
  EXPECT_EQ(message_of([&] { return PinholeCamerad(640, 480, {500, 500, std::nan(""), 239.5}); }),
            "camera::PinholeCamera: principal point cx is not finite (nan)");
  EXPECT_EQ(message_of([&] { return PinholeCamerad(640, 480, {500, 500, 319.5, 239.5, INFINITY}); }),
            "camera::PinholeCamera: skew is not finite (inf)");
  EXPECT_EQ(message_of([&] { return PinholeCamerad(0, 480, k); }),
            "camera::PinholeCamera: image width and height must be > 0 (0x480)");
  EXPECT_EQ(message_of([&] { return PinholeCamerad(640, -1, k); }),
            "camera::PinholeCamera: image width and height must be > 0 (640x-1)");
  EXPECT_EQ(message_of([&] { return PinholeCamerad(640, 480, k, {0, 0, std::nan(""), 0, 0}); }),
            "camera::PinholeCamera: distortion coefficient p1 is not finite (nan)");
  EXPECT_EQ(message_of([&] { return PinholeCameraf(640, 480, {std::nanf(""), 500.f, 319.5f, 239.5f}); }),
            "camera::PinholeCamera: focal length fx must be finite and > 0 (nan)");
  // a double focal length that overflows float
  EXPECT_THROW((void)PinholeCamerad(640, 480, {1e300, 500, 319.5, 239.5}).cast<float>(), InvalidArgument);
  const PinholeCamerad cam(640, 480, k);
  EXPECT_EQ(message_of([&] { return cam.backproject({1, 2}, -1.0); }),
            "camera::PinholeCamera::backproject: depth must be finite and > 0 (-1.000000)");
  EXPECT_THROW((void)cam.backproject({1, 2}, std::nan("")), InvalidArgument);
}
