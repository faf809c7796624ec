#include "horopter/stereo/zncc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"

namespace horopter::stereo {
namespace {

constexpr float kInvalid = -std::numeric_limits<float>::infinity();

/// Zero-means and normalises a window in place to unit L2 norm; returns the
/// grey standard deviation of the window (0 when flat).
double normalise(float* w, int n) {
  double s = 0, ss = 0;
  for (int i = 0; i < n; ++i) {
    s += w[i];
    ss += static_cast<double>(w[i]) * w[i];
  }
  const double mean = s / n;
  const double var = std::max(0.0, ss - s * mean);  // sum of squared deviations
  if (var <= 1e-9) return 0.0;
  const float m = static_cast<float>(mean);
  const float inv = static_cast<float>(1.0 / std::sqrt(var));
  for (int i = 0; i < n; ++i) w[i] = (w[i] - m) * inv;
  return std::sqrt(var / n);
}

/// Scores of all candidate windows of a strip (rows = w, cols = D + w - 1)
/// against a zero-mean unit-norm template: the dot products are accumulated
/// for all candidates at once (vectorised over q), the window sums and sums of
/// squares come from the strip's summed-area table (column sums + prefix).
void strip_scores(const float* __restrict tmpl, int w, const cv::Mat& strip, float* __restrict out) {
  const int cols = strip.cols;
  const int D = cols - w + 1;
  const int N = w * w;
  thread_local std::vector<float> corr;
  thread_local std::vector<double> ps, pq;
  corr.assign(static_cast<std::size_t>(D), 0.f);
  ps.assign(static_cast<std::size_t>(cols) + 1, 0.0);
  pq.assign(static_cast<std::size_t>(cols) + 1, 0.0);
  float* __restrict cr = corr.data();
  for (int r = 0; r < w; ++r) {
    const float* row = strip.ptr<float>(r);
    for (int j = 0; j < w; ++j) {
      const float a = tmpl[r * w + j];
      const float* __restrict s = row + j;
      for (int q = 0; q < D; ++q) cr[q] += a * s[q];
    }
  }
  // Summed-area table of the strip along x (its rows are exactly the window rows).
  for (int c = 0; c < cols; ++c) {
    double cs = 0, cq = 0;
    for (int r = 0; r < w; ++r) {
      const double v = strip.ptr<float>(r)[c];
      cs += v;
      cq += v * v;
    }
    ps[static_cast<std::size_t>(c) + 1] = ps[static_cast<std::size_t>(c)] + cs;
    pq[static_cast<std::size_t>(c) + 1] = pq[static_cast<std::size_t>(c)] + cq;
  }
  for (int q = 0; q < D; ++q) {
    const double s = ps[static_cast<std::size_t>(q + w)] - ps[static_cast<std::size_t>(q)];
    const double ss = pq[static_cast<std::size_t>(q + w)] - pq[static_cast<std::size_t>(q)];
    const double var = ss - s * s / N;
    out[q] = var > 1e-6 * N ? static_cast<float>(std::clamp(cr[q] / std::sqrt(var), -1.0, 1.0))
                            : kInvalid;
  }
}

/// Score of one sampled window against a zero-mean unit-norm template.
float window_score(const float* tmpl, const cv::Mat& win, int n) {
  const float* v = win.ptr<float>();
  double s = 0, ss = 0, dot = 0;
  for (int i = 0; i < n; ++i) {
    s += v[i];
    ss += static_cast<double>(v[i]) * v[i];
    dot += static_cast<double>(tmpl[i]) * v[i];
  }
  const double var = ss - s * s / n;
  return var > 1e-6 * n ? static_cast<float>(std::clamp(dot / std::sqrt(var), -1.0, 1.0)) : kInvalid;
}

bool inside(double x, double y, int h, const cv::Size& sz) {
  return x - h >= 0 && y - h >= 0 && x + h + 1 <= sz.width - 1 && y + h + 1 <= sz.height - 1;
}

enum class Verdict { ok, border, low_score, at_bound, not_unique };

/// Best candidate of a score array indexed by d - d_min.
Verdict pick(const std::vector<float>& sc, const ZnccParams& p, bool check_unique, int& best) {
  const int D = static_cast<int>(sc.size());
  int lo = -1, hi = -1;
  best = -1;
  for (int i = 0; i < D; ++i) {
    if (sc[static_cast<std::size_t>(i)] == kInvalid) continue;
    if (lo < 0) lo = i;
    hi = i;
    if (best < 0 || sc[static_cast<std::size_t>(i)] > sc[static_cast<std::size_t>(best)]) best = i;
  }
  if (best < 0 || hi - lo < 2) return Verdict::border;
  const float sb = sc[static_cast<std::size_t>(best)];
  if (sb < p.min_score) return Verdict::low_score;
  if (best == lo || best == hi) return Verdict::at_bound;
  if (check_unique && p.uniqueness > 0) {
    const double cb = (1.0 - sb) * (1.0 + p.uniqueness);
    for (int i = lo; i <= hi; ++i) {
      if (std::abs(i - best) <= 1 || sc[static_cast<std::size_t>(i)] == kInvalid) continue;
      if (cb >= 1.0 - sc[static_cast<std::size_t>(i)]) return Verdict::not_unique;
    }
  }
  return Verdict::ok;
}

float subpixel(const std::vector<float>& sc, int best) {
  const double sm = sc[static_cast<std::size_t>(best - 1)], s0 = sc[static_cast<std::size_t>(best)],
               sp = sc[static_cast<std::size_t>(best + 1)];
  if (sm == kInvalid || sp == kInvalid) return 0.f;
  const double den = sm - 2 * s0 + sp;
  if (!(den < 0)) return 0.f;
  return static_cast<float>(std::clamp(0.5 * (sm - sp) / den, -0.5, 0.5));
}

/// Gauss-Newton refinement of a rectified disparity (1-D Lucas-Kanade on the
/// normalised windows): minimises |Lhat - Rhat(d)|^2 = 2 - 2 ZNCC(d), with
/// Rhat(d) the zero-mean unit-norm right window centred at (cx - d, cy),
/// dRhat/dd = -(I - Rhat Rhat^T)(g_x - mean g_x)/|R - mean R|.
/// Stays within 1 px of d_int; returns d unchanged when ill-conditioned.
double refine_gauss_newton(const cv::Mat& right, const float* lhat, int h, float cx, float cy, double d,
                           int d_int, int iterations) {
  const int w = 2 * h + 1, N = w * w;
  cv::Mat patch;
  std::vector<double> R(static_cast<std::size_t>(N)), g(static_cast<std::size_t>(N));
  for (int it = 0; it < iterations; ++it) {
    cv::getRectSubPix(right, cv::Size(w + 2, w), cv::Point2f(cx - static_cast<float>(d), cy), patch, CV_32F);
    double sr = 0, sg = 0;
    for (int r = 0; r < w; ++r) {
      const float* row = patch.ptr<float>(r);
      for (int j = 0; j < w; ++j) {
        const auto k = static_cast<std::size_t>(r * w + j);
        R[k] = row[j + 1];
        g[k] = 0.5 * (row[j + 2] - row[j]);
        sr += R[k];
        sg += g[k];
      }
    }
    const double mr = sr / N, mg = sg / N;
    double nn = 0;
    for (int k = 0; k < N; ++k) nn += (R[static_cast<std::size_t>(k)] - mr) * (R[static_cast<std::size_t>(k)] - mr);
    if (!(nn > 1e-6 * N)) return d;
    const double n = std::sqrt(nn);
    double gr = 0;
    for (int k = 0; k < N; ++k) {
      auto& rk = R[static_cast<std::size_t>(k)];
      auto& gk = g[static_cast<std::size_t>(k)];
      rk = (rk - mr) / n;
      gk = -(gk - mg) / n;
      gr += gk * rk;
    }
    double num = 0, den = 0;
    for (int k = 0; k < N; ++k) {
      const double gk = g[static_cast<std::size_t>(k)] - gr * R[static_cast<std::size_t>(k)];
      num += gk * (lhat[k] - R[static_cast<std::size_t>(k)]);
      den += gk * gk;
    }
    if (!(den > 1e-12)) return d;
    const double step = std::clamp(num / den, -0.5, 0.5);
    d = std::clamp(d + step, d_int - 1.0, d_int + 1.0);
    if (std::abs(step) < 1e-3) break;
  }
  return d;
}

void count(MatchStats* st, Verdict v) {
  if (!st) return;
  switch (v) {
    case Verdict::border: ++st->border; break;
    case Verdict::low_score: ++st->low_score; break;
    case Verdict::at_bound: ++st->at_bound; break;
    case Verdict::not_unique: ++st->not_unique; break;
    case Verdict::ok: break;
  }
}

cv::Mat to_float_grey(const cv::Mat& m, const char* which) {
  if (m.empty()) throw InvalidArgument(std::string("The ") + which + " image is empty.");
  cv::Mat g;
  if (m.channels() == 3)
    cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
  else if (m.channels() == 1)
    g = m;
  else
    throw InvalidArgument(std::string("The ") + which + " image must have 1 or 3 channels.");
  cv::Mat f;
  g.convertTo(f, CV_32F);
  return f;
}

}  // namespace

ZnccMatcher::ZnccMatcher(const cv::Mat& left, const cv::Mat& right, const ZnccParams& p)
    : params_(p) {
  if (left.size() != right.size())
    throw InvalidArgument("The two images of a stereo pair have different sizes.", {},
                          std::to_string(left.cols) + "x" + std::to_string(left.rows) + " vs " +
                              std::to_string(right.cols) + "x" + std::to_string(right.rows));
  if (p.half_window < 1 || p.half_window > 32)
    throw InvalidArgument("ZNCC half window must be in [1, 32].", {}, std::to_string(p.half_window));
  if (p.d_max - p.d_min < 2)
    throw InvalidArgument("Disparity interval must hold at least 3 values.", {},
                          std::to_string(p.d_min) + ".." + std::to_string(p.d_max));
  if (!(p.min_score >= -1 && p.min_score <= 1) || !(p.uniqueness >= 0) || p.lr_tolerance < 0 ||
      !(p.min_texture >= 0))
    throw InvalidArgument("ZNCC parameters out of range (min_score, uniqueness, lr_tolerance, min_texture).");
  left_ = to_float_grey(left, "left");
  right_ = to_float_grey(right, "right");
}

std::vector<Match> ZnccMatcher::match_rectified(const std::vector<cv::Point2f>& pts,
                                                MatchStats* st) const {
  const ZnccParams& p = params_;
  const int h = p.half_window, w = 2 * h + 1, N = w * w;
  const int D = p.d_max - p.d_min + 1;
  const int ws = D + 2 * h;
  const cv::Size sz = left_.size();
  // Window offsets: the centred window, then (shiftable windows) the windows
  // shifted by h left/right and, for 2, up/down.
  std::vector<cv::Point> offsets;
  offsets.reserve(5);
  offsets.emplace_back(0, 0);
  if (p.shiftable_windows >= 1) {
    offsets.emplace_back(-h, 0);
    offsets.emplace_back(h, 0);
  }
  if (p.shiftable_windows >= 2) {
    offsets.emplace_back(0, -h);
    offsets.emplace_back(0, h);
  }
  const std::size_t K = offsets.size();
  std::vector<Match> out;
  out.reserve(pts.size());
  cv::Mat win, tmpl_r, back_strip;
  std::vector<cv::Mat> strips(K);
  std::vector<std::vector<float>> sc(K, std::vector<float>(static_cast<std::size_t>(D)));
  std::vector<float> raw(static_cast<std::size_t>(D)), comb(static_cast<std::size_t>(D)),
      back(static_cast<std::size_t>(D));
  std::vector<int> arg(static_cast<std::size_t>(D));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const float xl = pts[i].x, yl = pts[i].y;
    if (!std::isfinite(xl) || !std::isfinite(yl) || !inside(xl, yl, h, sz)) {
      if (st) ++st->border;
      continue;
    }
    bool textured = false, any_window = false;
    for (std::size_t k = 0; k < K; ++k) {
      auto& s_k = sc[k];
      std::fill(s_k.begin(), s_k.end(), kInvalid);
      const float cx = xl + static_cast<float>(offsets[k].x), cy = yl + static_cast<float>(offsets[k].y);
      if (!inside(cx, cy, h, sz)) continue;
      any_window = true;
      // Left window: sampled, zero-meaned and normalised once (per window position).
      cv::getRectSubPix(left_, cv::Size(w, w), cv::Point2f(cx, cy), win, CV_32F);
      if (!win.isContinuous()) win = win.clone();
      if (normalise(win.ptr<float>(), N) < std::max(p.min_texture, 1e-6)) continue;
      textured = true;
      // Right strip: column c <-> x = cx - d_max - h + c; candidate d <-> columns [d_max - d, +w).
      cv::getRectSubPix(right_, cv::Size(ws, w),
                        cv::Point2f(cx - static_cast<float>(p.d_max + h) + 0.5f * static_cast<float>(ws - 1), cy),
                        strips[k], CV_32F);
      strip_scores(win.ptr<float>(), w, strips[k], raw.data());
      for (int di = 0; di < D; ++di)
        if (inside(cx - static_cast<float>(p.d_min + di), cy, h, sz))
          s_k[static_cast<std::size_t>(di)] = raw[static_cast<std::size_t>(D - 1 - di)];
    }
    if (!any_window || !textured) {
      if (st) ++(any_window ? st->no_texture : st->border);
      continue;
    }
    // Score of a disparity: the best of its windows.
    for (int di = 0; di < D; ++di) {
      float b = kInvalid;
      int a = -1;
      for (std::size_t k = 0; k < K; ++k)
        if (sc[k][static_cast<std::size_t>(di)] > b) b = sc[k][static_cast<std::size_t>(di)], a = static_cast<int>(k);
      comb[static_cast<std::size_t>(di)] = b;
      arg[static_cast<std::size_t>(di)] = a;
    }
    int best = -1;
    const Verdict v = pick(comb, p, true, best);
    if (v != Verdict::ok) {
      count(st, v);
      continue;
    }
    const auto kb = static_cast<std::size_t>(arg[static_cast<std::size_t>(best)]);
    const float ox = static_cast<float>(offsets[kb].x), oy = static_cast<float>(offsets[kb].y);
    const int d_best = p.d_min + best;
    if (p.left_right_check) {
      // Right window of the winning position at the best candidate becomes the
      // template; search the left row.
      const int q = D - 1 - best;
      strips[kb](cv::Rect(q, 0, w, w)).copyTo(tmpl_r);
      normalise(tmpl_r.ptr<float>(), N);
      const float xr = xl + ox - static_cast<float>(d_best), yr = yl + oy;
      cv::getRectSubPix(left_, cv::Size(ws, w),
                        cv::Point2f(xr + static_cast<float>(p.d_min - h) + 0.5f * static_cast<float>(ws - 1), yr),
                        back_strip, CV_32F);
      strip_scores(tmpl_r.ptr<float>(), w, back_strip, raw.data());
      for (int di = 0; di < D; ++di)
        back[static_cast<std::size_t>(di)] =
            inside(xr + static_cast<float>(p.d_min + di), yr, h, sz) ? raw[static_cast<std::size_t>(di)] : kInvalid;
      int best_back = -1;
      const auto it = std::max_element(back.begin(), back.end());
      if (*it != kInvalid) best_back = static_cast<int>(it - back.begin());
      if (best_back < 0 || std::abs(best_back - best) > p.lr_tolerance) {
        if (st) ++st->lr_failed;
        continue;
      }
    }
    // Sub-pixel: parabola through the score curve of the winning window
    // position, then Gauss-Newton on the normalised windows.
    double d_sub = d_best;
    if (p.subpixel) {
      d_sub += subpixel(sc[kb], best);
      if (p.subpixel_iterations > 0) {
        cv::getRectSubPix(left_, cv::Size(w, w), cv::Point2f(xl + ox, yl + oy), win, CV_32F);
        if (!win.isContinuous()) win = win.clone();
        normalise(win.ptr<float>(), N);
        d_sub = refine_gauss_newton(right_, win.ptr<float>(), h, xl + ox, yl + oy, d_sub, d_best,
                                    p.subpixel_iterations);
      }
    }
    Match m;
    m.index = i;
    m.left = pts[i];
    m.disparity = static_cast<float>(d_sub);
    m.right = cv::Point2f(xl - m.disparity, yl);
    m.score = comb[static_cast<std::size_t>(best)];
    out.push_back(m);
    if (st) ++st->matched;
  }
  return out;
}

