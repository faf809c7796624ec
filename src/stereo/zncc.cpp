#include "horopter/stereo/zncc.hpp"

#include "horopter/stereo/zncc_score.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include <opencv2/imgproc.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "horopter/detail/grey.hpp"
#include "horopter/error.hpp"

namespace horopter::stereo {
namespace {

constexpr float kInvalid = -std::numeric_limits<float>::infinity();

using v8f = float __attribute__((vector_size(32)));

// Loads through an out-parameter: returning a 32-byte vector by value changes
// the ABI when AVX is not enabled (-Wpsabi), e.g. in the sanitizer build.
inline void load8(v8f& v, const float* p) { std::memcpy(&v, p, sizeof v); }

/// sum_i a_i b_i in 8 float lanes (the order differs from a serial sum).
inline float dot8(const float* a, const float* b, int n) {
  v8f acc{};
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    v8f x, y;
    load8(x, a + i);
    load8(y, b + i);
    acc += x * y;
  }
  float s = 0.f;
  for (; i < n; ++i) s += a[i] * b[i];
  for (int l = 0; l < 8; ++l) s += acc[l];
  return s;
}

/// sum_i a_i in 8 float lanes.
inline float sum8(const float* a, int n) {
  v8f acc{};
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    v8f x;
    load8(x, a + i);
    acc += x;
  }
  float s = 0.f;
  for (; i < n; ++i) s += a[i];
  for (int l = 0; l < 8; ++l) s += acc[l];
  return s;
}

/// Zero-means and normalises a window in place to unit L2 norm; returns the
/// grey standard deviation of the window (0 when flat).
double normalise(float* w, int n) {
  const float m = sum8(w, n) / static_cast<float>(n);
  for (int i = 0; i < n; ++i) w[i] -= m;  // two-pass: no cancellation
  const double var = dot8(w, w, n);       // sum of squared deviations
  if (var <= 1e-9) return 0.0;
  const float inv = static_cast<float>(1.0 / std::sqrt(var));
  for (int i = 0; i < n; ++i) w[i] *= inv;
  return std::sqrt(var / n);
}

/// Dot products of the template with the candidate windows q0 .. q0 + 8*kV - 1
/// of the strip; the kV accumulators stay in registers over the whole window.
template <int kV>
inline void correlate_block(const float* __restrict tmpl, int w, const cv::Mat& strip, int q0, float* __restrict cr) {
  v8f acc[kV];
  for (int v = 0; v < kV; ++v) acc[v] = v8f{};
  for (int r = 0; r < w; ++r) {
    const float* row = strip.ptr<float>(r) + q0;
    const float* t = tmpl + r * w;
    for (int j = 0; j < w; ++j) {
      const float a = t[j];
      for (int v = 0; v < kV; ++v) {
        v8f x;
        load8(x, row + j + 8 * v);
        acc[v] += a * x;
      }
    }
  }
  std::memcpy(cr + q0, acc, sizeof acc);
}

/// Scores of all candidate windows of a strip (rows = w, cols = D + w - 1)
/// against a zero-mean unit-norm template: one multiply-add per window pixel
/// and candidate, vectorised over the candidates. The window sums and sums of
/// squares come from the image's integral images when the strip is a view of
/// the image at integer position (x0, y0) (isum/isq non-null), otherwise from
/// the strip's own summed-area table (column sums + prefix).
void strip_scores(const float* __restrict tmpl, int w, const cv::Mat& strip, float* __restrict out,
                  const cv::Mat* isum = nullptr, const cv::Mat* isq = nullptr, int x0 = 0, int y0 = 0) {
  const int cols = strip.cols;
  const int D = cols - w + 1;
  const int N = w * w;
  thread_local std::vector<float> corr, var;
  thread_local std::vector<double> ps, pq;
  corr.resize(static_cast<std::size_t>(D) + 32);
  var.resize(static_cast<std::size_t>(D));
  float* __restrict cr = corr.data();
  int q0 = 0;
  for (; q0 + 32 <= D; q0 += 32) correlate_block<4>(tmpl, w, strip, q0, cr);
  for (; q0 + 8 <= D; q0 += 8) correlate_block<1>(tmpl, w, strip, q0, cr);
  for (int q = q0; q < D; ++q) {
    float a = 0.f;
    for (int r = 0; r < w; ++r) {
      const float* row = strip.ptr<float>(r) + q;
      for (int j = 0; j < w; ++j) a += tmpl[r * w + j] * row[j];
    }
    cr[q] = a;
  }
  // Sum of squared deviations of every candidate window (double: exact box sums).
  float* __restrict vr = var.data();
  const double invN = 1.0 / N;
  if (isum && isq) {
    const double* st = isum->ptr<double>(y0) + x0;
    const double* sb = isum->ptr<double>(y0 + w) + x0;
    const double* qt = isq->ptr<double>(y0) + x0;
    const double* qb = isq->ptr<double>(y0 + w) + x0;
    for (int q = 0; q < D; ++q) {
      const double sum = sb[q + w] - st[q + w] - sb[q] + st[q];
      const double ss = qb[q + w] - qt[q + w] - qb[q] + qt[q];
      vr[q] = static_cast<float>(ss - sum * sum * invN);
    }
  } else {
    ps.assign(static_cast<std::size_t>(cols) + 1, 0.0);
    pq.assign(static_cast<std::size_t>(cols) + 1, 0.0);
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
      const double sum = ps[static_cast<std::size_t>(q + w)] - ps[static_cast<std::size_t>(q)];
      const double ss = pq[static_cast<std::size_t>(q + w)] - pq[static_cast<std::size_t>(q)];
      vr[q] = static_cast<float>(ss - sum * sum * invN);
    }
  }
  // ZNCC = <Lhat, R> / sqrt(sum (R - mean R)^2) (branch-free, vectorisable).
  const float thr = 1e-6f * static_cast<float>(N);
  for (int q = 0; q < D; ++q) {
    const float v = vr[q] > thr ? vr[q] : 1.f;
    const float z = std::min(1.f, std::max(-1.f, cr[q] / std::sqrt(v)));
    out[q] = vr[q] > thr ? z : kInvalid;
  }
}

