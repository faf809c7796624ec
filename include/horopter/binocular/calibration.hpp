#pragma once
/// @file
/// StereoRig from OpenCV calibration output (compiled in src/binocular/calibration.cpp).

#include <string>

#include <opencv2/core.hpp>

#include "horopter/binocular/rig.hpp"

namespace horopter::binocular {

/// StereoRig::from_calibration with cv::Mat R (3×3, or a 3×1 Rodrigues
/// vector) and T (3×1) as cv::stereoCalibrate writes them (X_r = R X_l + T),
/// any floating depth. Throws InvalidArgument for wrong shapes or values.
StereoRig rig_from_stereo_calibration(const cv::Mat& R, const cv::Mat& T);

/// Reads R and T (keys "R", "T") from an OpenCV YAML/XML file (as
/// cv::FileStorage writes them, e.g. extrinsics.yml of the stereo_calib
/// sample). Throws IoError when the file or a key is missing.
StereoRig rig_from_extrinsics_file(const std::string& path);

}  // namespace horopter::binocular
