#pragma once
/// @file
/// Image front end of the stereo EKF (MonoSLAM's loop, Sec. 4.1 and 4.4 of the
/// paper): for each stereo frame
///  1. predict (Eq. 13);
///  2. active search: every feature predicted in view is searched, in each
///     image where it is predicted, inside the 3-sigma ellipse of its
///     innovation covariance by ZNCC against the patch stored at
///     initialisation (active_search.hpp);
///  3. defer: matches inside wide search regions wait unless a consensus of
///     them supports one another (StereoEkf::consensus);
///  4. EKF update with the matches (chi^2 gating and the deletion policy
///     inside StereoEkf);
///  5. manage the map: when fewer than `target_in_view` features were
///     accepted and the bounded map has no room, evict the least established
///     features out of view;
///  6. initialise new features from stereo: Shi-Tomasi corners of the
///     (undistorted) left image away from the tracked ones, ZNCC matched
///     along the epipolar line of the current rig
///     (stereo::ZnccMatcher::match_epipolar through F, FrontEndOptions::matcher),
///     DLT triangulation with its first-order covariance (stereo module),
///     added with their cross-covariances (StereoEkf::add_feature).
///  7. optional landmark stage (LandmarkStageOptions, landmark_sensor.hpp):
///     on every k-th frame a LandmarkSensor (recognition::CascadeLandmarkSensor:
///     Viola-Jones on the left image, then the right image's epipolar band of
///     the current rig, 3D landmark with covariance) gives head-frame landmark
///     observations; they update the filter after the points
///     (StereoEkf::update_landmarks: association by label and Mahalanobis
///     distance, first sightings added to the state). When tracking is lost
///     (LandmarkStageOptions::lost_after starved frames: black frames, a
///     kidnap) the observations go to relocalise() instead; an unambiguous
///     fix from at least relocalise_min_landmarks restarts the head there
///     (StereoEkf::reset_head), removes the features initialised while lost
///     and updates with the observations.
/// Per-frame wall-clock timings of the stages are reported.
/// Bad input (image of the wrong size or type, a calibration whose size does
/// not match the images, a non-rigid head_T_left/right) throws
/// horopter::InvalidArgument before the filter is touched.

#include "horopter/slam/active_search.hpp"
#include "horopter/slam/landmark_sensor.hpp"
#include "horopter/slam/options.hpp"
#include "horopter/slam/relocalisation.hpp"
#include "horopter/slam/stereo_ekf.hpp"
#include "horopter/stereo/calibration.hpp"

#include <opencv2/core.hpp>

#include <memory>
#include <optional>

