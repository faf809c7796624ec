#pragma once
/// @file
/// The object's narrow-camera depth Z (the input of Eqs. 7–8) from the
/// stereo pair of wide cameras: the object's wide-view pixels in both eyes
/// are undistorted, triangulated with stereo::triangulate_dlt (in the head
/// frame of the rig), expressed in one eye's wide frame as M_w, and
///     Z = e3·(Rᵀ M_w + t)
/// with R, t of that eye's wide/narrow transform (Eq. 2, WideFromNarrow).
///
/// Errors (horopter::InvalidArgument): a pixel that is not finite or has no
/// ray (beyond the distortion's fold), rays that do not meet (parallel: the
/// wide cameras do not see the point from different directions), a point
/// behind either wide camera, or Z ≤ 0 (the object is behind the narrow camera).

#include <cstddef>

#include <Eigen/Core>

#include "horopter/camera/rig.hpp"

namespace horopter::foveation {

/// A point triangulated from the wide pair.
struct WideStereoPoint {
  Eigen::Vector3d head_point;  ///< in the rig's head frame H
  Eigen::Matrix3d cov;         ///< its covariance from isotropic pixel noise sigma_px (first order)
};

/// Triangulates the wide-view pixels uv_left (camera wide_left, on the left
/// eye) and uv_right (camera wide_right) of one object point. sigma_px is
/// the pixel noise of the covariance. Throws as in the file comment.
[[nodiscard]] WideStereoPoint triangulate_wide(const camera::Rigd& rig, std::size_t wide_left, std::size_t wide_right,
                                               const Eigen::Vector2d& uv_left, const Eigen::Vector2d& uv_right,
                                               double sigma_px = 0.5);

/// Z = e3·(Rᵀ M_w + t) of the head-frame point X for the narrow camera
/// `narrow`, computed through the wide camera `wide` of the same eye
/// (M_w = wide_T_head X). Throws InvalidArgument for Z ≤ 0 or cameras on different eyes.
[[nodiscard]] double narrow_depth(const camera::Rigd& rig, std::size_t wide, std::size_t narrow,
                                  const Eigen::Vector3d& head_point);

/// triangulate_wide() then narrow_depth() for the narrow camera `narrow`
/// behind the wide camera `wide` (one of wide_left, wide_right).
[[nodiscard]] double narrow_depth_from_stereo(const camera::Rigd& rig, std::size_t wide_left, std::size_t wide_right,
                                              const Eigen::Vector2d& uv_left, const Eigen::Vector2d& uv_right,
                                              std::size_t wide, std::size_t narrow);

}  // namespace horopter::foveation
