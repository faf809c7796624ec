#pragma once
/// @file
/// Image side of the filter (MonoSLAM's active search, Sec. 4.1): patches
/// stored at initialisation and a ZNCC search restricted to the n-sigma
/// innovation ellipse of a predicted measurement; frame/calibration checks.
/// (The full front end -- feature detection, stereo triangulation of new
/// features, the example program -- is not built yet; see docs/slam.md.)

#include <horopter/slam/stereo_ekf.hpp>

#include <opencv2/core.hpp>

#include <optional>

namespace horopter::slam {

/// (2h+1)^2 patch of an 8-bit grey image centred at the pixel nearest to uv;
/// nullopt when it does not fit inside the image.
std::optional<Patch> extract_patch(const cv::Mat& grey, const Vec2& uv, int half);

struct SearchResult {
  Vec2 uv;       ///< sub-pixel position (parabola fit of the ZNCC peak)
  double score;  ///< ZNCC at the best integer position
};

/// Best ZNCC match of `patch` among the integer pixels inside the ellipse
/// (x - z)^T S^-1 (x - z) <= n_sigma^2 (never more than max_radius px from z);
/// nullopt when no candidate reaches min_score. Throws InvalidArgument for a
/// non-8-bit-grey image, an empty patch, or an S that is not positive definite.
std::optional<SearchResult> active_search(const cv::Mat& grey, const Patch& patch, const Vec2& z,
                                          const Eigen::Matrix2d& S, double n_sigma = 3.0, double min_score = 0.8,
                                          int max_radius = 80);

/// Throws InvalidArgument unless both frames are 8-bit single-channel images
/// of the sizes of the rig's calibration.
void check_stereo_frame(const StereoRig& rig, const cv::Mat& left, const cv::Mat& right);

}  // namespace horopter::slam