/// A (cols x rows) block of img whose top-left sample is at (x0, y0): a view
/// into the image when (x0, y0) is integer and the block lies inside (sets
/// *integer), otherwise a bilinear resample (border replicated) into buf.
cv::Mat sample_block(const cv::Mat& img, float x0, float y0, int cols, int rows, cv::Mat& buf, bool* integer) {
  const bool whole = x0 == std::floor(x0) && y0 == std::floor(y0);
  const cv::Rect r(static_cast<int>(x0), static_cast<int>(y0), cols, rows);
  if (whole && (r & cv::Rect(0, 0, img.cols, img.rows)) == r) {
    if (integer) *integer = true;
    return img(r);
  }
  if (integer) *integer = false;
  cv::getRectSubPix(img, cv::Size(cols, rows),
                    cv::Point2f(x0 + 0.5f * static_cast<float>(cols - 1), y0 + 0.5f * static_cast<float>(rows - 1)), buf,
                    CV_32F);
  return buf;
}

/// Score of one sampled w x w window (continuous) against a zero-mean
/// unit-norm template: zncc_unit_template, clamped to [-1, 1].
float window_score(const float* tmpl, const cv::Mat& win, int w) {
  const std::optional<double> z = zncc_unit_template(tmpl, win.ptr<float>(), w, w);
  return z ? static_cast<float>(std::clamp(*z, -1.0, 1.0)) : kInvalid;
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
  return static_cast<float>(parabola_peak_offset(sm, s0, sp));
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
  thread_local std::vector<float> Rb, gb, eb;
  Rb.resize(static_cast<std::size_t>(N));
  gb.resize(static_cast<std::size_t>(N));
  eb.resize(static_cast<std::size_t>(N));
  float* R = Rb.data();
  float* g = gb.data();
  float* e = eb.data();
  for (int it = 0; it < iterations; ++it) {
    cv::getRectSubPix(right, cv::Size(w + 2, w), cv::Point2f(cx - static_cast<float>(d), cy), patch, CV_32F);
    for (int r = 0; r < w; ++r) {
      const float* row = patch.ptr<float>(r);
      for (int j = 0; j < w; ++j) {
        R[r * w + j] = row[j + 1];
        g[r * w + j] = 0.5f * (row[j + 2] - row[j]);
      }
    }
    const float mr = sum8(R, N) / static_cast<float>(N), mg = sum8(g, N) / static_cast<float>(N);
    for (int k = 0; k < N; ++k) R[k] -= mr, g[k] = mg - g[k];  // g = -(g_x - mean g_x)
    const double nn = dot8(R, R, N);
    if (!(nn > 1e-6 * N)) return d;
    const float inv = static_cast<float>(1.0 / std::sqrt(nn));
    for (int k = 0; k < N; ++k) R[k] *= inv, g[k] *= inv;
    const float gr = dot8(g, R, N);
    for (int k = 0; k < N; ++k) g[k] -= gr * R[k], e[k] = lhat[k] - R[k];
    const double num = dot8(g, e, N), den = dot8(g, g, N);
    if (!(den > 1e-12)) return d;
    const double step = std::clamp(num / den, -0.5, 0.5);
    d = std::clamp(d + step, d_int - 1.0, d_int + 1.0);
    if (std::abs(step) < 1e-3) break;
  }
  return d;
}

