#pragma once
/// @file
/// Cyclopean view (paper Fig. 7(b)/(c)): 3D points drawn around the
/// egocentre, coloured by their vergence angle σ, with the Vieth–Müller
/// circles of the current fixation (compiled in src/binocular/cyclopean.cpp).
///
/// Projection: the meridian view. Each point is turned about the baseline
/// into the half plane κ = 0 (which keeps σ and τ), so it is drawn at
/// (x_H, ρ) with ρ its distance to the baseline; a point then lies exactly on
/// the drawn horopter circle of its σ (the circle through LC, RC with centre
/// (0, a cot σ) and radius a / sin σ in that plane). Image: x_H to the right,
/// ρ upward, egocentre at the bottom centre (`margin` pixels up).

#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/binocular/coordinates.hpp"
#include "horopter/binocular/rig.hpp"

namespace horopter::binocular {

struct CyclopeanOptions {
  int width = 800, height = 600, margin = 20;
  /// Largest ρ shown (metres); <= 0: fit the points (1.1 × the 98th
  /// percentile of their ρ, at least the fixation's).
  double range = 0;
  /// σ range of the colour scale (cv::COLORMAP_JET, blue = σ_min = far);
  /// sigma_max <= sigma_min: the points' own range.
  double sigma_min = 0, sigma_max = 0;
  int point_radius = 2;
  /// Extra horopter circles to draw (σ values), besides the fixation's.
  std::vector<double> circle_sigmas;
  cv::Scalar circle_colour{255, 255, 255}, fixation_colour{0, 255, 255}, background{0, 0, 0};
};

/// The image position of a head-frame point (meridian view) for the scale
/// the renderer chose (pixels per metre).
cv::Point2d cyclopean_pixel(const Vec3d& p_head, const CyclopeanOptions& o, double pixels_per_metre);

struct CyclopeanView {
  cv::Mat image;                 ///< CV_8UC3
  double pixels_per_metre = 0;   ///< scale used
  double sigma_min = 0, sigma_max = 0;
  std::size_t drawn = 0, skipped = 0;  ///< points drawn / without binocular coordinates
};

/// Renders base-frame points of `rig`. Points that are not in front of the
/// rig are skipped (counted). Throws InvalidArgument for bad options.
CyclopeanView render_cyclopean(const StereoRig& rig, std::span<const Vec3d> points_base, const CyclopeanOptions& o = {});

/// The BGR colour the renderer gives to σ for a colour range.
cv::Vec3b sigma_colour(double sigma, double sigma_min, double sigma_max);

/// Writes an image with cv::imwrite to a temporary file next to `path` and
/// renames it (no partial output). Throws IoError on failure.
void write_image_atomic(const std::string& path, const cv::Mat& image);

}  // namespace horopter::binocular
