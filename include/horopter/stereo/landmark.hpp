#pragma once
/// @file
/// Landmark geometry from the triangulated points of a region (Sec. 4.3):
/// the centre of gravity, the covering sphere centred on it whose radius
/// holds a chosen share of the points, and a robust plane fit (gravity
/// centre + normal of the landmark's reference plane, fed to the EKF).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <optional>

#include <Eigen/Core>

#include "horopter/cga/plane.hpp"
#include "horopter/cga/sphere.hpp"

namespace horopter::stereo {

/// Centre of gravity (mean). @throws horopter::InvalidArgument no points or non-finite.
[[nodiscard]] Eigen::Vector3d centre_of_gravity(const std::vector<Eigen::Vector3d>& points);

/// The paper's covering sphere: centre = centre of gravity, radius = the
/// smallest radius such that at least ceil(share * n) points lie within it
/// (distance <= radius).
struct CoveringSphere {
  Eigen::Vector3d centre;
  double radius = 0.0;
  std::size_t inside = 0;  ///< points within the radius
};

/// @param share in (0, 1]; 1 covers every point.
/// @throws horopter::InvalidArgument no points, non-finite, share outside (0, 1].
[[nodiscard]] CoveringSphere covering_sphere(const std::vector<Eigen::Vector3d>& points,
                                             double share = 0.9);

/// A plane n . x = d with unit normal n (oriented towards the origin of the
/// frame of the points, i.e. towards the camera: d < 0 unless it passes through it).
struct PlaneFit {
  Eigen::Vector3d normal;
  double d = 0.0;
  Eigen::Vector3d centroid;   ///< centre of gravity of the inliers (on the plane)
  std::vector<std::size_t> inliers;
  double rms = 0.0;           ///< RMS point-plane distance of the inliers
};

/// Robust plane fit: RANSAC over point triples (fixed seed, `iterations`
/// draws, inlier when |n . x - d| <= threshold), then a least-squares refit
/// (smallest eigenvector of the inliers' scatter) and one re-selection.
/// @throws horopter::InvalidArgument fewer than 3 points, non-finite, threshold <= 0,
///         or all points (nearly) collinear.
[[nodiscard]] PlaneFit fit_plane_robust(const std::vector<Eigen::Vector3d>& points,
                                        double threshold, int iterations = 200,
                                        std::uint64_t seed = 1);

/// Least-squares plane through all points (no outlier rejection).
/// @throws horopter::InvalidArgument as fit_plane_robust.
[[nodiscard]] PlaneFit fit_plane_least_squares(const std::vector<Eigen::Vector3d>& points);

/// The covering sphere as a CGA sphere (centre, radius): the entity stored
/// in the map and labelled as the landmark (Sec. 4.3, Fig. 6(b)).
[[nodiscard]] cga::Sphere<double> to_cga(const CoveringSphere& s);

/// The plane as a CGA plane n . x = d.
[[nodiscard]] cga::Plane<double> to_cga(const PlaneFit& p);

/// Everything Sec. 4.3 derives from the triangulated points of a landmark
/// region, as plain Eigen values and as CGA entities.
struct LandmarkGeometry {
  Eigen::Vector3d centre_of_gravity;
  CoveringSphere sphere;
  std::optional<PlaneFit> plane;  ///< empty when the points are (nearly) collinear
  cga::Sphere<double> cga_sphere;
  std::optional<cga::Plane<double>> cga_plane;
};

/// @param share share of the points the covering sphere holds, in (0, 1].
/// @param plane_threshold RANSAC inlier distance (units of the points).
/// @throws horopter::InvalidArgument as covering_sphere() / fit_plane_robust();
///         fewer than 3 points.
[[nodiscard]] LandmarkGeometry landmark_geometry(const std::vector<Eigen::Vector3d>& points,
                                                 double share, double plane_threshold);

}  // namespace horopter::stereo