/// Bilinear samples of an image and its x derivative at (x, y) with the same
/// weights; coordinates clamped to the image (border replicated).
struct Bilinear {
  const cv::Mat* img;
  const cv::Mat* gx;
  void at(double x, double y, float& v, float& g) const {
    x = std::clamp(x, 0.0, static_cast<double>(img->cols - 1));
    y = std::clamp(y, 0.0, static_cast<double>(img->rows - 1));
    const int x0 = std::min(static_cast<int>(x), img->cols - 2), y0 = std::min(static_cast<int>(y), img->rows - 2);
    const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
    const float w00 = (1 - fx) * (1 - fy), w01 = fx * (1 - fy), w10 = (1 - fx) * fy, w11 = fx * fy;
    const float* r0 = img->ptr<float>(y0) + x0;
    const float* r1 = img->ptr<float>(y0 + 1) + x0;
    const float* g0 = gx->ptr<float>(y0) + x0;
    const float* g1 = gx->ptr<float>(y0 + 1) + x0;
    v = w00 * r0[0] + w01 * r0[1] + w10 * r1[0] + w11 * r1[1];
    g = w00 * g0[0] + w01 * g0[1] + w10 * g1[0] + w11 * g1[1];
  }
};

/// Gauss-Newton refinement with a slanted and/or robustly weighted window of
/// half size h (the general case of refine_gauss_newton; rectified path).
/// refine_gauss_newton stays as the fast path of the default options (the
/// fronto-parallel, unweighted search window): routing those through this
/// function gives the same disparities but made the default matcher 1.3x
/// slower (bench stereo/zncc_match 3.8 -> 5.0 ms).
/// Model: the left pixel (cx + u, cy + v) corresponds to the right sample at
/// x = cx + u - (d + a u + b v), y = cy + v (a plane's disparity, linear in
/// the image; a = b = 0 when !slanted). Minimises sum_k w_k (Lhat_k -
/// Rhat_k(p))^2 over p = (d[, a, b]) with Lhat, Rhat the zero-mean unit-norm
/// windows; dRhat/dp_j = -(I - Rhat Rhat^T) centred(g_x c_j) / |R - mean R|
/// with c = (1, u, v), g_x the right image's x derivative (central
/// difference, interpolated) at the sample.
/// Weights (robust > 0): Cauchy, w = 1 / (1 + (r / s)^2), r = Lhat - Rhat,
/// recomputed every iteration (IRLS); the scale s = robust * 1.4826 *
/// median |r| is taken once, from the residual of the starting estimate (a
/// median per iteration doubled the cost and changed no Middlebury count by
/// more than one point).
/// d stays within 1 px of d_int; returns d unchanged when ill-conditioned.
double refine_general(const cv::Mat& left, const cv::Mat& right, const cv::Mat& right_gx, int h, float cx, float cy,
                      double d, int d_int, int iterations, bool slanted, double robust) {
  const int w = 2 * h + 1, N = w * w, np = slanted ? 3 : 1;
  const auto n = static_cast<std::size_t>(N);
  thread_local std::vector<float> L, R, G, J, W, res, tmp;
  L.resize(n);
  R.resize(n);
  G.resize(n);
  W.assign(n, 1.f);
  res.resize(n);
  tmp.resize(n);
  J.resize(3 * n);
  {
    cv::Mat lw;
    cv::getRectSubPix(left, cv::Size(w, w), cv::Point2f(cx, cy), lw, CV_32F);
    for (int r = 0; r < w; ++r) std::memcpy(L.data() + r * w, lw.ptr<float>(r), sizeof(float) * static_cast<std::size_t>(w));
  }
  if (normalise(L.data(), N) <= 0) return d;
  const Bilinear rb{&right, &right_gx};
  double p[3] = {d, 0.0, 0.0};
  float inv_s2 = 0.f;
  for (int it = 0; it < iterations; ++it) {
    for (int v = -h, k = 0; v <= h; ++v) {
      const double xr = cx - p[0] - p[2] * v;  // x of u = 0 in this row
      for (int u = -h; u <= h; ++u, ++k) rb.at(xr + (1.0 - p[1]) * u, cy + v, R[static_cast<std::size_t>(k)], G[static_cast<std::size_t>(k)]);
    }
    const float mr = sum8(R.data(), N) / static_cast<float>(N);
    for (float& r : R) r -= mr;
    const double nn2 = dot8(R.data(), R.data(), N);
    if (!(nn2 > 1e-6 * N)) return p[0];
    const auto inv = static_cast<float>(1.0 / std::sqrt(nn2));
    for (float& r : R) r *= inv;
    for (int j = 0; j < np; ++j) {
      float* Jj = J.data() + static_cast<std::ptrdiff_t>(j) * N;
      for (int v = -h, k = 0; v <= h; ++v)
        for (int u = -h; u <= h; ++u, ++k)
          Jj[k] = G[static_cast<std::size_t>(k)] * static_cast<float>(j == 0 ? 1 : (j == 1 ? u : v));
      const float m = sum8(Jj, N) / static_cast<float>(N);
      for (int k = 0; k < N; ++k) Jj[k] = -(Jj[k] - m) * inv;  // d R / d p_j = -g_x c_j, centred, scaled
      const float jr = dot8(Jj, R.data(), N);
      for (int k = 0; k < N; ++k) Jj[k] -= jr * R[static_cast<std::size_t>(k)];
    }
    for (int k = 0; k < N; ++k) res[static_cast<std::size_t>(k)] = L[static_cast<std::size_t>(k)] - R[static_cast<std::size_t>(k)];
    if (robust > 0) {
      if (it == 0) {  // the scale comes from the starting estimate's residual
        for (int k = 0; k < N; ++k) tmp[static_cast<std::size_t>(k)] = std::abs(res[static_cast<std::size_t>(k)]);
        std::nth_element(tmp.begin(), tmp.begin() + N / 2, tmp.end());
        const double sc = robust * 1.4826 * std::max<double>(tmp[static_cast<std::size_t>(N / 2)], 1e-12);
        inv_s2 = static_cast<float>(1.0 / (sc * sc));
      }
      for (int k = 0; k < N; ++k) {
        const float e = res[static_cast<std::size_t>(k)];
        W[static_cast<std::size_t>(k)] = 1.f / (1.f + e * e * inv_s2);
      }
    }
    // Weighted normal equations; res holds the residual e, reused as w * e.
    for (int k = 0; k < N; ++k) res[static_cast<std::size_t>(k)] *= W[static_cast<std::size_t>(k)];
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (int i = 0; i < np; ++i) {
      const float* Ji = J.data() + static_cast<std::ptrdiff_t>(i) * N;
      b[i] = dot8(Ji, res.data(), N);
      for (int k = 0; k < N; ++k) tmp[static_cast<std::size_t>(k)] = W[static_cast<std::size_t>(k)] * Ji[k];
      for (int j = 0; j <= i; ++j) A(i, j) = A(j, i) = dot8(tmp.data(), J.data() + static_cast<std::ptrdiff_t>(j) * N, N);
    }
    if (!(A(0, 0) > 1e-12)) return p[0];
    Eigen::Vector3d st = Eigen::Vector3d::Zero();
    if (np == 1) {
      st[0] = b[0] / A(0, 0);
    } else {
      // A tiny ridge on the slopes keeps the system regular on a straight edge,
      // where the slope along the edge is unobservable.
      A(1, 1) += 1e-6 * A(0, 0);
      A(2, 2) += 1e-6 * A(0, 0);
      const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
      if (ldlt.info() != Eigen::Success) return p[0];
      st = ldlt.solve(b);
      if (!st.allFinite()) return p[0];
    }
    const double step = std::clamp(st[0], -0.5, 0.5);
    p[0] = std::clamp(p[0] + step, d_int - 1.0, d_int + 1.0);
    for (int i = 1; i < np; ++i) p[i] = std::clamp(p[i] + st[i], -0.5, 0.5);
    if (std::abs(step) < 1e-3) break;
  }
  return p[0];
}

