// Gentle AdaBoost stumps: the fitted split is the best one found by trying
// every threshold (Haar) or every category subset (LBP) of every feature on
// small hand-made sets; weight trimming; the stage threshold rule; a stage
// boosted on a separable set; the result does not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include <opencv2/core/utility.hpp>

#include "error_of.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/cascade_boost.hpp"

using namespace horopter::recognition;

namespace {

// Windows of random texture (std well above OpenCV's gate of 10).
std::vector<cv::Mat> textures(int n, cv::Size s, unsigned seed) {
  std::vector<cv::Mat> out;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 255);
  for (int i = 0; i < n; ++i) {
    cv::Mat m(s, CV_8UC1);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) m.at<uchar>(y, x) = static_cast<uchar>(d(rng));
    out.push_back(m);
  }
  return out;
}

// Weighted squared error of the best constant on each side of a partition.
double partition_error(const std::vector<double>& w, const std::vector<int>& y, const std::vector<std::uint8_t>& active,
                       const std::vector<bool>& left) {
  double WL = 0, SL = 0, WR = 0, SR = 0, Q = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!active[i]) continue;
    Q += w[i];
    (left[i] ? WL : WR) += w[i];
    (left[i] ? SL : SR) += w[i] * y[i];
  }
  if (WL <= 0 || WR <= 0) return INFINITY;
  return Q - SL * SL / WL - SR * SR / WR;
}

double stump_error(const FeatureResponses& r, const Stump& k, const std::vector<double>& w, const std::vector<int>& y,
                   const std::vector<std::uint8_t>& active) {
  std::vector<bool> left(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const auto f = static_cast<std::size_t>(k.feature);
    if (r.type() == CascadeFeatureType::Haar)
      left[i] = r.values(f)[i] < k.threshold;
    else {
      const int c = r.codes(f)[i];
      left[i] = (k.subset[static_cast<std::size_t>(c >> 5)] >> (c & 31)) & 1;
    }
  }
  return partition_error(w, y, active, left);
}

void random_weights(std::size_t n, unsigned seed, std::vector<double>& w, std::vector<int>& y) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  w.resize(n);
  y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = u(rng);
    y[i] = (rng() % 2) ? 1 : -1;
  }
}

}  // namespace

TEST(CascadeBoost, HaarStumpThresholdIsTheBestOfEveryThresholdOfEveryFeature) {
  const cv::Size win(6, 6);
  const auto windows = textures(12, win, 5);
  const auto pool = generate_haar_features(win, HaarMode::All);
  const auto r = FeatureResponses::haar(windows, pool);
  std::vector<double> w;
  std::vector<int> y;
  random_weights(windows.size(), 9, w, y);
  std::vector<std::uint8_t> active(windows.size(), 1);
  active[3] = 0;  // a trimmed sample takes no part in the fit
  const StumpFit fit = fit_stump(r, w, y, active);
  ASSERT_TRUE(fit.valid);

  // brute force: every feature, every threshold between two sorted values of the active samples
  double best = INFINITY;
  for (std::size_t f = 0; f < pool.size(); ++f) {
    const float* v = r.values(f);
    for (std::size_t a = 0; a < windows.size(); ++a) {
      std::vector<bool> left(windows.size());
      for (std::size_t i = 0; i < windows.size(); ++i) left[i] = v[i] <= v[a];
      best = std::min(best, partition_error(w, y, active, left));
    }
  }
  const double got = stump_error(r, fit.stump, w, y, active);
  EXPECT_NEAR(got, best, 1e-12);
  // the leaves are the weighted label means of the two sides
  double WL = 0, SL = 0;
  for (std::size_t i = 0; i < windows.size(); ++i)
    if (active[i] && r.values(static_cast<std::size_t>(fit.stump.feature))[i] < fit.stump.threshold) {
      WL += w[i];
      SL += w[i] * y[i];
    }
  EXPECT_NEAR(fit.stump.left, SL / WL, 1e-6);
  EXPECT_GE(fit.stump.left, -1.f);
  EXPECT_LE(fit.stump.left, 1.f);
}

