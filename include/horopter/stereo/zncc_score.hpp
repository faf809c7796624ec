#pragma once
/// @file
/// The ZNCC score of one window against a normalised template, and the
/// parabola refinement of a score peak: the primitives that the epipolar
/// matcher (ZnccMatcher::match_epipolar, one sampled window per candidate)
/// and slam's active search (integer windows of an 8-bit image inside an
/// innovation ellipse) both use. The rectified matcher scores whole strips of
/// candidates at once (vectorised across candidates, window sums from
/// integral images; zncc.hpp) and shares only the parabola.
///
/// ZNCC(t, W) = sum (t - mean t)(W - mean W) / sqrt(sum (t - mean t)^2 sum (W - mean W)^2)
/// (paper Sec. 4.3). With the template zero-mean and of unit norm
/// (sum t = 0, |t| = 1) the window's mean drops out of the numerator:
/// ZNCC = <t, W> / sqrt(sum W^2 - (sum W)^2 / N), so one pass over the
/// window gives it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

namespace horopter::stereo {

/// A window whose sum of squared deviations is at or below this times its
/// pixel count N is flat: it has no ZNCC. (For an 8-bit window any two
/// different pixels make the sum at least (N - 1) / N, so every threshold in
/// (0, 0.5) is the same test there.)
inline constexpr double kFlatWindowVariance = 1e-6;

/// ZNCC of a zero-mean, unit-norm template `t` (w x w, row-major) against the
/// w x w window whose top-left pixel is `window`, rows `row_step` elements
/// apart (an image row's stride in elements, or w for a sampled window).
/// Sums in double, pixel by pixel in row-major order. Not clamped: rounding
/// can put a perfect match a few ulps above 1. nullopt for a flat window
/// (kFlatWindowVariance). T and P are any arithmetic types (the active
/// search: double template, 8-bit image; the epipolar matcher: float both).
template <class T, class P>
[[nodiscard]] inline std::optional<double> zncc_unit_template(const T* t, const P* window, std::ptrdiff_t row_step,
                                                              int w) {
  double s = 0, ss = 0, dot = 0;
  for (int r = 0; r < w; ++r) {
    const P* row = window + r * row_step;
    const T* tr = t + static_cast<std::ptrdiff_t>(r) * w;
    for (int c = 0; c < w; ++c) {
      const double v = static_cast<double>(row[c]);
      s += v;
      ss += v * v;
      dot += static_cast<double>(tr[c]) * v;
    }
  }
  const double n = static_cast<double>(w) * w;
  const double var = ss - s * s / n;
  if (!(var > kFlatWindowVariance * n)) return std::nullopt;
  return dot / std::sqrt(var);
}

/// Sub-pixel offset of a score peak at 0 from the scores at -1, 0 and +1:
/// the vertex of the parabola through the three, clamped to [-0.5, 0.5];
/// 0 when they do not curve down (s_minus - 2 s0 + s_plus not < 0, or NaN).
[[nodiscard]] inline double parabola_peak_offset(double s_minus, double s0, double s_plus) {
  const double den = s_minus - 2 * s0 + s_plus;
  if (!(den < 0)) return 0.0;
  return std::clamp(0.5 * (s_minus - s_plus) / den, -0.5, 0.5);
}

}  // namespace horopter::stereo