/// The options need refine_general (else the fast path refine_gauss_newton).
bool uses_general_refinement(const ZnccParams& p) {
  return p.subpixel && p.subpixel_iterations > 0 &&
         (p.slanted_subpixel || p.robust_subpixel > 0 ||
          (p.subpixel_half_window > 0 && p.subpixel_half_window != p.half_window));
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
  cv::Mat f;
  horopter::detail::to_grey(m, std::string("ZnccMatcher: the ") + which + " image").convertTo(f, CV_32F);
  return f;
}

[[noreturn]] void reject(const std::string& function, const std::string& what, const std::string& value) {
  throw InvalidArgument(function + ": " + what, {}, value);
}

std::string text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

/// Ranges of every field, and the fields that the other fields leave unused
/// (a field that does nothing must not be set).
void check_params(const ZnccParams& p, const std::string& f) {
  if (p.half_window < 1 || p.half_window > 32) reject(f, "half_window must be in [1, 32]", std::to_string(p.half_window));
  if (p.d_max - p.d_min < 2)
    reject(f, "the disparity interval [d_min, d_max] must hold at least 3 values",
           std::to_string(p.d_min) + ".." + std::to_string(p.d_max));
  if (!(p.min_score >= -1 && p.min_score <= 1)) reject(f, "min_score must be in [-1, 1]", text(p.min_score));
  if (!(p.uniqueness >= 0) || !std::isfinite(p.uniqueness)) reject(f, "uniqueness must be finite and >= 0", text(p.uniqueness));
  if (p.lr_tolerance < 0) reject(f, "lr_tolerance must be >= 0", std::to_string(p.lr_tolerance));
  if (!(p.min_texture >= 0) || !std::isfinite(p.min_texture)) reject(f, "min_texture must be finite and >= 0", text(p.min_texture));
  if (p.subpixel_iterations < 0) reject(f, "subpixel_iterations must be >= 0", std::to_string(p.subpixel_iterations));
  if (p.subpixel_half_window < 0 || p.subpixel_half_window > 32)
    reject(f, "subpixel_half_window must be in [0, 32]", std::to_string(p.subpixel_half_window));
  if (!(p.robust_subpixel >= 0) || !std::isfinite(p.robust_subpixel))
    reject(f, "robust_subpixel must be finite and >= 0", text(p.robust_subpixel));
  if (p.shiftable_windows < 0 || p.shiftable_windows > 2)
    reject(f, "shiftable_windows must be 0, 1 or 2", std::to_string(p.shiftable_windows));
  // Fields that the others leave unused.
  const ZnccParams d;
  if (!p.left_right_check && p.lr_tolerance != d.lr_tolerance)
    reject(f, "lr_tolerance is set but left_right_check is off", std::to_string(p.lr_tolerance));
  if (p.window_consistency && p.shiftable_windows == 0)
    reject(f, "window_consistency needs shiftable_windows >= 1", "0");
  if (!p.subpixel && p.subpixel_iterations != d.subpixel_iterations)
    reject(f, "subpixel_iterations is set but subpixel is off", std::to_string(p.subpixel_iterations));
  const bool refines = p.subpixel && p.subpixel_iterations > 0;
  if (!refines) {
    const char* why = p.subpixel ? " is set but subpixel_iterations is 0" : " is set but subpixel is off";
    if (p.subpixel_half_window != 0) reject(f, std::string("subpixel_half_window") + why, std::to_string(p.subpixel_half_window));
    if (p.slanted_subpixel) reject(f, std::string("slanted_subpixel") + why, "true");
    if (p.robust_subpixel != 0) reject(f, std::string("robust_subpixel") + why, text(p.robust_subpixel));
    if (p.symmetric_subpixel) reject(f, std::string("symmetric_subpixel") + why, "true");
  }
}

