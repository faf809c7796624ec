#pragma once
/// @file
/// ZNCC matching along the epipolar line within a disparity interval
/// [d_min, d_max] (paper Sec. 4.3), for rectified pairs and, through the
/// fundamental matrix, for unrectified ones.
///
/// Disparity convention: d = x_left - x_right (x_right = x_left - d), as in
/// Middlebury and cv::StereoSGBM.
///
/// ZNCC(L, R) = sum (L - mean L)(R - mean R) / sqrt(sum (L - mean L)^2 sum (R - mean R)^2).
/// Rectified path: the left window is sampled once (bilinear at the point's
/// sub-pixel position), zero-meaned and normalised to unit norm (Lhat), so
/// that ZNCC = <Lhat, R> / sqrt(sum R^2 - (sum R)^2 / N) (because sum Lhat = 0).
/// The right windows' sums and sums of squares come from the integral images
/// of the right image (computed once per pair) when the point has integer
/// coordinates (Canny points, Shi-Tomasi corners); for a sub-pixel point the
/// right row strip covering the whole interval is resampled once at the same
/// sub-pixel offset and its own summed-area table is used. The dot products
/// <Lhat, R_d> of all candidates are accumulated together, vectorised across
/// candidates (one multiply-add per window pixel and candidate).
/// F path: candidate windows are centred on the epipolar line F x_left at
/// x_right = x_left - d and sampled bilinearly one by one, so their means and
/// variances are computed from the samples (no integral-table shortcut).

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include <opencv2/core.hpp>

namespace horopter::stereo {

/// Parameters of the matcher. The defaults are the paper's matcher (paper())
/// and suit 8-bit images; the other presets are epipolar() and middlebury().
///
/// A field that the other fields leave unused must not be set (the
/// constructor throws InvalidArgument naming it): lr_tolerance without
/// left_right_check, window_consistency without shiftable_windows,
/// subpixel_iterations without subpixel, and the refinement options
/// (subpixel_half_window, slanted_subpixel, robust_subpixel,
/// symmetric_subpixel) without subpixel_iterations > 0. "Set" means
/// "different from the default" for lr_tolerance and subpixel_iterations
/// (whose defaults are on), and "on" for the others.
/// match_epipolar() refines by the parabola only and samples one centred
/// window per candidate: it throws unless the seven rectified-only fields
/// (subpixel_iterations, subpixel_half_window, slanted_subpixel,
/// robust_subpixel, symmetric_subpixel, shiftable_windows,
/// window_consistency) are 0 / false, as in epipolar().
struct ZnccParams {
  int half_window = 5;           ///< window is (2h+1) x (2h+1)
  int d_min = 0;                 ///< smallest disparity searched (px)
  int d_max = 63;                ///< largest disparity searched (px), inclusive
  double min_score = 0.5;        ///< reject the best candidate below this ZNCC
  /// Uniqueness as in cv::StereoSGBM on the cost c = 1 - ZNCC: the best
  /// candidate is kept only if c_best * (1 + uniqueness) < c_other for every
  /// candidate more than 1 px away. 0 disables.
  double uniqueness = 0.1;
  bool left_right_check = true;  ///< search back from the right match
  int lr_tolerance = 1;          ///< px, |d_lr - d_rl| allowed
  double min_texture = 2.0;      ///< reject a left window whose grey std is below (grey levels)
  bool subpixel = true;          ///< parabola through the scores at d-1, d, d+1, then:
  /// Gauss-Newton iterations on the normalised windows after the parabola
  /// (rectified path only; 0 = parabola only).
  int subpixel_iterations = 5;
  /// Half window of the Gauss-Newton refinement (0 = half_window; rectified
  /// path only, like the two options below). A larger
  /// support than the search window lowers the variance of the sub-pixel
  /// estimate; with slanted_subpixel it does not bias it on slanted surfaces.
  int subpixel_half_window = 0;
  /// Refine a slanted window instead of a fronto-parallel one: the right
  /// sample of left pixel (cx + u, cy + v) is at x = cx + u - (d + a u + b v),
  /// i.e. the disparity of a plane through the point; d, a, b are estimated
  /// together (a, b within [-0.5, 0.5] px/px). The returned disparity is d,
  /// the plane's disparity at the point.
  bool slanted_subpixel = false;
  /// Robust refinement (iteratively reweighted least squares): Cauchy weights
  /// w = 1 / (1 + (r / c)^2) on the residuals r of the normalised windows,
  /// c = robust_subpixel * 1.4826 * median |r| (median of the starting
  /// estimate's residuals), so that pixels of another surface (occlusion,
  /// depth edge) pull less. 2.385 is Cauchy's usual 95% efficiency
  /// constant; 0 = unweighted.
  double robust_subpixel = 0.0;
  /// Symmetric sub-pixel estimate: also refine backwards, from the right
  /// pixel nearest the match (its window as sampled, the left image
  /// interpolated), and report the mean of the two when they agree within
  /// 1 px (otherwise the forward one). The forward step resamples only the
  /// right window, the backward step only the left one, so their errors
  /// differ; measured gains of the mean are in docs/stereo.md.
  bool symmetric_subpixel = false;
  /// Shiftable windows (rectified path only), against the foreground
  /// fattening of windows that straddle a depth edge: 0 = the centred window
  /// only (the paper's matcher); 1 = also the windows shifted by half_window
  /// left and right; 2 = also up and down. The score of a disparity is the
  /// best of its windows; each window is still normalised once per point.
  int shiftable_windows = 0;
  /// With shiftable_windows >= 1: choose the disparity with the centred
  /// window only and reject the point (MatchStats::depth_edge) when a shifted
  /// window's own best disparity differs by more than 1 px from it, i.e. when
  /// the window straddles a depth edge.
  bool window_consistency = false;

