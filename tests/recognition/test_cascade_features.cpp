// Cascade features against brute-force pixel sums: upright and tilted Haar
// rectangles, OpenCV's window norm and variance gate, multi-block LBP codes,
// and the sizes of OpenCV's feature sets.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "error_of.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/cascade_features.hpp"

using namespace horopter::recognition;

namespace {

cv::Mat random_image(cv::Size s, unsigned seed) {
  cv::Mat m(s, CV_8UC1);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 255);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) m.at<uchar>(y, x) = static_cast<uchar>(d(rng));
  return m;
}

// Pixel sum of an upright rectangle, pixel by pixel.
long upright_sum(const cv::Mat& img, cv::Point o, const cv::Rect& r) {
  long s = 0;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) s += img.at<uchar>(o.y + y, o.x + x);
  return s;
}

// The pixels of OpenCV's 45° rectangle (top corner (x, y) on the pixel-corner
// lattice, w steps along (+1, +1), h along (-1, +1)), from the definition of
// the tilted integral in cv::integral's documentation,
// T(X, Y) = sum over y' < Y, |x' - X + 1| <= Y - y' - 1: with a = x' + y',
// b = y' - x' the rectangle is x + y - 2 < a <= x + y + 2w - 2,
// y - x < b <= y - x + 2h.
std::vector<cv::Point> tilted_pixels(const cv::Rect& r, cv::Size window) {
  std::vector<cv::Point> px;
  for (int py = -window.height; py < 2 * window.height; ++py)
    for (int pxx = -window.width; pxx < 2 * window.width; ++pxx) {
      const int a = pxx + py, b = py - pxx;
      if (a > r.x + r.y - 2 && a <= r.x + r.y + 2 * r.width - 2 && b > r.y - r.x && b <= r.y - r.x + 2 * r.height)
        px.emplace_back(pxx, py);
    }
  return px;
}

float brute_raw(const HaarFeature& f, const cv::Mat& img, cv::Point o, cv::Size window) {
  float ret = 0.f;
  for (int i = 0; i < f.rect_count(); ++i) {
    const auto& hr = f.rects[static_cast<std::size_t>(i)];
    long s = 0;
    if (f.tilted) {
      for (const auto& p : tilted_pixels(hr.rect, window)) s += img.at<uchar>(o.y + p.y, o.x + p.x);
    } else {
      s = upright_sum(img, o, hr.rect);
    }
    // OpenCV's float expression: w0 * s0 + w1 * s1 (+ w2 * s2)
    if (i < 2)
      ret = i == 0 ? hr.weight * static_cast<float>(s) : ret + hr.weight * static_cast<float>(s);
    else
      ret += hr.weight * static_cast<float>(s);
  }
  return ret;
}

}  // namespace

TEST(CascadeFeatures, SetSizesMatchOpenCVsEnumeration) {
  // 24x24: x2 + y2 = 2 * 43200, x3 + y3 = 2 * 27600, 2x2 = 20736 (Lienhart's count)
  EXPECT_EQ(generate_haar_features({24, 24}, HaarMode::Basic).size(), 162336u);
  // LBP: (sum_{w=1..8} (25 - 3w))^2 = 92^2
  EXPECT_EQ(generate_lbp_features({24, 24}).size(), 8464u);
  const auto all = generate_haar_features({12, 10}, HaarMode::All);
  const auto core = generate_haar_features({12, 10}, HaarMode::Core);
  const auto basic = generate_haar_features({12, 10}, HaarMode::Basic);
  EXPECT_LT(basic.size(), core.size());
  EXPECT_LT(core.size(), all.size());
  std::size_t tilted = 0;
  for (const auto& f : all) tilted += f.tilted ? 1 : 0;
  EXPECT_EQ(all.size() - tilted, core.size());
  EXPECT_GT(tilted, 0u);
}

TEST(CascadeFeatures, EveryFeatureLiesInsideTheWindowAndTiltedAreasAre2wh) {
  const cv::Size win(11, 9);
  std::set<std::string> seen;
  for (const auto& f : generate_haar_features(win, HaarMode::All)) {
    ASSERT_TRUE(fits_window(f, win));
    std::ostringstream key;
    key << f.tilted;
    for (const auto& r : f.rects) key << ' ' << r.rect << ' ' << r.weight;
    EXPECT_TRUE(seen.insert(key.str()).second) << key.str();
    if (!f.tilted) continue;
    for (int i = 0; i < f.rect_count(); ++i) {
      const auto& r = f.rects[static_cast<std::size_t>(i)].rect;
      const auto px = tilted_pixels(r, win);
      EXPECT_EQ(px.size(), static_cast<std::size_t>(2 * r.width * r.height));
      for (const auto& p : px) {
        ASSERT_GE(p.x, 0);
        ASSERT_GE(p.y, 0);
        ASSERT_LT(p.x, win.width);
        ASSERT_LT(p.y, win.height);
      }
    }
  }
  for (const auto& f : generate_lbp_features(win)) ASSERT_TRUE(fits_window(f, win));
}

