#pragma once
/// @file
/// The 3D geometry of a detected landmark with its uncertainty (paper Sec.
/// 4.3): Canny points inside the left box I_L, matched by ZNCC along the
/// epipolar line of the (verging) rig within the detection pair's disparity
/// prior [d_min, d_max], triangulated with their covariances, then
///   - the covering sphere: centre = centre of gravity of the points, radius
///     = the smallest one about it that holds a share s of them;
///   - the reference plane: robust fit (RANSAC, least-squares refit on the
///     inliers), its centre of gravity and its normal,
/// each with a first-order covariance propagated from the point covariances
/// (derivation in src/recognition/landmark3d.cpp and docs/recognition.md).
///
/// Frame: everything is in the head frame H of the rig (camera/head_frame.hpp:
/// origin the egocentre, x toward the right eye, y down, z forward), so a
/// landmark "behind the head" has z ≤ 0. The normal points toward the
/// egocentre (n · centroid < 0).
///
/// Images must be undistorted with the rig's camera matrices
/// (recognition::undistort_pair) when the rig has distortion.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "horopter/camera/rig.hpp"
#include "horopter/cga/plane.hpp"
#include "horopter/cga/sphere.hpp"
#include "horopter/recognition/detector.hpp"
#include "horopter/stereo/features.hpp"
#include "horopter/stereo/zncc.hpp"

namespace horopter::recognition {

struct LandmarkOptions {
  stereo::CannyParams canny;                                  ///< points of interest in I_L
  /// The matcher (epipolar path); its d_min, d_max are replaced by the pair's prior.
  stereo::ZnccParams zncc = stereo::ZnccParams::epipolar();
  double box_inset = 0.1;       ///< share of the box's width/height trimmed from each side before Canny, [0, 0.5)
  double sigma_px = 0.5;        ///< pixel noise (std, each of u_l, v_l, u_r, v_r) of the triangulation covariance
  double share = 0.9;           ///< share of the points the covering sphere holds, (0, 1]
  double plane_threshold = 0.05;  ///< RANSAC inlier distance (m)
  int ransac_iterations = 200;
  std::uint64_t seed = 1;
  std::size_t min_points = 20;  ///< fewer triangulated points (or plane inliers): an error
  /// At most this many Canny points are matched (every n-th of them in
  /// image order, n = ceil(points / max)): the ZNCC matching is most of the
  /// step's time, and the covariances come from the points used. 0 = all.
  std::size_t max_canny_points = 0;
  /// Smallest ratio λ1/λ0 of the inliers' scatter eigenvalues (λ0 ≤ λ1 ≤ λ2):
  /// below it the normal is not defined by the points (degenerate plane).
  double min_planarity = 4.0;
  double min_depth = 0.05;      ///< points nearer than this to either camera (along its axis) are dropped (m)
  double max_depth = 100.0;
};

/// Throws horopter::InvalidArgument naming the first field out of range.
void validate(const LandmarkOptions& o);

/// A landmark's geometry in H with covariances (m, m²).
struct LandmarkEstimate {
  // --- covering sphere (all points) ---
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();     ///< centre of gravity
  Eigen::Matrix3d centre_cov = Eigen::Matrix3d::Zero();  ///< Σ_c = Σ_i Σ_i / n²
  double radius = 0;
  double radius_var = 0;                                  ///< first order, through the point that sets the radius
  Eigen::Vector3d centre_radius_cov = Eigen::Vector3d::Zero();  ///< cov(c, r)
  std::size_t inside = 0;                                 ///< points within the radius

  // --- reference plane (the RANSAC inliers) ---
  Eigen::Vector3d plane_centroid = Eigen::Vector3d::Zero();  ///< centre of gravity of the inliers
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();         ///< unit, toward the egocentre
  double d = 0;                                               ///< plane n · x = d (d < 0)
  /// Covariance of (plane_centroid, normal), 6 x 6; the normal block has rank
  /// 2 (its range is the plane orthogonal to the normal).
  Eigen::Matrix<double, 6, 6> plane_cov = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix4d plane_nd_cov = Eigen::Matrix4d::Zero();  ///< covariance of (normal, d)
  std::vector<std::size_t> inliers;                         ///< indices into points
  double plane_rms = 0;                                     ///< RMS point–plane distance of the inliers
  double planarity = 0;                                     ///< λ1/λ0 of the inliers' scatter

  // --- the points ---
  std::vector<Eigen::Vector3d> points;       ///< triangulated, in H
  std::vector<Eigen::Matrix3d> point_covs;   ///< their covariances, in H
  std::vector<cv::Point2f> left_pixels, right_pixels;  ///< the matches (empty from landmark_from_points)
  std::size_t canny_points = 0;              ///< Canny points in the (inset) left box
  stereo::MatchStats match_stats;

  [[nodiscard]] Eigen::Matrix3d normal_cov() const { return plane_cov.bottomRightCorner<3, 3>(); }
  [[nodiscard]] Eigen::Matrix3d plane_centroid_cov() const { return plane_cov.topLeftCorner<3, 3>(); }
  /// The covering sphere and the plane as CGA entities (stereo::to_cga).
  [[nodiscard]] cga::Sphere<double> cga_sphere() const;
  [[nodiscard]] cga::Plane<double> cga_plane() const;
};

/// The geometry and its covariance from triangulated points in H.
/// @throws horopter::InvalidArgument fewer than min_points points, a size
///         mismatch of points and covariances, a non-finite point or
///         covariance, the centre of gravity behind the head (z ≤ 0), a
///         degenerate plane (collinear points, planarity below min_planarity,
///         fewer than min_points inliers), options out of range.
[[nodiscard]] LandmarkEstimate landmark_from_points(const std::vector<Eigen::Vector3d>& points,
                                                    const std::vector<Eigen::Matrix3d>& point_covs,
                                                    const LandmarkOptions& options = {});

/// Sec. 4.3 on one left box: Canny points inside it (inset by box_inset),
/// ZNCC along the epipolar lines of the rig's primary pair within [d_min,
/// d_max], DLT triangulation with covariance (stereo::triangulate_dlt),
/// points in front of both cameras kept, moved to H, then
/// landmark_from_points().
/// @throws horopter::InvalidArgument empty images or sizes that differ from
///         the rig's, a box outside the left image, d_max − d_min < 2, and the
///         errors of landmark_from_points().
[[nodiscard]] LandmarkEstimate estimate_landmark(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                                 const cv::Rect& left_box, int d_min, int d_max,
                                                 const LandmarkOptions& options = {});

/// The same for a detection pair: its left box and disparity prior.
[[nodiscard]] LandmarkEstimate estimate_landmark(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                                 const StereoDetection& pair, const LandmarkOptions& options = {});

}  // namespace horopter::recognition
