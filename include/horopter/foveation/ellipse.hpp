#pragma once
/// @file
/// Ellipse: the tracker's estimate of the object's image (Ude & Asfour 2008,
/// Sec. 3: location, scale and orientation), in pixel coordinates of the
/// camera model's convention (pixel (i, j) has its centre at (u, v) = (i, j)).
///
/// Points: c + a cos s · u + b sin s · v, with u = (cos θ, sin θ) the first
/// axis (θ from the image x axis towards the image y axis, i.e. clockwise on
/// screen, as cv::RotatedRect) and v = (−sin θ, cos θ) the second.
/// Invariant of a valid ellipse (checked by validate(), which throws
/// horopter::InvalidArgument): every number finite, a, b ≥ kMinSemiAxis.

#include <cmath>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

namespace horopter::foveation {

struct Ellipse {
  /// Semi-axes below half a pixel have no area to sample: degenerate.
  static constexpr double kMinSemiAxis = 0.5;

  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< pixels
  double a = 0;      ///< semi-axis along u (pixels)
  double b = 0;      ///< semi-axis along v (pixels)
  double angle = 0;  ///< θ of u, radians

  [[nodiscard]] Eigen::Vector2d u() const { return {std::cos(angle), std::sin(angle)}; }
  [[nodiscard]] Eigen::Vector2d v() const { return {-std::sin(angle), std::cos(angle)}; }
  /// The boundary point at parameter s.
  [[nodiscard]] Eigen::Vector2d point(double s) const { return centre + a * std::cos(s) * u() + b * std::sin(s) * v(); }
  /// Throws InvalidArgument ("<where>: degenerate ellipse ...") unless valid.
  void validate(const std::string& where) const;

  /// From cv::RotatedRect (CamShift, cv::fitEllipse): full axes size.width
  /// along angle (degrees) and size.height across it. The result has a ≥ b
  /// (the first axis is the major one: θ turned by 90° when width < height).
  [[nodiscard]] static Ellipse from_rotated_rect(const cv::RotatedRect& r);
  [[nodiscard]] cv::RotatedRect rotated_rect() const;
  /// From the image moments of a region (m00 > 0): centroid, and semi-axes
  /// 2 √λ of the second central moments' eigenvalues (exact for a uniform
  /// filled ellipse), major axis first. Throws for m00 ≤ 0.
  [[nodiscard]] static Ellipse from_moments(const cv::Moments& m);
};

}  // namespace horopter::foveation