  /// The paper's matcher (Sec. 4.3) with our sub-pixel step: the centred
  /// 11x11 window, min ZNCC 0.5, uniqueness 0.1, left-right check (1 px),
  /// parabola + 5 Gauss-Newton iterations (the defaults), d in [0, 63].
  [[nodiscard]] static ZnccParams paper();
  /// paper() for match_epipolar: parabola only (subpixel_iterations 0).
  [[nodiscard]] static ZnccParams epipolar();
  /// The settings of the Middlebury comparison with cv::StereoSGBM
  /// (docs/stereo.md): 9x9 windows, min ZNCC 0.6, uniqueness 1.0, exact
  /// left-right consistency, shiftable windows (2) with window consistency
  /// (depth-edge rejection); sub-pixel: Gauss-Newton on a 13x13 slanted
  /// window with Cauchy weights (2.385), forward and backward averaged;
  /// d in [d_min, d_max] (the tests use [0, numDisparities - 1]).
  [[nodiscard]] static ZnccParams middlebury(int d_min = 0, int d_max = 63);
  /// The preset of that name ("paper", "epipolar", "middlebury").
  /// @throws horopter::InvalidArgument another name.
  [[nodiscard]] static ZnccParams preset(const std::string& name);
};

/// Calls v(name, field) for every field of p (for option files: the one
/// list of the fields, in declaration order). P is ZnccParams or const ZnccParams.
template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, ZnccParams>
void visit_fields(P& p, V&& v) {
  v("half_window", p.half_window);
  v("d_min", p.d_min);
  v("d_max", p.d_max);
  v("min_score", p.min_score);
  v("uniqueness", p.uniqueness);
  v("left_right_check", p.left_right_check);
  v("lr_tolerance", p.lr_tolerance);
  v("min_texture", p.min_texture);
  v("subpixel", p.subpixel);
  v("subpixel_iterations", p.subpixel_iterations);
  v("subpixel_half_window", p.subpixel_half_window);
  v("slanted_subpixel", p.slanted_subpixel);
  v("robust_subpixel", p.robust_subpixel);
  v("symmetric_subpixel", p.symmetric_subpixel);
  v("shiftable_windows", p.shiftable_windows);
  v("window_consistency", p.window_consistency);
}

/// Throws horopter::InvalidArgument naming the first field of p that is out
/// of range or set while the other fields leave it unused (the rules above);
/// the ZnccMatcher constructor calls it.
void validate(const ZnccParams& p);
/// validate(p), and the seven rectified-only fields off: what
/// ZnccMatcher::match_epipolar accepts.
void validate_epipolar(const ZnccParams& p);

/// One correspondence. index is the position of the left point in the input.
struct Match {
  std::size_t index = 0;
  cv::Point2f left;
  cv::Point2f right;
  float disparity = 0.f;  ///< x_left - x_right (sub-pixel when refined)
  float score = 0.f;      ///< ZNCC of the best integer candidate, in [-1, 1]
};

/// Why points got no match (counts).
struct MatchStats {
  std::size_t border = 0;        ///< left window or all candidates outside the image
  std::size_t no_texture = 0;    ///< left window std below min_texture
  std::size_t low_score = 0;     ///< best ZNCC below min_score
  std::size_t at_bound = 0;      ///< best at d_min or d_max (true match may be outside)
  std::size_t not_unique = 0;    ///< uniqueness test failed
  std::size_t lr_failed = 0;     ///< left-right consistency failed
  std::size_t depth_edge = 0;    ///< window_consistency: shifted windows disagree
  std::size_t bad_epipolar = 0;  ///< F path: epipolar line closer to vertical than horizontal
  std::size_t matched = 0;
};

/// ZNCC matcher over one stereo pair. Holds float copies of the images.
class ZnccMatcher {
 public:
  /// @throws horopter::InvalidArgument empty images, different sizes, a
  ///         parameter out of range or set while unused (see ZnccParams).
  ZnccMatcher(const cv::Mat& left, const cv::Mat& right, const ZnccParams& params = {});

  /// Rectified pair: the epipolar line of (x, y) is row y of the right image.
  /// Steps per point: score every candidate with every window position, pick
  /// the best (min_score, interval ends, uniqueness), reject depth edges
  /// (window_consistency) and left-right inconsistent matches, refine.
  [[nodiscard]] std::vector<Match> match_rectified(const std::vector<cv::Point2f>& left_points,
                                                   MatchStats* stats = nullptr) const;

  /// Unrectified pair: search along F (x, y, 1)^T in the right image, with
  /// candidates at x_right = x_left - d; F maps left points to right lines.
  /// @throws horopter::InvalidArgument F not finite, or a rectified-only
  ///         option set (see ZnccParams; ZnccParams::epipolar() is the preset).
  [[nodiscard]] std::vector<Match> match_epipolar(const std::vector<cv::Point2f>& left_points,
                                                  const cv::Matx33d& F,
                                                  MatchStats* stats = nullptr) const;

  [[nodiscard]] const ZnccParams& params() const { return params_; }

 private:
  cv::Mat left_, right_;  // CV_32F grey
  cv::Mat left_sum_, left_sq_, right_sum_, right_sq_;  // integral images (CV_64F)
  cv::Mat right_gx_, left_gx_;  // x derivatives (CV_32F), only when the options need the general refinement
  ZnccParams params_;
};

/// Convenience: build a matcher and match a rectified pair.
[[nodiscard]] std::vector<Match> match_rectified(const cv::Mat& left, const cv::Mat& right,
                                                 const std::vector<cv::Point2f>& left_points,
                                                 const ZnccParams& params = {},
                                                 MatchStats* stats = nullptr);

}  // namespace horopter::stereo