std::vector<Match> ZnccMatcher::match_epipolar(const std::vector<cv::Point2f>& pts,
                                               const cv::Matx33d& F, MatchStats* st) const {
  for (int k = 0; k < 9; ++k)
    if (!std::isfinite(F.val[k])) throw InvalidArgument("Fundamental matrix is not finite.");
  const ZnccParams& p = params_;
  const int h = p.half_window, w = 2 * h + 1, N = w * w;
  const int D = p.d_max - p.d_min + 1;
  const cv::Size sz = left_.size();
  std::vector<Match> out;
  cv::Mat win, rwin, best_win;
  std::vector<float> sc(static_cast<std::size_t>(D)), back(static_cast<std::size_t>(D));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double xl = pts[i].x, yl = pts[i].y;
    if (!std::isfinite(xl) || !std::isfinite(yl) || !inside(xl, yl, h, sz)) {
      if (st) ++st->border;
      continue;
    }
    const cv::Vec3d l = F * cv::Vec3d(xl, yl, 1.0);
    if (!(std::abs(l[1]) > std::abs(l[0]))) {
      if (st) ++st->bad_epipolar;
      continue;
    }
    cv::getRectSubPix(left_, cv::Size(w, w), cv::Point2f(static_cast<float>(xl), static_cast<float>(yl)), win, CV_32F);
    if (!win.isContinuous()) win = win.clone();
    if (normalise(win.ptr<float>(), N) < std::max(p.min_texture, 1e-6)) {
      if (st) ++st->no_texture;
      continue;
    }
    auto yr_of = [&](double xr) { return -(l[0] * xr + l[2]) / l[1]; };
    for (int di = 0; di < D; ++di) {
      const double xr = xl - (p.d_min + di), yr = yr_of(xr);
      if (!inside(xr, yr, h, sz)) {
        sc[static_cast<std::size_t>(di)] = kInvalid;
        continue;
      }
      cv::getRectSubPix(right_, cv::Size(w, w), cv::Point2f(static_cast<float>(xr), static_cast<float>(yr)), rwin, CV_32F);
      sc[static_cast<std::size_t>(di)] = window_score(win.ptr<float>(), rwin, N);
    }
    int best = -1;
    const Verdict v = pick(sc, p, true, best);
    if (v != Verdict::ok) {
      count(st, v);
      continue;
    }
    const double xr_b = xl - (p.d_min + best), yr_b = yr_of(xr_b);
    if (p.left_right_check) {
      cv::getRectSubPix(right_, cv::Size(w, w), cv::Point2f(static_cast<float>(xr_b), static_cast<float>(yr_b)), best_win, CV_32F);
      if (!best_win.isContinuous()) best_win = best_win.clone();
      normalise(best_win.ptr<float>(), N);
      const cv::Vec3d lb = F.t() * cv::Vec3d(xr_b, yr_b, 1.0);
      int best_back = -1;
      if (std::abs(lb[1]) > std::abs(lb[0])) {
        for (int di = 0; di < D; ++di) {
          const double x = xr_b + (p.d_min + di), y = -(lb[0] * x + lb[2]) / lb[1];
          if (!inside(x, y, h, sz)) {
            back[static_cast<std::size_t>(di)] = kInvalid;
            continue;
          }
          cv::getRectSubPix(left_, cv::Size(w, w), cv::Point2f(static_cast<float>(x), static_cast<float>(y)), rwin, CV_32F);
          back[static_cast<std::size_t>(di)] = window_score(best_win.ptr<float>(), rwin, N);
        }
        const auto it = std::max_element(back.begin(), back.end());
        if (*it != kInvalid) best_back = static_cast<int>(it - back.begin());
      }
      if (best_back < 0 || std::abs(best_back - best) > p.lr_tolerance) {
        if (st) ++st->lr_failed;
        continue;
      }
    }
    const float delta = p.subpixel ? subpixel(sc, best) : 0.f;
    Match m;
    m.index = i;
    m.left = pts[i];
    m.disparity = static_cast<float>(p.d_min + best) + delta;
    const double xr = xl - m.disparity;
    m.right = cv::Point2f(static_cast<float>(xr), static_cast<float>(yr_of(xr)));
    m.score = sc[static_cast<std::size_t>(best)];
    out.push_back(m);
    if (st) ++st->matched;
  }
  return out;
}

std::vector<Match> match_rectified(const cv::Mat& left, const cv::Mat& right,
                                   const std::vector<cv::Point2f>& left_points,
                                   const ZnccParams& params, MatchStats* stats) {
  return ZnccMatcher(left, right, params).match_rectified(left_points, stats);
}

}  // namespace horopter::stereo