/// match_epipolar samples every candidate window on the epipolar line and
/// refines by the parabola only: the options of the rectified path must be off.
void check_epipolar_params(const ZnccParams& p, const std::string& f) {
  const char* only = " applies to rectified pairs only (match_rectified); set it to its off value";
  // The options that depend on another one first, so that the message names the field that was set.
  if (p.symmetric_subpixel) reject(f, std::string("symmetric_subpixel") + only + " false", "true");
  if (p.robust_subpixel != 0) reject(f, std::string("robust_subpixel") + only + " 0", text(p.robust_subpixel));
  if (p.slanted_subpixel) reject(f, std::string("slanted_subpixel") + only + " false", "true");
  if (p.subpixel_half_window != 0) reject(f, std::string("subpixel_half_window") + only + " 0", std::to_string(p.subpixel_half_window));
  if (p.subpixel_iterations != 0)
    reject(f, std::string("subpixel_iterations (Gauss-Newton refinement)") + only + " 0", std::to_string(p.subpixel_iterations));
  if (p.window_consistency) reject(f, std::string("window_consistency") + only + " false", "true");
  if (p.shiftable_windows != 0) reject(f, std::string("shiftable_windows") + only + " 0", std::to_string(p.shiftable_windows));
}

/// The search of match_rectified for one left point at a time, in named steps:
/// score every candidate disparity with every window position
/// (score_candidates), combine the windows and pick the best candidate
/// (choose), reject depth edges (straddles_depth_edge) and left-right
/// inconsistent matches (left_right_consistent), then refine to sub-pixel
/// (refine_subpixel). Holds the matcher's images and the working buffers of
/// one call.
class RectifiedSearch {
 public:
  RectifiedSearch(const cv::Mat& left, const cv::Mat& right, const cv::Mat& left_sum, const cv::Mat& left_sq,
                  const cv::Mat& right_sum, const cv::Mat& right_sq, const cv::Mat& left_gx, const cv::Mat& right_gx,
                  const ZnccParams& p)
      : left_(left), right_(right), left_sum_(left_sum), left_sq_(left_sq), right_sum_(right_sum),
        right_sq_(right_sq), left_gx_(left_gx), right_gx_(right_gx), p_(p), h_(p.half_window), w_(2 * h_ + 1),
        N_(w_ * w_), D_(p.d_max - p.d_min + 1), ws_(D_ + 2 * h_), sz_(left.size()),
        general_(uses_general_refinement(p)) {
    // Window offsets: the centred window, then (shiftable windows) the
    // windows shifted by h left/right and, for 2, up/down.
    offsets_.emplace_back(0, 0);
    if (p.shiftable_windows >= 1) {
      offsets_.emplace_back(-h_, 0);
      offsets_.emplace_back(h_, 0);
    }
    if (p.shiftable_windows >= 2) {
      offsets_.emplace_back(0, -h_);
      offsets_.emplace_back(0, h_);
    }
    const std::size_t K = offsets_.size();
    const auto D = static_cast<std::size_t>(D_);
    strips_.resize(K);
    strip_buf_.resize(K);
    sc_.assign(K, std::vector<float>(D));
    raw_.resize(D);
    comb_.resize(D);
    back_.resize(D);
    arg_.resize(D);
  }

