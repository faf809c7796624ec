#pragma once
/// @file
/// Landmark: a labelled 3D landmark ready for the map (paper Sec. 4.3,
/// Fig. 6(b): "the sphere is stored in the 3D virtual map using CGA and
/// labeled as a landmark"), with the covariances the filter needs:
///   - the covering sphere as a CGA sphere, and the covariance of its
///     (centre, radius);
///   - the reference plane as a CGA plane n · x = d, the covariance of its
///     (n, d), and its centre of gravity with the covariance of
///     (centroid, normal) — the measurement the EKF takes (Sec. 4.3:
///     "the gravity center and its normal").
/// Coordinates are in one frame: the head frame H when made from a
/// LandmarkEstimate; transformed() moves it to another (e.g. the world
/// frame of the map with world_T_head).

#include <string>

#include <Eigen/Core>

#include "horopter/cga/motor.hpp"
#include "horopter/cga/plane.hpp"
#include "horopter/cga/sphere.hpp"
#include "horopter/recognition/landmark3d.hpp"

namespace horopter::recognition {

struct Landmark {
  std::string label;
  cga::Sphere<double> sphere;                      ///< covering sphere (round, radius > 0)
  Eigen::Matrix4d sphere_cov = Eigen::Matrix4d::Zero();  ///< of (centre, radius)
  cga::Plane<double> plane;                        ///< n · x = d, unit n toward the head it was seen from
  Eigen::Matrix4d plane_cov = Eigen::Matrix4d::Zero();   ///< of (n, d); rank 3 (n is a unit vector)
  Eigen::Vector3d plane_centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> centroid_normal_cov = Eigen::Matrix<double, 6, 6>::Zero();  ///< of (centroid, n)
  std::size_t points = 0;                          ///< triangulated points it was made from

  [[nodiscard]] Eigen::Vector3d centre() const;
  [[nodiscard]] double radius() const;
  [[nodiscard]] Eigen::Vector3d normal() const;
  [[nodiscard]] double distance() const;  ///< d

  /// The landmark in frame b, given b_T_a (this landmark's frame a): centres
  /// and normal moved, d' = d + n' · t, covariances J Σ Jᵀ with the motion's
  /// Jacobians (the radius does not change).
  [[nodiscard]] Landmark transformed(const cga::Motord& b_T_a) const;
};

/// A labelled landmark from an estimate (in the estimate's frame, H).
/// @throws horopter::InvalidArgument an empty label or one with a control
///         character (line breaks, tabs: the map file's separators), a radius
///         that is not positive.
[[nodiscard]] Landmark make_landmark(std::string label, const LandmarkEstimate& estimate);

}  // namespace horopter::recognition
