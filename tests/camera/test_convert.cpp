// Conversions to and from OpenCV and Eigen: values, conventions (x_a = R x_b + t is
// a_T_b), both signs of a rotor, rotations near π, and the refused inputs.
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "check.hpp"
#include "horopter/camera.hpp"

using namespace horopter;
using namespace horopter::camera;
using namespace horopter::camera::test;
using cga::Motord;
using cga::Vec3d;

TEST(CameraConvert, IntrinsicsToAndFromOpenCv) {
  const PinholeCamerad cam(1280, 720, {910.5, 905.25, 641.3, 359.8}, {-0.21, 0.05, 0.001, -0.0007, -0.004});
  cv::Mat K, D;
  to_opencv(cam, K, D);
  EXPECT_EQ(K.type(), CV_64F);
  EXPECT_EQ(D.type(), CV_64F);
  EXPECT_EQ(D.rows, 1);
  EXPECT_EQ(D.cols, 5);
  EXPECT_EQ(cv::norm(K, cv::Mat(cv::Matx33d(910.5, 0, 641.3, 0, 905.25, 359.8, 0, 0, 1)), cv::NORM_INF), 0);
  EXPECT_EQ(D.at<double>(0, 0), -0.21);
  EXPECT_EQ(D.at<double>(0, 4), -0.004);
  EXPECT_EQ(camera_from_opencv(K, D, cv::Size(1280, 720)), cam);
  EXPECT_EQ(camera_from_opencv(camera_matrix(cam), distortion_coefficients(cam), cv::Size(1280, 720)), cam);
  // float matrices, a column vector, 4 / 8 / 14 coefficients with zeros beyond k3, no D at all
  cv::Mat Kf, Dcol;
  K.convertTo(Kf, CV_32F);
  EXPECT_NEAR(camera_from_opencv(Kf, D.t(), cv::Size(1280, 720)).fx(), 910.5, 1e-4);
  cv::Mat D4 = D.colRange(0, 4).clone(), D8 = cv::Mat::zeros(1, 8, CV_64F), D14 = cv::Mat::zeros(14, 1, CV_64F);
  D.copyTo(D8.colRange(0, 5));
  EXPECT_EQ(camera_from_opencv(K, D4, cv::Size(1280, 720)).distortion().k3, 0.0);
  EXPECT_EQ(camera_from_opencv(K, D8, cv::Size(1280, 720)), cam);
  EXPECT_FALSE(camera_from_opencv(K, D14, cv::Size(1280, 720)).has_distortion());
  EXPECT_FALSE(camera_from_opencv(K, cv::Mat(), cv::Size(1280, 720)).has_distortion());
  // K(0,1) is read as the skew γ
  cv::Mat Ks = K.clone();
  Ks.at<double>(0, 1) = 1.5;
  EXPECT_EQ(camera_from_opencv(Ks, D, cv::Size(1280, 720)).skew(), 1.5);
}

