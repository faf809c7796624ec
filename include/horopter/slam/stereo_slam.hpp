#pragma once
/// @file
/// Image front end of the stereo EKF (MonoSLAM's loop, Sec. 4.1 and 4.4 of the
/// paper): for each stereo frame
///  1. predict (Eq. 13);
///  2. active search: every feature predicted in view is searched, in each
///     image where it is predicted, inside the 3-sigma ellipse of its
///     innovation covariance by ZNCC against the patch stored at
///     initialisation (active_search.hpp);
///  3. EKF update with the matches (chi^2 gating inside StereoEkf);
///  4. when fewer than `target_in_view` features are tracked, new features
///     from stereo: Shi-Tomasi corners of the (undistorted) left image away
///     from the tracked ones, ZNCC matched along the epipolar line of the
///     current rig (stereo::ZnccMatcher::match_epipolar through F), DLT
///     triangulation with its first-order covariance (stereo module), added
///     with their cross-covariances (StereoEkf::add_feature).
/// Per-frame wall-clock timings of the stages are reported.
/// Bad input (image of the wrong size or type, a calibration whose size does
/// not match the images, a non-rigid head_T_left/right) throws
/// horopter::InvalidArgument before the filter is touched.

#include <horopter/slam/active_search.hpp>
#include <horopter/slam/stereo_ekf.hpp>
#include <horopter/stereo/calibration.hpp>

#include <opencv2/core.hpp>

#include <optional>

namespace horopter::slam {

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
  /// Ambiguity test of the active search: a second ZNCC peak within this
  /// margin of the best rejects the match (repeated textures; matters most
  /// when the search regions are large, e.g. at a loop closure). 0 = off.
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
  int corner_candidates = 200;   ///< Shi-Tomasi corners detected per initialisation
  double corner_min_distance = 20;  ///< px between new corners and tracked features
  int border = 12;               ///< px kept free at the image border for new corners
  double sigma_triangulation_px = 0.5;  ///< pixel noise used for the triangulation covariance
  double min_depth = 0.3, max_depth = 12.0;  ///< accepted depth of new features (m, left camera z)
  int d_min = -110, d_max = 150;  ///< disparity interval of the epipolar ZNCC search (px)
  /// Front-end deletion policy (on top of the filter's max_failures): a
  /// feature with at least `delete_after_failures` consecutive failures is
  /// removed unless it was matched `keep_if_matched` times or more; such
  /// well-established features stay in the map (Sec. 4.4) so that they can be
  /// re-observed when the head returns (the loop). Set the filter's
  /// max_failures high to let this policy decide.
  int delete_after_failures = 6;
  int keep_if_matched = 15;
};

/// What the front end did on one frame (besides the filter's UpdateReport).
struct FrontEndReport {
  UpdateReport update;
  int searched = 0;     ///< features predicted in view and searched
  int not_searched = 0; ///< predicted in view but outside the appearance limits
  int deferred = 0;     ///< uncertain matches held back for lack of consensus
  int found = 0;        ///< with a ZNCC match in at least one image
  int initialised = 0;  ///< new features added this frame
  int removed = 0;      ///< features removed by the front-end policy
  /// The matches given to the update (raw pixels), e.g. for drawing; the
  /// update's rejected_ids say which of them the chi^2 gate refused.
  std::vector<StereoObservation> observations;
  double predict_us = 0, search_us = 0, update_us = 0, init_us = 0, total_us = 0;
};

/// The filter's rig from a stereo calibration (X_r = R X_l + T) whose image
/// size is known (stereo::resolve_image_size).
/// @throws horopter::InvalidArgument invalid calibration or unknown image size.
StereoRig rig_from_calibration(const stereo::StereoCalibration& calibration);

class StereoSlam {
 public:
  /// @throws horopter::InvalidArgument invalid calibration, unknown image size.
  StereoSlam(const stereo::StereoCalibration& calibration, const FilterOptions& filter_options,
             const FrontEndOptions& options, const HeadState& initial,
             const Eigen::Matrix<double, 12, 12>& initial_covariance);

  /// One frame dt seconds after the previous one (dt ignored on the first).
  /// left/right: 8-bit grey or BGR, of the calibration's size. head_T_left /
  /// head_T_right: the per-frame rig (verging eyes); both or neither.
  /// @throws horopter::InvalidArgument bad input, filter state unchanged.
  FrontEndReport process(const cv::Mat& left, const cv::Mat& right, double dt,
                         const std::optional<Pose>& head_T_left = std::nullopt,
                         const std::optional<Pose>& head_T_right = std::nullopt);

  [[nodiscard]] const StereoEkf& filter() const { return ekf_; }
  [[nodiscard]] StereoEkf& filter() { return ekf_; }
  [[nodiscard]] const FrontEndOptions& options() const { return opt_; }
  [[nodiscard]] long frames_processed() const { return frames_; }

 private:
  int initialise_features(const cv::Mat& left, const cv::Mat& right, const std::vector<Vec2>& tracked);

  stereo::StereoCalibration cal_;
  StereoRig fixed_rig_;
  FrontEndOptions opt_;
  StereoEkf ekf_;
  cv::Mat D1_, D2_;
  long frames_ = 0;
};

}  // namespace horopter::slam