namespace horopter::slam {

/// What the landmark stage did on one frame.
struct LandmarkStageReport {
  bool ran = false;      ///< the sensor was run on this frame
  int detections = 0;    ///< the sensor's left boxes, pairs and failed 3D landmarks (LandmarkSensing)
  int pairs = 0;
  int failed = 0;
  /// The sensor's observations that passed validate_landmark_observation
  /// (head frame), given to the update or to relocalise().
  std::vector<LandmarkObservation> observations;
  int invalid = 0;       ///< observations refused by that check (e.g. behind the head): not used
  bool updated = false;  ///< update_landmarks was called (its report below)
  LandmarkUpdateReport update;
  bool lost = false;         ///< the head counted as lost on this frame (before any fix)
  int tentative = 0;         ///< first sightings waiting for confirmation after this frame
  bool relocalised = false;  ///< a fix restarted the head on this frame
  /// Lost, and on this frame at least FilterOptions::min_matched features of
  /// the map from before were accepted again: no longer lost, no fix.
  bool regained = false;
  std::optional<Relocalisation> fix;  ///< the relocalise() result tried while lost (used when relocalised)
  int removed_features = 0;  ///< features initialised while lost, removed at the fix
  double us = 0;             ///< sensor + update/relocalisation (wall clock)
  bool full = false;         ///< the sensor ran its full pass (a discovery frame, or lost)
  int regions = 0;           ///< predicted regions searched (a predicted-region frame)
  double sense_us = 0;       ///< the sensor alone (wall clock; on the second thread when concurrent)
  double detect_us = 0, landmark_us = 0;  ///< its detection and 3D landmark parts (LandmarkSensing)
  double wait_us = 0;        ///< concurrent: waiting for the sensor after the point update
};

/// What the front end did on one frame (besides the filter's UpdateReport).
struct FrontEndReport {
  UpdateReport update;
  int searched = 0;     ///< features predicted in view and searched
  int not_searched = 0; ///< predicted in view but outside the appearance limits
  int deferred = 0;     ///< uncertain matches held back for lack of consensus
  int found = 0;        ///< with a ZNCC match in at least one image
  int initialised = 0;  ///< new features added this frame
  int evicted = 0;      ///< features out of view evicted to make room in a full map
  // (features deleted by the deletion policy: update.deleted)
  /// The matches given to the update (raw pixels), e.g. for drawing; the
  /// update's rejected_ids say which of them the chi^2 gate refused.
  std::vector<StereoObservation> observations;
  LandmarkStageReport landmarks;  ///< the landmark stage (ran = false when off or not this frame)
  double predict_us = 0, search_us = 0, update_us = 0, init_us = 0, total_us = 0;
};

/// The head at rest at a pose (e.g. the first ground-truth pose): world_T_head
/// (orthogonalised, cga::orthogonalize), zero velocities.
[[nodiscard]] HeadState head_state_at(const cga::Motord& world_T_head);

/// The filter's rig from a stereo calibration (X_r = R X_l + T) whose image
/// size is known (stereo::resolve_image_size): camera::rig_from_calibration
/// (the one head-frame construction) plus slam's rules: no skew (the image
/// undistortion is OpenCV's, whose K has none) and the principal points
/// inside the image (the calibration fits the images).
/// @throws horopter::InvalidArgument invalid calibration or unknown image size.
camera::Rigd filter_rig(const stereo::StereoCalibration& calibration);

class StereoSlam {
 public:
  /// Starts at `initial` with the covariance options.initial.covariance().
  /// @throws horopter::InvalidArgument invalid calibration, unknown image
  ///         size, options out of range (validate(SlamOptions)).
  explicit StereoSlam(const stereo::StereoCalibration& calibration, const SlamOptions& options = {},
                      const HeadState& initial = {});
  /// The same with an explicit 12x12 initial covariance (rotation, position,
  /// velocity, angular velocity) instead of options.initial.
  StereoSlam(const stereo::StereoCalibration& calibration, const SlamOptions& options, const HeadState& initial,
             const Eigen::Matrix<double, 12, 12>& initial_covariance);
  /// With a landmark stage: `sensor` gives the landmark observations
  /// (recognition::make_stereo_slam builds a Viola-Jones one from
  /// options.front_end.landmarks.cascade). The constructors without a
  /// sensor refuse options whose landmarks.cascade is set
  /// (InvalidArgument: the slam module loads no cascade).
  /// @throws horopter::InvalidArgument as above, a null sensor.
  StereoSlam(const stereo::StereoCalibration& calibration, const SlamOptions& options, const HeadState& initial,
             const Eigen::Matrix<double, 12, 12>& initial_covariance, std::shared_ptr<LandmarkSensor> sensor);

  /// One frame dt seconds after the previous one (dt ignored on the first).
  /// left/right: 8-bit grey or BGR, of the calibration's size. head_T_left /
  /// head_T_right: the per-frame rig (verging eyes); both or neither.
  /// @throws horopter::InvalidArgument bad input, filter state unchanged.
  FrontEndReport process(const cv::Mat& left, const cv::Mat& right, double dt,
                         const std::optional<cga::Motord>& head_T_left = std::nullopt,
                         const std::optional<cga::Motord>& head_T_right = std::nullopt);

