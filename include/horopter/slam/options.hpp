#pragma once
/// @file
/// The options of the slam module, in one place: the filter's
/// (FilterOptions), the image front end's (FrontEndOptions, with its ZNCC
/// matcher as a stereo::ZnccParams) and the initial uncertainty of the head
/// (InitialUncertainty), gathered in SlamOptions. The defaults are the
/// settings the corridor loop and the Fig. 9 sequence were measured with
/// (docs/results.md), so that SlamOptions{} is a working configuration.
///
/// SlamOptions are read from and written to one JSON file
/// (read_slam_options / write_slam_options; every field written, in the order
/// below; a file may leave fields out; an unknown key is an error naming it),
/// the file that slam_run takes with --config and prints with --print-config.

#include "horopter/slam/head_model.hpp"
#include "horopter/stereo/zncc.hpp"

#include <filesystem>
#include <limits>
#include <string>
#include <type_traits>

namespace horopter::slam {

/// The variant of that name ("error_state", "quaternion", "motor").
/// @throws horopter::InvalidArgument another name.
Variant variant_from_string(const std::string& name);

struct FilterOptions {
  Variant variant = Variant::ErrorState;
  double sigma_accel = 2.0;   ///< linear acceleration noise (m/s^2)
  double sigma_alpha = 2.0;   ///< angular acceleration noise (rad/s^2)
  double sigma_pixel = 1.0;   ///< measurement noise (pixels, each coordinate)
  double gate_probability = 0.999;  ///< chi^2 gate per feature measurement
  int max_features = 400;     ///< bounded map: add_feature refuses beyond this
  /// Deletion policy (the only one): a feature predicted in view but not
  /// matched (or gated out) in `max_failures` consecutive frames is deleted,
  /// unless it was matched `keep_if_matched` times or more before: such
  /// well-established features stay in the map, out of view or not, so that
  /// they can be re-observed when the head returns (the loop, Sec. 4.4).
  /// keep_if_matched = 0 keeps none for its history.
  int max_failures = 6;
  int keep_if_matched = 15;
  int min_matched = 4;        ///< fewer accepted features -> "too few features"
  /// Features whose triangulated depth exceeds this are initialised in
  /// inverse depth (FeatureType::InverseDepth); +inf = always Xyz.
  double inverse_depth_beyond = std::numeric_limits<double>::infinity();
  double image_border = 6.0;  ///< pixels; the predicted-in-view test's margin
  /// Landmark association (StereoEkf::update_landmarks): an observation
  /// whose Mahalanobis distance (5 dof) to every landmark of its label
  /// exceeds the chi^2 quantile of this probability is a new landmark; one
  /// between the gate (gate_probability) and it is ambiguous and dropped.
  double landmark_new_probability = 0.999999;
  int max_landmarks = 64;     ///< bounded landmark map: new landmarks are refused beyond this
};

/// The epipolar matcher of the front end's new features: ZnccParams::epipolar()
/// (11x11, parabola sub-pixel) over d in [-110, 150] px (verging eyes: the
/// disparity changes sign), ZNCC >= 0.9, uniqueness 0.2, left-right check.
inline stereo::ZnccParams front_end_matcher() {
  stereo::ZnccParams p = stereo::ZnccParams::epipolar();
  p.half_window = 5;
  p.d_min = -110;
  p.d_max = 150;
  p.min_score = 0.9;
  p.uniqueness = 0.2;
  return p;
}

/// The front end's optional landmark stage (paper Secs. 4.2-4.5): a
/// Viola-Jones cascade run on the stereo pair (left image, then the right
/// image's epipolar band), each pair turned into a 3D landmark (Canny points,
/// ZNCC, triangulation: plane centroid and normal with covariance) and given
/// to StereoEkf::update_landmarks; a lost head is relocalised from them
/// (relocalise, StereoEkf::reset_head). Off while `cascade` is empty. The
/// slam module has no detector of its own: the stage is a LandmarkSensor
/// (landmark_sensor.hpp) that recognition::make_stereo_slam builds from these
/// options (recognition/landmark_sensor.hpp); the detection and geometry
/// fields below are handed to recognition::DetectorOptions / LandmarkOptions.
/// The defaults are the settings the long tour was measured with
/// (docs/results.md).
struct LandmarkStageOptions {
  /// Cascade file, or a name recognition::resolve_cascade finds
  /// (e.g. "poster_long_tour"); empty = no landmark stage.
  std::string cascade;
  /// Label of the landmarks it finds; empty = the cascade file's stem.
  std::string label;
  int every = 1;                  ///< full pass (discovery) on every k-th frame (1 = every frame)
  /// Predicted regions (for real-time use): on the frames between the full
  /// passes, the sensor searches the left image only where a landmark of the
  /// map, or a first sighting waiting for confirmation, is predicted (the
  /// head predicted by the motion model to this frame, the frame's rig; box
  /// height s = f region_object_size / z at the centre's depth z), box sizes
  /// [s / t, s t] (t = region_size_tolerance) inside the square of side
  /// s t + 2 region_margin_px around the predicted centre; the right image in
  /// the epipolar band of each box found. false: nothing between full passes.
  bool predicted = false;
  double region_object_size = 1.2;    ///< m, the poster boxes' physical height (0.8 m posters, boxes 1.25-1.7x)
  double region_size_tolerance = 2.0; ///< > 1
  int region_margin_px = 24;          ///< >= 0
  /// Run the sensor on a second thread while the point front end (predict,
  /// search, update) of the same frame runs; joined before the landmark
  /// update. The sensor sees only the images, the rig and the regions
  /// predicted before the frame: the results are those of the serial order.
  bool concurrent = false;
  // --- detection (recognition::DetectorOptions) ---
  double scale_factor = 1.1;      ///< pyramid step, > 1
  int min_neighbors = 3;          ///< grouping threshold, >= 0
  int min_size_px = 32;           ///< smallest box searched (px, square), >= 0
  double min_depth = 0.3;         ///< the right image's band: depth range along the left box's ray (m)
  double max_depth = 20.0;
  /// A pair is kept when the box height at its triangulated depth is within
  /// these (m): the posters are 0.8-1 m high, their boxes 1.25-1.7x that.
  double min_object_size = 0.4;
  double max_object_size = 2.0;
  // --- 3D landmark (recognition::LandmarkOptions) ---
  double box_inset = 0.1;         ///< share of the box trimmed from each side before Canny, [0, 0.5)
  double sigma_px = 0.5;          ///< pixel noise of the triangulation covariance (px)
  double plane_threshold = 0.05;  ///< RANSAC inlier distance (m)
  int min_points = 20;            ///< fewer triangulated points or plane inliers: no landmark
  double min_planarity = 4.0;     ///< smallest lambda1/lambda0 of the inliers' scatter
  /// At most this many Canny points of a box are matched (evenly thinned;
  /// the ZNCC matching is most of the 3D step's time). 0 = all.
  int max_canny_points = 0;
  /// The plane centroid of the points inside a detection box moves with the
  /// box (the cascade places it to a few per cent of its size), which the
  /// triangulation covariance does not hold: the sensor adds an in-plane
  /// variance (centre_sigma_fraction x the box's physical height)^2 (I - n n^T)
  /// to the centre's covariance. 0 = off.
  double centre_sigma_fraction = 0.05;
  // --- first sightings ---
  /// An observation that no landmark of its label explains (beyond
  /// FilterOptions::landmark_new_probability) becomes a landmark only once it
  /// was seen confirm_sightings times, each within confirm_within frames of
  /// the previous, at world centres within confirm_distance and normals within
  /// confirm_angle_deg of the first sighting's (a cascade's false positives
  /// rarely repeat in place; those on a corner repeat with a wandering normal).
  /// 1 = every first sighting is added at once.
  int confirm_sightings = 3;
  int confirm_within = 10;          ///< frames
  double confirm_distance = 0.2;    ///< m
  double confirm_angle_deg = 15.0;  ///< deg
  /// A confirmed first sighting whose world centre lies within this of a map
  /// landmark of its label whose normal is within confirm_angle_deg of its own
  /// is not added: it is that landmark seen with a shifted detection box (a
  /// poster seen obliquely is boxed on part of it, which moves the centre by
  /// a quarter of its height, far beyond the observation's covariance). Two
  /// posters of one plane cannot be closer than their size. 0 = off.
  double min_landmark_separation = 0.5;  ///< m
  // --- tracking lost, relocalisation (relocalisation.hpp) ---
  /// The head counts as lost after this many consecutive frames in which at
  /// least FilterOptions::min_matched features were predicted in view but
  /// fewer were accepted (black frames, a kidnap). While lost, landmark
  /// observations are not used for updates (their association rests on the
  /// pose) but for relocalise(); features initialised while lost are
  /// removed when the fix comes (they were placed from an unknown pose).
  int lost_after = 3;
  int relocalise_min_landmarks = 2;     ///< RelocalisationOptions::min_landmarks
  double relocalise_max_centre_residual = 0.15;  ///< m
  double relocalise_max_normal_residual = 0.1;   ///< rad
  /// Upright prior of the fix (RelocalisationOptions::world_up, max_tilt):
  /// the head frame's up (-y) at the filter's start is taken as the world's
  /// up, and fits that tilt the head more than this from it are refused. Two
  /// same-label landmarks that share a normal (posters on one wall) fit both
  /// assignments exactly, the second upside down: without the prior such a
  /// fix is ambiguous and refused. 0 = no prior (the default: on the long
  /// tour, whose map drifted while the head was lost, the prior let a wrong
  /// fix through, 24 m / 55 deg off, where without it the ambiguity refused
  /// every fix; the demo, whose map is good, sets 30).
  double relocalise_max_tilt_deg = 0.0;  ///< deg
  /// Standard deviations of the head restarted at a fix (reset_head's
  /// covariance: rotation, position; velocities zero with sigma_velocity /
  /// sigma_angular_velocity).
  double fix_sigma_rotation = 0.05;          ///< rad
  double fix_sigma_position = 0.1;           ///< m
  double fix_sigma_velocity = 0.5;           ///< m/s
  double fix_sigma_angular_velocity = 0.5;   ///< rad/s
};

struct FrontEndOptions {
  int patch_half = 5;            ///< searched template is (2h+1)^2
  /// The patch stored at initialisation is (2s+1)^2 (s >= patch_half) and
  /// is warped into the predicted view before each search
  /// (patch_warp_jacobian); s = patch_half stores the template unwarped.
  int patch_source_half = 15;
  /// Features whose predicted appearance changed too much since their patch
  /// was cut are not searched (and not counted as failures): scale change
  /// beyond this factor either way, or a viewing direction more than
  /// max_view_angle_deg away (MonoSLAM's limits for a planar patch).
  double max_scale_change = 2.0;
  double max_view_angle_deg = 45.0;
  double search_sigma = 3.0;     ///< active search inside the n-sigma ellipse
  double min_score = 0.8;        ///< ZNCC acceptance of the active search
  /// Uniqueness test of the active search (active_search's
  /// uniqueness_margin): a second ZNCC peak within this margin of the best
  /// rejects the match (repeated textures; matters most when the search
  /// regions are large, e.g. at a loop closure). 0 = off. A margin on the
  /// score, not stereo's ratio on the cost (ZnccParams::uniqueness); the
  /// option keeps its name "search_margin" so that the option files written
  /// before still load.
  double search_margin = 0.05;
  /// Association of uncertain predictions (e.g. the start's features when the
  /// head comes back at the end of a loop): matches whose search region has a
  /// standard deviation above `uncertain_sigma_px` (larger axis) are used only
  /// when at least `min_consensus` of them support one another in the
  /// one-observation consensus of StereoEkf::consensus (1-point RANSAC's
  /// hypothesis step, threshold `consensus_px`); otherwise they wait for a
  /// later frame (not counted as failures). 0 = off.
  double uncertain_sigma_px = 6.0;
  int min_consensus = 3;
  double consensus_px = 3.0;
  int max_search_radius = 60;    ///< px cap of the search region
  int target_in_view = 24;       ///< initialise new features when fewer are matched
  int max_new_per_frame = 12;    ///< features added per initialisation
  /// The bounded map's eviction order (StereoSlam, when FilterOptions::max_features
  /// leaves no room for new features): features out of view go, the least
  /// established first (fewest accepted measurements, then the longest unseen),
  /// so that the ones a loop closure needs stay. With `evict_unseen_after` = N > 0,
  /// features unmatched for more than N frames go before all others (the longest
  /// unseen first): a map bounded in time as well as in size, for long tours
  /// whose first pass should be forgotten before the return. 0 = off.
  int evict_unseen_after = 0;
  int corner_candidates = 200;   ///< Shi-Tomasi corners detected per initialisation
  double corner_min_distance = 20;  ///< px between new corners and tracked features
  int border = 12;               ///< px kept free at the image border for new corners
  double sigma_triangulation_px = 0.5;  ///< pixel noise used for the triangulation covariance
  double min_depth = 0.3, max_depth = 12.0;  ///< accepted depth of new features (m, left camera z)
  /// ZNCC matching of new corners along the epipolar line of the current rig
  /// (stereo::ZnccMatcher::match_epipolar: the rectified-only fields must stay off).
  stereo::ZnccParams matcher = front_end_matcher();
  /// The landmark stage (off by default: no cascade).
  LandmarkStageOptions landmarks;
};

/// Standard deviations of the initial head state (the filter's 12x12 initial
/// covariance is their squares on the diagonal, in the order rotation,
/// position, velocity, angular velocity). The defaults start the filter at a
/// known pose (e.g. the first ground-truth pose) with an unknown motion.
struct InitialUncertainty {
  double sigma_rotation = 1e-4;          ///< rad, each axis (head frame)
  double sigma_position = 1e-4;          ///< m, each axis (world)
  double sigma_velocity = 0.05;          ///< m/s, each axis (world)
  double sigma_angular_velocity = 0.05;  ///< rad/s, each axis (head frame)

