#pragma once
/// @file
/// Pinhole camera with OpenCV's intrinsics and distortion model (the same
/// matrices cv::stereoCalibrate estimates: K = M, D = k1 k2 p1 p2 k3), and the
/// OpenGL projection matrix that renders exactly that camera's undistorted
/// image in OpenCV's pixel convention (docs/sim.md, "Pixel convention").

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace horopter::sim {

/// Camera frame: OpenCV convention (x right, y down, z forward along the
/// optical axis). Pixel (0,0) has its centre at image coordinates (0,0):
/// u = fx x/z + cx, v = fy y/z + cy for an undistorted camera. As in OpenCV
/// (cv::projectPoints, cv::stereoCalibrate) there is no skew: K(0,1) must be 0.
struct PinholeCamera {
  int width = 640;
  int height = 480;
  Eigen::Matrix3d K = (Eigen::Matrix3d() << 500, 0, 319.5, 0, 500, 239.5, 0, 0, 1).finished();
  /// OpenCV order k1 k2 p1 p2 k3 (radial k1 k2 k3, tangential p1 p2).
  std::array<double, 5> dist{0, 0, 0, 0, 0};

  [[nodiscard]] bool has_distortion() const noexcept;
  /// Pixel of a point in camera coordinates (z > 0), with distortion:
  /// the same formula as cv::projectPoints.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& X_cam) const;
  /// Distorted normalised coordinates (x'', y'') of undistorted ones (x, y).
  [[nodiscard]] Eigen::Vector2d distort_normalised(const Eigen::Vector2d& xy) const;
  /// Throws horopter::InvalidArgument for a non-positive size or focal length, skew, NaN entries.
  void validate() const;
};

/// The OpenGL projection matrix (column-vector convention, as glLoadMatrix
/// takes it after transposition to column-major) that maps camera coordinates
/// (OpenCV frame, z forward) to clip coordinates such that
///  - window x = u + 1/2 and window y = v + 1/2, where (u, v) is the pixel of
///    the pinhole model K (OpenGL samples pixel i at window coordinate i + 1/2:
///    the half-pixel offset), so row v of the buffer glReadPixels returns is
///    image row v (no vertical flip is needed);
///  - window depth d = (A + B/z + 1)/2 with A = (f+n)/(f-n), B = -2fn/(f-n).
/// Handedness flips (image y down), so front faces are clockwise; the renderer
/// does not cull.
[[nodiscard]] Eigen::Matrix4d gl_projection(const Eigen::Matrix3d& K, int width, int height,
                                            double near, double far);

/// Inverse of the depth mapping of gl_projection: camera z (metres) of a window depth d in [0, 1].
[[nodiscard]] double linearise_depth(double d, double near, double far) noexcept;

}  // namespace horopter::sim
