#include "horopter/foveation/tracker.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"

namespace horopter::foveation {

namespace {

constexpr int kChannels[] = {0, 1};
constexpr float kHueRange[] = {0, 180};
constexpr float kSatRange[] = {0, 256};
// OpenCV takes const float** (non-const pointers to const ranges)
const float* kRanges[] = {kHueRange, kSatRange};  // NOLINT: read only

/// The ellipse's bounding box × scale, clipped to the image (may be empty).
cv::Rect search_rect(const Ellipse& e, double scale, cv::Size size) {
  const double c = std::cos(e.angle), s = std::sin(e.angle);
  const double hx = scale * std::hypot(e.a * c, e.b * s), hy = scale * std::hypot(e.a * s, e.b * c);
  const int x0 = int(std::floor(e.centre.x() - hx)), y0 = int(std::floor(e.centre.y() - hy));
  const int x1 = int(std::ceil(e.centre.x() + hx)) + 1, y1 = int(std::ceil(e.centre.y() + hy)) + 1;
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1)) & cv::Rect(cv::Point(0, 0), size);
}

}  // namespace

void TrackerOptions::validate() const {
  const std::string where = "foveation::TrackerOptions";
  const auto fail = [&](const std::string& what, double v) {
    throw InvalidArgument(where + ": " + what, {}, std::to_string(v));
  };
  if (hue_bins < 1 || hue_bins > 180) fail("hue_bins must be in [1, 180]", hue_bins);
  if (saturation_bins < 1 || saturation_bins > 256) fail("saturation_bins must be in [1, 256]", saturation_bins);
  if (min_saturation < 0 || min_saturation > 255) fail("min_saturation must be in [0, 255]", min_saturation);
  if (min_value < 0 || min_value > 255) fail("min_value must be in [0, 255]", min_value);
  if (min_likelihood < 1 || min_likelihood > 255) fail("min_likelihood must be in [1, 255]", min_likelihood);
  if (!(search_scale >= 1 && search_scale <= 10)) fail("search_scale must be in [1, 10]", search_scale);
  if (max_iterations < 1 || max_iterations > 100) fail("max_iterations must be in [1, 100]", max_iterations);
  if (!(convergence_px > 0 && convergence_px < 100)) fail("convergence_px must be in (0, 100)", convergence_px);
  if (!(min_mass_px >= 1 && std::isfinite(min_mass_px))) fail("min_mass_px must be >= 1", min_mass_px);
  if (!(lost_ratio >= 0 && lost_ratio < 1)) fail("lost_ratio must be in [0, 1)", lost_ratio);
  if (!(round_ratio > 0 && round_ratio <= 1)) fail("round_ratio must be in (0, 1]", round_ratio);
}

ColourTracker::ColourTracker(const cv::Mat& bgr, const Ellipse& initial, const TrackerOptions& options)
    : opt_(options), size_(bgr.size()), last_(initial) {
  const std::string where = "foveation::ColourTracker";
  opt_.validate();
  check_image(bgr, "foveation::ColourTracker");
  initial.validate(where);
  const cv::Rect roi = search_rect(initial, 1.0, size_);
  if (roi.area() == 0) throw InvalidArgument(where + ": the initial ellipse lies outside the image");
  cv::cvtColor(bgr(roi), hsv_, cv::COLOR_BGR2HSV);
  cv::inRange(hsv_, cv::Scalar(0, opt_.min_saturation, opt_.min_value), cv::Scalar(180, 256, 256), mask_);
  cv::Mat inside(roi.size(), CV_8U, cv::Scalar(0));
  const cv::RotatedRect rr = initial.rotated_rect();
  cv::ellipse(inside, cv::RotatedRect(rr.center - cv::Point2f(float(roi.x), float(roi.y)), rr.size, rr.angle),
              cv::Scalar(255), cv::FILLED);
  mask_ &= inside;
  const int n = cv::countNonZero(mask_);
  if (n < opt_.min_mass_px)
    throw InvalidArgument(where + ": the initial ellipse holds too few coloured pixels for a colour model", {},
                          std::to_string(n) + " < " + std::to_string(opt_.min_mass_px));
  const int hist_size[] = {opt_.hue_bins, opt_.saturation_bins};
  cv::calcHist(&hsv_, 1, kChannels, mask_, hist_, 2, hist_size, kRanges);
  cv::normalize(hist_, hist_, 0, 255, cv::NORM_MINMAX);
  const auto first = iterate(bgr, initial);
  last_mass_ = first ? first->second : double(n);
}

