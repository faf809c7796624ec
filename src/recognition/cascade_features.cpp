#include "horopter/recognition/cascade_features.hpp"

#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"

namespace horopter::recognition {
namespace {

void check_window(cv::Size window, const char* who) {
  if (window.width < 3 || window.height < 3)
    throw InvalidArgument(std::string(who) + ": the window must be at least 3x3 pixels",
                          {}, std::to_string(window.width) + "x" + std::to_string(window.height));
}

HaarFeature make(bool tilted, cv::Rect r0, float w0, cv::Rect r1, float w1, cv::Rect r2 = {}, float w2 = 0.f) {
  HaarFeature f;
  f.tilted = tilted;
  f.rects[0] = {r0, w0};
  f.rects[1] = {r1, w1};
  f.rects[2] = {r2, w2};
  return f;
}

// Upright rectangle corners: (x, y), (x + w, y), (x, y + h), (x + w, y + h).
std::array<int, 4> upright_ofs(const cv::Rect& r, int step) {
  return {r.x + step * r.y, r.x + r.width + step * r.y, r.x + step * (r.y + r.height),
          r.x + r.width + step * (r.y + r.height)};
}

// Tilted rectangle corners in the tilted integral: (x, y), (x - h, y + h),
// (x + w, y + w), (x + w - h, y + w + h).
std::array<int, 4> tilted_ofs(const cv::Rect& r, int step) {
  return {r.x + step * r.y, r.x - r.height + step * (r.y + r.height), r.x + r.width + step * (r.y + r.width),
          r.x + r.width - r.height + step * (r.y + r.width + r.height)};
}

}  // namespace

std::vector<HaarFeature> generate_haar_features(cv::Size window, HaarMode mode) {
  check_window(window, "generate_haar_features");
  const int W = window.width, H = window.height;
  std::vector<HaarFeature> out;
  using R = cv::Rect;
  for (int x = 0; x < W; ++x)
    for (int y = 0; y < H; ++y)
      for (int dx = 1; dx <= W; ++dx)
        for (int dy = 1; dy <= H; ++dy) {
          // edges and lines: the whole span weighted -1, the inner part +2 / +3
          if (x + dx * 2 <= W && y + dy <= H) out.push_back(make(false, R(x, y, dx * 2, dy), -1, R(x + dx, y, dx, dy), 2));
          if (x + dx <= W && y + dy * 2 <= H) out.push_back(make(false, R(x, y, dx, dy * 2), -1, R(x, y + dy, dx, dy), 2));
          if (x + dx * 3 <= W && y + dy <= H) out.push_back(make(false, R(x, y, dx * 3, dy), -1, R(x + dx, y, dx, dy), 3));
          if (x + dx <= W && y + dy * 3 <= H) out.push_back(make(false, R(x, y, dx, dy * 3), -1, R(x, y + dy, dx, dy), 3));
          if (mode != HaarMode::Basic) {
            if (x + dx * 4 <= W && y + dy <= H)
              out.push_back(make(false, R(x, y, dx * 4, dy), -1, R(x + dx, y, dx * 2, dy), 2));
            if (x + dx <= W && y + dy * 4 <= H)
              out.push_back(make(false, R(x, y, dx, dy * 4), -1, R(x, y + dy, dx, dy * 2), 2));
          }
          // 2x2 checkerboard
          if (x + dx * 2 <= W && y + dy * 2 <= H)
            out.push_back(make(false, R(x, y, dx * 2, dy * 2), -1, R(x, y, dx, dy), 2, R(x + dx, y + dy, dx, dy), 2));
          if (mode != HaarMode::Basic && x + dx * 3 <= W && y + dy * 3 <= H)  // centre-surround
            out.push_back(make(false, R(x, y, dx * 3, dy * 3), -1, R(x + dx, y + dy, dx, dy), 9));
          if (mode == HaarMode::All) {
            if (x + 2 * dx <= W && y + 2 * dx + dy <= H && x - dy >= 0)
              out.push_back(make(true, R(x, y, dx * 2, dy), -1, R(x, y, dx, dy), 2));
            if (x + dx <= W && y + dx + 2 * dy <= H && x - 2 * dy >= 0)
              out.push_back(make(true, R(x, y, dx, 2 * dy), -1, R(x, y, dx, dy), 2));
            if (x + 3 * dx <= W && y + 3 * dx + dy <= H && x - dy >= 0)
              out.push_back(make(true, R(x, y, dx * 3, dy), -1, R(x + dx, y + dx, dx, dy), 3));
            if (x + dx <= W && y + dx + 3 * dy <= H && x - 3 * dy >= 0)
              out.push_back(make(true, R(x, y, dx, 3 * dy), -1, R(x - dy, y + dy, dx, dy), 3));
            if (x + 4 * dx <= W && y + 4 * dx + dy <= H && x - dy >= 0)
              out.push_back(make(true, R(x, y, dx * 4, dy), -1, R(x + dx, y + dx, dx * 2, dy), 2));
            if (x + dx <= W && y + dx + 4 * dy <= H && x - 4 * dy >= 0)
              out.push_back(make(true, R(x, y, dx, 4 * dy), -1, R(x - dy, y + dy, dx, 2 * dy), 2));
          }
        }
  return out;
}

std::vector<LbpFeature> generate_lbp_features(cv::Size window) {
  check_window(window, "generate_lbp_features");
  std::vector<LbpFeature> out;
  for (int x = 0; x < window.width; ++x)
    for (int y = 0; y < window.height; ++y)
      for (int w = 1; w <= window.width / 3; ++w)
        for (int h = 1; h <= window.height / 3; ++h)
          if (x + 3 * w <= window.width && y + 3 * h <= window.height) out.push_back({cv::Rect(x, y, w, h)});
  return out;
}

bool fits_window(const HaarFeature& f, cv::Size window) noexcept {
  for (int i = 0; i < f.rect_count(); ++i) {
    const cv::Rect& r = f.rects[static_cast<std::size_t>(i)].rect;
    if (r.width <= 0 || r.height <= 0) return false;
    if (f.tilted) {
      // pixels: x - h <= px <= x + w - 1, y <= py <= y + w + h - 1 (corner x - h of the integral >= 0)
      if (r.x - r.height < 0 || r.y < 0 || r.x + r.width > window.width || r.y + r.width + r.height > window.height)
        return false;
    } else if (r.x < 0 || r.y < 0 || r.x + r.width > window.width || r.y + r.height > window.height) {
      return false;
    }
  }
  return true;
}

bool fits_window(const LbpFeature& f, cv::Size window) noexcept {
  const cv::Rect& b = f.block;
  return b.width > 0 && b.height > 0 && b.x >= 0 && b.y >= 0 && b.x + 3 * b.width <= window.width &&
         b.y + 3 * b.height <= window.height;
}

IntegralImages compute_integrals(const cv::Mat& gray, bool with_tilted) {
  if (gray.empty() || gray.type() != CV_8UC1)
    throw InvalidArgument("compute_integrals: the image must be a non-empty 8-bit single-channel image");
  IntegralImages ii;
  if (with_tilted)
    cv::integral(gray, ii.sum, ii.sqsum, ii.tilted, CV_32S, CV_64F);
  else
    cv::integral(gray, ii.sum, ii.sqsum, CV_32S, CV_64F);
  return ii;
}

namespace detail {

HaarOffsets compile(const HaarFeature& f, int step) {
  HaarOffsets o;
  o.tilted = f.tilted;
  for (std::size_t i = 0; i < 3; ++i) {
    o.weight[i] = f.rects[i].weight;
    if (f.rects[i].weight == 0.f) continue;  // offsets 0: never read
    o.ofs[i] = f.tilted ? tilted_ofs(f.rects[i].rect, step) : upright_ofs(f.rects[i].rect, step);
  }
  return o;
}

LbpOffsets compile(const LbpFeature& f, int step) {
  LbpOffsets o;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      o.ofs[static_cast<std::size_t>(4 * r + c)] = (f.block.x + c * f.block.width) + step * (f.block.y + r * f.block.height);
  return o;
}

WindowNorm window_norm(const int* sum, int sum_step, const double* sq, int sq_step, cv::Size window) {
  // inner region Rect(1, 1, w - 2, h - 2)
  const int x0 = 1, y0 = 1, x1 = window.width - 1, y1 = window.height - 1;
  const int valsum = sum[x0 + sum_step * y0] - sum[x1 + sum_step * y0] - sum[x0 + sum_step * y1] + sum[x1 + sum_step * y1];
  const double sqd = sq[x0 + sq_step * y0] - sq[x1 + sq_step * y0] - sq[x0 + sq_step * y1] + sq[x1 + sq_step * y1];
  // OpenCV keeps the squares in 32-bit ints and reads the window's sum as unsigned
  const auto valsqsum = static_cast<unsigned>(static_cast<std::uint64_t>(static_cast<std::int64_t>(sqd)));
  const double area = static_cast<double>(window.width - 2) * static_cast<double>(window.height - 2);
  double nf = area * valsqsum - static_cast<double>(valsum) * valsum;
  WindowNorm n;
  if (nf > 0.) {
    nf = std::sqrt(nf);
    n.factor = static_cast<float>(1. / nf);
    n.accepted = area * n.factor < 1e-1;
  }
  return n;
}

}  // namespace detail

WindowNorm haar_window_norm(const IntegralImages& ii, cv::Point origin, cv::Size window) {
  if (origin.x < 0 || origin.y < 0 || origin.x + window.width >= ii.sum.cols || origin.y + window.height >= ii.sum.rows)
    throw InvalidArgument("haar_window_norm: the window does not lie inside the image");
  const int* s = ii.sum.ptr<int>(origin.y) + origin.x;
  const double* q = ii.sqsum.ptr<double>(origin.y) + origin.x;
  return detail::window_norm(s, static_cast<int>(ii.sum.step1()), q, static_cast<int>(ii.sqsum.step1()), window);
}

float haar_raw_value(const HaarFeature& f, const IntegralImages& ii, cv::Point origin) {
  if (f.tilted && ii.tilted.empty())
    throw InvalidArgument("haar_raw_value: a tilted feature needs the tilted integral (compute_integrals(img, true))");
  const int step = static_cast<int>(ii.sum.step1());
  const auto o = detail::compile(f, step);
  const int* s = ii.sum.ptr<int>(origin.y) + origin.x;
  const int* t = f.tilted ? ii.tilted.ptr<int>(origin.y) + origin.x : s;
  return detail::raw_value(o, s, t);
}

int lbp_code(const LbpFeature& f, const IntegralImages& ii, cv::Point origin) {
  const auto o = detail::compile(f, static_cast<int>(ii.sum.step1()));
  return detail::code(o, ii.sum.ptr<int>(origin.y) + origin.x);
}

}  // namespace horopter::recognition
