// The one head-frame construction against binocular's
// StereoRig::from_calibration on random cv::stereoCalibrate-like rigs (slam's
// own copy is gone: slam builds its rig with camera::Rig).
#include <cmath>

#include <gtest/gtest.h>

#include "check.hpp"
#include "horopter/binocular/rig.hpp"
#include "horopter/camera.hpp"

using namespace horopter;
using namespace horopter::camera::test;
using cga::Vec3d;

TEST(CameraCrossCheck, HeadFrameEqualsBinocularConstruction) {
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
    for (const double d : {pose_diff(h.base_T_head(), bino.base_T_head()), pose_diff(h.head_T_left(), bino.head_T_left()),
                           pose_diff(h.head_T_right(), bino.head_T_right())}) {
      EXPECT_LE(d, 1e-14) << "rig " << i;
      worst = std::fmax(worst, d);
    }
    EXPECT_NEAR(h.baseline(), bino.baseline(), 1e-15);
  }
  std::cout << "[figures] camera::HeadFrame vs binocular construction: max pose difference " << worst
            << " over 40 rigs\n";
}