TEST(CascadeFeatures, HaarValuesEqualBruteForcePixelSums) {
  const cv::Size win(13, 11);
  const cv::Point origin(7, 5);  // a window inside a larger image
  const cv::Mat img = random_image({31, 23}, 7);
  const IntegralImages ii = compute_integrals(img, true);
  const auto features = generate_haar_features(win, HaarMode::All);
  std::size_t n = 0, ntilted = 0;
  for (std::size_t i = 0; i < features.size(); i += 7) {  // every 7th of 13 000 features
    const auto& f = features[i];
    ASSERT_EQ(haar_raw_value(f, ii, origin), brute_raw(f, img, origin, win)) << "feature " << i;
    ++n;
    ntilted += f.tilted ? 1 : 0;
  }
  EXPECT_GT(n, 1000u);
  EXPECT_GT(ntilted, 300u);
}

TEST(CascadeFeatures, WindowNormIsNTimesTheInnerStdAndGatesFlatWindows) {
  const cv::Size win(12, 10);
  cv::Mat img = random_image({20, 16}, 3);
  const cv::Point o(5, 4);
  auto brute = [&](const cv::Mat& m) {
    double s = 0, q = 0;
    const double N = (win.width - 2) * (win.height - 2);
    for (int y = 1; y < win.height - 1; ++y)
      for (int x = 1; x < win.width - 1; ++x) {
        const double v = m.at<uchar>(o.y + y, o.x + x);
        s += v;
        q += v * v;
      }
    return std::make_pair(std::sqrt(N * q - s * s), N);
  };
  const auto [nf, N] = brute(img);
  const WindowNorm n = haar_window_norm(compute_integrals(img, false), o, win);
  EXPECT_TRUE(n.accepted);
  EXPECT_NEAR(n.factor * nf, 1.0, 1e-6);
  // std of the inner region: nf / N; the gate is std > 10
  EXPECT_GT(nf / N, 10.0);

  // a window of std 5 (values 100 +- 5 in a checkerboard) is rejected, std 20 accepted
  for (int amp : {5, 20}) {
    cv::Mat flat(16, 20, CV_8UC1);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 20; ++x) flat.at<uchar>(y, x) = static_cast<uchar>(100 + ((x + y) % 2 ? amp : -amp));
    const WindowNorm g = haar_window_norm(compute_integrals(flat, false), o, win);
    EXPECT_EQ(g.accepted, amp == 20) << amp;
  }
  // a constant window: norm 0, rejected
  cv::Mat c(16, 20, CV_8UC1, cv::Scalar(77));
  EXPECT_FALSE(haar_window_norm(compute_integrals(c, false), o, win).accepted);
}

TEST(CascadeFeatures, LbpCodesEqualBruteForceBlockComparisons) {
  const cv::Size win(14, 12);
  const cv::Mat img = random_image({25, 19}, 11);
  const cv::Point o(6, 3);
  const IntegralImages ii = compute_integrals(img, false);
  // clockwise from the top-left block: (0,0) bit 7, (1,0) 6, (2,0) 5, (2,1) 4, (2,2) 3, (1,2) 2, (0,2) 1, (0,1) 0
  const int order[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  std::set<int> codes;
  for (const auto& f : generate_lbp_features(win)) {
    const cv::Rect& b = f.block;
    auto block = [&](int bx, int by) { return upright_sum(img, o, {b.x + bx * b.width, b.y + by * b.height, b.width, b.height}); };
    const long centre = block(1, 1);
    int code = 0;
    for (int k = 0; k < 8; ++k)
      if (block(order[k][0], order[k][1]) >= centre) code |= 1 << (7 - k);
    ASSERT_EQ(lbp_code(f, ii, o), code);
    codes.insert(code);
  }
  EXPECT_GT(codes.size(), 100u);  // the test saw many different codes
}

TEST(CascadeFeatures, BadInputIsRejected) {
  EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([] { (void)generate_haar_features({2, 5}, HaarMode::Basic); })
                .what.find("at least 3x3"),
            std::string::npos);
  EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([] { (void)compute_integrals(cv::Mat(4, 4, CV_32F), false); })
                .what.find("8-bit"),
            std::string::npos);
  const cv::Mat img = random_image({10, 10}, 1);
  const IntegralImages ii = compute_integrals(img, false);
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)haar_window_norm(ii, {1, 0}, {10, 10}); });
  HaarFeature t;
  t.tilted = true;
  t.rects[0] = {cv::Rect(2, 0, 2, 1), -1.f};
  t.rects[1] = {cv::Rect(2, 0, 1, 1), 2.f};
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)haar_raw_value(t, ii, {0, 0}); });
}
