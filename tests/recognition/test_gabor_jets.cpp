// Gabor jets (docs/recognition.md, "Gabor jets"): the layout's counts, a
// sinusoid's jet peaking at its own kernel, the fast (folded-spectrum) jets
// against direct spatial convolution in double, and the error paths.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"
#include "horopter/recognition/gabor_jets.hpp"

namespace {

using horopter::recognition::GaborJetExtractor;
using horopter::recognition::JetOptions;
using horopter::recognition::jet_layout;

// A textured test window: smoothed uniform noise plus an oblique edge.
cv::Mat texture(int w, int h, unsigned seed) {
  cv::Mat img(h, w, CV_32F);
  cv::RNG rng(seed);
  rng.fill(img, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.2);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (x + 0.6 * y > 0.7 * w) img.at<float>(y, x) += 60;
  return img;
}

}  // namespace

TEST(GaborJets, LayoutCountsAtTheThreeResolutions) {
  const auto l160 = jet_layout(JetOptions::for_window(160, 120));
  EXPECT_EQ(l160.kernels.size(), 40u);
  EXPECT_EQ(l160.points.size(), 420u);
  EXPECT_EQ(l160.dimension(), 16800);
  EXPECT_NEAR(l160.kernels.front().k, std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(l160.kernels.back().k, std::numbers::pi / 8, 1e-15);
  EXPECT_NEAR(l160.kernels[3].phi, 3 * std::numbers::pi / 8, 1e-15);
  // 80x60: k_0 = pi (dropped); 40x30: k_0 = 2pi, k_1 = 4.44, k_2 = pi (dropped).
  const auto l80 = jet_layout(JetOptions::for_window(80, 60));
  EXPECT_EQ(l80.kernels.size(), 32u);
  EXPECT_EQ(l80.kernels.front().nu, 1);
  EXPECT_EQ(l80.points.size(), 104u);
  const auto l40 = jet_layout(JetOptions::for_window(40, 30));
  EXPECT_EQ(l40.kernels.size(), 16u);
  EXPECT_EQ(l40.kernels.front().nu, 3);
  EXPECT_NEAR(l40.kernels.front().k, std::numbers::pi / std::numbers::sqrt2, 1e-15);
  EXPECT_NEAR(l40.kernels.back().k, std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(l40.points.size(), 27u);
  JetOptions clamp = JetOptions::for_window(40, 30);
  clamp.high_frequency = horopter::recognition::HighFrequencyPolicy::clamp;
  const auto lc = jet_layout(clamp);
  EXPECT_EQ(lc.kernels.size(), 40u);
  EXPECT_NEAR(lc.kernels.front().k, std::numbers::pi / std::numbers::sqrt2, 1e-15);
  JetOptions literal = JetOptions::for_window(160, 120);
  literal.frequency_set = horopter::recognition::GaborFrequencies::paper_literal;
  EXPECT_NEAR(jet_layout(literal).kernels.front().k, 0.5, 1e-15);
  EXPECT_NE(jet_layout(literal).description(), l160.description());
  // The grid: x = 3 + 6i, y = 3 + 6j inside the inscribed ellipse.
  for (const auto& p : l160.points) {
    EXPECT_EQ((p.x - 3) % 6, 0);
    EXPECT_EQ((p.y - 3) % 6, 0);
    EXPECT_LE(std::pow((p.x - 79.5) / 80, 2) + std::pow((p.y - 59.5) / 60, 2), 1.0);
  }
}

// A plane wave cos(k_j . x) gives its largest coefficient at kernel j, for
// every frequency and several orientations (both ends of the half circle).
TEST(GaborJets, SinusoidPeaksAtItsKernel) {
  const GaborJetExtractor ex(JetOptions::for_window(160, 120));
  const auto& l = ex.layout();
  for (const int nu : {0, 1, 2, 3, 4})
    for (const int mu : {0, 3, 5, 7}) {
      const auto& kern = l.kernels[static_cast<std::size_t>(nu * 8 + mu)];
      cv::Mat img(120, 160, CV_64F);
      for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 160; ++x)
          img.at<double>(y, x) = 100 + 50 * std::cos(kern.k * (std::cos(kern.phi) * x + std::sin(kern.phi) * y) + 0.3);
      const cv::Mat j = ex.jets(img);
      // the grid point nearest the centre
      int best_p = 0;
      double best_d = 1e9;
      for (std::size_t p = 0; p < l.points.size(); ++p) {
        const double d = std::hypot(l.points[p].x - 80, l.points[p].y - 60);
        if (d < best_d) best_d = d, best_p = static_cast<int>(p);
      }
      int arg = -1;
      float top = -1, second = -1;
      for (int k = 0; k < 40; ++k) {
        const float v = j.at<float>(0, best_p * 40 + k);
        if (v > top) second = top, top = v, arg = k;
        else if (v > second) second = v;
      }
      EXPECT_EQ(arg, nu * 8 + mu) << "nu " << nu << " mu " << mu;
      EXPECT_GT(top, 1.2f * second) << "nu " << nu << " mu " << mu;
      // the response of a matched kernel: |J| ~ amplitude/2 * Psi(k) = 25 * 2pi (1 - e^{-sigma^2})
      EXPECT_NEAR(top, 25 * 2 * std::numbers::pi, 0.05 * 25 * 2 * std::numbers::pi) << nu << " " << mu;
    }
}

// The folded-spectrum jets equal direct spatial convolution (double, the
// whole window) at the grid points at least 3 sigma/k_min from the border,
// to 1e-6 of the jet's magnitude there; the single-precision magnitudes to 1e-4.
TEST(GaborJets, FastJetsEqualDirectConvolution) {
  for (const auto& [w, h] : {std::pair{160, 120}, std::pair{80, 60}, std::pair{40, 30}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const GaborJetExtractor ex(JetOptions::for_window(w, h));
    const auto& l = ex.layout();
    EXPECT_EQ(ex.dft_size().width % 6, 0);
    EXPECT_EQ(ex.dft_size().height % 6, 0);
    const cv::Mat img = texture(w, h, 7u + static_cast<unsigned>(w));
    const cv::Mat fast = ex.complex_jets(img);
    const cv::Mat mags = ex.jets(img);
    const cv::Mat direct = horopter::recognition::spatial_jets(img, l, 0, false);
    double k_min = 10;
    for (const auto& k : l.kernels) k_min = std::min(k_min, k.k);
    const double margin = 3 * l.options.sigma / k_min;
    int checked = 0;
    double worst = 0, worst_single = 0;
    for (int p = 0; p < static_cast<int>(l.points.size()); ++p) {
      const auto& g = l.points[static_cast<std::size_t>(p)];
      if (g.x < margin || g.y < margin || g.x > w - 1 - margin || g.y > h - 1 - margin) continue;
      ++checked;
      double norm = 0;
      for (int k = 0; k < fast.cols; ++k) norm += std::norm(std::complex<double>(direct.at<cv::Vec2d>(p, k)[0],
                                                                                 direct.at<cv::Vec2d>(p, k)[1]));
      norm = std::sqrt(norm);
      ASSERT_GT(norm, 1.0);
      for (int k = 0; k < fast.cols; ++k) {
        const cv::Vec2d a = fast.at<cv::Vec2d>(p, k), b = direct.at<cv::Vec2d>(p, k);
        worst = std::max(worst, std::hypot(a[0] - b[0], a[1] - b[1]) / norm);
        worst_single =
            std::max(worst_single, std::abs(mags.at<float>(0, p * fast.cols + k) - std::hypot(b[0], b[1])) / norm);
        ASSERT_TRUE(std::isfinite(a[0]) && std::isfinite(a[1]));
      }
    }
    EXPECT_GE(checked, 2);
    EXPECT_LE(worst, 1e-6);
    EXPECT_LE(worst_single, 1e-4);
    std::printf("%dx%d: %d points checked, worst relative error double %.3g, single %.3g\n", w, h, checked, worst,
                worst_single);
  }
}

TEST(GaborJets, BadInputIsRefused) {
  const GaborJetExtractor ex(JetOptions::for_window(80, 60));
  EXPECT_THROW((void)ex.jets(cv::Mat()), horopter::InvalidArgument);
  EXPECT_THROW((void)ex.jets(cv::Mat(60, 81, CV_8U, cv::Scalar(3))), horopter::InvalidArgument);
  EXPECT_THROW((void)ex.jets(cv::Mat(60, 80, CV_8UC2, cv::Scalar(3))), horopter::InvalidArgument);
  EXPECT_THROW((void)ex.jets(cv::Mat(60, 80, CV_16U, cv::Scalar(3))), horopter::InvalidArgument);
  cv::Mat nan(60, 80, CV_32F, cv::Scalar(1));
  nan.at<float>(10, 10) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW((void)ex.jets(nan), horopter::InvalidArgument);
  EXPECT_NO_THROW((void)ex.jets(cv::Mat(60, 80, CV_8UC3, cv::Scalar(1, 2, 3))));
  JetOptions bad = JetOptions::for_window(160, 120);
  bad.grid_offset_x = 6;
  EXPECT_THROW((void)jet_layout(bad), horopter::InvalidArgument);
  bad = JetOptions::for_window(160, 120);
  bad.sigma = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)jet_layout(bad), horopter::InvalidArgument);
  bad = JetOptions::for_window(8, 8);  // every kernel k >= pi at 8 pixels wide
  EXPECT_THROW((void)jet_layout(bad), horopter::InvalidArgument);
}
