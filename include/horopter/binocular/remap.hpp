#pragma once
/// @file
/// RetinotopicRemap: an image resampled into a "cortical" image through a 2D
/// retinotopic map (retinotopic.hpp) and back, with cv::remap tables that are
/// built once, in the constructor, for one image size, fovea, cortical size,
/// cortical window and map parameter set (compiled in
/// src/binocular/retinotopic_remap.cpp).
///
/// Pixel conventions: retinal z = (u − fovea.x) + i (v − fovea.y) (pixels,
/// y down); cortical pixel (col, row) ↔ w = u_min + (col + ½)·(u_max − u_min)/W
/// + i (v_min + (row + ½)·(v_max − v_min)/H) (pixel centres; set
/// `pixel_centres = false` for w = u_min + col·du, which is OpenCV's warpPolar
/// sampling). Cortical pixels whose inverse image is outside the domain or
/// outside the image are filled with `border_value`.

#include <atomic>
#include <complex>
#include <functional>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/binocular/retinotopic.hpp"

namespace horopter::binocular {

/// The rectangle of the w plane a cortical image shows.
struct CorticalWindow {
  double u_min = -1, u_max = 1, v_min = -1, v_max = 1;
};

class RetinotopicRemap {
 public:
  using Fn = std::function<std::complex<double>(std::complex<double>)>;

  /// Builds both tables. Throws InvalidArgument for empty sizes, an empty or
  /// non-finite window.
  RetinotopicRemap(Fn forward, Fn inverse, cv::Size image_size, cv::Point2d fovea, cv::Size cortical_size,
                   CorticalWindow window, bool pixel_centres = true);
  /// Any map of retinotopic.hpp (copied into the table builder).
  template <class Map>
  static RetinotopicRemap of(const Map& map, cv::Size image_size, cv::Point2d fovea, cv::Size cortical_size,
                             CorticalWindow window, bool pixel_centres = true) {
    return RetinotopicRemap([map](std::complex<double> z) { return map.forward(z); },
                            [map](std::complex<double> w) { return map.inverse(w); }, image_size, fovea,
                            cortical_size, window, pixel_centres);
  }
  /// The smallest window holding the forward image of every pixel centre
  /// of the image (points where forward() is NaN are ignored).
  static CorticalWindow fit_window(const Fn& forward, cv::Size image_size, cv::Point2d fovea);

  /// Cortical image of `image` (size must equal image_size(), any type
  /// cv::remap takes). Throws InvalidArgument otherwise.
  [[nodiscard]] cv::Mat to_cortical(const cv::Mat& image, int interpolation = cv::INTER_LINEAR) const;
  /// Back from a cortical image (size must equal cortical_size()).
  [[nodiscard]] cv::Mat from_cortical(const cv::Mat& cortical, int interpolation = cv::INTER_LINEAR) const;
  /// Mask (CV_8U, 255 = valid) of cortical pixels whose source lies inside
  /// the image with a margin of `margin` pixels (for bilinear sampling use 1).
  [[nodiscard]] cv::Mat cortical_valid_mask(double margin = 1.0) const;

  /// The w of a cortical pixel and the cortical pixel of a w (floating).
  [[nodiscard]] std::complex<double> w_of_pixel(double col, double row) const;
  [[nodiscard]] cv::Point2d pixel_of_w(std::complex<double> w) const;

  [[nodiscard]] cv::Size image_size() const { return image_size_; }
  [[nodiscard]] cv::Size cortical_size() const { return cortical_size_; }
  [[nodiscard]] const CorticalWindow& window() const { return window_; }
  /// Tables: for each cortical pixel the image position (CV_32F x, y), and
  /// for each image pixel the cortical position.
  [[nodiscard]] const cv::Mat& cortical_map_x() const { return cx_; }
  [[nodiscard]] const cv::Mat& cortical_map_y() const { return cy_; }
  [[nodiscard]] const cv::Mat& image_map_x() const { return ix_; }
  [[nodiscard]] const cv::Mat& image_map_y() const { return iy_; }
  /// How many table pairs have been built by any RetinotopicRemap (for
  /// checking that remapping never rebuilds them).
  static long tables_built() { return built_.load(); }

  double border_value = 0;

 private:
  cv::Size image_size_, cortical_size_;
  cv::Point2d fovea_;
  CorticalWindow window_;
  bool centres_;
  cv::Mat cx_, cy_, ix_, iy_;
  inline static std::atomic<long> built_{0};
};

}  // namespace horopter::binocular