void ColourTracker::check_image(const cv::Mat& bgr, const char* where) const {
  if (bgr.empty()) throw InvalidArgument(std::string(where) + ": the image is empty");
  if (bgr.type() != CV_8UC3) throw InvalidArgument(std::string(where) + ": the image must be 8-bit BGR (CV_8UC3)", {},
                                                   std::to_string(bgr.type()));
  if (bgr.size() != size_)
    throw InvalidArgument(std::string(where) + ": the image size differs from the first image's", {},
                          std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + " for " +
                              std::to_string(size_.width) + "x" + std::to_string(size_.height));
}

void ColourTracker::back_project(const cv::Mat& bgr, const cv::Rect& roi, cv::Mat& out) {
  cv::cvtColor(bgr(roi), hsv_, cv::COLOR_BGR2HSV);
  cv::inRange(hsv_, cv::Scalar(0, opt_.min_saturation, opt_.min_value), cv::Scalar(180, 256, 256), mask_);
  cv::calcBackProject(&hsv_, 1, kChannels, hist_, out, kRanges);
  cv::bitwise_and(out, mask_, out);
  cv::threshold(out, out, opt_.min_likelihood - 1, 0, cv::THRESH_TOZERO);
}

std::optional<std::pair<Ellipse, double>> ColourTracker::iterate(const cv::Mat& bgr, Ellipse e) {
  double mass = 0;
  for (int it = 0; it < opt_.max_iterations; ++it) {
    const cv::Rect r = search_rect(e, opt_.search_scale, size_);
    if (r.area() == 0) return std::nullopt;
    back_project(bgr, r, likelihood_);
    const cv::Moments m = cv::moments(likelihood_, false);
    mass = m.m00 / 255.0;
    if (!(mass >= opt_.min_mass_px)) return std::nullopt;
    Ellipse n = Ellipse::from_moments(m);
    n.centre += Eigen::Vector2d(r.x, r.y);
    if (!(n.b >= Ellipse::kMinSemiAxis)) return std::nullopt;
    const bool converged = (n.centre - e.centre).norm() < opt_.convergence_px &&
                           std::abs(n.a - e.a) < opt_.convergence_px && std::abs(n.b - e.b) < opt_.convergence_px;
    e = n;
    if (converged) break;
  }
  return std::make_pair(e, mass);
}

std::optional<Ellipse> ColourTracker::search_whole(const cv::Mat& bgr) {
  back_project(bgr, cv::Rect(cv::Point(0, 0), size_), likelihood_);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(likelihood_ > 0, labels, stats, centroids, 8, CV_32S);
  int best = -1, best_area = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area > best_area) {
      best = i;
      best_area = area;
    }
  }
  if (best < 0 || best_area < opt_.min_mass_px) return std::nullopt;
  Ellipse seed;
  seed.centre = {centroids.at<double>(best, 0), centroids.at<double>(best, 1)};
  seed.a = seed.b = 0.5 * std::max(stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT)) + 1;
  seed.angle = last_.angle;
  return seed;
}

Ellipse ColourTracker::apply_angle_rule(Ellipse e) const {
  const double prev = last_.angle;
  const bool round = e.b > opt_.round_ratio * e.a;
  const double step = round ? 0.5 * std::numbers::pi : std::numbers::pi;
  const double k = std::round((prev - e.angle) / step);
  e.angle += k * step;
  if (round && (static_cast<long long>(k) % 2 != 0)) std::swap(e.a, e.b);
  return e;
}

TrackResult ColourTracker::track(const cv::Mat& bgr) {
  check_image(bgr, "foveation::ColourTracker::track");
  TrackResult out;
  if (!lost_) {
    const auto r = iterate(bgr, last_);
    if (r && r->second >= opt_.lost_ratio * last_mass_) {
      out.found = true;
      out.ellipse = apply_angle_rule(r->first);
      out.mass_px = r->second;
    } else {
      lost_ = true;
      frames_lost_ = 0;
    }
  }
  if (lost_) {
    if (const auto seed = search_whole(bgr)) {
      if (const auto r = iterate(bgr, *seed)) {
        out.found = true;
        out.reacquired = true;
        out.ellipse = apply_angle_rule(r->first);
        out.mass_px = r->second;
        lost_ = false;
      }
    }
  }
  if (out.found) {
    last_ = out.ellipse;
    last_mass_ = out.mass_px;
    frames_lost_ = 0;
  } else {
    ++frames_lost_;
  }
  return out;
}

}  // namespace horopter::foveation
