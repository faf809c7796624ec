// The calibration the sim writes loads in the stereo module's reader.
#include <filesystem>

#include <gtest/gtest.h>

#include "horopter/sim.hpp"
#include "horopter/stereo/calibration.hpp"
#include "sim_test_scene.hpp"

TEST(SimStereo, CalibrationLoadsInStereoModule) {
  using namespace horopter::sim;
  const SimulationSpec spec = parse_scene(sim_test::small_scene(), "t", ".");
  const auto dir = std::filesystem::temp_directory_path() / ("horopter_sim_stereo_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  JointAngles q;
  q.vergence_left = q.vergence_right = 0.02;
  const horopter::camera::StereoCalibration c = stereo_calibration(spec, 0, 1, q);
  write_stereo_calibration((dir / "calib.yml").string(), c);
  const horopter::stereo::StereoCalibration s = horopter::stereo::read_calibration(dir / "calib.yml");
  horopter::stereo::validate(s);
  ASSERT_TRUE(s.image_size.has_value());
  EXPECT_EQ(*s.image_size, cv::Size(160, 120));
  EXPECT_NEAR(s.M1.at<double>(0, 0), 130, 1e-12);
  EXPECT_NEAR(s.M2.at<double>(0, 2), 80.5, 1e-12);
  EXPECT_NEAR(s.D1.at<double>(0, 0), -0.05, 1e-15);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.T.at<double>(i), c.T.at<double>(i), 1e-15);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(s.R.at<double>(i, j), c.R.at<double>(i, j), 1e-15);
  }
  std::filesystem::remove_all(dir);
}