  /// The match of the left point (xl, yl), or nullopt with the reason counted in st.
  std::optional<Match> match(float xl, float yl, MatchStats* st) {
    if (!std::isfinite(xl) || !std::isfinite(yl) || !inside(xl, yl, h_, sz_)) {
      if (st) ++st->border;
      return std::nullopt;
    }
    bool any_window = false;
    if (!score_candidates(xl, yl, any_window)) {
      if (st) ++(any_window ? st->no_texture : st->border);
      return std::nullopt;
    }
    int best = -1;
    const Verdict v = choose(best);
    if (v != Verdict::ok) {
      count(st, v);
      return std::nullopt;
    }
    if (straddles_depth_edge(best)) {
      if (st) ++st->depth_edge;
      return std::nullopt;
    }
    const auto kb = static_cast<std::size_t>(arg_[static_cast<std::size_t>(best)]);
    const float cx = xl + static_cast<float>(offsets_[kb].x), cy = yl + static_cast<float>(offsets_[kb].y);
    if (p_.left_right_check && !left_right_consistent(kb, cx, cy, best)) {
      if (st) ++st->lr_failed;
      return std::nullopt;
    }
    Match m;
    m.left = cv::Point2f(xl, yl);
    m.disparity = static_cast<float>(p_.subpixel ? refine_subpixel(kb, cx, cy, best) : p_.d_min + best);
    m.right = cv::Point2f(xl - m.disparity, yl);
    m.score = comb_[static_cast<std::size_t>(best)];
    return m;
  }

 private:
  /// sc_[k][d - d_min]: ZNCC of every candidate for window position k (the
  /// left window sampled, zero-meaned and normalised once per position; the
  /// right strip's window sums from the integral images when the strip lies
  /// at integer coordinates). False when no window is inside the image
  /// (any_window false) or none is textured.
  bool score_candidates(float xl, float yl, bool& any_window) {
    bool textured = false;
    any_window = false;
    for (std::size_t k = 0; k < offsets_.size(); ++k) {
      auto& s_k = sc_[k];
      std::fill(s_k.begin(), s_k.end(), kInvalid);
      const float cx = xl + static_cast<float>(offsets_[k].x), cy = yl + static_cast<float>(offsets_[k].y);
      if (!inside(cx, cy, h_, sz_)) continue;
      any_window = true;
      sample_block(left_, cx - static_cast<float>(h_), cy - static_cast<float>(h_), w_, w_, buf_, nullptr).copyTo(win_);
      if (normalise(win_.ptr<float>(), N_) < std::max(p_.min_texture, 1e-6)) continue;
      textured = true;
      // Right strip: column c <-> x = cx - d_max - h + c; candidate d <-> columns [d_max - d, +w).
      const float sx = cx - static_cast<float>(p_.d_max + h_), sy = cy - static_cast<float>(h_);
      bool integer = false;
      strips_[k] = sample_block(right_, sx, sy, ws_, w_, strip_buf_[k], &integer);
      if (integer)
        strip_scores(win_.ptr<float>(), w_, strips_[k], raw_.data(), &right_sum_, &right_sq_, static_cast<int>(sx),
                     static_cast<int>(sy));
      else
        strip_scores(win_.ptr<float>(), w_, strips_[k], raw_.data());
      for (int di = 0; di < D_; ++di)
        if (inside(cx - static_cast<float>(p_.d_min + di), cy, h_, sz_))
          s_k[static_cast<std::size_t>(di)] = raw_[static_cast<std::size_t>(D_ - 1 - di)];
    }
    return any_window && textured;
  }

