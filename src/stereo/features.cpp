#include "horopter/stereo/features.hpp"

#include <string>

#include <opencv2/imgproc.hpp>

#include "horopter/detail/grey.hpp"
#include "horopter/error.hpp"

namespace horopter::stereo {
namespace {

cv::Mat grey_roi(const cv::Mat& image, const cv::Rect& roi, const std::string& function) {
  const cv::Mat g = horopter::detail::to_grey(image, function);
  if (roi.width <= 0 || roi.height <= 0)
    throw InvalidArgument(function + ": the region of interest is empty", {},
                          std::to_string(roi.width) + "x" + std::to_string(roi.height));
  if ((roi & cv::Rect(0, 0, image.cols, image.rows)) != roi)
    throw InvalidArgument(function + ": the region of interest is not inside the image", {},
                          std::to_string(roi.x) + "," + std::to_string(roi.y) + " " +
                              std::to_string(roi.width) + "x" + std::to_string(roi.height));
  if (g.depth() != CV_8U) throw InvalidArgument(function + ": the image must be 8-bit");
  return g(roi);
}

}  // namespace

std::vector<cv::Point2f> canny_points(const cv::Mat& image, const cv::Rect& roi,
                                      const CannyParams& p) {
  cv::Mat g = grey_roi(image, roi, "canny_points");
  cv::Mat edges;
  cv::Canny(g, edges, p.low, p.high, p.aperture, p.l2_gradient);
  std::vector<cv::Point2f> pts;
  for (int y = 0; y < edges.rows; ++y) {
    const uchar* e = edges.ptr<uchar>(y);
    for (int x = 0; x < edges.cols; ++x)
      if (e[x]) pts.emplace_back(static_cast<float>(x + roi.x), static_cast<float>(y + roi.y));
  }
  return pts;
}

std::vector<cv::Point2f> shi_tomasi_corners(const cv::Mat& image, const cv::Rect& roi,
                                            const CornerParams& p) {
  cv::Mat g = grey_roi(image, roi, "shi_tomasi_corners");
  if (p.max_corners <= 0) throw InvalidArgument("shi_tomasi_corners: max_corners must be positive", {}, std::to_string(p.max_corners));
  std::vector<cv::Point2f> pts;
  cv::goodFeaturesToTrack(g, pts, p.max_corners, p.quality, p.min_distance, cv::noArray(),
                          p.block_size, false);
  for (auto& q : pts) q += cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
  return pts;
}

}  // namespace horopter::stereo
