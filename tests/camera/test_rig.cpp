// HeadFrame and Rig: the head-frame construction against its definition and
// against cv::stereoRectify, multi-camera rigs with per-frame vergence, bad input.
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "check.hpp"
#include "horopter/camera.hpp"

using namespace horopter;
using namespace horopter::camera;
using namespace horopter::camera::test;
using cga::Motord;
using cga::Vec3d;

namespace {

/// A cv::stereoCalibrate-like R, T: right camera B to the right (±5 mm off the x axis),
/// turned inward by 0.02..0.32 rad plus a random rotation of ≤ 0.1 rad.
struct StereoExtrinsics {
  Eigen::Matrix3d R;
  Eigen::Vector3d T;
  Vec3d rc;  // right centre in the left frame
};
StereoExtrinsics random_extrinsics(Rng& rng) {
  const double b = rng.uniform(0.03, 0.53);
  const auto small = cga::rotor(rng.unit3(), rng.uniform(0, 0.1));
  const auto left_R_right = small * cga::rotor(Vec3d{0, 1, 0}, -rng.uniform(0.02, 0.32));
  StereoExtrinsics e;
  e.rc = {b, rng.uniform(-0.005, 0.005), rng.uniform(-0.005, 0.005)};
  e.R = cga::to_eigen(left_R_right.inverse().matrix());  // X_r = R (X_l − rc)
  e.T = -e.R * cga::to_eigen(e.rc);
  return e;
}

double dist(const Vec3d& a, const Vec3d& b) { return cga::norm(a - b); }

const PinholeCamerad kCam(640, 480, {500, 500, 319.5, 239.5}, {-0.1, 0.02, 0, 0, 0});

}  // namespace

// The construction against its definition on 40 random stereoCalibrate-like rigs, also
// re-expressed in a base frame 1 km from the origin.
TEST(CameraHeadFrame, FromStereoCalibrationFollowsTheDefinition) {
  Rng rng(21);
  for (int i = 0; i < 40; ++i) {
    const StereoExtrinsics e = random_extrinsics(rng);
    const HeadFramed h = HeadFramed::from_stereo_calibration(e.R, e.T);
    const double B = cga::norm(e.rc);
    EXPECT_NEAR(h.baseline(), B, 1e-15);
    // origin at the egocentre, x toward RC (base = left camera: LC = 0)
    EXPECT_LT(dist(h.base_T_head().translation(), e.rc * 0.5), 1e-15);
    const auto m = h.base_T_head().rotation_matrix();
    const Vec3d x{m(0, 0), m(1, 0), m(2, 0)}, y{m(0, 1), m(1, 1), m(2, 1)}, z{m(0, 2), m(1, 2), m(2, 2)};
    EXPECT_LT(dist(x, e.rc / B), 1e-15);
    // z = normalised part of z_left + z_right orthogonal to x; y = z × x
    const Vec3d zl{0, 0, 1}, zr{e.R(2, 0), e.R(2, 1), e.R(2, 2)};  // right optical axis in the left frame = Rᵀ e3
    Vec3d s = zl + zr;
    s = cga::normalized(s - x * cga::dot(s, x));
    EXPECT_LT(dist(z, s), 1e-15);
    EXPECT_LT(dist(y, cga::cross(z, x)), 1e-15);
    EXPECT_GT(y.y, 0.9);  // down, like the cameras' y
    // the cameras in H: centres at ∓B/2 on x, and X_r = R X_l + T through the motors
    EXPECT_LT(dist(h.head_T_left().translation(), Vec3d{-B / 2, 0, 0}), 1e-15);
    EXPECT_LT(dist(h.head_T_right().translation(), Vec3d{B / 2, 0, 0}), 1e-15);
    const Vec3d Xl{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.5, 5)};
    const Vec3d Xr = (h.head_T_right().inverse() * h.head_T_left()).transform(Xl);
    EXPECT_TRUE(near(cga::to_eigen(Xr), e.R * cga::to_eigen(Xl) + e.T, 1e-14));
    // the same rig in a base frame far from the origin: the same head-frame poses
    const Motord world_T_left = rng.motor(1000.0);
    const HeadFramed far = HeadFramed::from_poses(world_T_left, world_T_left * h.base_T_right());
    // (relative 1e-14 of the 1 km distance the construction sees)
    EXPECT_LT(pose_diff(far.head_T_left(), h.head_T_left()), 1e-11);
    EXPECT_LT(pose_diff(far.head_T_right(), h.head_T_right()), 1e-11);
    EXPECT_NEAR(far.baseline(), B, 1e-12);
  }
}