TEST(CameraConvert, RefusedIntrinsics) {
  const PinholeCamerad skewed(640, 480, {500, 500, 319.5, 239.5, 0.75});
  cv::Mat K, D;
  EXPECT_EQ(message_of([&] { to_opencv(skewed, K, D); }),
            "camera::to_opencv: a camera with skew has no OpenCV form (OpenCV's K has K(0,1) = 0) (0.750000)");
  EXPECT_EQ(message_of([&] { (void)camera_matrix(skewed); }),
            "camera::camera_matrix: a camera with skew has no OpenCV form (OpenCV's K has K(0,1) = 0) ("
            "0.750000)");
  EXPECT_TRUE(K.empty());
  const cv::Mat good = cv::Mat(cv::Matx33d(500, 0, 319.5, 0, 500, 239.5, 0, 0, 1));
  cv::Mat D8 = cv::Mat::zeros(1, 8, CV_64F);
  D8.at<double>(0, 5) = 0.01;
  EXPECT_EQ(message_of([&] { (void)camera_from_opencv(good, D8, cv::Size(640, 480)); }),
            "camera::camera_from_opencv: only k1 k2 p1 p2 k3 are supported; a further coefficient is non-zero ("
            "k4 = 0.010000)");
  EXPECT_EQ(message_of([&] { (void)camera_from_opencv(good, cv::Mat::zeros(1, 3, CV_64F), cv::Size(640, 480)); }),
            "camera::camera_from_opencv: D must be 1xN or Nx1 with N in {4, 5, 8, 12, 14} (1x3x1)");
  cv::Mat bad = good.clone();
  bad.at<double>(2, 2) = 2;
  EXPECT_NE(message_of([&] { (void)camera_from_opencv(bad, cv::Mat(), cv::Size(640, 480)); })
                .find("camera::camera_from_opencv: K must be [fx s cx; 0 fy cy; 0 0 1]"),
            std::string::npos);
  EXPECT_EQ(message_of([&] { (void)camera_from_opencv(cv::Mat::eye(2, 2, CV_64F), cv::Mat(), cv::Size(640, 480)); }),
            "camera::camera_from_opencv: K must be 3x3 (2x2x1)");
  EXPECT_EQ(message_of([&] { (void)camera_from_opencv(cv::Mat::eye(3, 3, CV_8U), cv::Mat(), cv::Size(640, 480)); }),
            "camera::camera_from_opencv: K must be CV_32F or CV_64F (3x3x1)");
  cv::Mat nanK = good.clone();
  nanK.at<double>(0, 2) = std::nan("");
  EXPECT_EQ(message_of([&] { (void)camera_from_opencv(nanK, cv::Mat(), cv::Size(640, 480)); }),
            "camera::camera_from_opencv: K is not finite");
  cv::Mat negK = good.clone();
  negK.at<double>(0, 0) = -500;
  EXPECT_EQ(message_of([&] { (void)camera_from_opencv(negK, cv::Mat(), cv::Size(640, 480)); }),
            "camera::PinholeCamera: focal length fx must be finite and > 0 (-500.000000)");
  EXPECT_EQ(message_of([&] { (void)camera_from_opencv(good, cv::Mat(), cv::Size(0, 480)); }),
            "camera::PinholeCamera: image width and height must be > 0 (0x480)");
}

