#include "horopter/slam/options.hpp"

#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/json.hpp"
#include "horopter/error.hpp"

#include <cmath>
#include <sstream>

namespace horopter::slam {

namespace {

const std::string kDocument = "slam options";

std::string text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

[[noreturn]] void reject(const char* type, const std::string& what, const std::string& value) {
  throw InvalidArgument(std::string(type) + ": " + what, {}, value);
}

void positive(const char* type, const char* name, double v) {
  if (!(v > 0) || !std::isfinite(v)) reject(type, std::string(name) + " must be finite and > 0", text(v));
}
void non_negative(const char* type, const char* name, double v) {
  if (!(v >= 0) || !std::isfinite(v)) reject(type, std::string(name) + " must be finite and >= 0", text(v));
}
void at_least(const char* type, const char* name, long v, long lo) {
  if (v < lo) reject(type, std::string(name) + " must be >= " + std::to_string(lo), std::to_string(v));
}

}  // namespace

Variant variant_from_string(const std::string& name) {
  for (const auto& [v, n] : enum_names(Variant{}))
    if (name == n) return v;
  throw InvalidArgument("variant_from_string: unknown variant (error_state, quaternion, motor)", {}, name);
}

Eigen::Matrix<double, 12, 12> InitialUncertainty::covariance() const {
  Eigen::Matrix<double, 12, 12> P = Eigen::Matrix<double, 12, 12>::Zero();
  P.diagonal() << Vec3::Constant(sigma_rotation * sigma_rotation), Vec3::Constant(sigma_position * sigma_position),
      Vec3::Constant(sigma_velocity * sigma_velocity), Vec3::Constant(sigma_angular_velocity * sigma_angular_velocity);
  return P;
}

void validate(const FilterOptions& o) {
  const char* t = "FilterOptions";
  non_negative(t, "sigma_accel", o.sigma_accel);
  non_negative(t, "sigma_alpha", o.sigma_alpha);
  positive(t, "sigma_pixel", o.sigma_pixel);
  if (!(o.gate_probability > 0 && o.gate_probability < 1)) reject(t, "gate_probability must be in (0, 1)", text(o.gate_probability));
  at_least(t, "max_features", o.max_features, 1);  // 0 left the filter without a map: dead reckoning
  at_least(t, "max_failures", o.max_failures, 1);
  at_least(t, "keep_if_matched", o.keep_if_matched, 0);
  at_least(t, "min_matched", o.min_matched, 0);
  if (!(o.inverse_depth_beyond > 0)) reject(t, "inverse_depth_beyond must be > 0 (inf: never)", text(o.inverse_depth_beyond));
  non_negative(t, "image_border", o.image_border);
  if (!(o.landmark_new_probability >= o.gate_probability && o.landmark_new_probability < 1))
    reject(t, "landmark_new_probability must be in [gate_probability, 1)", text(o.landmark_new_probability));
  at_least(t, "max_landmarks", o.max_landmarks, 0);
}

void validate(const LandmarkStageOptions& o) {
  const char* t = "LandmarkStageOptions";
  for (const std::string* s : {&o.cascade, &o.label})
    for (const char c : *s)
      if (static_cast<unsigned char>(c) < 0x20)
        reject(t, std::string(s == &o.cascade ? "cascade" : "label") + " must not hold a control character", *s);
  at_least(t, "every", o.every, 1);
  positive(t, "region_object_size", o.region_object_size);
  if (!(o.region_size_tolerance > 1) || !std::isfinite(o.region_size_tolerance))
    reject(t, "region_size_tolerance must be finite and > 1", text(o.region_size_tolerance));
  at_least(t, "region_margin_px", o.region_margin_px, 0);
  if (!(o.scale_factor > 1) || !std::isfinite(o.scale_factor)) reject(t, "scale_factor must be finite and > 1", text(o.scale_factor));
  at_least(t, "min_neighbors", o.min_neighbors, 0);
  at_least(t, "min_size_px", o.min_size_px, 0);
  positive(t, "min_depth", o.min_depth);
  if (!(o.max_depth > o.min_depth)) reject(t, "max_depth must be > min_depth", text(o.max_depth));
  non_negative(t, "min_object_size", o.min_object_size);
  if (!(o.max_object_size > o.min_object_size)) reject(t, "max_object_size must be > min_object_size", text(o.max_object_size));
  if (!(o.box_inset >= 0 && o.box_inset < 0.5)) reject(t, "box_inset must be in [0, 0.5)", text(o.box_inset));
  positive(t, "sigma_px", o.sigma_px);
  positive(t, "plane_threshold", o.plane_threshold);
  at_least(t, "min_points", o.min_points, 3);
  if (!(o.min_planarity >= 1) || !std::isfinite(o.min_planarity)) reject(t, "min_planarity must be finite and >= 1", text(o.min_planarity));
  non_negative(t, "centre_sigma_fraction", o.centre_sigma_fraction);
  at_least(t, "max_canny_points", o.max_canny_points, 0);
  at_least(t, "confirm_sightings", o.confirm_sightings, 1);
  at_least(t, "confirm_within", o.confirm_within, 1);
  positive(t, "confirm_distance", o.confirm_distance);
  if (!(o.confirm_angle_deg > 0 && o.confirm_angle_deg <= 180))
    reject(t, "confirm_angle_deg must be in (0, 180]", text(o.confirm_angle_deg));
  non_negative(t, "min_landmark_separation", o.min_landmark_separation);
  at_least(t, "lost_after", o.lost_after, 1);
  at_least(t, "relocalise_min_landmarks", o.relocalise_min_landmarks, 2);
  positive(t, "relocalise_max_centre_residual", o.relocalise_max_centre_residual);
  positive(t, "relocalise_max_normal_residual", o.relocalise_max_normal_residual);
  if (!(o.relocalise_max_tilt_deg >= 0 && o.relocalise_max_tilt_deg <= 180))
    reject(t, "relocalise_max_tilt_deg must be in [0, 180]", text(o.relocalise_max_tilt_deg));
  positive(t, "fix_sigma_rotation", o.fix_sigma_rotation);
  positive(t, "fix_sigma_position", o.fix_sigma_position);
  positive(t, "fix_sigma_velocity", o.fix_sigma_velocity);
  positive(t, "fix_sigma_angular_velocity", o.fix_sigma_angular_velocity);
}

void validate(const FrontEndOptions& o) {
  const char* t = "FrontEndOptions";
  at_least(t, "patch_half", o.patch_half, 1);
  if (o.patch_source_half != 0 && o.patch_source_half < o.patch_half)
    reject(t, "patch_source_half must be 0 or >= patch_half", std::to_string(o.patch_source_half));
  if (!(o.max_scale_change >= 1.0) || !std::isfinite(o.max_scale_change))
    reject(t, "max_scale_change must be finite and >= 1", text(o.max_scale_change));
  if (!(o.max_view_angle_deg > 0 && o.max_view_angle_deg <= 180))
    reject(t, "max_view_angle_deg must be in (0, 180]", text(o.max_view_angle_deg));
  positive(t, "search_sigma", o.search_sigma);
  if (!(o.min_score >= -1 && o.min_score <= 1)) reject(t, "min_score must be in [-1, 1]", text(o.min_score));
  non_negative(t, "search_margin", o.search_margin);
  non_negative(t, "uncertain_sigma_px", o.uncertain_sigma_px);
  at_least(t, "min_consensus", o.min_consensus, 1);
  positive(t, "consensus_px", o.consensus_px);
  at_least(t, "max_search_radius", o.max_search_radius, 1);
  at_least(t, "target_in_view", o.target_in_view, 0);
  at_least(t, "max_new_per_frame", o.max_new_per_frame, 0);
  at_least(t, "evict_unseen_after", o.evict_unseen_after, 0);
  at_least(t, "corner_candidates", o.corner_candidates, 1);
  non_negative(t, "corner_min_distance", o.corner_min_distance);
  at_least(t, "border", o.border, 0);
  positive(t, "sigma_triangulation_px", o.sigma_triangulation_px);
  positive(t, "min_depth", o.min_depth);
  if (!(o.max_depth > o.min_depth)) reject(t, "max_depth must be > min_depth", text(o.max_depth));
  // The matcher as match_epipolar takes it: its ranges, and the rectified-only fields off.
  try {
    stereo::validate_epipolar(o.matcher);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string(t) + ": matcher: " + e.message(), {}, e.value());
  }
  try {
    validate(o.landmarks);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string(t) + ": landmarks: " + e.message(), {}, e.value());
  }
}

