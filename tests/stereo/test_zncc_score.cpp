// The one-window ZNCC and the parabola peak (stereo/zncc_score.hpp) that the
// epipolar matcher and slam's active search share: against the textbook
// two-pass formula, its invariance to gain and offset, flat windows, and the
// vertex of known parabolas.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "horopter/stereo/zncc_score.hpp"

using namespace horopter::stereo;

namespace {

/// ZNCC by its definition: both means subtracted, both norms divided out.
double zncc_textbook(const std::vector<double>& a, const std::vector<double>& b) {
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) * (a[i] - ma);
    bb += (b[i] - mb) * (b[i] - mb);
  }
  return ab / std::sqrt(aa * bb);
}

/// Zero-mean, unit-norm copy.
std::vector<double> unit_template(std::vector<double> t) {
  double m = 0;
  for (double v : t) m += v;
  m /= static_cast<double>(t.size());
  double n = 0;
  for (double& v : t) v -= m, n += v * v;
  for (double& v : t) v /= std::sqrt(n);
  return t;
}

}  // namespace

TEST(ZnccScore, MatchesTheDefinitionInsideAnImage) {
  std::mt19937 g(3);
  std::uniform_int_distribution<int> px(0, 255);
  const int W = 40, H = 30, w = 7;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(W) * H);
  for (auto& v : img) v = static_cast<std::uint8_t>(px(g));
  std::vector<double> raw(static_cast<std::size_t>(w) * w);
  for (auto& v : raw) v = px(g);
  const std::vector<double> t = unit_template(raw);
  for (int y0 : {0, 11, H - w})
    for (int x0 : {0, 17, W - w}) {
      std::vector<double> win;
      for (int r = 0; r < w; ++r)
        for (int c = 0; c < w; ++c) win.push_back(img[static_cast<std::size_t>(y0 + r) * W + x0 + c]);
      const std::optional<double> z = zncc_unit_template(t.data(), img.data() + y0 * W + x0, W, w);
      ASSERT_TRUE(z.has_value());
      EXPECT_NEAR(*z, zncc_textbook(raw, win), 1e-12) << x0 << " " << y0;
    }
}

TEST(ZnccScore, GainAndOffsetInvariantInFloatAndOne) {
  std::mt19937 g(4);
  std::normal_distribution<double> n(0, 1);
  const int w = 9;
  std::vector<double> raw(static_cast<std::size_t>(w) * w);
  for (auto& v : raw) v = 100 + 20 * n(g);
  const std::vector<double> t = unit_template(raw);
  // the window is the template's own image under gain 0.37 and offset 1e4 (far from 0), in float
  std::vector<float> win;
  for (double v : raw) win.push_back(static_cast<float>(0.37 * v + 1e4));
  std::vector<float> tf(t.begin(), t.end());
  const std::optional<double> z = zncc_unit_template(tf.data(), win.data(), w, w);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(*z, 1.0, 2e-4);  // float rounding of 1e4-sized samples
  // a negative gain: -1 (to the one-pass variance's rounding, which grows with mean^2 / sigma^2 =
  // (300 / 60)^2 here: 26 x 2.2e-16 x a few)
  std::vector<double> neg;
  for (double v : raw) neg.push_back(-3.0 * v + 7.0);
  EXPECT_NEAR(zncc_unit_template(t.data(), neg.data(), w, w).value(), -1.0, 1e-13);
}

TEST(ZnccScore, FlatWindowsHaveNoScore) {
  const int w = 5;
  const std::vector<double> t = unit_template({1, 2, 3, 4, 5, 5, 4, 3, 2, 1, 0, 1, 0, 1, 0, 9, 8, 7, 6, 5, 1, 1, 2, 2, 3});
  for (double level : {0.0, 128.0, 1e6}) {
    const std::vector<double> flat(static_cast<std::size_t>(w) * w, level);
    EXPECT_FALSE(zncc_unit_template(t.data(), flat.data(), w, w).has_value()) << level;
  }
  // one 8-bit level of contrast is not flat
  std::vector<std::uint8_t> one(static_cast<std::size_t>(w) * w, 50);
  one[7] = 51;
  EXPECT_TRUE(zncc_unit_template(t.data(), one.data(), w, w).has_value());
  // a NaN sample gives no score (no NaN out)
  std::vector<double> bad(static_cast<std::size_t>(w) * w, 3.0);
  bad[0] = 4.0;
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(zncc_unit_template(t.data(), bad.data(), w, w).has_value());
}

TEST(ZnccScore, ParabolaVertex) {
  // s(x) = c - k (x - x0)^2 sampled at -1, 0, 1: the vertex is x0 exactly
  for (double x0 : {0.3, -0.45, 0.0, 0.5, -0.5})
    for (double k : {0.01, 2.0}) {
      auto s = [&](double x) { return 0.9 - k * (x - x0) * (x - x0); };
      EXPECT_NEAR(parabola_peak_offset(s(-1), s(0), s(1)), x0, 1e-14) << x0 << " " << k;
    }
  // beyond half a pixel: clamped; not a maximum (flat, convex, NaN): 0
  auto s = [](double x) { return -(x - 0.8) * (x - 0.8); };
  EXPECT_EQ(parabola_peak_offset(s(-1), s(0), s(1)), 0.5);
  EXPECT_EQ(parabola_peak_offset(0.5, 0.5, 0.5), 0.0);
  EXPECT_EQ(parabola_peak_offset(1.0, 0.0, 1.0), 0.0);
  EXPECT_EQ(parabola_peak_offset(std::nan(""), 0.9, 0.8), 0.0);
}
