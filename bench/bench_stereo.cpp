// Benchmarks of horopter::stereo (docs/benchmarks.md, section stereo).
//   stereo/zncc_match          our matcher (default ZnccParams: 11x11, 64 disparities,
//                              uniqueness, left-right check, sub-pixel) on 2000 points
//   stereo/zncc_match_no_lr    the same without the left-right check (half the searches)
//   stereo/zncc_match_slanted_robust  the same with a 13x13 slanted window and Cauchy weights
//   stereo/zncc_match_slanted_robust_symmetric  the sub-pixel step of the Middlebury tests
//                              (the above, forward and backward, averaged)
//   baseline/naive_zncc_match  the baseline (a naive matcher): for every candidate one pass over both
//                              windows accumulating sum L, sum R, sum L^2, sum R^2, sum LR,
//                              then the ZNCC; best candidate per point (no checks)
//   baseline/stereo_bm         cv::StereoBM (64 disparities, 11x11) on the whole pair, for context
// Data: the real 640x480 pair left12/right12 of opencv-doc, rectified with the calibration
// of the 10 training pairs (scripts/fetch-data.sh),
// found under $HOROPTER_DATA_CACHE or <source>/.cache/data.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/stereo.hpp"

namespace {

namespace fs = std::filesystem;
using namespace horopter::stereo;

// 64 disparities centred on the board of pair 12 (d ~ 140 px after rectification).
constexpr int kHalf = 5, kDmin = 108, kDmax = 171, kPoints = 2000;

fs::path data_dir() {
  if (const char* e = std::getenv("HOROPTER_DATA_CACHE")) return fs::path(e) / "stereo";
  return fs::path(__FILE__).parent_path().parent_path() / ".cache" / "data" / "stereo";
}

struct Fixture {
  cv::Mat left8, right8, left, right;  // 8-bit and CV_32F
  std::vector<cv::Point2f> points;
  Fixture() {
    const fs::path d = data_dir() / "chessboard";
    // Rectify pair 12 with the calibration of the 10 training pairs.
    std::vector<std::pair<fs::path, fs::path>> pairs;
    for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11}) {
      char l[32], r[32];
      std::snprintf(l, sizeof l, "left%02d.jpg", i);
      std::snprintf(r, sizeof r, "right%02d.jpg", i);
      pairs.emplace_back(d / l, d / r);
    }
    const auto cal = calibrate_chessboard(pairs, {{9, 6}, 0.025, 0.0});
    const Rectification rect = make_rectification(cal.calib);
    std::tie(left8, right8) = rectify_pair(rect, read_grey(d / "left12.jpg"), read_grey(d / "right12.jpg"));
    left8.convertTo(left, CV_32F);
    right8.convertTo(right, CV_32F);
    // 2000 Canny points, evenly subsampled, where the whole interval fits in the image.
    const cv::Rect roi(kDmax + kHalf + 2, kHalf + 2, left8.cols - kDmax - 2 * kHalf - 4, left8.rows - 2 * kHalf - 4);
    auto all = canny_points(left8, roi);
    if (all.size() < static_cast<std::size_t>(kPoints)) throw std::runtime_error("too few Canny points");
    const double step = static_cast<double>(all.size()) / kPoints;
    for (int i = 0; i < kPoints; ++i) points.push_back(all[static_cast<std::size_t>(i * step)]);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

ZnccParams params() {
  ZnccParams p;
  p.half_window = kHalf;
  p.d_min = kDmin;
  p.d_max = kDmax;
  return p;
}

/// The baseline, literally: per candidate one pass over both windows.
int naive_best(const cv::Mat& L, const cv::Mat& R, int x, int y, float* score) {
  const int w = 2 * kHalf + 1;
  const float n = static_cast<float>(w * w);
  int best = -1;
  float bs = -2.f;
  for (int d = kDmin; d <= kDmax; ++d) {
    float sl = 0, sr = 0, sll = 0, srr = 0, slr = 0;
    for (int r = -kHalf; r <= kHalf; ++r) {
      const float* lp = L.ptr<float>(y + r) + x - kHalf;
      const float* rp = R.ptr<float>(y + r) + x - d - kHalf;
      for (int j = 0; j < w; ++j) {
        const float a = lp[j], b = rp[j];
        sl += a;
        sr += b;
        sll += a * a;
        srr += b * b;
        slr += a * b;
      }
    }
    const float cov = slr - sl * sr / n, vl = sll - sl * sl / n, vr = srr - sr * sr / n;
    const float z = (vl > 0 && vr > 0) ? cov / std::sqrt(vl * vr) : -2.f;
    if (z > bs) bs = z, best = d;
  }
  *score = bs;
  return best;
}

void BM_zncc_match(benchmark::State& state) {
  const Fixture& f = fixture();
  const ZnccMatcher m(f.left8, f.right8, params());
  std::size_t matched = 0;
  for (auto _ : state) {
    auto r = m.match_rectified(f.points);
    matched = r.size();
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["points"] = kPoints;
  state.counters["matched"] = static_cast<double>(matched);
}

/// Times match_rectified on the fixture's points with the given parameters.
void time_matcher(benchmark::State& state, const ZnccParams& p) {
  const Fixture& f = fixture();
  const ZnccMatcher m(f.left8, f.right8, p);
  for (auto _ : state) {
    auto r = m.match_rectified(f.points);
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["points"] = kPoints;
}

void BM_zncc_match_no_lr(benchmark::State& state) {
  ZnccParams p = params();
  p.left_right_check = false;
  time_matcher(state, p);
}

/// The sub-pixel step of the Middlebury tests (13x13 slanted, Cauchy), with or without the backward estimate.
ZnccParams slanted_robust(bool symmetric) {
  ZnccParams p = params();
  p.subpixel_half_window = 6;
  p.slanted_subpixel = true;
  p.robust_subpixel = 2.385;
  p.symmetric_subpixel = symmetric;
  return p;
}

void BM_zncc_match_slanted_robust(benchmark::State& state) { time_matcher(state, slanted_robust(false)); }
void BM_zncc_match_slanted_robust_symmetric(benchmark::State& state) { time_matcher(state, slanted_robust(true)); }

void BM_naive_zncc_match(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<int> best(f.points.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      float s;
      best[i] = naive_best(f.left, f.right, static_cast<int>(f.points[i].x), static_cast<int>(f.points[i].y), &s);
    }
    benchmark::DoNotOptimize(best.data());
    benchmark::ClobberMemory();
  }
  // Agreement with our integer disparity (sanity: same search, same windows).
  ZnccParams p = params();
  p.subpixel = false;
  p.uniqueness = 0;
  p.left_right_check = false;
  p.min_score = -1;
  const auto ours = ZnccMatcher(f.left8, f.right8, p).match_rectified(f.points);
  std::size_t agree = 0;
  for (const auto& m : ours) agree += static_cast<int>(m.disparity) == best[m.index];
  state.counters["points"] = kPoints;
  state.counters["agree_with_ours"] = static_cast<double>(agree) / static_cast<double>(std::max<std::size_t>(1, ours.size()));
}

void BM_stereo_bm(benchmark::State& state) {
  const Fixture& f = fixture();
  auto bm = cv::StereoBM::create(kDmax - kDmin + 1, 2 * kHalf + 1);
  cv::Mat disp;
  for (auto _ : state) {
    bm->compute(f.left8, f.right8, disp);
    benchmark::DoNotOptimize(disp.data);
  }
}

}  // namespace

BENCHMARK(BM_zncc_match)->Name("stereo/zncc_match")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_zncc_match_no_lr)->Name("stereo/zncc_match_no_lr")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_zncc_match_slanted_robust)->Name("stereo/zncc_match_slanted_robust")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_zncc_match_slanted_robust_symmetric)
    ->Name("stereo/zncc_match_slanted_robust_symmetric")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_naive_zncc_match)->Name("baseline/naive_zncc_match")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_stereo_bm)->Name("baseline/stereo_bm")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
