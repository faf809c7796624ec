#pragma once
/// @file
/// Gabor jets after Wiskott et al. (paper Sec. 3): the magnitudes of 40
/// complex, DC-free Gabor responses sampled on a regular grid of a
/// normalised object window, the grid points outside the window's inscribed
/// ellipse left out (docs/recognition.md, "Gabor jets").
///
/// Kernel j = (ν, μ), wave vector k_j = k_ν (cos φ_μ, sin φ_μ), φ_μ = μπ/8:
///
///   ψ_j(x) = k_ν²/σ² · exp(−k_ν² |x|² / (2σ²)) · [exp(i k_j·x) − exp(−σ²/2)]
///
/// with σ = 2π and k_ν = 2^(−(ν+2)/2) · π (Wiskott's kernels; the paper's
/// text prints k_ν = 2^(−(ν+2)/2) without π, selectable as
/// GaborFrequencies::paper_literal). A jet coefficient is the convolution
/// J_j(x) = Σ_x' I(x') ψ_j(x − x') of the window (grey, its mean removed,
/// zero outside the window).
///
/// The filters are scaled with the resolution: at a window width w the wave
/// numbers are k_ν · reference_width / w (the kernels cover the same part of
/// the object at every resolution). A kernel whose wave number reaches
/// k ≥ π (it would alias) is dropped (HighFrequencyPolicy::drop, default) or
/// clamped to k = π/√2 (HighFrequencyPolicy::clamp).

#include <complex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace horopter::recognition {

/// Which frequencies k_ν the kernels use.
enum class GaborFrequencies {
  wiskott,        ///< k_ν = 2^(−(ν+2)/2) · π (Wiskott et al.; the default)
  paper_literal,  ///< k_ν = 2^(−(ν+2)/2) as printed in the paper (no π)
};

/// What happens to a kernel whose scaled wave number reaches k ≥ π.
enum class HighFrequencyPolicy {
  drop,   ///< left out of the jet (fewer coefficients at low resolutions)
  clamp,  ///< its wave number set to π/√2 (the jet keeps 5 × 8 coefficients)
};

/// The feature layout: window size, grid, ellipse and kernel set.
struct JetOptions {
  int width = 160;             ///< window width (pixels)
  int height = 120;            ///< window height (pixels)
  int reference_width = 160;   ///< the width at which k_ν holds unscaled
  int grid_step = 6;           ///< grid spacing (pixels, both directions)
  int grid_offset_x = 3;       ///< first grid column
  int grid_offset_y = 3;       ///< first grid row
  int frequencies = 5;         ///< ν = 0 .. frequencies − 1
  int orientations = 8;        ///< μ = 0 .. orientations − 1, φ_μ = μπ/orientations
  double sigma = 6.283185307179586;  ///< σ = 2π
  GaborFrequencies frequency_set = GaborFrequencies::wiskott;
  HighFrequencyPolicy high_frequency = HighFrequencyPolicy::drop;

  /// The default layout for a width × height window (the filters scaled from
  /// reference_width as for every other size).
  static JetOptions for_window(int width, int height) {
    JetOptions o;
    o.width = width;
    o.height = height;
    return o;
  }
};

/// One Gabor kernel of the set.
struct GaborKernel {
  int nu = 0;       ///< frequency index ν
  int mu = 0;       ///< orientation index μ
  double k = 0;     ///< wave number after scaling (and clamping), rad/pixel
  double phi = 0;   ///< orientation φ_μ
};

/// A grid point (pixel coordinates in the window).
struct GridPoint {
  int x = 0;
  int y = 0;
};

/// The layout that a feature vector follows: the kernels and the grid
/// points, in the order of the vector (point-major: point p, kernel j at
/// p * kernels.size() + j).
struct JetLayout {
  JetOptions options;
  std::vector<GaborKernel> kernels;
  std::vector<GridPoint> points;
  /// Feature dimension: points.size() * kernels.size().
  [[nodiscard]] int dimension() const { return static_cast<int>(points.size() * kernels.size()); }
  /// One line naming everything the features depend on (resolution, grid,
  /// ellipse, kernel set): two layouts give comparable features if and only
  /// if their descriptions are equal.
  [[nodiscard]] std::string description() const;
};