  /// diag(sigma_rotation^2 I3, sigma_position^2 I3, sigma_velocity^2 I3, sigma_angular_velocity^2 I3).
  [[nodiscard]] Eigen::Matrix<double, 12, 12> covariance() const;
};

/// Everything the slam module can be told, in one struct (one JSON file).
struct SlamOptions {
  FilterOptions filter;
  FrontEndOptions front_end;
  InitialUncertainty initial;
};

// ---- the one list of the fields of each struct (option files) ----

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, FilterOptions>
void visit_fields(P& p, V&& v) {
  v("variant", p.variant);
  v("sigma_accel", p.sigma_accel);
  v("sigma_alpha", p.sigma_alpha);
  v("sigma_pixel", p.sigma_pixel);
  v("gate_probability", p.gate_probability);
  v("max_features", p.max_features);
  v("max_failures", p.max_failures);
  v("keep_if_matched", p.keep_if_matched);
  v("min_matched", p.min_matched);
  v("inverse_depth_beyond", p.inverse_depth_beyond);
  v("image_border", p.image_border);
  v("landmark_new_probability", p.landmark_new_probability);
  v("max_landmarks", p.max_landmarks);
}

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, LandmarkStageOptions>
void visit_fields(P& p, V&& v) {
  v("cascade", p.cascade);
  v("label", p.label);
  v("every", p.every);
  v("predicted", p.predicted);
  v("region_object_size", p.region_object_size);
  v("region_size_tolerance", p.region_size_tolerance);
  v("region_margin_px", p.region_margin_px);
  v("concurrent", p.concurrent);
  v("scale_factor", p.scale_factor);
  v("min_neighbors", p.min_neighbors);
  v("min_size_px", p.min_size_px);
  v("min_depth", p.min_depth);
  v("max_depth", p.max_depth);
  v("min_object_size", p.min_object_size);
  v("max_object_size", p.max_object_size);
  v("box_inset", p.box_inset);
  v("sigma_px", p.sigma_px);
  v("plane_threshold", p.plane_threshold);
  v("min_points", p.min_points);
  v("min_planarity", p.min_planarity);
  v("max_canny_points", p.max_canny_points);
  v("centre_sigma_fraction", p.centre_sigma_fraction);
  v("confirm_sightings", p.confirm_sightings);
  v("confirm_within", p.confirm_within);
  v("confirm_distance", p.confirm_distance);
  v("confirm_angle_deg", p.confirm_angle_deg);
  v("min_landmark_separation", p.min_landmark_separation);
  v("lost_after", p.lost_after);
  v("relocalise_min_landmarks", p.relocalise_min_landmarks);
  v("relocalise_max_centre_residual", p.relocalise_max_centre_residual);
  v("relocalise_max_normal_residual", p.relocalise_max_normal_residual);
  v("relocalise_max_tilt_deg", p.relocalise_max_tilt_deg);
  v("fix_sigma_rotation", p.fix_sigma_rotation);
  v("fix_sigma_position", p.fix_sigma_position);
  v("fix_sigma_velocity", p.fix_sigma_velocity);
  v("fix_sigma_angular_velocity", p.fix_sigma_angular_velocity);
}

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, FrontEndOptions>
void visit_fields(P& p, V&& v) {
  v("patch_half", p.patch_half);
  v("patch_source_half", p.patch_source_half);
  v("max_scale_change", p.max_scale_change);
  v("max_view_angle_deg", p.max_view_angle_deg);
  v("search_sigma", p.search_sigma);
  v("min_score", p.min_score);
  v("search_margin", p.search_margin);
  v("uncertain_sigma_px", p.uncertain_sigma_px);
  v("min_consensus", p.min_consensus);
  v("consensus_px", p.consensus_px);
  v("max_search_radius", p.max_search_radius);
  v("target_in_view", p.target_in_view);
  v("max_new_per_frame", p.max_new_per_frame);
  v("evict_unseen_after", p.evict_unseen_after);
  v("corner_candidates", p.corner_candidates);
  v("corner_min_distance", p.corner_min_distance);
  v("border", p.border);
  v("sigma_triangulation_px", p.sigma_triangulation_px);
  v("min_depth", p.min_depth);
  v("max_depth", p.max_depth);
  v("matcher", p.matcher);
  v("landmarks", p.landmarks);
}

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, InitialUncertainty>
void visit_fields(P& p, V&& v) {
  v("sigma_rotation", p.sigma_rotation);
  v("sigma_position", p.sigma_position);
  v("sigma_velocity", p.sigma_velocity);
  v("sigma_angular_velocity", p.sigma_angular_velocity);
}

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, SlamOptions>
void visit_fields(P& p, V&& v) {
  v("filter", p.filter);
  v("front_end", p.front_end);
  v("initial", p.initial);
}

// ---- checks and the option file ----

/// @throws horopter::InvalidArgument a field out of range, named
///         ("FilterOptions: max_failures must be >= 1 (0)").
void validate(const FilterOptions& options);
/// The same for the front end, its matcher (as match_epipolar takes it:
/// stereo::ZnccParams' ranges and its rectified-only fields off) included.
void validate(const FrontEndOptions& options);
/// The landmark stage's numbers (the cascade file is checked where it is
/// loaded: recognition::make_stereo_slam, IoError).
void validate(const LandmarkStageOptions& options);
void validate(const InitialUncertainty& options);
void validate(const SlamOptions& options);

/// The options as JSON text (every field, 2-space indented).
[[nodiscard]] std::string to_json(const SlamOptions& options);
/// Options from JSON text: the fields present replace the defaults; then validate().
/// @throws horopter::IoError a syntax error (line and column); horopter::InvalidArgument
///         an unknown key, a value of the wrong type or out of range (the key named).
[[nodiscard]] SlamOptions slam_options_from_json(const std::string& text, const std::string& file = {});
/// slam_options_from_json() of a file (IoError if it cannot be read).
[[nodiscard]] SlamOptions read_slam_options(const std::filesystem::path& file);
/// Writes to_json(options) through a temporary file and a rename.
void write_slam_options(const std::filesystem::path& file, const SlamOptions& options);

}  // namespace horopter::slam