void validate(const InitialUncertainty& o) {
  const char* t = "InitialUncertainty";
  non_negative(t, "sigma_rotation", o.sigma_rotation);
  non_negative(t, "sigma_position", o.sigma_position);
  non_negative(t, "sigma_velocity", o.sigma_velocity);
  non_negative(t, "sigma_angular_velocity", o.sigma_angular_velocity);
}

void validate(const SlamOptions& o) {
  validate(o.filter);
  validate(o.front_end);
  validate(o.initial);
}

std::string to_json(const SlamOptions& options) { return horopter::detail::options_to_text(options); }

SlamOptions slam_options_from_json(const std::string& text, const std::string& file) {
  const SlamOptions o = horopter::detail::options_from_text<SlamOptions>(text, kDocument, file);
  try {
    validate(o);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(kDocument + ": " + e.message(), file, e.value());
  }
  return o;
}

SlamOptions read_slam_options(const std::filesystem::path& file) {
  return slam_options_from_json(horopter::detail::read_text_file(file, kDocument), file.string());
}

void write_slam_options(const std::filesystem::path& file, const SlamOptions& options) {
  validate(options);
  const std::string s = to_json(options);
  horopter::detail::write_stream_atomically(file, [&](std::ostream& os) { os << s; });
}

}  // namespace horopter::slam
