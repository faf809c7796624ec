#pragma once
/// @file
/// Positive training samples synthesised from one image of a landmark (the
/// job of opencv_createsamples, which OpenCV 4 no longer ships): the
/// landmark is seen through a random perspective (a rotation of its plane
/// about all three axes, projected by a pinhole camera), scaled and shifted
/// a little, given a random gain and offset of its grey levels, composited
/// over a random window of a background image, and Gaussian noise is added.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace horopter::recognition {

struct SampleSynthesisOptions {
  cv::Size window{24, 24};        ///< size of the samples
  double fill = 0.8;              ///< the landmark's longer side, as a share of the window's
  double max_tilt_deg = 20.0;     ///< out-of-plane rotation about x and y, uniform in +-
  double max_roll_deg = 10.0;     ///< in-plane rotation, uniform in +-
  double scale_jitter = 0.1;      ///< scale uniform in [1 - j, 1 + j]
  double max_shift = 0.05;        ///< shift of the centre, uniform in +- (share of the window)
  double gain_min = 0.7, gain_max = 1.3;  ///< landmark grey levels: g * v + o
  double max_offset = 30.0;       ///< o uniform in +-
  double noise_sigma = 4.0;       ///< Gaussian noise of the whole sample (grey levels)
  double focal = 3.0;             ///< pinhole focal length / viewing distance (in landmark sizes)
  std::uint64_t seed = 1;
};

/// `count` samples of options.window (CV_8UC1).
/// @param landmark grey or colour image of the landmark.
/// @param backgrounds grey or colour images, each at least the window's size.
/// @throws horopter::InvalidArgument empty landmark, no background, a
/// background smaller than the window, parameters out of range (fill in
/// (0, 1], angles in [0, 80), gain_min <= gain_max, non-negative jitter,
/// shift, offset and noise, focal > 1, window at least 3x3).
[[nodiscard]] std::vector<cv::Mat> synthesize_positives(const cv::Mat& landmark, const std::vector<cv::Mat>& backgrounds,
                                                        std::size_t count, const SampleSynthesisOptions& options);

}  // namespace horopter::recognition
