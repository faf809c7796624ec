#pragma once
/// @file
/// Disparity maps of a rectified pair -> 3D points -> binocular coordinates
/// (compiled in src/binocular/disparity.cpp).
///
/// The rectified rig: both cameras share the rectified left camera's
/// orientation; base = the rectified left camera frame, LC = 0, RC = (B, 0, 0).
/// Points come from the reprojection matrix Q of cv::stereoRectify:
/// (X, Y, Z, W)ᵀ = Q (u, v, d, 1)ᵀ, p = (X, Y, Z)/W. For Q built from
/// (f, cx, cy, B): Z = fB/d, X = (u − cx)Z/f, Y = (v − cy)Z/f.
///
/// Disparity types: CV_32F / CV_64F in pixels, CV_16S in StereoSGBM's fixed
/// point (pixels × 16), CV_8U / CV_16U in pixels. Pixels with d ≤ min_disparity
/// or non-finite d are invalid (reported, not converted).

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/binocular/coordinates.hpp"
#include "horopter/binocular/rig.hpp"
#include "horopter/binocular/voxel_grid.hpp"
#include "horopter/camera/pinhole.hpp"

namespace horopter::binocular {

/// Intrinsics of a rectified pair (pixels), its baseline (metres) and the
/// disparity offset doffs = cx' − cx (pixels; Middlebury's "doffs"), so that
/// Z = fB/(d + doffs).
struct RectifiedCamera {
  double focal = 500, cx = 320, cy = 240, baseline = 0.1, doffs = 0;
  /// Q of cv::stereoRectify for this camera: Q(3,2) = 1/B, Q(3,3) = doffs/B.
  [[nodiscard]] cv::Matx44d Q() const;
  /// f, cx, cy, B, doffs read back from a Q (B = 1/|Q(3,2)|, doffs = Q(3,3)·B).
  /// Throws InvalidArgument for a Q that is not of that form.
  static RectifiedCamera from_Q(const cv::Matx44d& Q);
  /// The rectified rig (base = rectified left camera frame).
  [[nodiscard]] StereoRig rig() const;
  /// The rectified left camera as the shared camera model (no distortion)
  /// for images of the given size; throws InvalidArgument when it is not valid.
  [[nodiscard]] camera::PinholeCamerad left_camera(cv::Size size) const;
};

/// Disparity in pixels at (row, col) (NaN when not finite / unknown).
double disparity_at(const cv::Mat& disparity, int row, int col);

struct DisparityPoints {
  std::vector<Vec3d> points;       ///< base frame = rectified left camera
  std::vector<cv::Point> pixels;   ///< (col, row) of each point
  std::size_t invalid = 0;         ///< pixels with no valid disparity
};

/// The 3D points of the valid pixels (Q as above). Throws InvalidArgument
/// for an empty map or an unsupported type.
DisparityPoints points_from_disparity(const cv::Mat& disparity, const cv::Matx44d& Q, double min_disparity = 0.0);

/// (σ, τ, κ) per pixel as CV_64FC3; NaN where the disparity is invalid or
/// the point has no binocular coordinates (PointStatus != ok). `valid`
/// receives the number of converted pixels.
cv::Mat binocular_from_disparity(const cv::Mat& disparity, const RectifiedCamera& camera, std::size_t* valid = nullptr,
                                 double min_disparity = 0.0);

/// Fills a LogPolarGrid from a disparity map; returns the points that fell
/// inside the grid.
std::size_t accumulate_disparity(LogPolarGrid& grid, const cv::Mat& disparity, const RectifiedCamera& camera,
                                 double min_disparity = 0.0);

/// Back: a disparity map (CV_32F, NaN = empty) of the occupied voxel centres
/// of a grid, projected into the rectified left image with the camera above
/// (the nearest voxel wins at each pixel).
cv::Mat disparity_from_grid(const LogPolarGrid& grid, const RectifiedCamera& camera, cv::Size size);

}  // namespace horopter::binocular