// Independent truth: cv::stereoRectify puts both centres on its rectified x axis, which
// must therefore be H's x axis, and places RC at +B on it (P2).
TEST(CameraHeadFrame, XAxisEqualsStereoRectifyBaselineAxis) {
  Rng rng(22);
  double worst = 0;
  for (int i = 0; i < 30; ++i) {
    const StereoExtrinsics e = random_extrinsics(rng);
    const HeadFramed h = head_frame_from_opencv(cv::Mat(cv::Matx33d(e.R.data()).t()), cv::Mat(cv::Vec3d(e.T.data())));
    cv::Mat K1, D1;
    to_opencv(kCam, K1, D1);
    cv::Mat R1, R2, P1, P2, Q;
    cv::Matx33d Rcv;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Rcv(r, c) = e.R(r, c);
    cv::stereoRectify(K1, D1, K1, D1, cv::Size(640, 480), Rcv, cv::Vec3d(e.T.x(), e.T.y(), e.T.z()), R1, R2, P1, P2,
                      Q);
    const auto m = h.base_T_head().rotation_matrix();
    const Eigen::Vector3d x_rect(R1.at<double>(0, 0), R1.at<double>(0, 1), R1.at<double>(0, 2));
    const double ex = max_abs_diff(Eigen::Vector3d(m(0, 0), m(1, 0), m(2, 0)), x_rect);
    worst = std::fmax(worst, ex);
    EXPECT_LE(ex, 1e-9);
    EXPECT_NEAR(-P2.at<double>(0, 3) / P2.at<double>(0, 0), h.baseline(), 1e-9);
  }
  std::cout << "[figures] |x_H - x_rect| over 30 rigs: max " << worst << "\n";
}

