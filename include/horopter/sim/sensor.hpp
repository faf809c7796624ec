#pragma once
/// @file
/// Sensor effects applied to a rendered 8-bit image: optical blur (Gaussian
/// point spread), exposure (gain) change and additive noise, seeded and
/// deterministic.

#include <cstdint>

#include <opencv2/core.hpp>

namespace horopter::sim {

/// gain(t) = 1 + exposure_amplitude * sin(2 pi t / exposure_period) + exposure_jitter * n,
/// n a standard normal drawn per frame and camera; then every channel value
/// I' = clamp(round(gain * I + noise_sigma * e)), e approximately standard
/// normal per pixel and channel (Irwin–Hall sum of 4 uniforms, scaled to unit
/// variance; tails end at 3.46 sigma).
/// The blur (if blur_sigma > 0) comes first: a Gaussian PSF of blur_sigma pixels
/// (cv::GaussianBlur, replicated border). It is point-symmetric, so it does not
/// move corners or edges of the ideal image.
struct SensorModel {
  double blur_sigma = 0;           ///< pixels
  double noise_sigma = 0;          ///< grey levels (0..255 scale)
  double exposure_amplitude = 0;   ///< relative
  double exposure_period = 10;     ///< seconds
  double exposure_jitter = 0;      ///< relative, per frame
  [[nodiscard]] bool active() const noexcept {
    return blur_sigma > 0 || noise_sigma > 0 || exposure_amplitude != 0 || exposure_jitter > 0;
  }
};

/// The gain of frame `frame` (time t) of camera `camera`.
[[nodiscard]] double exposure_gain(const SensorModel& m, std::uint64_t seed, long frame, int camera, double t);

/// Applies the model in place to a CV_8UC1/CV_8UC3 image.
void apply_sensor(cv::Mat& image, const SensorModel& m, std::uint64_t seed, long frame, int camera, double t);

}  // namespace horopter::sim
