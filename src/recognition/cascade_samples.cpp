#include "horopter/recognition/cascade_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <opencv2/imgproc.hpp>

#include "horopter/detail/grey.hpp"
#include "horopter/error.hpp"

namespace horopter::recognition {
namespace {

void check(const SampleSynthesisOptions& o) {
  auto fail = [](const std::string& what) { throw InvalidArgument("synthesize_positives: " + what); };
  if (o.window.width < 3 || o.window.height < 3) fail("the window must be at least 3x3");
  if (!(o.fill > 0 && o.fill <= 1)) fail("fill must be in (0, 1]");
  if (!(o.max_tilt_deg >= 0 && o.max_tilt_deg < 80) || !(o.max_roll_deg >= 0 && o.max_roll_deg < 80))
    fail("rotation limits must be in [0, 80) degrees");
  if (!(o.scale_jitter >= 0 && o.scale_jitter < 1)) fail("scale_jitter must be in [0, 1)");
  if (!(o.max_shift >= 0) || !(o.max_offset >= 0) || !(o.noise_sigma >= 0)) fail("shift, offset and noise must be >= 0");
  if (!(o.gain_min > 0 && o.gain_min <= o.gain_max)) fail("gain_min must be > 0 and <= gain_max");
  if (!(o.focal > 1)) fail("focal must be > 1");
}

}  // namespace

std::vector<cv::Mat> synthesize_positives(const cv::Mat& landmark, const std::vector<cv::Mat>& backgrounds,
                                          std::size_t count, const SampleSynthesisOptions& o) {
  check(o);
  cv::Mat lm = horopter::detail::to_grey(landmark, "synthesize_positives");
  if (lm.depth() != CV_8U) throw InvalidArgument("synthesize_positives: the landmark must be an 8-bit image");
  {
    // shrink the landmark once to about its largest size in the samples (area
    // averaging), so that the perspective warp does not alias
    const double largest = o.fill * std::min(o.window.width, o.window.height) * (1.0 + o.scale_jitter);
    const double f = largest / std::max(lm.cols, lm.rows);
    if (f < 1.0) {
      cv::Mat small;
      cv::resize(lm, small, cv::Size(std::max(1, static_cast<int>(std::lround(lm.cols * f))),
                                     std::max(1, static_cast<int>(std::lround(lm.rows * f)))),
                 0, 0, cv::INTER_AREA);
      lm = small;
    }
  }
  if (backgrounds.empty()) throw InvalidArgument("synthesize_positives: no background image");
  std::vector<cv::Mat> bgs;
  for (const auto& b : backgrounds) {
    cv::Mat g = horopter::detail::to_grey(b, "synthesize_positives");
    if (g.depth() != CV_8U || g.cols < o.window.width || g.rows < o.window.height)
      throw InvalidArgument("synthesize_positives: every background must be 8-bit and at least the window's size", {},
                            std::to_string(g.cols) + "x" + std::to_string(g.rows));
    bgs.push_back(g);
  }
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double deg = std::numbers::pi / 180.0;
  const cv::Size W = o.window;
  const double lw = lm.cols, lh = lm.rows, side = std::max(lw, lh);
  const std::array<cv::Point2f, 4> src = {cv::Point2f(0, 0), cv::Point2f(static_cast<float>(lw), 0),
                                          cv::Point2f(static_cast<float>(lw), static_cast<float>(lh)),
                                          cv::Point2f(0, static_cast<float>(lh))};
  const cv::Mat white(lm.size(), CV_8UC1, cv::Scalar(255));
  std::vector<cv::Mat> out;
  out.reserve(count);
  for (std::size_t n = 0; n < count; ++n) {
    // background window: a random crop of a random image, at a random scale
    const cv::Mat& b = bgs[static_cast<std::size_t>(u01(rng) * static_cast<double>(bgs.size())) % bgs.size()];
    const double smax = std::min(static_cast<double>(b.cols) / W.width, static_cast<double>(b.rows) / W.height);
    const double s = std::exp(u01(rng) * std::log(smax));
    const int cw = std::clamp(static_cast<int>(std::lround(W.width * s)), W.width, b.cols);
    const int ch = std::clamp(static_cast<int>(std::lround(W.height * s)), W.height, b.rows);
    const int cx = std::min(static_cast<int>(u01(rng) * (b.cols - cw + 1)), b.cols - cw);
    const int cy = std::min(static_cast<int>(u01(rng) * (b.rows - ch + 1)), b.rows - ch);
    cv::Mat canvas;
    cv::resize(b(cv::Rect(cx, cy, cw, ch)), canvas, W, 0, 0, cv::INTER_AREA);
    canvas.convertTo(canvas, CV_32F);

    // the landmark plane rotated by Rz(roll) Ry(tilt_y) Rx(tilt_x), seen by a pinhole at distance `focal`
    const double ax = unit(rng) * o.max_tilt_deg * deg, ay = unit(rng) * o.max_tilt_deg * deg,
                 az = unit(rng) * o.max_roll_deg * deg;
    const cv::Matx33d Rx(1, 0, 0, 0, std::cos(ax), -std::sin(ax), 0, std::sin(ax), std::cos(ax));
    const cv::Matx33d Ry(std::cos(ay), 0, std::sin(ay), 0, 1, 0, -std::sin(ay), 0, std::cos(ay));
    const cv::Matx33d Rz(std::cos(az), -std::sin(az), 0, std::sin(az), std::cos(az), 0, 0, 0, 1);
    const cv::Matx33d R = Rz * Ry * Rx;
    const double scale = o.fill * std::min(W.width, W.height) * (1.0 + unit(rng) * o.scale_jitter);
    const double sx = unit(rng) * o.max_shift * W.width, sy = unit(rng) * o.max_shift * W.height;
    std::array<cv::Point2f, 4> dst;
    for (std::size_t i = 0; i < 4; ++i) {
      // corner in landmark units (longer side 1), centred
      const cv::Vec3d p((src[i].x - lw / 2) / side, (src[i].y - lh / 2) / side, 0.0);
      const cv::Vec3d q = R * p;
      const double z = o.focal + q[2];
      dst[i] = cv::Point2f(static_cast<float>(W.width / 2.0 + sx + scale * o.focal * q[0] / z),
                           static_cast<float>(W.height / 2.0 + sy + scale * o.focal * q[1] / z));
    }
    const cv::Mat H = cv::getPerspectiveTransform(src.data(), dst.data());
    cv::Mat warped, mask;
    cv::warpPerspective(lm, warped, H, W, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::warpPerspective(white, mask, H, W, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    warped.convertTo(warped, CV_32F);
    mask.convertTo(mask, CV_32F, 1.0 / 255.0);
    const double gain = o.gain_min + u01(rng) * (o.gain_max - o.gain_min);
    const double offset = unit(rng) * o.max_offset;
    cv::Mat sample(W, CV_32F);
    for (int y = 0; y < W.height; ++y)
      for (int x = 0; x < W.width; ++x) {
        const float m = mask.at<float>(y, x);
        const double v = m * (gain * warped.at<float>(y, x) + offset) + (1.0 - m) * canvas.at<float>(y, x) +
                         o.noise_sigma * noise(rng);
        sample.at<float>(y, x) = static_cast<float>(v);
      }
    cv::Mat s8;
    sample.convertTo(s8, CV_8U);  // rounds and saturates to [0, 255]
    out.push_back(s8);
  }
  return out;
}

}  // namespace horopter::recognition
