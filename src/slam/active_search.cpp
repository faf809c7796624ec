#include "horopter/slam/active_search.hpp"

#include "horopter/stereo/zncc_score.hpp"

#include <Eigen/Cholesky>
#include <opencv2/imgproc.hpp>
#include <cmath>

namespace horopter::slam {

std::optional<Patch> extract_patch(const cv::Mat& grey, const Vec2& uv, int half) {
  if (grey.empty() || grey.type() != CV_8UC1) throw InvalidArgument("extract_patch: needs an 8-bit single-channel image");
  if (half < 1 || !uv.allFinite()) throw InvalidArgument("extract_patch: bad half size or position");
  const int cx = static_cast<int>(std::lround(uv.x())), cy = static_cast<int>(std::lround(uv.y()));
  if (cx - half < 0 || cy - half < 0 || cx + half >= grey.cols || cy + half >= grey.rows) return std::nullopt;
  Patch p;
  p.size = 2 * half + 1;
  p.pixels.reserve(static_cast<std::size_t>(p.size) * p.size);
  for (int y = cy - half; y <= cy + half; ++y)
    for (int x = cx - half; x <= cx + half; ++x) p.pixels.push_back(grey.at<std::uint8_t>(y, x));
  p.centre = Vec2(uv.x() - (cx - half), uv.y() - (cy - half));
  return p;
}

Eigen::Matrix2d patch_warp_jacobian(const camera::PinholeCamerad& source_camera, const cga::Motord& world_T_source,
                                    const camera::PinholeCamerad& camera, const cga::Motord& world_T_camera,
                                    const Vec3& point_world) {
  if (!point_world.allFinite()) throw InvalidArgument("patch_warp_jacobian: non-finite point");
  const Mat3 Rs = rotation_of(world_T_source), Rc = rotation_of(world_T_camera);
  const Vec3 ts = translation_of(world_T_source), tc = translation_of(world_T_camera);
  const Vec3 ray = point_world - ts;
  if (ray.norm() <= 0) throw InvalidArgument("patch_warp_jacobian: point at the source camera centre");
  // Basis of the plane through the point facing the source camera.
  const Vec3 n = ray.normalized();
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = n.cross(a).normalized();
  E.col(1) = n.cross(E.col(0));
  const Vec3 Xs = Rs.transpose() * ray;
  const Vec3 Xc = Rc.transpose() * (point_world - tc);
  if (Xs.z() <= 0 || Xc.z() <= 0) throw InvalidArgument("patch_warp_jacobian: point behind a camera");
  Mat23 Js, Jc;
  (void)source_camera.project(Xs, &Js);
  (void)camera.project(Xc, &Jc);
  const Eigen::Matrix2d Us = Js * Rs.transpose() * E;  // d u_source / d(plane coords)
  const Eigen::Matrix2d Uc = Jc * Rc.transpose() * E;  // d u_now / d(plane coords)
  if (std::abs(Uc.determinant()) < 1e-12 * Uc.squaredNorm())
    throw InvalidArgument("patch_warp_jacobian: the plane is seen edge-on");
  return Us * Uc.inverse();
}

std::optional<Patch> warp_patch(const Patch& source, const Eigen::Matrix2d& A_source_now, int half) {
  if (half < 1 || source.size < 1 || source.pixels.size() != static_cast<std::size_t>(source.size) * source.size ||
      !A_source_now.allFinite())
    throw InvalidArgument("warp_patch: bad patch, half size or warp");
  // Template pixel (x, y) samples the source at centre + A (x - h, y - h); all
  // four template corners (and with them every sample) must lie inside.
  const double lim = source.size - 1;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) {
      const Vec2 q = source.centre + A_source_now * Vec2(sx * half, sy * half);
      if (q.x() < 0 || q.y() < 0 || q.x() > lim || q.y() > lim) return std::nullopt;
    }
  const cv::Mat src(source.size, source.size, CV_8UC1, const_cast<std::uint8_t*>(source.pixels.data()));
  const Vec2 o = source.centre - A_source_now * Vec2(half, half);
  const cv::Matx23d M(A_source_now(0, 0), A_source_now(0, 1), o.x(), A_source_now(1, 0), A_source_now(1, 1), o.y());
  cv::Mat dst;
  cv::warpAffine(src, dst, M, cv::Size(2 * half + 1, 2 * half + 1), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  Patch p;
  p.size = 2 * half + 1;
  p.pixels.assign(dst.begin<std::uint8_t>(), dst.end<std::uint8_t>());
  p.centre = Vec2(half, half);
  p.world_T_camera = source.world_T_camera;
  return p;
}

namespace {
// ZNCC of the zero-mean unit-norm template t against the window centred at
// (cx, cy) (inside the image); -1 for a flat window.
double zncc_at(const cv::Mat& img, const std::vector<double>& t, int size, int cx, int cy) {
  const int h = size / 2;
  const std::uint8_t* window = img.ptr<std::uint8_t>(cy - h) + (cx - h);
  return stereo::zncc_unit_template(t.data(), window, static_cast<std::ptrdiff_t>(img.step1()), size).value_or(-1.0);
}
}  // namespace

std::optional<SearchResult> active_search(const cv::Mat& grey, const Patch& patch, const Vec2& z,
                                          const Eigen::Matrix2d& S, double n_sigma, double min_score, int max_radius,
                                          double uniqueness_margin) {
  if (grey.empty() || grey.type() != CV_8UC1) throw InvalidArgument("active_search: needs an 8-bit single-channel image");
  if (patch.size < 3 || patch.size % 2 == 0 || patch.pixels.size() != static_cast<std::size_t>(patch.size) * patch.size)
    throw InvalidArgument("active_search: patch must be odd-sized and complete");
  if (!z.allFinite() || !S.allFinite()) throw InvalidArgument("active_search: non-finite prediction");
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (llt.info() != Eigen::Success) throw InvalidArgument("active_search: innovation covariance is not positive definite");
  const Eigen::Matrix2d Si = S.inverse();
  // zero-mean, unit-norm template
  std::vector<double> t(patch.pixels.begin(), patch.pixels.end());
  double mean = 0;
  for (double v : t) mean += v;
  mean /= static_cast<double>(t.size());
  double nrm = 0;
  for (double& v : t) {
    v -= mean;
    nrm += v * v;
  }
  if (nrm <= 1e-9) return std::nullopt;  // flat patch: nothing to match
  for (double& v : t) v /= std::sqrt(nrm);
  const int h = patch.size / 2;
  const double rx = std::min<double>(max_radius, n_sigma * std::sqrt(S(0, 0)));
  const double ry = std::min<double>(max_radius, n_sigma * std::sqrt(S(1, 1)));
  const int x0 = std::max(h, static_cast<int>(std::floor(z.x() - rx))), x1 = std::min(grey.cols - 1 - h, static_cast<int>(std::ceil(z.x() + rx)));
  const int y0 = std::max(h, static_cast<int>(std::floor(z.y() - ry))), y1 = std::min(grey.rows - 1 - h, static_cast<int>(std::ceil(z.y() + ry)));
  const double n2 = n_sigma * n_sigma;
  double best = -2;
  int bx = 0, by = 0;
  if (x1 < x0 || y1 < y0) return std::nullopt;
  const int W = x1 - x0 + 1;
  std::vector<double> score(static_cast<std::size_t>(W) * (y1 - y0 + 1), -2.0);  // -2: outside the ellipse
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const Vec2 d(x - z.x(), y - z.y());
      if (d.dot(Si * d) > n2 || d.norm() > max_radius) continue;
      const double c = zncc_at(grey, t, patch.size, x, y);
      score[static_cast<std::size_t>(y - y0) * W + (x - x0)] = c;
      if (c > best) {
        best = c;
        bx = x;
        by = y;
      }
    }
  if (best < min_score) return std::nullopt;
  if (uniqueness_margin > 0) {
    // Uniqueness (repeated texture): the best other local maximum, more than
    // 2 px away from the peak, must score at least uniqueness_margin lower.
    auto at = [&](int x, int y) {
      return x < x0 || x > x1 || y < y0 || y > y1 ? -2.0 : score[static_cast<std::size_t>(y - y0) * W + (x - x0)];
    };
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (std::abs(x - bx) <= 2 && std::abs(y - by) <= 2) continue;
        const double c = at(x, y);
        if (c <= best - uniqueness_margin) continue;
        bool peak = true;
        for (int dy = -1; dy <= 1 && peak; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if ((dx || dy) && at(x + dx, y + dy) > c) {
              peak = false;
              break;
            }
        if (peak) return std::nullopt;
      }
  }
  // sub-pixel: 1D parabolas through the neighbours (when they exist)
  double ox = 0, oy = 0;
  if (bx - 1 >= h && bx + 1 < grey.cols - h)
    ox = stereo::parabola_peak_offset(zncc_at(grey, t, patch.size, bx - 1, by), best,
                                      zncc_at(grey, t, patch.size, bx + 1, by));
  if (by - 1 >= h && by + 1 < grey.rows - h)
    oy = stereo::parabola_peak_offset(zncc_at(grey, t, patch.size, bx, by - 1), best,
                                      zncc_at(grey, t, patch.size, bx, by + 1));
  return SearchResult{Vec2(bx + ox, by + oy), best};
}

void check_stereo_frame(const camera::Rigd& rig, const cv::Mat& left, const cv::Mat& right) {
  for (int c = 0; c < 2; ++c) {
    const cv::Mat& im = c == 0 ? left : right;
    const camera::PinholeCamerad& cam = c == 0 ? rig.left().model : rig.right().model;
    const char* name = c == 0 ? "left" : "right";
    if (im.empty() || im.type() != CV_8UC1)
      throw InvalidArgument(std::string("check_stereo_frame: the ") + name + " image must be 8-bit single-channel");
    if (im.cols != cam.width() || im.rows != cam.height())
      throw InvalidArgument(std::string("check_stereo_frame: the ") + name + " image does not match the calibration", {},
                            std::to_string(im.cols) + "x" + std::to_string(im.rows) + " vs " + std::to_string(cam.width()) +
                                "x" + std::to_string(cam.height()));
  }
}

}  // namespace horopter::slam
