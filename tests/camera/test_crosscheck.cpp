// The one head-frame construction against the two it replaces: binocular's
// StereoRig::from_calibration (before it was moved onto camera::HeadFrame) and
// slam's StereoRig::from_calibration (an independent Eigen implementation), on
// random cv::stereoCalibrate-like rigs.
#include <cmath>

#include <gtest/gtest.h>

#include "check.hpp"
#include "horopter/binocular/rig.hpp"
#include "horopter/camera.hpp"
#include "horopter/slam/camera.hpp"

using namespace horopter;
using namespace horopter::camera::test;
using cga::Vec3d;

TEST(CameraCrossCheck, HeadFrameEqualsBinocularAndSlamConstructions) {
  Rng rng(51);
  double worst = 0;
  for (int i = 0; i < 40; ++i) {
    // right camera B to the right (±5 mm off axis), turned inward plus a random small rotation
    const double b = rng.uniform(0.03, 0.53);
    const auto left_R_right = cga::rotor(rng.unit3(), rng.uniform(0, 0.1)) * cga::rotor(Vec3d{0, 1, 0}, -rng.uniform(0.02, 0.32));
    const Vec3d rc{b, rng.uniform(-0.005, 0.005), rng.uniform(-0.005, 0.005)};
    const Eigen::Matrix3d R = cga::to_eigen(left_R_right.inverse().matrix());
    const Eigen::Vector3d T = -R * cga::to_eigen(rc);

    const auto h = camera::HeadFramed::from_stereo_calibration(R, T);
    const auto bino = binocular::StereoRig::from_calibration(R, T);
    const slam::CameraModel cam;
    const auto sl = slam::StereoRig::from_calibration(cam, cam, R, T);

    const auto slam_motor = [](const slam::Pose& p) { return camera::motor_from_rotation<double>(p.R, p.t); };
    for (const double d : {pose_diff(h.base_T_head(), bino.base_T_head()), pose_diff(h.head_T_left(), bino.head_T_left()),
                           pose_diff(h.head_T_right(), bino.head_T_right()),
                           pose_diff(h.head_T_left(), slam_motor(sl.head_T_left)),
                           pose_diff(h.head_T_right(), slam_motor(sl.head_T_right))}) {
      EXPECT_LE(d, 1e-14) << "rig " << i;
      worst = std::fmax(worst, d);
    }
    EXPECT_NEAR(h.baseline(), bino.baseline(), 1e-15);
  }
  std::cout << "[figures] camera::HeadFrame vs binocular and slam constructions: max pose difference " << worst
            << " over 40 rigs\n";
}
