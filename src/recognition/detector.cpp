#include "horopter/recognition/detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/camera/convert.hpp"
#include "horopter/detail/grey.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/detail/pair_geometry.hpp"
#include "horopter/stereo/triangulation.hpp"

namespace horopter::recognition {

namespace fs = std::filesystem;

namespace {

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

using detail::PairGeometry;

/// ZNCC of the left box's grey levels and the right box's, resampled to the
/// left box's size (cv::matchTemplate TM_CCOEFF_NORMED of equal sizes); 0
/// when either is flat.
double box_zncc(const cv::Mat& left, const cv::Rect& bl, const cv::Mat& right, const cv::Rect& br) {
  cv::Mat a, b, r;
  left(bl).convertTo(a, CV_32F);
  cv::resize(right(br), r, bl.size(), 0, 0, cv::INTER_LINEAR);
  r.convertTo(b, CV_32F);
  cv::Scalar ma, sa, mb, sb;
  cv::meanStdDev(a, ma, sa);
  cv::meanStdDev(b, mb, sb);
  if (!(sa[0] > 1e-3 && sb[0] > 1e-3)) return 0.0;
  cv::Mat res;
  cv::matchTemplate(a, b, res, cv::TM_CCOEFF_NORMED);
  return double(res.at<float>(0, 0));
}

}  // namespace

std::vector<fs::path> stock_cascade_dirs() {
  std::vector<fs::path> dirs{"/usr/share/opencv4/haarcascades", "/usr/share/opencv4/lbpcascades"};
  if (const char* env = std::getenv("HOROPTER_CASCADE_DIR"); env && *env) dirs.emplace_back(env);
  dirs.emplace_back(HOROPTER_INSTALLED_CASCADE_DIR);
  dirs.emplace_back(HOROPTER_SOURCE_CASCADE_DIR);
  return dirs;
}

fs::path resolve_cascade(const std::string& name_or_path) {
  const std::string where = "recognition::resolve_cascade";
  if (name_or_path.empty()) throw IoError(where + ": no cascade named (empty name)");
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  std::string tried = name_or_path;
  if (name_or_path.find('/') == std::string::npos) {
    const bool has_ext = fs::path(name_or_path).extension() == ".xml";
    for (const fs::path& dir : stock_cascade_dirs()) {
      const fs::path p = dir / (has_ext ? name_or_path : name_or_path + ".xml");
      if (fs::is_regular_file(p, ec)) return p;
      tried += ", " + p.string();
    }
  }
  throw IoError(where + ": no cascade file of that name (looked for: " + tried + "; Debian's opencv-data installs the stock ones)",
                {}, name_or_path);
}

void validate(const DetectorOptions& o) {
  const std::string w = "recognition::DetectorOptions: ";
  if (!(o.scale_factor > 1.0 && std::isfinite(o.scale_factor)))
    throw InvalidArgument(w + "scale_factor must be > 1", {}, std::to_string(o.scale_factor));
  if (o.min_neighbors < 0) throw InvalidArgument(w + "min_neighbors must be >= 0", {}, std::to_string(o.min_neighbors));
  if (o.min_size.width < 0 || o.min_size.height < 0 || o.max_size.width < 0 || o.max_size.height < 0)
    throw InvalidArgument(w + "min_size and max_size must not be negative");
  if (!(o.min_depth > 0 && std::isfinite(o.min_depth)))
    throw InvalidArgument(w + "min_depth must be positive and finite", {}, std::to_string(o.min_depth));
  if (!(o.max_depth > o.min_depth)) throw InvalidArgument(w + "max_depth must exceed min_depth", {}, std::to_string(o.max_depth));
  if (!(o.max_scale_ratio >= 1.0 && std::isfinite(o.max_scale_ratio)))
    throw InvalidArgument(w + "max_scale_ratio must be >= 1", {}, std::to_string(o.max_scale_ratio));
  if (!(o.epipolar_tolerance_px >= 0 && o.epipolar_tolerance_fraction >= 0 &&
        o.epipolar_tolerance_px + o.epipolar_tolerance_fraction > 0 && std::isfinite(o.epipolar_tolerance_px) &&
        std::isfinite(o.epipolar_tolerance_fraction)))
    throw InvalidArgument(w + "the epipolar tolerance must be non-negative, finite and not zero");
  if (!(o.disparity_margin_px >= 0 && o.disparity_margin_fraction >= 0 && std::isfinite(o.disparity_margin_px) &&
        std::isfinite(o.disparity_margin_fraction)))
    throw InvalidArgument(w + "the disparity margin must be non-negative and finite");
  if (!(o.min_object_size >= 0 && o.max_object_size > o.min_object_size))
    throw InvalidArgument(w + "need 0 <= min_object_size < max_object_size", {},
                          std::to_string(o.min_object_size) + ".." + std::to_string(o.max_object_size));
  if (!(o.min_box_zncc >= -1 && o.min_box_zncc <= 1))
    throw InvalidArgument(w + "min_box_zncc must be in [-1, 1]", {}, std::to_string(o.min_box_zncc));
}

CascadeDetector::CascadeDetector(const std::string& name_or_path, const DetectorOptions& options) : options_(options) {
  validate(options_);
  file_ = resolve_cascade(name_or_path);
  const std::string where = "recognition::CascadeDetector";
  bool ok = false;
  try {
    ok = cascade_.load(file_.string());
  } catch (const cv::Exception& e) {
    throw IoError(where + ": malformed cascade file: " + e.what(), file_.string());
  }
  if (!ok || cascade_.empty())
    throw IoError(where + ": not a cascade file OpenCV can read (malformed or of another kind)", file_.string());
  // getFeatureType() returns OpenCV's internal FeatureEvaluator codes: HAAR 0, LBP 1, HOG 2.
  constexpr int kHaar = 0, kLbp = 1;
  const int type = cascade_.getFeatureType();
  if (type == kHaar)
    kind_ = CascadeKind::Haar;
  else if (type == kLbp)
    kind_ = CascadeKind::Lbp;
  else
    throw IoError(where + ": the cascade's features are neither HAAR nor LBP", file_.string(), std::to_string(type));
  window_ = cascade_.getOriginalWindowSize();
}

std::vector<Detection> CascadeDetector::detect(const cv::Mat& image, std::optional<cv::Rect> roi, cv::Size min_size,
                                               cv::Size max_size) {
  const std::string where = "recognition::CascadeDetector::detect";
  cv::Mat grey = horopter::detail::to_grey(image, where);
  if (grey.depth() != CV_8U) throw InvalidArgument(where + ": the image must be 8-bit", {}, std::to_string(grey.depth()));
  const cv::Rect full(0, 0, grey.cols, grey.rows);
  const cv::Rect r = roi.value_or(full);
  if (r.empty() || (r & full) != r)
    throw InvalidArgument(where + ": the region is empty or not inside the image", {},
                          std::to_string(r.x) + "," + std::to_string(r.y) + " " + size_text(r.width, r.height) + " in " +
                              size_text(grey.cols, grey.rows));
  cv::Mat sub = grey(r);
  if (options_.equalize) {
    cv::Mat eq;
    cv::equalizeHist(sub, eq);
    sub = eq;
  }
  if (min_size.area() == 0) min_size = options_.min_size;
  if (max_size.area() == 0) max_size = options_.max_size;
  if (sub.cols < window_.width || sub.rows < window_.height) return {};
  // The boxes and their neighbour counts: the stock grouping (detectMultiScale2),
  // i.e. what cv::CascadeClassifier::detectMultiScale returns.
  std::vector<cv::Rect> boxes;
  std::vector<int> neighbours;
  cascade_.detectMultiScale(sub, boxes, neighbours, options_.scale_factor, options_.min_neighbors, 0, min_size, max_size);
  std::vector<Detection> out;
  out.reserve(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    Detection d;
    d.box = boxes[i] + r.tl();
    d.neighbors = i < neighbours.size() ? neighbours[i] : 0;
    out.push_back(d);
  }
  if (options_.level_weights && !out.empty()) {
    // The scores: detectMultiScale3 with reject levels groups differently
    // (and keeps only windows that reached the last stages), so its boxes
    // are matched to the stock ones by overlap (IoU > 0.5, the best weight).
    std::vector<cv::Rect> wboxes;
    std::vector<int> levels;
    std::vector<double> weights;
    cascade_.detectMultiScale(sub, wboxes, levels, weights, options_.scale_factor, options_.min_neighbors, 0, min_size,
                              max_size, true);
    for (Detection& d : out)
      for (std::size_t k = 0; k < wboxes.size() && k < weights.size(); ++k)
        if (iou(d.box, wboxes[k] + r.tl()) > 0.5 && (!d.has_weight || weights[k] > d.weight)) {
          d.has_weight = true;
          d.weight = weights[k];
          d.level = k < levels.size() ? levels[k] : 0;
        }
  }
  return out;
}

Eigen::Vector2d box_centre(const cv::Rect& b) {
  return {b.x + 0.5 * (b.width - 1), b.y + 0.5 * (b.height - 1)};
}

double iou(const cv::Rect& a, const cv::Rect& b) {
  const double inter = (a & b).area();
  const double uni = double(a.area()) + double(b.area()) - inter;
  return uni > 0 ? inter / uni : 0.0;
}

void check_stereo_images(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig, const std::string& function) {
  for (int c = 0; c < 2; ++c) {
    const cv::Mat& im = c == 0 ? left : right;
    const camera::PinholeCamerad& cam = c == 0 ? rig.left().model : rig.right().model;
    const char* name = c == 0 ? "left" : "right";
    if (im.empty()) throw InvalidArgument(function + ": the " + name + " image is empty");
    if (im.cols != cam.width() || im.rows != cam.height())
      throw InvalidArgument(function + ": the " + name + " image's size differs from its camera's", {},
                            size_text(im.cols, im.rows) + " vs " + size_text(cam.width(), cam.height()));
  }
}

void undistort_pair(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig, cv::Mat& left_out,
                    cv::Mat& right_out) {
  check_stereo_images(left, right, rig, "recognition::undistort_pair");
  for (int c = 0; c < 2; ++c) {
    const camera::PinholeCamerad& cam = c == 0 ? rig.left().model : rig.right().model;
    const cv::Mat& in = c == 0 ? left : right;
    cv::Mat& out = c == 0 ? left_out : right_out;
    if (!cam.has_distortion()) {
      out = in;
      continue;
    }
    const cv::Matx33d K = camera::camera_matrix(cam);
    const cv::Vec<double, 5> D = camera::distortion_coefficients(cam);
    cv::Mat u;
    cv::undistort(in, u, K, D, K);
    out = u;
  }
}

cv::Rect CascadeDetector::epipolar_band(const cv::Rect& left_box, const camera::Rigd& rig) const {
  return epipolar_band(left_box, rig, options_.min_depth, options_.max_depth);
}

cv::Rect CascadeDetector::epipolar_band(const cv::Rect& left_box, const camera::Rigd& rig, double min_depth,
                                        double max_depth) const {
  if (!(min_depth > 0 && max_depth > min_depth))
    throw InvalidArgument("recognition::CascadeDetector::epipolar_band: need 0 < min_depth < max_depth", {},
                          std::to_string(min_depth) + ".." + std::to_string(max_depth));
  const PairGeometry g(rig);
  const Eigen::Vector2d c = box_centre(left_box);
  const Eigen::Vector3d ray = g.Kl_inv * Eigen::Vector3d(c.x(), c.y(), 1.0);  // z = 1
  // Right-camera point of depth z along the ray: z (R ray) + t; its depth must be positive.
  const Eigen::Vector3d Rr = g.R * ray;
  constexpr double eps = 1e-6;
  double z0 = min_depth, z1 = max_depth;
  // (R ray)_z z + t_z > eps  <=>  z > (eps - t_z) / (R ray)_z when (R ray)_z > 0, z < ... when < 0.
  if (std::abs(Rr.z()) < 1e-12) {
    if (g.t.z() <= eps) return {};
  } else if (Rr.z() > 0) {
    z0 = std::max(z0, (eps - g.t.z()) / Rr.z());
  } else {
    z1 = std::min(z1, (eps - g.t.z()) / Rr.z());
  }
  if (!(z1 > z0)) return {};
  const auto pixel_at = [&](double z) -> Eigen::Vector2d {
    const Eigen::Vector3d h = std::isinf(z) ? Eigen::Vector3d(g.Kr * Rr) : Eigen::Vector3d(g.Kr * (Rr * z + g.t));
    return h.hnormalized();
  };
  const Eigen::Vector2d a = pixel_at(z0), b = pixel_at(z1);
  if (!a.allFinite() || !b.allFinite()) return {};
  const double r = options_.max_scale_ratio;
  const double hw = 0.5 * left_box.width * r + 1.0, hh = 0.5 * left_box.height * r + 1.0;
  const double tol = options_.epipolar_tolerance_px + options_.epipolar_tolerance_fraction * left_box.height * r;
  const double x0 = std::min(a.x(), b.x()) - hw - tol, x1 = std::max(a.x(), b.x()) + hw + tol;
  const double y0 = std::min(a.y(), b.y()) - hh - tol, y1 = std::max(a.y(), b.y()) + hh + tol;
  const cv::Rect full(0, 0, rig.right().model.width(), rig.right().model.height());
  const auto clampi = [](double v, int lo, int hi) { return int(std::clamp(v, double(lo), double(hi))); };
  const int ix0 = clampi(std::floor(x0), 0, full.width), ix1 = clampi(std::ceil(x1) + 1, 0, full.width);
  const int iy0 = clampi(std::floor(y0), 0, full.height), iy1 = clampi(std::ceil(y1) + 1, 0, full.height);
  const cv::Rect band(ix0, iy0, ix1 - ix0, iy1 - iy0);
  return band & full;
}

StereoDetections CascadeDetector::detect_stereo(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig) {
  check_stereo_images(left, right, rig, "recognition::CascadeDetector::detect_stereo");
  return pair_stereo(left, right, rig, detect(left));
}

StereoDetections CascadeDetector::detect_stereo(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                                const std::vector<DetectionRegion>& regions) {
  check_stereo_images(left, right, rig, "recognition::CascadeDetector::detect_stereo");
  const cv::Rect full(0, 0, left.cols, left.rows);
  std::vector<Detection> boxes;
  std::vector<std::pair<double, double>> depths;
  for (const DetectionRegion& reg : regions) {
    const cv::Rect roi = reg.roi & full;
    if (roi.width < window_.width || roi.height < window_.height) continue;
    const double z0 = reg.min_depth > 0 ? reg.min_depth : options_.min_depth;
    const double z1 = reg.max_depth > 0 ? reg.max_depth : options_.max_depth;
    for (const Detection& d : detect(left, roi, reg.min_size, reg.max_size)) {
      // One box per object when regions overlap (IoU > 0.7: the same box).
      bool seen = false;
      for (const Detection& k : boxes) seen = seen || iou(k.box, d.box) > 0.7;
      if (seen) continue;
      boxes.push_back(d);
      depths.emplace_back(z0, z1);
    }
  }
  return pair_stereo(left, right, rig, std::move(boxes), depths);
}

StereoDetections CascadeDetector::pair_stereo(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                              std::vector<Detection> left_boxes,
                                              const std::vector<std::pair<double, double>>& depths) {
  const PairGeometry g(rig);
  StereoDetections out;
  out.left = std::move(left_boxes);
  const cv::Mat grey_l = horopter::detail::to_grey(left, "recognition::CascadeDetector::detect_stereo");
  const cv::Mat grey_r = horopter::detail::to_grey(right, "recognition::CascadeDetector::detect_stereo");
  const double r = options_.max_scale_ratio, log_r = std::log(r);

  struct Candidate {
    std::size_t l, rr;
    StereoDetection s;
  };
  std::vector<Candidate> cands;
  for (std::size_t i = 0; i < out.left.size(); ++i) {
    const Detection& dl = out.left[i];
    const cv::Rect band = i < depths.size() ? epipolar_band(dl.box, rig, depths[i].first, depths[i].second)
                                            : epipolar_band(dl.box, rig);
    out.bands.push_back(band);
    if (band.empty()) continue;
    const cv::Size mn(int(std::floor(dl.box.width / r)), int(std::floor(dl.box.height / r)));
    const cv::Size mx(int(std::ceil(dl.box.width * r)), int(std::ceil(dl.box.height * r)));
    const std::vector<Detection> found = detect(right, band, mn, mx);
    const Eigen::Vector2d cl = box_centre(dl.box);
    const Eigen::Vector3d line = g.F * Eigen::Vector3d(cl.x(), cl.y(), 1.0);
    const double line_norm = line.head<2>().norm();
    const double tol = options_.epipolar_tolerance_px + options_.epipolar_tolerance_fraction * dl.box.height;
    for (const Detection& dr : found) {
      // The same face may be found from several (overlapping) bands: one
      // right detection per object (IoU > 0.7 counts as the same box).
      std::size_t ri = out.right.size();
      for (std::size_t k = 0; k < out.right.size() && ri == out.right.size(); ++k)
        if (iou(out.right[k].box, dr.box) > 0.7) ri = k;
      if (ri == out.right.size()) out.right.push_back(dr);
      const Eigen::Vector2d cr = box_centre(dr.box);
      const double e = line_norm > 0 ? std::abs(line.dot(Eigen::Vector3d(cr.x(), cr.y(), 1.0))) / line_norm : 0.0;
      const double s = double(dr.box.height) / double(dl.box.height);
      if (!(e <= tol) || s > r * (1 + 1e-9) || s < 1 / r * (1 - 1e-9)) continue;
      const double z = box_zncc(grey_l, dl.box, grey_r, dr.box);
      if (!(z >= options_.min_box_zncc)) continue;
      const auto X = stereo::triangulate_dlt(g.Pl, g.Pr, cl, cr, 1.0);
      if (!X || !X->X.allFinite()) continue;
      const double zl = X->X.z(), zr = (g.R * X->X + g.t).z();
      if (!(zl >= options_.min_depth && zl <= options_.max_depth && zr > 0)) continue;
      const double size = dl.box.height * zl / g.Kl(1, 1);
      if (!(size >= options_.min_object_size && size <= options_.max_object_size)) continue;
      StereoDetection sd;
      sd.left_index = i;
      sd.left = dl;
      sd.right = dr;
      sd.disparity = cl.x() - cr.x();
      const double m = options_.disparity_margin_px + options_.disparity_margin_fraction * dl.box.width;
      sd.d_min = int(std::floor(sd.disparity - m));
      sd.d_max = int(std::ceil(sd.disparity + m));
      sd.epipolar_error = e;
      sd.scale_ratio = s;
      sd.depth = zl;
      sd.object_size = size;
      const double es = tol > 0 ? e / tol : 0.0;
      const double ls = log_r > 0 ? std::log(s) / log_r : 0.0;
      // Scores: the level weights when both boxes have one, else the neighbour counts.
      const bool w = dl.has_weight && dr.has_weight;
      const double a = w ? dl.weight : dl.neighbors, b = w ? dr.weight : dr.neighbors;
      sd.zncc = z;
      sd.cost = es * es + ls * ls + std::abs(a - b) / (std::abs(a) + std::abs(b) + 1.0) + (1.0 - z);
      cands.push_back({i, ri, sd});
    }
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.s.cost < b.s.cost; });
  std::vector<char> used_l(out.left.size(), 0), used_r(out.right.size(), 0);
  for (const Candidate& c : cands) {
    if (used_l[c.l] || used_r[c.rr]) continue;
    used_l[c.l] = used_r[c.rr] = 1;
    out.pairs.push_back(c.s);
  }
  return out;
}

}  // namespace horopter::recognition
