#include "horopter/sim/sensor.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"
#include "horopter/sim/random.hpp"

namespace horopter::sim {

double exposure_gain(const SensorModel& m, std::uint64_t seed, long frame, int camera, double t) {
  double g = 1.0;
  if (m.exposure_amplitude != 0 && m.exposure_period > 0)
    g += m.exposure_amplitude * std::sin(6.283185307179586 * t / m.exposure_period);
  if (m.exposure_jitter > 0) {
    SplitMix64 r(mix_seed(mix_seed(seed, 0x6a696e676c65ULL + static_cast<std::uint64_t>(frame)),
                          static_cast<std::uint64_t>(camera)));
    g += m.exposure_jitter * r.normal();
  }
  return std::max(0.0, g);
}

void apply_sensor(cv::Mat& img, const SensorModel& m, std::uint64_t seed, long frame, int camera, double t) {
  if (!m.active()) return;
  if (img.depth() != CV_8U) throw InvalidArgument("sensor: the image must be 8-bit");
  if (m.blur_sigma > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), m.blur_sigma, m.blur_sigma, cv::BORDER_REPLICATE);
  if (m.noise_sigma <= 0 && m.exposure_amplitude == 0 && m.exposure_jitter <= 0) return;
  const double gain = exposure_gain(m, seed, frame, camera, t);
  const double sig = m.noise_sigma * std::sqrt(3.0);  // (sum of 4 U(0,1)) - 2 has variance 1/3
  const bool noise = m.noise_sigma > 0;
  const int rows = img.rows, cols = img.cols * img.channels();
  for (int y = 0; y < rows; ++y) {
    SplitMix64 r(mix_seed(mix_seed(mix_seed(seed, static_cast<std::uint64_t>(frame)), static_cast<std::uint64_t>(camera)),
                          static_cast<std::uint64_t>(y)));
    unsigned char* const p = img.ptr<unsigned char>(y);
    // The same values as one r.next() per pixel, in locals the compiler can
    // keep out of memory (the pixel writes may alias anything reached through
    // `m` or `img`), so that the loops vectorise.
    if (noise) {
      for (int x = 0; x < cols; ++x) {
        double v = gain * p[x];
        // Four 16-bit uniforms in [0,1): their sum has mean 2 and variance 4/12 = 1/3.
        const std::uint64_t b = r.next();
        const double s = static_cast<double>((b & 0xFFFF) + ((b >> 16) & 0xFFFF) + ((b >> 32) & 0xFFFF) + (b >> 48)) /
                         65536.0;
        v += sig * (s - 2.0);
        p[x] = static_cast<unsigned char>(std::clamp(v + 0.5, 0.0, 255.0));  // round half up
      }
    } else {
      for (int x = 0; x < cols; ++x) {
        const double v = gain * p[x];
        p[x] = static_cast<unsigned char>(std::clamp(v + 0.5, 0.0, 255.0));
      }
    }
  }
}

}  // namespace horopter::sim
