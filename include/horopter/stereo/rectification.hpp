#pragma once
/// @file
/// Rectification maps (cv::stereoRectify + cv::initUndistortRectifyMap) so
/// that epipolar lines become image rows and the ZNCC search of Sec. 4.3 runs
/// along a row.

#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/stereo/calibration.hpp"

namespace horopter::stereo {

/// Remap tables of both cameras plus the rectification they implement.
struct Rectification {
  cv::Size size;
  cv::Mat map1x, map1y, map2x, map2y;  ///< CV_32FC1 remap tables
  cv::Mat R1, R2, P1, P2, Q;           ///< as cv::stereoRectify (CV_64F)
};

/// Builds the rectification of a calibration: its R1 R2 P1 P2 Q when it has
/// them, otherwise cv::stereoRectify(CALIB_ZERO_DISPARITY, alpha).
/// @throws horopter::InvalidArgument invalid calibration or no image size.
[[nodiscard]] Rectification make_rectification(const StereoCalibration& calib,
                                               double alpha = 0.0);

/// Remaps a pair (bilinear). @throws horopter::InvalidArgument wrong sizes.
[[nodiscard]] std::pair<cv::Mat, cv::Mat> rectify_pair(const Rectification& rect,
                                                       const cv::Mat& left,
                                                       const cv::Mat& right);

/// Maps points of the raw left (camera 0) or right (camera 1) image into the
/// rectified image (cv::undistortPoints with R_i, P_i).
[[nodiscard]] std::vector<cv::Point2f> rectify_points(const StereoCalibration& calib,
                                                      const Rectification& rect, int camera,
                                                      const std::vector<cv::Point2f>& points);

}  // namespace horopter::stereo