// A wide + narrow camera per eye (the narrow 3 cm above, as in Ude & Asfour's head and the
// sim's foveation scene); per-frame vergence set from joint angles by the caller.
TEST(CameraRig, WideAndNarrowPerEyeWithVergence) {
  const double B = 0.12;
  const PinholeCamerad wide(640, 480, {400, 400, 319.5, 239.5});
  const PinholeCamerad narrow(640, 480, {1600, 1600, 319.5, 239.5});
  const auto head_T_eye = [&](camera::Eye e, double v) {
    return e == camera::Eye::Left ? Motord(cga::rotor(Vec3d{0, 1, 0}, v), Vec3d{-B / 2, 0, 0})
                                  : Motord(cga::rotor(Vec3d{0, 1, 0}, -v), Vec3d{B / 2, 0, 0});
  };
  const Motord eye_T_narrow(cga::Rotor<double>(), Vec3d{0, -0.03, 0});
  Rigd rig(RigCamera<double>{"left_wide", camera::Eye::Left, wide, head_T_eye(camera::Eye::Left, 0)},
           RigCamera<double>{"right_wide", camera::Eye::Right, wide, head_T_eye(camera::Eye::Right, 0)});
  EXPECT_EQ(rig.add_camera({"left_narrow", camera::Eye::Left, narrow, head_T_eye(camera::Eye::Left, 0) * eye_T_narrow}),
            2u);
  EXPECT_EQ(rig.add_camera({"right_narrow", camera::Eye::Right, narrow,
                            head_T_eye(camera::Eye::Right, 0) * eye_T_narrow}),
            3u);
  EXPECT_EQ(rig.size(), 4u);
  EXPECT_EQ(rig.cameras_of(camera::Eye::Left), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(rig.cameras_of(camera::Eye::Right), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(rig.index("right_narrow"), 3u);
  EXPECT_FALSE(rig.find("nose").has_value());
  EXPECT_EQ(rig.camera("left_narrow").model.fx(), 1600);
  EXPECT_EQ(rig.left().name, "left_wide");
  EXPECT_EQ(rig.right().name, "right_wide");
  EXPECT_NEAR(rig.baseline(), B, 1e-15);
  // the wide cameras' head frame is the rig's H
  EXPECT_LT(pose_diff(rig.head_frame().base_T_head(), Motord()), 1e-15);

  // verge on a point 0.9 m ahead: the caller sets every pose from the joint angle
  const double v = std::atan2(B / 2, 0.9);
  std::vector<Motord> poses;
  for (std::size_t i = 0; i < rig.size(); ++i) {
    const auto e = rig.camera(i).eye;
    poses.push_back(i < 2 ? head_T_eye(e, v) : head_T_eye(e, v) * eye_T_narrow);
  }
  rig.set_head_T_cameras(poses);
  // both wide optical axes pass through (0, 0, 0.9); H is unchanged by vergence about y
  for (std::size_t i : {0u, 1u}) {
    const Motord& m = rig.camera(i).head_T_camera;
    const Vec3d a = m.rotor().rotate(Vec3d{0, 0, 1}), c = m.translation();
    EXPECT_LT(cga::norm(cga::cross(a, Vec3d{0, 0, 0.9} - c)), 1e-15);
    EXPECT_TRUE(near(rig.camera(i).model.project(cga::to_eigen(m.inverse().transform(Vec3d{0, 0, 0.9}))),
                     Eigen::Vector2d(319.5, 239.5), 1e-12));
  }
  EXPECT_LT(pose_diff(rig.head_frame().base_T_head(), Motord()), 1e-15);
  // the narrow camera stays 3 cm above the wide one of its eye
  const Motord wide_T_narrow = rig.camera_T_camera(0, 2);
  EXPECT_LT(dist(wide_T_narrow.translation(), Vec3d{0, -0.03, 0}), 1e-15);
  // right_T_left = cv::stereoCalibrate's R, T of the wide pair
  const Motord r_T_l = rig.right_T_left();
  EXPECT_LT(dist(r_T_l.transform(Vec3d{0, 0, 0}),
                 rig.right().head_T_camera.inverse().transform(rig.left().head_T_camera.translation())),
            1e-15);
}

TEST(CameraRig, FactoriesAgree) {
  Rng rng(23);
  for (int i = 0; i < 20; ++i) {
    const StereoExtrinsics e = random_extrinsics(rng);
    const Rigd a = Rigd::from_stereo_calibration(kCam, kCam, e.R, e.T);
    const Motord r_T_l = motor_from_rotation<double>(e.R, e.T);
    const Rigd b = Rigd::from_right_T_left(kCam, kCam, r_T_l);
    const Motord world_T_left = rng.motor(5.0);
    const Rigd c = Rigd::from_poses(kCam, world_T_left, kCam, world_T_left * r_T_l.inverse());
    for (const Rigd* r : {&b, &c}) {  // c went through a base frame up to 5 m away: 1e-13 = 2e-14 relative
      EXPECT_LT(pose_diff(r->left().head_T_camera, a.left().head_T_camera), 1e-13);
      EXPECT_LT(pose_diff(r->right().head_T_camera, a.right().head_T_camera), 1e-13);
    }
    EXPECT_LT(pose_diff(a.right_T_left(), r_T_l) , 1e-14);
    // float rig: the same construction in float
    const Rigf f = Rigf::from_stereo_calibration(kCam.cast<float>(), kCam.cast<float>(), e.R.cast<float>(),
                                                 e.T.cast<float>());
    const auto as_double = [](const cga::Motorf& m) {
      std::array<double, 8> c{};
      for (int k = 0; k < 8; ++k) c[static_cast<std::size_t>(k)] = m[k];
      // float coefficients are unit to float precision only: restore M M~ = 1 in double before comparing
      return orthogonalize(Motord(Motord::Base(c)));
    };
    EXPECT_LT(pose_diff(as_double(f.left().head_T_camera), a.left().head_T_camera), 2e-6);
    EXPECT_LT(pose_diff(as_double(f.right().head_T_camera), a.right().head_T_camera), 2e-6);
  }
}

TEST(CameraRig, BadInputThrowsWithAClearMessage) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_EQ(message_of([&] { (void)HeadFramed::from_stereo_calibration(I, Eigen::Vector3d::Zero()); }),
            "camera::HeadFrame::from_poses: coincident camera centres (the baseline is zero) ((0, 0, 0) (0, 0, "
            "0))");
  EXPECT_EQ(message_of([&] { (void)HeadFramed::from_stereo_calibration(2.0 * I, Eigen::Vector3d(-0.1, 0, 0)); }),
            "camera::HeadFrame::from_stereo_calibration: R is not a rotation matrix (|R R^T - I| = 3, det R = "
            "8)");
  Eigen::Matrix3d reflection = I;
  reflection(0, 0) = -1;
  EXPECT_EQ(message_of([&] { (void)HeadFramed::from_stereo_calibration(reflection, Eigen::Vector3d(-0.1, 0, 0)); }),
            "camera::HeadFrame::from_stereo_calibration: R is not a rotation matrix (|R R^T - I| = 0, det R = "
            "-1)");
  Eigen::Matrix3d nan_R = I;
  nan_R(1, 2) = std::nan("");
  EXPECT_EQ(message_of([&] { (void)HeadFramed::from_stereo_calibration(nan_R, Eigen::Vector3d(-0.1, 0, 0)); }),
            "camera::HeadFrame::from_stereo_calibration: R is not finite");
  EXPECT_EQ(message_of([&] { (void)HeadFramed::from_stereo_calibration(I, Eigen::Vector3d(std::nan(""), 0, 0)); }),
            "camera::HeadFrame::from_stereo_calibration: T is not finite");
  // optical axes whose sum lies along the baseline: both cameras look along ±x... summing to x
  const Motord look_x(cga::rotor(Vec3d{0, 1, 0}, std::numbers::pi / 2));
  EXPECT_NE(message_of([&] { (void)HeadFramed::from_poses(look_x, Motord(look_x.rotor(), Vec3d{1, 0, 0})); })
                .find("the optical axes give no forward direction"),
            std::string::npos);
  // a scaled motor is not a rigid motion
  const Motord scaled(Motord::Base(Motord(cga::Rotor<double>(), Vec3d{1, 0, 0}) * 2.0));
  EXPECT_NE(message_of([&] { (void)HeadFramed::from_poses(Motord(), scaled); })
                .find("camera::HeadFrame::from_poses: base_T_right is not a rigid motion"),
            std::string::npos);

  const Motord l(cga::Rotor<double>(), Vec3d{-0.06, 0, 0}), r(cga::Rotor<double>(), Vec3d{0.06, 0, 0});
  using Cam = RigCamera<double>;
  EXPECT_EQ(message_of([&] { Rigd(Cam{"a", camera::Eye::Right, kCam, l}, Cam{"b", camera::Eye::Right, kCam, r}); }),
            "camera::Rig: the primary left camera must be on the left eye (a)");
  EXPECT_EQ(message_of([&] { Rigd(Cam{"a", camera::Eye::Left, kCam, l}, Cam{"a", camera::Eye::Right, kCam, r}); }),
            "camera::Rig: two cameras with the same name (a)");
  EXPECT_EQ(message_of([&] { Rigd(Cam{"", camera::Eye::Left, kCam, l}, Cam{"b", camera::Eye::Right, kCam, r}); }),
            "camera::Rig: a camera needs a name");
  EXPECT_NE(message_of([&] { Rigd(Cam{"a", camera::Eye::Left, kCam, l}, Cam{"b", camera::Eye::Right, kCam, l}); })
                .find("coincident camera centres"),
            std::string::npos);
  Rigd rig(Cam{"left", camera::Eye::Left, kCam, l}, Cam{"right", camera::Eye::Right, kCam, r});
  EXPECT_EQ(message_of([&] { (void)rig.camera(7); }), "camera::Rig::camera: camera index out of range (7 of 2)");
  EXPECT_EQ(message_of([&] { (void)rig.index("nose"); }), "camera::Rig::index: no camera of that name (nose)");
  // a failed per-frame update changes nothing
  const Motord before = rig.right().head_T_camera;
  EXPECT_NE(message_of([&] { rig.set_head_T_camera(1, l); }).find("coincident"), std::string::npos);
  EXPECT_NE(message_of([&] { rig.set_head_T_camera(1, scaled); }).find("is not a rigid motion"), std::string::npos);
  const std::vector<Motord> two_bad{l, Motord(cga::Rotor<double>(), Vec3d{std::nan(""), 0, 0})};
  EXPECT_EQ(message_of([&] { rig.set_head_T_cameras(two_bad); }),
            "camera::Rig::set_head_T_cameras: head_T_camera of 'right' is not finite");
  EXPECT_EQ(message_of([&] { rig.set_head_T_cameras(std::vector<Motord>{l}); }),
            "camera::Rig::set_head_T_cameras: need one pose per camera (1 for 2)");
  EXPECT_EQ(pose_diff(rig.right().head_T_camera, before), 0.0);
  EXPECT_EQ(pose_diff(rig.left().head_T_camera, l), 0.0);
}

// Cameras in any order (as a scene file lists them): the primary pair is the first camera
// of each eye unless given, and a rig without a camera on an eye is refused.
TEST(CameraRig, CamerasInAnyOrder) {
  const Motord l(cga::Rotor<double>(), Vec3d{-0.06, 0, 0}), r(cga::Rotor<double>(), Vec3d{0.06, 0, 0});
  const Motord up(cga::Rotor<double>(), Vec3d{0, -0.03, 0});
  using Cam = RigCamera<double>;
  const std::vector<Cam> cams{{"left_narrow", camera::Eye::Left, kCam, l * up},
                              {"right_narrow", camera::Eye::Right, kCam, r * up},
                              {"left", camera::Eye::Left, kCam, l},
                              {"right", camera::Eye::Right, kCam, r}};
  const Rigd first(cams);
  EXPECT_EQ(first.left_index(), 0u);
  EXPECT_EQ(first.right_index(), 1u);
  const Rigd chosen(cams, 2, 3);
  EXPECT_EQ(chosen.left().name, "left");
  EXPECT_EQ(chosen.right().name, "right");
  EXPECT_NEAR(chosen.baseline(), 0.12, 1e-15);
  EXPECT_LT(pose_diff(chosen.head_frame().base_T_head(), Motord()), 1e-15);
  EXPECT_LT(pose_diff(first.head_frame().base_T_head(), Motord(cga::Rotor<double>(), Vec3d{0, -0.03, 0})), 1e-15);
  EXPECT_EQ(message_of([&] { Rigd(cams, 1, 3); }),
            "camera::Rig: the primary left camera must be on the left eye (right_narrow)");
  EXPECT_EQ(message_of([&] { Rigd(cams, 0, 9); }), "camera::Rig: primary camera index out of range (9 of 4)");
  EXPECT_EQ(message_of([&] { Rigd(std::vector<Cam>{cams[0], cams[2]}); }), "camera::Rig: no camera on the right eye");
}
