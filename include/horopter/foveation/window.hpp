#pragma once
/// @file
/// The object window of Ude & Asfour (2008), Sec. 3: the narrow-view image of
/// the tracked object "warped, i.e. translated, rotated and scaled along the
/// principal axes, to a window of constant size" (160 × 120), with the
/// pixels outside the enclosing ellipse excluded. This window is what a
/// view-based recogniser (Gabor jets on a grid) consumes: scale and planar
/// rotation are normalised away.
///
/// The map (one affine transform, applied with one cv::warpAffine):
///
///     p_w = c_w + S Rθᵀ (p − c),   S = diag(W / 2a, H / 2b),
///     c_w = ((W − 1)/2, (H − 1)/2),
///
/// takes the ellipse (c, a, b, θ) onto the window's inscribed ellipse
/// (centre c_w, semi-axes W/2 and H/2: it touches the window's edges, which
/// are at −½ and W − ½ in the pixel-centre convention): its first axis u
/// (the major axis from the tracker) along the window's x axis, its second
/// axis v along the window's y axis. Window pixels whose centres lie outside
/// the inscribed ellipse are set to `fill` and are 0 in the mask.
///
/// Errors (horopter::InvalidArgument): an empty image, a window size < 2, a
/// degenerate ellipse (Ellipse::validate), a window that would sample
/// nothing of the image (the ellipse entirely outside it).

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/foveation/ellipse.hpp"

namespace horopter::foveation {

struct WindowOptions {
  int width = 160;                         ///< W (pixels): the paper's 160 × 120
  int height = 120;                        ///< H
  int interpolation = cv::INTER_LINEAR;    ///< cv::warpAffine's flag
  bool mask_outside = true;                ///< set pixels outside the inscribed ellipse to `fill`
  cv::Scalar fill = cv::Scalar::all(0);    ///< value outside the ellipse and outside the image
};

/// The 2×3 affine map image → window of the file comment (cv::warpAffine's
/// matrix without WARP_INVERSE_MAP). Validates the ellipse and the size.
[[nodiscard]] cv::Matx23d window_from_image(const Ellipse& e, const WindowOptions& options = {});

/// The window's inscribed-ellipse mask (CV_8U, 255 inside: pixel centres
/// with ((x − c_x)/(W/2))² + ((y − c_y)/(H/2))² ≤ 1).
[[nodiscard]] cv::Mat window_mask(const WindowOptions& options = {});

/// A warped object window and what produced it.
struct ObjectWindow {
  cv::Mat image;                   ///< H × W, the input's type
  cv::Mat mask;                    ///< H × W CV_8U, 255 inside the inscribed ellipse
  cv::Matx23d window_from_image;   ///< the affine map used
  Ellipse ellipse;                 ///< the ellipse it was warped from
  cv::Mat outside;                 ///< 255 − mask, kept for the masking step
};

/// Warps the ellipse of `image` (any type cv::warpAffine takes) to the window.
[[nodiscard]] ObjectWindow warp_window(const cv::Mat& image, const Ellipse& e, const WindowOptions& options = {});
/// The same into `out`, reusing its buffers (the mask is recomputed only
/// when the size changes): no allocation per frame once warmed up.
void warp_window(const cv::Mat& image, const Ellipse& e, ObjectWindow& out, const WindowOptions& options = {});

}  // namespace horopter::foveation