  [[nodiscard]] const StereoEkf& filter() const { return ekf_; }
  [[nodiscard]] StereoEkf& filter() { return ekf_; }
  [[nodiscard]] const FrontEndOptions& options() const { return opt_; }
  [[nodiscard]] long frames_processed() const { return frames_; }
  /// Whether the front end has a landmark stage.
  [[nodiscard]] bool has_landmark_stage() const { return sensor_ != nullptr; }
  /// Whether the head counts as lost (waiting for a landmark fix).
  [[nodiscard]] bool lost() const { return lost_; }
  /// Where the landmarks of the map and the first sightings waiting for
  /// confirmation are predicted in the left image of a frame dt seconds
  /// after the last one with rig `rig` (LandmarkStageOptions::predicted):
  /// the head predicted by the motion model (Eq. 13, zero impulses), the
  /// landmarks in front of the left camera (depth >= min_depth) and facing
  /// it, regions clipped to the image. Does not change the filter.
  [[nodiscard]] std::vector<LandmarkRegion> predicted_regions(const camera::Rigd& rig, double dt) const;

 private:
  /// The matches of one frame's active search, before the update.
  struct Search {
    std::vector<StereoObservation> observations;
    std::vector<double> sigma;      ///< per observation: largest search-region sigma (px)
    std::vector<int> not_searched;  ///< predicted in view, not searched or held back: not failures
    std::vector<Vec2> tracked;      ///< left positions of the features found (new corners keep away)
  };
  // The steps of process(), in order.
  /// Grey images of the calibration's size and the frame's rig, checked;
  /// the filter's rig set (throws before anything changes).
  camera::Rigd begin_frame(const cv::Mat& left_in, const cv::Mat& right_in, double dt, cv::Mat& left, cv::Mat& right,
                           const std::optional<cga::Motord>& head_T_left,
                           const std::optional<cga::Motord>& head_T_right);
  /// The template of feature f for camera c: its stored patch warped into
  /// the predicted view; nullopt outside the appearance limits.
  std::optional<Patch> predicted_template(const Feature& f, const Vec3& X, const camera::Rigd& rig, int c,
                                          const cga::Motord& world_T_cam) const;
  Search search(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig, FrontEndReport& rep) const;
  void defer_uncertain(Search& s, FrontEndReport& rep) const;
  void manage_map(FrontEndReport& rep);
  int initialise_features(const cv::Mat& left, const cv::Mat& right, const std::vector<Vec2>& tracked);
  /// The sensor's valid observations of this frame (before the filter
  /// changes): the full pass, or only in `regions` when given.
  void sense_landmarks(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig, LandmarkStageReport& rep,
                       const std::vector<LandmarkRegion>* regions = nullptr);
  /// After the point update: lost or not, then update or relocalise.
  void use_landmarks(FrontEndReport& rep);
  /// First sightings through confirmation (LandmarkStageOptions::confirm_sightings).
  void confirm_new_landmarks(LandmarkStageReport& lr);
  /// A first sighting waiting for confirmation.
  struct Tentative {
    LandmarkObservation last;
    /// World centre and normal of the FIRST sighting: every later one must lie within
    /// confirm_distance / confirm_angle_deg of it (not only of the one before, which
    /// let a wandering false detection creep into a landmark).
    Vec3 centre = Vec3::Zero(), normal = Vec3::UnitZ();
    int seen = 0;
    long last_frame = 0;
  };

  stereo::StereoCalibration cal_;
  camera::Rigd fixed_rig_;
  FrontEndOptions opt_;
  StereoEkf ekf_;
  cv::Mat D1_, D2_;
  /// The undistortion maps of the two cameras (cv::initUndistortRectifyMap
  /// once; cv::remap per frame is what cv::undistort does with a new map).
  cv::Mat undistort_map_[2][2];
  void make_undistort_maps();
  long frames_ = 0;
  std::shared_ptr<LandmarkSensor> sensor_;
  LandmarkStageOptions lmk_;
  bool lost_ = false;
  int starved_frames_ = 0;
  int id_watermark_ = 0;
  Vec3 world_up_ = Vec3::Zero();  ///< the head's up (-y) at the start, world frame: the fix's upright prior
  std::vector<Tentative> tentative_;  ///< features with ids from here on were initialised since the last good frame
};

}  // namespace horopter::slam
