#include "horopter/binocular/calibration.hpp"

#include "horopter/camera/convert.hpp"
#include "horopter/camera/stereo_calibration.hpp"

namespace horopter::binocular {

StereoRig rig_from_stereo_calibration(const cv::Mat& R, const cv::Mat& T) {
  const Motord right_T_left = camera::motor_from_opencv(R, T);
  return StereoRig::from_poses(Motord(), right_T_left.inverse());
}

StereoRig rig_from_extrinsics_file(const std::string& path) {
  const camera::StereoCalibration c = camera::read_stereo_calibration(path, {"R", "T"});
  return rig_from_stereo_calibration(c.R, c.T);
}

}  // namespace horopter::binocular
