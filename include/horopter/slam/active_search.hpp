#pragma once
/// @file
/// Image side of the filter (MonoSLAM's active search, Sec. 4.1): patches
/// stored at initialisation and a ZNCC search restricted to the n-sigma
/// innovation ellipse of a predicted measurement; frame/calibration checks.
/// The front end that uses them is StereoSlam (stereo_slam.hpp).

#include "horopter/slam/stereo_ekf.hpp"

#include <opencv2/core.hpp>

#include <optional>

namespace horopter::slam {

/// (2h+1)^2 patch of an 8-bit grey image centred at the pixel nearest to uv;
/// nullopt when it does not fit inside the image.
/// Patch::centre is set to uv in patch coordinates.
std::optional<Patch> extract_patch(const cv::Mat& grey, const Vec2& uv, int half);

/// Local affine map A = d u_source / d u_now between the image a patch was
/// cut from and the image it is searched in, for the plane through the
/// feature's point facing the source camera (MonoSLAM's patch warping with
/// the normal along the viewing ray, Davison et al. 2007, Sec. 3.5):
/// A = U_s U_c^-1 with U = J_proj R^T E, E a basis of the plane and J_proj
/// the projection Jacobian including distortion. sqrt|det A| is the scale
/// change (> 1: the point is now farther away than when the patch was cut).
/// @throws horopter::InvalidArgument point behind a camera or plane edge-on.
Eigen::Matrix2d patch_warp_jacobian(const camera::PinholeCamerad& source_camera, const cga::Motord& world_T_source,
                                    const camera::PinholeCamerad& camera, const cga::Motord& world_T_camera,
                                    const Vec3& point_world);

/// The (2h+1)^2 template predicted for the current view: template pixel
/// (x, y) samples `source` bilinearly at source.centre + A (x - h, y - h).
/// nullopt when the warped template would reach outside the source patch.
std::optional<Patch> warp_patch(const Patch& source, const Eigen::Matrix2d& A_source_now, int half);

struct SearchResult {
  Vec2 uv;       ///< sub-pixel position (parabola fit of the ZNCC peak)
  double score;  ///< ZNCC at the best integer position
};

/// Best ZNCC match of `patch` among the integer pixels inside the ellipse
/// (x - z)^T S^-1 (x - z) <= n_sigma^2 (never more than max_radius px from z),
/// scored by stereo's zncc_unit_template and refined by its
/// parabola_peak_offset (horopter/stereo/zncc_score.hpp, the matcher's own).
/// nullopt when no candidate reaches min_score, or when the uniqueness test
/// fails (uniqueness_margin > 0): another local maximum more than 2 px from
/// the best scores within uniqueness_margin of it (an ambiguous match, e.g.
/// on a repeated texture). The test is the same idea as
/// stereo::ZnccParams::uniqueness, in another form: a margin on the score,
/// over the 2-D local maxima of the search region, where the matcher's is a
/// ratio on the cost 1 - ZNCC over the 1-D candidates more than 1 px away.
/// Throws InvalidArgument for a non-8-bit-grey image, an empty patch, or an S
/// that is not positive definite.
std::optional<SearchResult> active_search(const cv::Mat& grey, const Patch& patch, const Vec2& z,
                                          const Eigen::Matrix2d& S, double n_sigma = 3.0, double min_score = 0.8,
                                          int max_radius = 80, double uniqueness_margin = 0.0);

/// Throws InvalidArgument unless both frames are 8-bit single-channel images
/// of the sizes of the rig's calibration.
void check_stereo_frame(const camera::Rigd& rig, const cv::Mat& left, const cv::Mat& right);

}  // namespace horopter::slam
