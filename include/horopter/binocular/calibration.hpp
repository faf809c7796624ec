#pragma once
/// @file
/// StereoRig from OpenCV calibration output (compiled in src/binocular/calibration.cpp),
/// through the camera module's conversions and calibration file reader.

#include <string>

#include <opencv2/core.hpp>

#include "horopter/binocular/rig.hpp"

namespace horopter::binocular {

/// StereoRig::from_calibration with cv::Mat R (3×3, or a 3-element
/// Rodrigues vector) and T (3 elements) as cv::stereoCalibrate writes them
/// (X_r = R X_l + T), any floating depth (camera::motor_from_opencv).
/// Throws InvalidArgument for wrong shapes or values.
StereoRig rig_from_stereo_calibration(const cv::Mat& R, const cv::Mat& T);

/// Reads R and T (keys "R", "T") from an OpenCV YAML/XML calibration file
/// (camera::read_stereo_calibration; e.g. extrinsics.yml of OpenCV's
/// stereo_calib sample, or a full stereo calibration). Throws IoError when
/// the file or a key is missing or malformed.
StereoRig rig_from_extrinsics_file(const std::string& path);

}  // namespace horopter::binocular
