#pragma once
/// @file
/// Points of interest inside a region of interest (Sec. 4.3): Canny edge
/// points (the paper's choice for landmark regions) and Shi-Tomasi corners.
/// Points are returned in full-image pixel coordinates, row-major order.

#include <vector>

#include <opencv2/core.hpp>

namespace horopter::stereo {

/// Parameters of canny_points().
struct CannyParams {
  double low = 50.0;    ///< hysteresis thresholds of cv::Canny
  double high = 150.0;
  int aperture = 3;
  bool l2_gradient = false;
};

/// Pixels on Canny edges inside roi of an 8-bit grey (or BGR) image.
/// @throws horopter::InvalidArgument empty image, empty ROI or ROI not inside the image.
[[nodiscard]] std::vector<cv::Point2f> canny_points(const cv::Mat& image, const cv::Rect& roi,
                                                    const CannyParams& params = {});

/// Parameters of shi_tomasi_corners() (cv::goodFeaturesToTrack).
struct CornerParams {
  int max_corners = 500;
  double quality = 0.01;
  double min_distance = 5.0;
  int block_size = 3;
};

/// Shi-Tomasi corners inside roi (integer pixel positions).
/// @throws horopter::InvalidArgument empty image, empty ROI or ROI not inside the image.
[[nodiscard]] std::vector<cv::Point2f> shi_tomasi_corners(const cv::Mat& image,
                                                          const cv::Rect& roi,
                                                          const CornerParams& params = {});

}  // namespace horopter::stereo
