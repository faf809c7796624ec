#pragma once
// The sim's recognition set (docs/sim.md, "Recognition set") as object
// windows: for each frame and object, the object's camera is rendered and
// the object warped to 160x120 from its ground-truth mask, as the paper's
// tracker does (translate, rotate and scale along the principal axes): the
// mask's centroid to the window's centre, its major axis to the window's x
// axis, and 2 standard deviations along each principal axis to the
// semi-axes of the window's inscribed ellipse (80 and 60 pixels); bilinear,
// replicated border. WindowWarp::box instead cuts the mask's box widened to
// 4:3 (no rotation). Lower resolutions are made from the 160x120 window by
// INTER_AREA (docs/results.md, "Recognition").
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "horopter/sim/scene_file.hpp"
#include "horopter/sim/simulator.hpp"

namespace horopter::test_support {

struct RecognitionViews {
  std::vector<std::string> classes;   ///< object names, label = index
  std::vector<cv::Mat> windows;       ///< 160x120 BGR, class-major, frames in order within a class
  std::vector<int> labels;
  std::vector<long> frames;
};

enum class WindowWarp { principal_axes, box };

/// The window of `object` in view `v` (160x120 BGR), from its mask; empty if the mask is empty.
inline cv::Mat object_window(const sim::View& v, int object, WindowWarp warp = WindowWarp::principal_axes,
                             int width = 160, int height = 120) {
  const cv::Mat mask = sim::object_mask(v, object);
  if (warp == WindowWarp::principal_axes) {
    const cv::Moments m = cv::moments(mask, true);
    if (m.m00 < 3) return {};
    const double cx = m.m10 / m.m00, cy = m.m01 / m.m00;
    const double a = m.mu20 / m.m00, b = m.mu11 / m.m00, c = m.mu02 / m.m00;
    const double th = 0.5 * std::atan2(2 * b, a - c);
    const double d = std::sqrt((a - c) * (a - c) + 4 * b * b);
    const double s1 = std::sqrt(std::max(1e-6, (a + c + d) / 2)), s2 = std::sqrt(std::max(1e-6, (a + c - d) / 2));
    // window (u, v) -> image: c + R(th) diag(2 s1 / (w/2), 2 s2 / (h/2)) (u - (w-1)/2, v - (h-1)/2)
    const double sx = 2 * s1 / (width / 2.0), sy = 2 * s2 / (height / 2.0);
    const double ct = std::cos(th), st = std::sin(th);
    cv::Matx23d map(ct * sx, -st * sy, 0, st * sx, ct * sy, 0);
    const double u0 = (width - 1) / 2.0, v0 = (height - 1) / 2.0;
    map(0, 2) = cx - map(0, 0) * u0 - map(0, 1) * v0;
    map(1, 2) = cy - map(1, 0) * u0 - map(1, 1) * v0;
    cv::Mat out;
    cv::warpAffine(v.image, out, cv::Mat(map), cv::Size(width, height), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_REPLICATE);
    return out;
  }
  std::vector<cv::Point> nz;
  cv::findNonZero(mask, nz);
  if (nz.empty()) return {};
  const cv::Rect box = cv::boundingRect(nz);
  const double aspect = static_cast<double>(width) / height;
  double w = box.width, h = box.height;
  if (w / h < aspect) w = h * aspect; else h = w / aspect;
  const double cx = box.x + box.width / 2.0, cy = box.y + box.height / 2.0;
  const int x0 = static_cast<int>(std::floor(cx - w / 2)), y0 = static_cast<int>(std::floor(cy - h / 2));
  const int ww = static_cast<int>(std::ceil(w)), hh = static_cast<int>(std::ceil(h));
  cv::Mat padded;
  const int pad = std::max({0, -x0, -y0, x0 + ww - v.image.cols, y0 + hh - v.image.rows});
  cv::copyMakeBorder(v.image, padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);
  cv::Mat out;
  cv::resize(padded(cv::Rect(x0 + pad, y0 + pad, ww, hh)), out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return out;
}

/// Renders every `stride`-th frame (from `first`) of a recognition scene and cuts every object's window.
inline RecognitionViews render_recognition_views(const std::string& scene, const std::string& data_cache, int stride,
                                                 WindowWarp warp = WindowWarp::principal_axes, long first = 0,
                                                 long max_frames = -1) {
  sim::SceneFileOptions opt;
  opt.data_cache = data_cache;
  const sim::SimulationSpec spec = sim::load_scene_file(scene, opt);
  sim::Simulator s(spec);
  RecognitionViews out;
  const auto& objs = spec.scene.objects();
  std::vector<int> cam_of;
  for (const auto& o : objs) {
    out.classes.push_back(o.name);
    int cam = -1;
    for (int c = 0; c < static_cast<int>(spec.cameras.size()); ++c)
      if (spec.cameras[static_cast<std::size_t>(c)].name == o.name) cam = c;
    cam_of.push_back(cam);
  }
  std::vector<std::vector<cv::Mat>> per(objs.size());
  std::vector<std::vector<long>> per_frame(objs.size());
  const long last = max_frames > 0 ? std::min<long>(spec.frames, first + max_frames * stride) : spec.frames;
  for (long f = first; f < last; f += stride) {
    const sim::FrameTruth t = s.truth(f);
    for (std::size_t k = 0; k < objs.size(); ++k) {
      if (cam_of[k] < 0) continue;
      const sim::View v = s.render_camera(t, cam_of[k]);
      cv::Mat w = object_window(v, static_cast<int>(k), warp);
      if (w.empty()) continue;
      per[k].push_back(w);
      per_frame[k].push_back(f);
    }
  }
  for (std::size_t k = 0; k < objs.size(); ++k)
    for (std::size_t i = 0; i < per[k].size(); ++i) {
      out.windows.push_back(per[k][i]);
      out.labels.push_back(static_cast<int>(k));
      out.frames.push_back(per_frame[k][i]);
    }
  return out;
}

}  // namespace horopter::test_support
