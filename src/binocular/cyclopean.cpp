#include "horopter/binocular/cyclopean.hpp"

#include "horopter/detail/atomic_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/binocular/horopter.hpp"
#include "horopter/error.hpp"

namespace horopter::binocular {

cv::Point2d cyclopean_pixel(const Vec3d& p, const CyclopeanOptions& o, double s) {
  const double rho = std::hypot(p.y, p.z);
  return {0.5 * o.width + p.x * s, o.height - o.margin - rho * s};
}

cv::Vec3b sigma_colour(double sigma, double lo, double hi) {
  double t = hi > lo ? (sigma - lo) / (hi - lo) : 0.5;
  t = std::clamp(t, 0.0, 1.0);
  // The JET map's 256 colours, made once: cv::applyColorMap builds its table
  // on every call (about 1 ms per call here, per point of a view before).
  static const cv::Mat lut = [] {
    cv::Mat ramp(1, 256, CV_8U), c;
    for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
    cv::applyColorMap(ramp, c, cv::COLORMAP_JET);
    return c;
  }();
  return lut.at<cv::Vec3b>(0, static_cast<int>(std::lround(255 * t)));
}

namespace {
/// Draws the meridian horopter circle of vergence σ (arc in front, ρ ≥ 0).
void draw_sigma_circle(cv::Mat& img, double a, double sigma, const CyclopeanOptions& o, double s,
                       const cv::Scalar& colour, int thickness) {
  const double zc = a / std::tan(sigma), r = a / std::sin(sigma);
  std::vector<cv::Point> pts;
  const int n = 720;
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    const double x = r * std::cos(t), rho = zc + r * std::sin(t);
    if (rho < 0) {
      if (pts.size() > 1) cv::polylines(img, pts, false, colour, thickness, cv::LINE_AA);
      pts.clear();
      continue;
    }
    const cv::Point2d p = cyclopean_pixel(Vec3d{x, 0, rho}, o, s);
    pts.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  }
  if (pts.size() > 1) cv::polylines(img, pts, false, colour, thickness, cv::LINE_AA);
}
}  // namespace

CyclopeanView render_cyclopean(const StereoRig& rig, std::span<const Vec3d> points_base, const CyclopeanOptions& o) {
  if (o.width < 16 || o.height < 16 || o.margin < 0 || o.margin * 2 >= o.height || o.point_radius < 0)
    throw InvalidArgument("render_cyclopean: bad image size, margin or point radius");
  const double a = rig.half_baseline();
  std::vector<Vec3d> head;
  std::vector<double> sig;
  CyclopeanView v;
  for (const Vec3d& p : points_base) {
    const Vec3d h = rig.head_from_base(p);
    if (classify_head_point(h, a) != PointStatus::ok) {
      ++v.skipped;
      continue;
    }
    head.push_back(h);
    sig.push_back(binocular_from_head(h, a).sigma);
  }
  double range = o.range;
  if (!(range > 0)) {
    // the 98th percentile of ρ (robust to a few far outliers), and the fixation
    std::vector<double> rho;
    rho.reserve(head.size());
    for (const Vec3d& h : head) rho.push_back(std::hypot(h.y, h.z));
    range = 0;
    if (!rho.empty()) {
      const auto k = static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(rho.size() - 1));
      std::nth_element(rho.begin(), rho.begin() + k, rho.end());
      range = rho[static_cast<std::size_t>(k)];
    }
    const auto f = rig.fixation_point();
    if (f) {
      const Vec3d fh = rig.head_from_base(*f);
      range = std::max(range, std::hypot(fh.y, fh.z));
    }
    range = range > 0 ? 1.1 * range : 4 * a;
  }
  const double s = std::min((o.height - 2.0 * o.margin) / range, (o.width - 2.0 * o.margin) / (2.0 * range));
  v.pixels_per_metre = s;
  v.sigma_min = o.sigma_min;
  v.sigma_max = o.sigma_max;
  if (!(o.sigma_max > o.sigma_min) && !sig.empty()) {
    v.sigma_min = *std::min_element(sig.begin(), sig.end());
    v.sigma_max = *std::max_element(sig.begin(), sig.end());
  }
  v.image = cv::Mat(o.height, o.width, CV_8UC3, o.background);
  for (double sg : o.circle_sigmas)
    if (sg > 0 && sg < std::numbers::pi) draw_sigma_circle(v.image, a, sg, o, s, o.circle_colour, 1);
  // Vieth–Müller circle of the fixation: σ = the fixation's vergence angle
  if (const auto f = rig.fixation_point()) {
    const Vec3d fh = rig.head_from_base(*f);
    if (classify_head_point(fh, a) == PointStatus::ok)
      draw_sigma_circle(v.image, a, binocular_from_head(fh, a).sigma, o, s, o.fixation_colour, 1);
  }
  // camera centres
  for (const Vec3d& c : {Vec3d{-a, 0, 0}, Vec3d{a, 0, 0}}) {
    const cv::Point2d p = cyclopean_pixel(c, o, s);
    cv::circle(v.image, cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))), 4,
               o.circle_colour, cv::FILLED);
  }
  for (std::size_t i = 0; i < head.size(); ++i) {
    const cv::Point2d p = cyclopean_pixel(head[i], o, s);
    const cv::Point q(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    if (q.x < 0 || q.y < 0 || q.x >= o.width || q.y >= o.height) continue;
    const cv::Vec3b c = sigma_colour(sig[i], v.sigma_min, v.sigma_max);
    if (o.point_radius == 0) {
      v.image.at<cv::Vec3b>(q) = c;
    } else {
      cv::circle(v.image, q, o.point_radius, cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    }
    ++v.drawn;
  }
  return v;
}

void write_image_atomic(const std::string& path, const cv::Mat& image) {
  if (image.empty()) throw InvalidArgument("write_image_atomic: empty image", path);
  horopter::detail::write_atomically(path, [&](const std::filesystem::path& tmp) {
    try {
      return cv::imwrite(tmp.string(), image);
    } catch (const cv::Exception& e) {
      throw IoError("write_image_atomic: cannot encode the image", path, e.what());
    }
  });
}

}  // namespace horopter::binocular