TEST(CascadeBoost, HaarStumpOnAHandMadeSetSplitsWhereTheLabelsChange) {
  // 8x8 windows: left half dark and right half bright for the positives,
  // the reverse for the negatives; one sample of each class is mixed up.
  std::vector<cv::Mat> windows;
  std::vector<int> y;
  std::mt19937 rng(1);
  for (int i = 0; i < 10; ++i) {
    const bool pos = i < 5;
    cv::Mat m(8, 8, CV_8UC1);
    const int lo = 40 + static_cast<int>(rng() % 20), hi = 200 + static_cast<int>(rng() % 20);
    for (int yy = 0; yy < 8; ++yy)
      for (int x = 0; x < 8; ++x) m.at<uchar>(yy, x) = static_cast<uchar>((x < 4) == pos ? lo : hi);
    windows.push_back(m);
    y.push_back(pos ? 1 : -1);
  }
  // the x2 feature over the whole window: -1 * all + 2 * right half (value > 0 for positives)
  HaarFeature edge;
  edge.rects[0] = {cv::Rect(0, 0, 8, 8), -1.f};
  edge.rects[1] = {cv::Rect(4, 0, 4, 8), 2.f};
  HaarFeature useless;  // top-bottom edge: zero on every window
  useless.rects[0] = {cv::Rect(0, 0, 8, 8), -1.f};
  useless.rects[1] = {cv::Rect(0, 4, 8, 4), 2.f};
  const auto r = FeatureResponses::haar(windows, {useless, edge});
  const std::vector<double> w(10, 0.1);
  const StumpFit fit = fit_stump(r, w, y, std::vector<std::uint8_t>(10, 1));
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.stump.feature, 1);
  float maxneg = -INFINITY, minpos = INFINITY;
  for (int i = 0; i < 10; ++i) (y[static_cast<std::size_t>(i)] == 1 ? minpos : maxneg) =
      y[static_cast<std::size_t>(i)] == 1 ? std::min(minpos, r.values(1)[i]) : std::max(maxneg, r.values(1)[i]);
  EXPECT_LT(maxneg, 0.f);
  EXPECT_GT(minpos, 0.f);
  EXPECT_GT(fit.stump.threshold, maxneg);
  EXPECT_LE(fit.stump.threshold, minpos);
  EXPECT_FLOAT_EQ(fit.stump.left, -1.f);  // pure sides
  EXPECT_FLOAT_EQ(fit.stump.right, 1.f);
}

TEST(CascadeBoost, LbpStumpSubsetIsTheBestOfEveryCategorySubset) {
  const cv::Size win(6, 6);
  const auto windows = textures(14, win, 21);
  const auto pool = generate_lbp_features(win);
  const auto r = FeatureResponses::lbp(windows, pool);
  std::vector<double> w;
  std::vector<int> y;
  random_weights(windows.size(), 4, w, y);
  const std::vector<std::uint8_t> active(windows.size(), 1);
  const StumpFit fit = fit_stump(r, w, y, active);
  ASSERT_TRUE(fit.valid);
  double best = INFINITY;
  for (std::size_t f = 0; f < pool.size(); ++f) {
    std::map<int, int> cat;  // distinct codes of this feature -> bit
    for (std::size_t i = 0; i < windows.size(); ++i) cat.emplace(r.codes(f)[i], 0);
    int b = 0;
    for (auto& [c, bit] : cat) bit = b++;
    ASSERT_LE(b, 14);
    for (int mask = 1; mask < (1 << b) - 1; ++mask) {
      std::vector<bool> left(windows.size());
      for (std::size_t i = 0; i < windows.size(); ++i) left[i] = (mask >> cat[r.codes(f)[i]]) & 1;
      best = std::min(best, partition_error(w, y, active, left));
    }
  }
  EXPECT_NEAR(stump_error(r, fit.stump, w, y, active), best, 1e-12);
}

TEST(CascadeBoost, ResultDoesNotDependOnTheThreadCount) {
  const cv::Size win(8, 8);
  const auto windows = textures(30, win, 2);
  const auto r = FeatureResponses::haar(windows, generate_haar_features(win, HaarMode::Basic));
  std::vector<double> w;
  std::vector<int> y;
  random_weights(windows.size(), 3, w, y);
  const std::vector<std::uint8_t> active(windows.size(), 1);
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const StumpFit one = fit_stump(r, w, y, active);
  cv::setNumThreads(threads);
  const StumpFit many = fit_stump(r, w, y, active);
  EXPECT_EQ(one.stump.feature, many.stump.feature);
  EXPECT_EQ(one.stump.threshold, many.stump.threshold);
  EXPECT_EQ(one.score, many.score);
}