// x_a = R x_b + t is a_T_b: a point transformed by OpenCV's (R, t) and by the motor agree,
// for rotation matrices and Rodrigues vectors, at both signs of the rotor and near θ = π.
TEST(CameraConvert, PosesToAndFromOpenCvAndEigen) {
  Rng rng(31);
  for (int i = 0; i < 200; ++i) {
    const double angle = i < 20 ? std::numbers::pi - 1e-9 * i : rng.uniform(-3.14, 3.14);
    const Motord m0(cga::rotor(rng.unit3(), angle), Vec3d{rng.uniform(-50, 50), rng.uniform(-50, 50), 0.3});
    const Motord m = i % 2 ? Motord(Motord::Base(m0 * -1.0)) : m0;  // −M: the same pose
    const OpenCvPose p = to_opencv(m);
    const Vec3d xb{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    const cv::Vec3d xa = p.R * cv::Vec3d(xb.x, xb.y, xb.z) + p.t;
    EXPECT_TRUE(near(Eigen::Vector3d(xa[0], xa[1], xa[2]), cga::to_eigen(m.transform(xb)), 1e-12));
    // back, from the matrix and from the Rodrigues vector
    EXPECT_LT(pose_diff(motor_from_opencv(p.R, p.t), m), 1e-13);
    cv::Mat R, t, rvec;
    to_opencv(m, R, t);
    EXPECT_EQ(R.type(), CV_64F);
    EXPECT_EQ(t.rows, 3);
    cv::Rodrigues(R, rvec);
    EXPECT_LT(pose_diff(motor_from_opencv(rvec, t), m), i < 20 ? 1e-6 : 1e-12);  // Rodrigues loses digits at π
    EXPECT_LT(pose_diff(motor_from_opencv(rvec.t(), t.t()), m), i < 20 ? 1e-6 : 1e-12);
    // Eigen: the checked forms and cga/eigen.hpp agree
    const Eigen::Isometry3d iso = cga::to_isometry(m);
    EXPECT_LT(pose_diff(motor_from_isometry(iso), m), 1e-13);
    EXPECT_LT(pose_diff(motor_from_rotation<double>(rotation_matrix(m), cga::to_eigen(m.translation())), m), 1e-13);
    EXPECT_TRUE(near(iso * cga::to_eigen(xb), cga::to_eigen(m.transform(xb)), 1e-12));
  }
}

TEST(CameraConvert, RefusedPoses) {
  EXPECT_EQ(message_of([&] { (void)motor_from_opencv(cv::Mat(), cv::Mat::zeros(3, 1, CV_64F)); }),
            "camera::motor_from_opencv: R is empty");
  EXPECT_EQ(message_of([&] { (void)motor_from_opencv(cv::Mat::eye(2, 2, CV_64F), cv::Mat::zeros(3, 1, CV_64F)); }),
            "camera::motor_from_opencv: R must be 3x3 or a Rodrigues 3-vector (2x2x1)");
  EXPECT_EQ(message_of([&] { (void)motor_from_opencv(cv::Mat::eye(3, 3, CV_64F), cv::Mat::zeros(4, 1, CV_64F)); }),
            "camera::motor_from_opencv: t must have 3 elements (4x1x1)");
  EXPECT_EQ(message_of([&] { (void)motor_from_opencv(cv::Matx33d::eye() * 2.0, cv::Vec3d(0, 0, 0)); }),
            "camera::motor_from_opencv: R is not a rotation matrix (|R R^T - I| = 3, det R = 8)");
  EXPECT_EQ(message_of([&] { (void)motor_from_opencv(cv::Matx33d::eye(), cv::Vec3d(0, INFINITY, 0)); }),
            "camera::motor_from_opencv: t is not finite");
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear()(0, 1) = 0.1;  // a shear stored in an isometry
  EXPECT_EQ(message_of([&] { (void)motor_from_isometry(iso); }),
            "camera::motor_from_rotation: R is not a rotation matrix (|R R^T - I| = 0.1, det R = 1)");
}

TEST(CameraConvert, RigFromOpenCvStereoCalibration) {
  // right camera 0.1 m to the right, turned 0.05 rad inward: X_r = R X_l + T
  const auto left_R_right = cga::rotor(Vec3d{0, 1, 0}, -0.05);
  const Vec3d rc{0.1, 0.002, -0.001};
  const cv::Matx33d R = [&] {
    const auto m = left_R_right.inverse().matrix();
    cv::Matx33d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
    return r;
  }();
  const cv::Vec3d T = -(R * cv::Vec3d(rc.x, rc.y, rc.z));
  const cv::Mat K = cv::Mat(cv::Matx33d(500, 0, 319.5, 0, 500, 239.5, 0, 0, 1)), D = cv::Mat::zeros(1, 5, CV_64F);
  const Rigd rig = rig_from_opencv(K, D, K, D, cv::Mat(R), cv::Mat(T), cv::Size(640, 480));
  EXPECT_NEAR(rig.baseline(), cga::norm(rc), 1e-15);
  EXPECT_EQ(rig.right().model.width(), 640);
  const Vec3d xl{0.2, -0.1, 1.5};
  const cv::Vec3d xr = R * cv::Vec3d(xl.x, xl.y, xl.z) + T;
  EXPECT_TRUE(near(cga::to_eigen(rig.right_T_left().transform(xl)), Eigen::Vector3d(xr[0], xr[1], xr[2]), 1e-15));
  const HeadFramed h = head_frame_from_opencv(cv::Mat(R), cv::Mat(T));
  EXPECT_EQ(pose_diff(h.head_T_right(), rig.right().head_T_camera), 0.0);
  // another size for the right camera
  EXPECT_EQ(rig_from_opencv(K, D, K, D, cv::Mat(R), cv::Mat(T), cv::Size(640, 480), cv::Size(320, 240))
                .right()
                .model.height(),
            240);
}
