// The sensor model's exposure and pixel noise (sim/sensor.hpp): the image
// equals the model written out pixel by pixel (one SplitMix64 draw per
// channel value, seeded by seed, frame, camera and row), and the noise has the
// stated spread.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "horopter/sim/random.hpp"
#include "horopter/sim/sensor.hpp"

using namespace horopter::sim;

namespace {

// The model without blur, one channel value at a time: v = gain * p +
// sigma sqrt(3) (sum of four 16-bit uniforms - 2), rounded half up, clamped.
cv::Mat reference(cv::Mat img, const SensorModel& m, std::uint64_t seed, long frame, int camera, double t) {
  img = img.clone();
  const double gain = exposure_gain(m, seed, frame, camera, t);
  for (int y = 0; y < img.rows; ++y) {
    SplitMix64 r(mix_seed(mix_seed(mix_seed(seed, static_cast<std::uint64_t>(frame)), static_cast<std::uint64_t>(camera)),
                          static_cast<std::uint64_t>(y)));
    unsigned char* p = img.ptr<unsigned char>(y);
    for (int x = 0; x < img.cols * img.channels(); ++x) {
      double v = gain * p[x];
      if (m.noise_sigma > 0) {
        const std::uint64_t b = r.next();
        const double s =
            static_cast<double>((b & 0xFFFF) + ((b >> 16) & 0xFFFF) + ((b >> 32) & 0xFFFF) + (b >> 48)) / 65536.0;
        v += m.noise_sigma * std::sqrt(3.0) * (s - 2.0);
      }
      p[x] = static_cast<unsigned char>(std::clamp(v + 0.5, 0.0, 255.0));
    }
  }
  return img;
}

}  // namespace

TEST(SimSensor, NoiseAndExposureEqualThePerPixelModel) {
  cv::RNG rng(11);
  // widths that are not a multiple of a vector's length, grey and colour,
  // saturating gains and noise, exposure alone
  const int sizes[][3] = {{640, 480, 3}, {37, 23, 3}, {33, 7, 1}, {1, 1, 1}, {320, 240, 1}};
  const double noise[] = {0.0, 1.5, 40.0};
  const double amplitude[] = {0.0, 0.05, 0.9};
  int cases = 0;
  for (const auto& sz : sizes)
    for (double n : noise)
      for (double a : amplitude) {
        SensorModel m;
        m.noise_sigma = n;
        m.exposure_amplitude = a;
        m.exposure_period = 12;
        m.exposure_jitter = n > 0 ? 0.01 : 0.0;
        if (!m.active()) continue;
        cv::Mat img(sz[1], sz[0], sz[2] == 3 ? CV_8UC3 : CV_8UC1);
        rng.fill(img, cv::RNG::UNIFORM, 0, 256);
        const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(cases);
        const long frame = 17 * cases;
        const int camera = cases % 2;
        const double t = 3.0 + 0.05 * frame;  // the exposure's sine away from 0
        const cv::Mat want = reference(img, m, seed, frame, camera, t);
        cv::Mat got = img.clone();
        apply_sensor(got, m, seed, frame, camera, t);
        cv::Mat ne;
        cv::compare(got.reshape(1), want.reshape(1), ne, cv::CMP_NE);
        EXPECT_EQ(cv::countNonZero(ne), 0) << sz[0] << "x" << sz[1] << "x" << sz[2] << " noise " << n << " amplitude " << a;
        ++cases;
      }
  EXPECT_EQ(cases, 40);
}

TEST(SimSensor, NoiseHasTheStatedSpread) {
  // Flat grey 128, sigma 1.5, no exposure change: the rounded values have mean
  // 128 and variance sigma^2 + 1/12 (rounding a continuous value to integers).
  SensorModel m;
  m.noise_sigma = 1.5;
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(128));
  apply_sensor(img, m, 7, 3, 1, 0.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(img, mean, sd);
  EXPECT_NEAR(mean[0], 128.0, 0.02);
  EXPECT_NEAR(sd[0], std::sqrt(1.5 * 1.5 + 1.0 / 12.0), 0.02);
}
