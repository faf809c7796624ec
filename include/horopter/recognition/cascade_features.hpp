#pragma once
/// @file
/// The features of a Viola–Jones cascade exactly as OpenCV's
/// cv::CascadeClassifier evaluates them (the paper's landmark detector,
/// Sec. 4.2): Haar-like rectangle features (sets BASIC, CORE and ALL, ALL
/// adding the 45°-tilted ones read from the tilted integral image) and
/// multi-block LBP codes, over the integral images of cv::integral.
///
/// A Haar feature's value is sum_i weight_i * (pixel sum of rect_i) divided by
/// OpenCV's window norm  sqrt(N * sum(x^2) - (sum x)^2)  taken over the window
/// shrunk by one pixel on each side (N = (w-2)(h-2) pixels), i.e. N times
/// the standard deviation of that inner region. OpenCV rejects a window
/// outright when this norm is not above 10 N (a standard deviation of at most
/// 10 grey levels) or is zero; haar_window_norm reports that gate. Every
/// operation is done in the same float/double/int arithmetic as OpenCV 4's
/// evaluator so that the decisions agree bit for bit (the sources of this
/// module are compiled with -ffp-contract=off for that reason).

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace horopter::recognition {

/// Which feature family a cascade uses (OpenCV's featureType HAAR or LBP).
enum class CascadeFeatureType { Haar, Lbp };

/// OpenCV's Haar feature sets: BASIC (upright 2- and 3-rectangle edges and
/// lines, the 2x2 checkerboard), CORE (adds 4-wide lines and the 3x3
/// centre-surround), ALL (adds the 45°-tilted edges and lines).
enum class HaarMode { Basic, Core, All };

/// One weighted rectangle of a Haar feature. For a tilted feature `rect` is
/// OpenCV's rotated rectangle: top corner (x, y), `width` steps along
/// (+1, +1) and `height` steps along (-1, +1).
struct HaarRect {
  cv::Rect rect;
  float weight = 0.f;
};

/// A Haar feature: two or three weighted rectangles (the third has weight 0
/// when unused), upright or tilted by 45°.
struct HaarFeature {
  std::array<HaarRect, 3> rects{};
  bool tilted = false;
  [[nodiscard]] int rect_count() const noexcept { return rects[2].weight != 0.f ? 3 : 2; }
};

/// A multi-block LBP feature: a 3x3 grid of blocks of size
/// block.width x block.height whose top-left corner is (block.x, block.y).
/// Its value is the 8-bit code of the eight outer blocks' sums compared
/// (>=) with the centre block's, clockwise from the top-left block (bit 7).
struct LbpFeature {
  cv::Rect block;
};

/// Every Haar feature of `mode` that fits a window of `window` pixels, in
/// OpenCV traincascade's enumeration order (x, y, dx, dy, then type).
/// 24x24 BASIC gives 162 336 features.
/// @throws horopter::InvalidArgument window smaller than 3x3.
[[nodiscard]] std::vector<HaarFeature> generate_haar_features(cv::Size window, HaarMode mode);

/// Every multi-block LBP feature that fits `window` (block sizes up to a
/// third of the window). 24x24 gives 8 464 features.
/// @throws horopter::InvalidArgument window smaller than 3x3.
[[nodiscard]] std::vector<LbpFeature> generate_lbp_features(cv::Size window);

/// Whether a feature lies inside a window of `window` pixels (every pixel
/// it reads, and every integral-image corner it uses).
[[nodiscard]] bool fits_window(const HaarFeature& f, cv::Size window) noexcept;
[[nodiscard]] bool fits_window(const LbpFeature& f, cv::Size window) noexcept;

/// The integral images of one 8-bit grey image: sum and tilted sum as
/// cv::integral computes them (CV_32S, (h+1) x (w+1)), and the sum of
/// squares (CV_64F; OpenCV keeps it in 32-bit ints, which agrees for every
/// window of fewer than 66 000 pixels).
struct IntegralImages {
  cv::Mat sum;
  cv::Mat sqsum;
  cv::Mat tilted;  ///< empty unless requested
};

/// @param with_tilted also compute the tilted integral (needed by tilted Haar features).
/// @throws horopter::InvalidArgument not a non-empty CV_8UC1 image.
[[nodiscard]] IntegralImages compute_integrals(const cv::Mat& gray, bool with_tilted);

/// OpenCV's variance gate and normalisation factor for the window of size
/// `window` at `origin`.
struct WindowNorm {
  bool accepted = false;  ///< false: OpenCV rejects the window before any stage
  float factor = 1.f;     ///< 1 / sqrt(N sum x^2 - (sum x)^2), float as OpenCV keeps it
};
[[nodiscard]] WindowNorm haar_window_norm(const IntegralImages& ii, cv::Point origin, cv::Size window);

/// A Haar feature's weighted rectangle sum (before normalisation) at `origin`.
[[nodiscard]] float haar_raw_value(const HaarFeature& f, const IntegralImages& ii, cv::Point origin);

/// The normalised value OpenCV compares with a node threshold: raw * factor.
[[nodiscard]] inline float haar_value(const HaarFeature& f, const IntegralImages& ii, cv::Point origin,
                                      const WindowNorm& norm) {
  return haar_raw_value(f, ii, origin) * norm.factor;
}

/// A multi-block LBP code (0..255) at `origin`.
[[nodiscard]] int lbp_code(const LbpFeature& f, const IntegralImages& ii, cv::Point origin);

namespace detail {

/// A Haar feature compiled to offsets into integral images of a given row
/// step (in ints), as OpenCV's HaarEvaluator::OptFeature.
struct HaarOffsets {
  std::array<std::array<int, 4>, 3> ofs{};
  std::array<float, 3> weight{};
  bool tilted = false;
};
[[nodiscard]] HaarOffsets compile(const HaarFeature& f, int step);

/// The raw value at `sum_base` / `tilted_base` (pointers to the window's
/// top-left corner in the sum and tilted integrals, same step).
[[nodiscard]] inline float raw_value(const HaarOffsets& o, const int* sum_base, const int* tilted_base) {
  const int* p = o.tilted ? tilted_base : sum_base;
  auto rs = [p](const std::array<int, 4>& q) { return p[q[0]] - p[q[1]] - p[q[2]] + p[q[3]]; };
  float ret = o.weight[0] * static_cast<float>(rs(o.ofs[0])) + o.weight[1] * static_cast<float>(rs(o.ofs[1]));
  if (o.weight[2] != 0.0f) ret += o.weight[2] * static_cast<float>(rs(o.ofs[2]));
  return ret;
}

/// An LBP feature compiled to the 16 grid corners (row-major 4x4).
struct LbpOffsets {
  std::array<int, 16> ofs{};
};
[[nodiscard]] LbpOffsets compile(const LbpFeature& f, int step);

[[nodiscard]] inline int code(const LbpOffsets& o, const int* p) {
  const auto& q = o.ofs;
  auto block = [p, &q](int a, int b, int c, int d) { return p[q[a]] - p[q[b]] - p[q[c]] + p[q[d]]; };
  const int c = block(5, 6, 9, 10);
  return (block(0, 1, 4, 5) >= c ? 128 : 0) | (block(1, 2, 5, 6) >= c ? 64 : 0) |
         (block(2, 3, 6, 7) >= c ? 32 : 0) | (block(6, 7, 10, 11) >= c ? 16 : 0) |
         (block(10, 11, 14, 15) >= c ? 8 : 0) | (block(9, 10, 13, 14) >= c ? 4 : 0) |
         (block(8, 9, 12, 13) >= c ? 2 : 0) | (block(4, 5, 8, 9) >= c ? 1 : 0);
}

/// The variance gate from raw pointers (sum: int, sqsum: double, same
/// layout as IntegralImages, steps in elements).
[[nodiscard]] WindowNorm window_norm(const int* sum, int sum_step, const double* sq, int sq_step, cv::Size window);

}  // namespace detail
}  // namespace horopter::recognition
