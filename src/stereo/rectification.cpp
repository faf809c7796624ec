#include "horopter/stereo/rectification.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"

namespace horopter::stereo {

Rectification make_rectification(const StereoCalibration& calib, double alpha) {
  stereo::validate(calib);
  if (!calib.image_size)
    throw InvalidArgument("make_rectification: the calibration has no image size (resolve_image_size)");
  Rectification r;
  r.size = *calib.image_size;
  if (calib.has_rectification()) {
    r.R1 = calib.R1.clone();
    r.R2 = calib.R2.clone();
    r.P1 = calib.P1.clone();
    r.P2 = calib.P2.clone();
    r.Q = calib.Q.clone();
  } else {
    cv::stereoRectify(calib.M1, calib.D1, calib.M2, calib.D2, r.size, calib.R, calib.T, r.R1,
                      r.R2, r.P1, r.P2, r.Q, cv::CALIB_ZERO_DISPARITY, alpha);
  }
  cv::initUndistortRectifyMap(calib.M1, calib.D1, r.R1, r.P1, r.size, CV_32FC1, r.map1x, r.map1y);
  cv::initUndistortRectifyMap(calib.M2, calib.D2, r.R2, r.P2, r.size, CV_32FC1, r.map2x, r.map2y);
  return r;
}

std::pair<cv::Mat, cv::Mat> rectify_pair(const Rectification& rect, const cv::Mat& left,
                                         const cv::Mat& right) {
  if (left.empty() || right.empty()) throw InvalidArgument("rectify_pair: an image of the pair is empty");
  if (left.size() != rect.size || right.size() != rect.size)
    throw InvalidArgument("rectify_pair: the pair does not have the rectification's image size");
  std::pair<cv::Mat, cv::Mat> out;
  cv::remap(left, out.first, rect.map1x, rect.map1y, cv::INTER_LINEAR);
  cv::remap(right, out.second, rect.map2x, rect.map2y, cv::INTER_LINEAR);
  return out;
}

std::vector<cv::Point2f> rectify_points(const StereoCalibration& calib, const Rectification& rect,
                                        int camera, const std::vector<cv::Point2f>& points) {
  if (camera != 0 && camera != 1) throw InvalidArgument("rectify_points: camera must be 0 (left) or 1 (right)");
  std::vector<cv::Point2f> out;
  if (points.empty()) return out;
  if (camera == 0)
    cv::undistortPoints(points, out, calib.M1, calib.D1, rect.R1, rect.P1);
  else
    cv::undistortPoints(points, out, calib.M2, calib.D2, rect.R2, rect.P2);
  return out;
}

}  // namespace horopter::stereo