TEST(CascadeBoost, WeightTrimmingKeepsTheHeaviestShare) {
  const std::vector<double> w = {0.05, 0.5, 0.1, 0.3, 0.05};
  EXPECT_EQ(trim_weights(w, 0.85), (std::vector<std::uint8_t>{0, 1, 1, 1, 0}));
  EXPECT_EQ(trim_weights(w, 0.5), (std::vector<std::uint8_t>{0, 1, 0, 0, 0}));
  EXPECT_EQ(trim_weights(w, 1.0), (std::vector<std::uint8_t>{1, 1, 1, 1, 1}));
  // ties at the cut-off are all kept
  EXPECT_EQ(trim_weights({0.25, 0.25, 0.25, 0.25}, 0.3), (std::vector<std::uint8_t>{1, 1, 1, 1}));
}

TEST(CascadeBoost, StageThresholdKeepsTheRequestedHitRateUnderOpenCVsOffset) {
  std::vector<double> sums;
  for (int i = 1; i <= 10; ++i) sums.push_back(0.1 * i);
  const float t = stage_threshold_for_hit_rate(sums, 0.9);  // rank floor(0.1 * 10) = 1: 0.2
  const double eff = effective_stage_threshold(t);
  EXPECT_LE(eff, 0.2);
  EXPECT_GT(eff, 0.1);
  int pass = 0;
  for (double s : sums) pass += s < eff ? 0 : 1;
  EXPECT_EQ(pass, 9);
  const float all = stage_threshold_for_hit_rate(sums, 1.0);
  EXPECT_LE(static_cast<double>(effective_stage_threshold(all)), 0.1);
}

TEST(CascadeBoost, StageOnASeparableSetMeetsItsTargets) {
  const cv::Size win(8, 8);
  std::vector<cv::Mat> windows = textures(60, win, 8);
  std::vector<int> y(60, -1);
  for (int i = 0; i < 30; ++i) {  // positives: a bright band across the middle rows
    windows[static_cast<std::size_t>(i)].rowRange(3, 5) = cv::Scalar(255);
    y[static_cast<std::size_t>(i)] = 1;
  }
  const auto r = FeatureResponses::haar(windows, generate_haar_features(win, HaarMode::Basic));
  CascadeStageParams p;
  p.min_hit_rate = 1.0;
  p.max_false_alarm = 0.1;
  p.max_weak_count = 20;
  const BoostedStage st = boost_stage(r, y, p);
  EXPECT_EQ(st.hit_rate, 1.0);
  EXPECT_LE(st.false_alarm, 0.1);
  EXPECT_GE(st.stage.weak.size(), 1u);
  EXPECT_LE(st.stage.weak.size(), 20u);
}

TEST(CascadeBoost, BadInputIsRejected) {
  const cv::Size win(6, 6);
  const auto windows = textures(4, win, 1);
  const auto r = FeatureResponses::haar(windows, generate_haar_features(win, HaarMode::Basic));
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)boost_stage(r, {1, 1, 1, 1}, {}); });
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)boost_stage(r, {1, -1, 2, 1}, {}); });
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)fit_stump(r, {1.0}, {1}, {1}); });
  std::vector<cv::Mat> flat = windows;
  flat.push_back(cv::Mat(win, CV_8UC1, cv::Scalar(9)));
  EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([&] {
              (void)FeatureResponses::haar(flat, generate_haar_features(win, HaarMode::Basic));
            }).what.find("variance gate"),
            std::string::npos);
  std::vector<cv::Mat> mixed = windows;
  mixed.push_back(cv::Mat(7, 6, CV_8UC1, cv::Scalar(9)));
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)FeatureResponses::lbp(mixed, generate_lbp_features(win)); });
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)FeatureResponses::lbp({}, generate_lbp_features(win)); });
}