  /// Score of a disparity: the best of its windows (with window_consistency
  /// the centred window's; the shifted windows only vote in
  /// straddles_depth_edge); then the best candidate with the min_score,
  /// interval-end and uniqueness tests.
  Verdict choose(int& best) {
    const std::size_t Kc = consistency() ? 1 : offsets_.size();
    for (int di = 0; di < D_; ++di) {
      float b = kInvalid;
      int a = -1;
      for (std::size_t k = 0; k < Kc; ++k)
        if (sc_[k][static_cast<std::size_t>(di)] > b) b = sc_[k][static_cast<std::size_t>(di)], a = static_cast<int>(k);
      comb_[static_cast<std::size_t>(di)] = b;
      arg_[static_cast<std::size_t>(di)] = a;
    }
    return pick(comb_, p_, true, best);
  }

  /// window_consistency: a shifted window that lies on another surface (a
  /// depth edge) prefers another disparity (more than 1 px away).
  bool straddles_depth_edge(int best) const {
    if (!consistency()) return false;
    for (std::size_t k = 1; k < offsets_.size(); ++k) {
      const auto it = std::max_element(sc_[k].begin(), sc_[k].end());
      if (*it != kInvalid && std::abs(static_cast<int>(it - sc_[k].begin()) - best) > 1) return true;
    }
    return false;
  }

  /// The right window of the winning position (centre cx, cy in the left
  /// image) at the best candidate becomes the template, searched along the
  /// left row; the two best disparities must agree within lr_tolerance.
  bool left_right_consistent(std::size_t kb, float cx, float cy, int best) {
    const int d_best = p_.d_min + best;
    const int q = D_ - 1 - best;
    strips_[kb](cv::Rect(q, 0, w_, w_)).copyTo(tmpl_r_);
    normalise(tmpl_r_.ptr<float>(), N_);
    const float xr = cx - static_cast<float>(d_best), yr = cy;
    const float sx = xr + static_cast<float>(p_.d_min - h_), sy = yr - static_cast<float>(h_);
    bool integer = false;
    const cv::Mat bs = sample_block(left_, sx, sy, ws_, w_, back_strip_, &integer);
    if (integer)
      strip_scores(tmpl_r_.ptr<float>(), w_, bs, raw_.data(), &left_sum_, &left_sq_, static_cast<int>(sx),
                   static_cast<int>(sy));
    else
      strip_scores(tmpl_r_.ptr<float>(), w_, bs, raw_.data());
    for (int di = 0; di < D_; ++di)
      back_[static_cast<std::size_t>(di)] =
          inside(xr + static_cast<float>(p_.d_min + di), yr, h_, sz_) ? raw_[static_cast<std::size_t>(di)] : kInvalid;
    int best_back = -1;
    const auto it = std::max_element(back_.begin(), back_.end());
    if (*it != kInvalid) best_back = static_cast<int>(it - back_.begin());
    return best_back >= 0 && std::abs(best_back - best) <= p_.lr_tolerance;
  }

  /// Sub-pixel disparity: parabola through the score curve of the winning
  /// window position, then Gauss-Newton on the normalised windows (the
  /// general or the fast path) and, with symmetric_subpixel, the mean with
  /// the backward estimate.
  double refine_subpixel(std::size_t kb, float cx, float cy, int best) {
    const int d_best = p_.d_min + best;
    double d_sub = d_best;
    d_sub += subpixel(sc_[kb], best);
    if (p_.subpixel_iterations <= 0) return d_sub;
    const int hs = p_.subpixel_half_window > 0 ? p_.subpixel_half_window : h_;
    d_sub = gauss_newton(left_, right_, right_gx_, cx, cy, d_sub, d_best, hs);
    if (p_.symmetric_subpixel) {
      // Backward estimate from the right pixel nearest the match (its window
      // unresampled, the left image interpolated), averaged with the forward one.
      const float xr = std::round(cx - static_cast<float>(d_sub)), yr = cy;
      if (inside(xr, yr, hs, sz_)) {
        const double back = -gauss_newton(right_, left_, left_gx_, xr, yr, -d_sub, -d_best, hs);
        if (std::abs(back - d_sub) <= 1.0) d_sub = 0.5 * (d_sub + back);
      }
    }
    return d_sub;
  }

  /// One Gauss-Newton refinement: the window of `from` at (cx, cy) against
  /// `to` at x = cx - d.
  double gauss_newton(const cv::Mat& from, const cv::Mat& to, const cv::Mat& to_gx, float cx, float cy, double d0,
                      int d_int, int hs) {
    if (general_)
      return refine_general(from, to, to_gx, hs, cx, cy, d0, d_int, p_.subpixel_iterations, p_.slanted_subpixel,
                            p_.robust_subpixel);
    cv::getRectSubPix(from, cv::Size(w_, w_), cv::Point2f(cx, cy), win_, CV_32F);
    if (!win_.isContinuous()) win_ = win_.clone();
    normalise(win_.ptr<float>(), N_);
    return refine_gauss_newton(to, win_.ptr<float>(), h_, cx, cy, d0, d_int, p_.subpixel_iterations);
  }