/// The layout of `options`: validates them (InvalidArgument naming the
/// field), the kernels after scaling and the high-frequency policy, and the
/// grid points x = grid_offset_x + i·grid_step, y = grid_offset_y + j·grid_step
/// inside the ellipse inscribed in the window, ((x − cx)/a)² + ((y − cy)/b)² ≤ 1
/// with cx = (width − 1)/2, cy = (height − 1)/2, a = width/2, b = height/2.
/// At 160×120 with offset (3, 3): 420 points, 16 800 dimensions.
[[nodiscard]] JetLayout jet_layout(const JetOptions& options);

/// ψ_j at offset (dx, dy) (the formula above), in double.
[[nodiscard]] std::complex<double> gabor_kernel_value(const GaborKernel& kernel, double sigma, double dx, double dy);

/// The window as the jets see it: grey (BGR converted, 8-bit or float
/// accepted), double, mean removed. InvalidArgument for a size other than
/// the layout's, an empty image, another type or a non-finite pixel.
[[nodiscard]] cv::Mat jet_input(const cv::Mat& window, const JetLayout& layout, const char* caller);

/// Gabor jets by one forward DFT of the zero-padded window and, per kernel,
/// the product spectrum folded to the grid's size before a small inverse DFT
/// (docs/recognition.md, "Fast jets"): the padded DFT size is a multiple of
/// the grid step, at least the window plus 3 envelope widths (3σ/k) of the
/// widest kernel; each kernel's spectrum is the DFT of the sampled kernel on
/// that torus, kept where its magnitude is ≥ 1e-12 of its peak.
class GaborJetExtractor {
 public:
  explicit GaborJetExtractor(const JetOptions& options = {});
  [[nodiscard]] const JetLayout& layout() const noexcept { return layout_; }
  /// The padded DFT size (columns, rows).
  [[nodiscard]] cv::Size dft_size() const noexcept { return padded_; }

  /// The magnitudes |J_j(x)| as one row (1 × dimension, CV_32F), in single precision.
  [[nodiscard]] cv::Mat jets(const cv::Mat& window) const;
  /// The complex coefficients, points × kernels (CV_64FC2), computed in double.
  [[nodiscard]] cv::Mat complex_jets(const cv::Mat& window) const;

 private:
  struct SpectrumEntry {
    int source = 0;  ///< index into the padded spectrum (row * cols + col)
    int folded = 0;  ///< index into the folded spectrum
    std::complex<double> weight;  ///< Ψ(u) · grid-offset phase / (cols · rows)
  };
  template <class T>
  cv::Mat run(const cv::Mat& window, bool complex_out) const;

  JetLayout layout_;
  cv::Size padded_;
  cv::Size folded_;
  /// The same entries, compact and in single precision (the float path's memory traffic).
  struct SpectrumEntryF {
    int source = 0;
    int folded = 0;
    float re = 0, im = 0;
  };
  std::vector<std::vector<SpectrumEntry>> spectra_;  ///< one per kernel
  std::vector<std::vector<SpectrumEntryF>> spectra_f_;
  std::vector<int> point_index_;                      ///< folded index of each grid point
};

/// Reference jets by direct spatial convolution at the layout's grid points:
/// J_j(x) = Σ_{x' in window, |x − x'|∞ ≤ r_j} I(x') ψ_j(x − x'), with
/// r_j = truncate · σ / k_j (truncate ≤ 0: the whole window). Complex,
/// points × kernels, CV_64FC2 (double) or CV_32FC2 (single, for the benchmark's baseline).
[[nodiscard]] cv::Mat spatial_jets(const cv::Mat& window, const JetLayout& layout, double truncate, bool single);

}  // namespace horopter::recognition