  bool consistency() const { return p_.window_consistency && offsets_.size() > 1; }

  const cv::Mat &left_, &right_, &left_sum_, &left_sq_, &right_sum_, &right_sq_, &left_gx_, &right_gx_;
  const ZnccParams& p_;
  const int h_, w_, N_, D_, ws_;
  const cv::Size sz_;
  const bool general_;  // slanted / robust / other window: refine_general
  std::vector<cv::Point> offsets_;
  cv::Mat win_, tmpl_r_, back_strip_, buf_;
  std::vector<cv::Mat> strips_, strip_buf_;
  std::vector<std::vector<float>> sc_;
  std::vector<float> raw_, comb_, back_;
  std::vector<int> arg_;
};

}  // namespace

void validate(const ZnccParams& p) { check_params(p, "ZnccParams"); }

void validate_epipolar(const ZnccParams& p) {
  check_params(p, "ZnccParams");
  check_epipolar_params(p, "ZnccParams (match_epipolar)");
}

ZnccParams ZnccParams::paper() { return ZnccParams{}; }

ZnccParams ZnccParams::epipolar() {
  ZnccParams p;
  p.subpixel_iterations = 0;
  return p;
}

ZnccParams ZnccParams::middlebury(int d_min, int d_max) {
  ZnccParams p;
  p.half_window = 4;
  p.d_min = d_min;
  p.d_max = d_max;
  p.min_score = 0.6;
  p.uniqueness = 1.0;
  p.lr_tolerance = 0;
  p.shiftable_windows = 2;
  p.window_consistency = true;
  p.subpixel_half_window = 6;
  p.slanted_subpixel = true;
  p.robust_subpixel = 2.385;
  p.symmetric_subpixel = true;
  return p;
}

ZnccParams ZnccParams::preset(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "epipolar") return epipolar();
  if (name == "middlebury") return middlebury();
  throw InvalidArgument("ZnccParams::preset: unknown preset (paper, epipolar, middlebury)", {}, name);
}

ZnccMatcher::ZnccMatcher(const cv::Mat& left, const cv::Mat& right, const ZnccParams& p)
    : params_(p) {
  if (left.size() != right.size())
    throw InvalidArgument("ZnccMatcher: the two images of the pair have different sizes", {},
                          std::to_string(left.cols) + "x" + std::to_string(left.rows) + " vs " +
                              std::to_string(right.cols) + "x" + std::to_string(right.rows));
  check_params(p, "ZnccMatcher");
  left_ = to_float_grey(left, "left");
  right_ = to_float_grey(right, "right");
  cv::integral(left_, left_sum_, left_sq_, CV_64F, CV_64F);
  cv::integral(right_, right_sum_, right_sq_, CV_64F, CV_64F);
  if (uses_general_refinement(p)) {
    // x derivatives (central difference, 0 in the border columns) for the general refinement.
    auto gradient_x = [](const cv::Mat& img) {
      cv::Mat g = cv::Mat::zeros(img.size(), CV_32F);
      for (int y = 0; y < img.rows; ++y) {
        const float* r = img.ptr<float>(y);
        float* o = g.ptr<float>(y);
        for (int x = 1; x + 1 < img.cols; ++x) o[x] = 0.5f * (r[x + 1] - r[x - 1]);
      }
      return g;
    };
    right_gx_ = gradient_x(right_);
    if (p.symmetric_subpixel) left_gx_ = gradient_x(left_);
  }
}

std::vector<Match> ZnccMatcher::match_rectified(const std::vector<cv::Point2f>& pts, MatchStats* st) const {
  RectifiedSearch search(left_, right_, left_sum_, left_sq_, right_sum_, right_sq_, left_gx_, right_gx_, params_);
  std::vector<Match> out;
  out.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::optional<Match> m = search.match(pts[i].x, pts[i].y, st);
    if (!m) continue;
    m->index = i;
    m->left = pts[i];
    out.push_back(*m);
    if (st) ++st->matched;
  }
  return out;
}

std::vector<Match> ZnccMatcher::match_epipolar(const std::vector<cv::Point2f>& pts,
                                               const cv::Matx33d& F, MatchStats* st) const {
  for (int k = 0; k < 9; ++k)
    if (!std::isfinite(F.val[k])) throw InvalidArgument("ZnccMatcher::match_epipolar: the fundamental matrix is not finite");
  check_epipolar_params(params_, "ZnccMatcher::match_epipolar");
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
      sc[static_cast<std::size_t>(di)] = window_score(win.ptr<float>(), rwin, w);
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
          back[static_cast<std::size_t>(di)] = window_score(best_win.ptr<float>(), rwin, w);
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
