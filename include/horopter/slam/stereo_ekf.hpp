#pragma once
/// @file
/// MonoSLAM-style EKF (Davison et al. 2007) for the stereo head, Sec. 4.1/4.4:
/// state x = (head, y_1, y_2, ...) with full covariance P (Eq. 8), constant
/// velocity prediction (Eq. 13), stereo point measurements with chi^2 gating,
/// features initialised from a triangulated point with correct
/// cross-covariances, features out of view kept (Sec. 4.4), features that fail
/// repeatedly deleted, bounded map, and the motor orthogonalisation after each
/// update for Variant::Motor (Eqs. 9-12).
///
/// Cost (n = state dimension, m = measurement rows, k = observed features):
/// the covariance is stored as its lower triangle only;
///  - predict: head block and head-feature cross blocks, O(n);
///  - update: P H^T from the head block and the observed features' block
///    columns, O(n m (head_dim + 3)); S (m x m) and its Cholesky factor are the
///    only inverses; P <- P - (P H^T L^-T)(P H^T L^-T)^T is one symmetric
///    rank-m update of the lower triangle, the only O(n^2) step.

#include "horopter/error.hpp"
#include "horopter/slam/feature_model.hpp"
#include "horopter/slam/landmark_model.hpp"
#include "horopter/slam/options.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace horopter::slam {

/// Grey-level patch stored with a feature at initialisation (row-major).
struct Patch {
  int size = 0;  ///< side length in pixels (0 = none)
  std::vector<std::uint8_t> pixels;
  /// Pose of the camera the patch was cut from (world_T_camera, as estimated
  /// then). The front end compares it with the predicted camera to warp the
  /// patch and to skip features seen from too different a viewpoint
  /// (MonoSLAM, Davison et al. 2007, Sec. 3.5). Absent: no such checks.
  std::optional<cga::Motord> world_T_camera;
  /// Where the feature's point lies in the patch (pixel coordinates, column x
  /// row y); extract_patch() sets it to the sub-pixel position it was cut at.
  Vec2 centre = Vec2::Zero();
};

/// One map feature. y holds feature_dim(type) parameters.
struct Feature {
  int id = -1;
  FeatureType type = FeatureType::Xyz;
  int offset = 0;  ///< first row of the feature in the covariance
  Vec6 y = Vec6::Zero();
  int failures = 0;       ///< consecutive frames predicted in view but not matched/accepted
  int times_matched = 0;  ///< accepted measurements so far
  long last_matched = -1;  ///< frame index of the last accepted measurement
  Patch patch;
};

/// A matched measurement of feature `id` in the left and/or right image (pixels).
struct StereoObservation {
  int id = -1;
  bool has_left = false, has_right = false;
  Vec2 left = Vec2::Zero(), right = Vec2::Zero();
};

/// What one update did.
struct UpdateReport {
  int predicted_in_view = 0;  ///< features predicted inside at least one image
  int observed = 0;           ///< observations given
  int accepted = 0;           ///< passed the gate and used
  int rejected = 0;           ///< failed the gate
  int deleted = 0;            ///< features deleted by the deletion policy (FilterOptions::max_failures)
  int rows = 0;               ///< measurement rows used
  double nis = 0.0;           ///< nu^T S^-1 nu of the joint update
  bool too_few_features = false;  ///< accepted < min_matched: caller should add features
  std::vector<int> rejected_ids;
};

/// Wall-clock time of the stages of the last predict/update (microseconds).
struct StageTimings {
  double predict_us = 0, linearise_us = 0, gate_us = 0, update_us = 0, correct_us = 0, manage_us = 0;
  double landmark_us = 0;  ///< the whole of update_landmarks (its other stages are not counted above)
};

/// What one landmark update did (StereoEkf::update_landmarks).
struct LandmarkUpdateReport {
  int observed = 0;  ///< observations given
  int accepted = 0;  ///< associated with a map landmark, passed the gate and used
  int added = 0;     ///< first sightings added to the state
  int rejected = 0;  ///< gated out, ambiguous, claimed twice, or refused by a full map
  int rows = 0;      ///< measurement rows used (5 per accepted observation)
  double nis = 0.0;  ///< nu^T S^-1 nu of the joint update
  /// Per observation: the id of the landmark it updated or created, -1 if rejected.
  std::vector<int> landmark_ids;
  /// Per observation: the smallest squared Mahalanobis distance to a landmark
  /// of its label (+inf when the map holds none).
  std::vector<double> distances;
};

/// Predicted measurement of one feature with its innovation covariance.
struct MeasurementPrediction {
  Eigen::Vector4d z;
  Eigen::Matrix4d S;  ///< innovation covariance of (u_l, v_l, u_r, v_r)
  bool in_view[2];    ///< predicted inside the left / right image
};

/// The complete estimate, for saving and resuming (io.hpp).
struct FilterSnapshot {
  Variant variant = Variant::ErrorState;
  VecX head;               ///< nominal head parameters
  std::vector<Feature> features;
  std::vector<MapLandmark> landmarks;  ///< their blocks interleave with the features' (by offset)
  MatX covariance;         ///< full symmetric n x n
  long frame = 0;
  int next_id = 0;
  int next_landmark_id = 0;
};

class StereoEkf {
 public:
  /// Starts at `initial` with the head covariance given in physical
  /// coordinates (theta_head, t_world, v_world, w_head) as a 12x12 matrix.
  StereoEkf(const camera::Rigd& rig, const FilterOptions& options, const HeadState& initial,
            const Eigen::Matrix<double, 12, 12>& initial_covariance);
  /// Resumes from a snapshot (e.g. a loaded map).
  StereoEkf(const camera::Rigd& rig, const FilterOptions& options, const FilterSnapshot& snapshot);

  /// Per-frame rig (eyes verging: the primary pair's head_T_camera from the
  /// joints); the filter uses the rig's primary pair. (camera::Rig checks that
  /// its poses are finite and rigid.)
  void set_rig(const camera::Rigd& rig);
  [[nodiscard]] const camera::Rigd& rig() const { return rig_; }

  /// Constant-velocity prediction over dt seconds (Eq. 13).
  void predict(double dt);

  /// Adds a feature from a head-frame point (e.g. stereo triangulation) with its
  /// 3x3 covariance; returns its id, or nullopt when the map is full.
  /// Throws InvalidArgument (nothing changed) for non-finite input, a
  /// non-positive-definite covariance, or a point behind the head.
  std::optional<int> add_feature(const Vec3& point_head, const Mat3& cov_head, Patch patch = {},
                                 std::optional<FeatureType> type = std::nullopt);
  /// Removes feature `id` (InvalidArgument if unknown).
  void remove_feature(int id);

  /// Prediction of feature `id` with innovation covariance; nullopt if behind both cameras.
  [[nodiscard]] std::optional<MeasurementPrediction> predict_measurement(int id) const;
  /// Ids of the features predicted inside at least one image.
  [[nodiscard]] std::vector<int> features_in_view() const;

  /// EKF update with the matched observations, in four steps: gate (each
  /// observation linearised and tested alone, chi^2 with 2 or 4 dof, from the
  /// head and its feature's blocks), joint update (one Cholesky of S, one
  /// symmetric rank-m update of P), correct (state correction, quaternion
  /// normalisation or motor orthogonalisation with their covariance
  /// projection), count failures (the deletion policy of FilterOptions).
  /// Features predicted in view but absent or gated out count a failure,
  /// except those listed in `not_searched` (the caller did not look for
  /// them, e.g. because their appearance from the current viewpoint is not
  /// predictable). Throws InvalidArgument (filter unchanged) for an unknown
  /// or repeated id, a non-finite coordinate or an observation with no camera.
  UpdateReport update(const std::vector<StereoObservation>& observations, const std::vector<int>& not_searched = {});

  /// One-observation consensus (the hypothesis step of 1-point RANSAC,
  /// Civera et al. 2010): for each observation listed in `hypotheses`
  /// (indices into `observations`), the state after an EKF update with that
  /// observation alone (x + K_j nu_j, covariance untouched) predicts every
  /// observation; those within `threshold_px` of their measurement in every
  /// camera they were measured in are its support. Returns the support
  /// (indices, ascending) of the hypothesis with the most supporting
  /// observations among `hypotheses`, ties broken by total support. Const:
  /// the filter is not changed. Throws like update() for bad observations.
  [[nodiscard]] std::vector<int> consensus(const std::vector<StereoObservation>& observations,
                                           const std::vector<int>& hypotheses, double threshold_px) const;

  // ---- landmarks (Secs. 4.4-4.5; landmark_model.hpp) ----
  /// EKF update with landmark observations in the head frame. Each is
  /// associated by label AND predicted geometry: among the landmarks of its
  /// label, the one of smallest squared Mahalanobis distance d2 = nu^T S^-1 nu
  /// (5 dof, S = H P H^T + R); accepted when d2 is inside the filter's chi^2
  /// gate (gate_probability), a new landmark when d2 exceeds the quantile of
  /// landmark_new_probability for every landmark of the label (or there is
  /// none), otherwise dropped as ambiguous; of two observations claiming one
  /// landmark, the nearer is kept. The accepted rows go through the same
  /// joint update and correction as the point features' (one Cholesky of S,
  /// one symmetric rank-m update of P); then the new landmarks are added at
  /// the corrected state with their cross-covariances (add_landmark).
  /// Throws InvalidArgument (filter unchanged) for a bad observation
  /// (validate_landmark_observation: behind the head, non-finite, non-unit
  /// normal, covariance not positive definite, empty label).
  LandmarkUpdateReport update_landmarks(const std::vector<LandmarkObservation>& observations, bool add_new = true);
  /// Adds a landmark from its first sighting (state augmentation, P_yy =
  /// J_h P_hh J_h^T + J_z Sigma J_z^T, P_y* = J_h P_h*); returns its id, or
  /// nullopt when the landmark map is full (max_landmarks). Throws like
  /// update_landmarks (nothing changed).
  std::optional<int> add_landmark(const LandmarkObservation& observation);
  /// Kidnapped head (Sec. 4.5): restarts the head at world_T_head (e.g. a
  /// relocalise() fix) with velocities zero and the 12 x 12 covariance in
  /// physical coordinates (theta_head, t_world, v_world, w_head), keeping the
  /// map (features, landmarks and their covariance block); the head's cross
  /// covariances with the map are zeroed. Give a covariance that covers the
  /// fix's error, then update_landmarks() with the same observations: that
  /// update makes the head's correlation with the landmarks again. Throws
  /// InvalidArgument (nothing changed) for a non-finite pose or covariance, or
  /// one that is not symmetric positive semi-definite.
  void reset_head(const cga::Motord& world_T_head, const Eigen::Matrix<double, 12, 12>& covariance);
  /// Removes landmark `id` (InvalidArgument if unknown).
  void remove_landmark(int id);
  /// Squared Mahalanobis distance of an observation to landmark `id` (5 dof).
  [[nodiscard]] double landmark_distance2(int id, const LandmarkObservation& observation) const;
  [[nodiscard]] const std::vector<MapLandmark>& landmarks() const { return landmarks_; }
  [[nodiscard]] int landmark_count() const { return static_cast<int>(landmarks_.size()); }
  [[nodiscard]] const MapLandmark* find_landmark(int id) const;
  /// Covariance (5 x 5) of landmark `id`'s (centre, normal tangent) block.
  [[nodiscard]] Eigen::Matrix<double, 5, 5> landmark_covariance(int id) const;

  // ---- state access ----
  [[nodiscard]] Variant variant() const { return opt_.variant; }
  [[nodiscard]] const FilterOptions& options() const { return opt_; }
  [[nodiscard]] HeadState head() const { return params_to_head(opt_.variant, head_); }
  [[nodiscard]] const VecX& head_parameters() const { return head_; }
  [[nodiscard]] cga::Motord world_T_head() const;
  /// 6x6 covariance of e = (head-frame rotation error, world translation error).
  [[nodiscard]] Eigen::Matrix<double, 6, 6> pose_covariance() const;
  /// |M M~ - 1| of the motor variant's pose (0 for the others).
  [[nodiscard]] double motor_constraint_error() const;
  [[nodiscard]] int state_dim() const { return n_; }
  [[nodiscard]] int feature_count() const { return static_cast<int>(features_.size()); }
  [[nodiscard]] const std::vector<Feature>& features() const { return features_; }
  [[nodiscard]] const Feature* find_feature(int id) const;
  [[nodiscard]] Vec3 feature_position(int id) const;
  /// World covariance of feature `id`'s Euclidean position.
  [[nodiscard]] Mat3 feature_covariance(int id) const;
  /// Full symmetric covariance (n x n copy).
  [[nodiscard]] MatX covariance() const;
  [[nodiscard]] const StageTimings& timings() const { return timings_; }
  [[nodiscard]] long frame() const { return frame_; }
  [[nodiscard]] FilterSnapshot snapshot() const;

 private:
  /// The measured rows of one observation of feature index k: innovation nu
  /// (first m entries) and the matching rows of H_head and H_feat. m = 0 when
  /// no measured camera sees the point in front.
  /// A landmark's 5 rows carry their noise R (5 x 5); a feature's rows
  /// have R empty (sigma_pixel^2 I).
  struct Linearisation {
    int k = -1;    ///< feature (or landmark) index
    int off = 0;   ///< its block's first row in P
    int dim = 0;   ///< its block's size
    int m = 0;
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> nu = Eigen::Vector4d::Zero();
    MatX Hh, Hf;
    MatX R;
  };
  Linearisation linearise(const StereoObservation& o, int k) const;
  /// The one in-view test: the point is in front of camera c (0 left, 1
  /// right) and its prediction lies inside the image, image_border px in.
  [[nodiscard]] bool in_view(const StereoPrediction& p, int c) const;
  [[nodiscard]] bool in_view(const StereoPrediction& p) const { return in_view(p, 0) || in_view(p, 1); }
  /// Innovation covariance H P H^T + R of one feature's rows from the head
  /// block, the feature's block and their cross block only.
  [[nodiscard]] MatX feature_innovation_covariance(const MatX& Hh, const MatX& Hf, const Feature& f) const;
  /// The same for any block (off, dim) with noise R (empty: sigma_pixel^2 I).
  [[nodiscard]] MatX block_innovation_covariance(const MatX& Hh, const MatX& Hf, int off, int dim, const MatX& R) const;
  /// The one gate test: d2 = nu^T S^-1 nu (returned in *d2) <= the chi^2 gate of nu's rows.
  bool passes_gate(const Eigen::VectorXd& nu, const MatX& S, double* d2 = nullptr) const;
  /// Linearised observation z of landmark index k.
  Linearisation linearise_landmark_at(const LandmarkObservation& z, int k) const;
  /// The H_head rows of all observations, stacked (m x head_dim).
  [[nodiscard]] MatX stacked_head_rows(const std::vector<Linearisation>& rows) const;
  /// P H^T (n x m) of the stacked rows, built once per update (and once per
  /// consensus hypothesis): the head block column times Hh^T, plus each
  /// observed feature's block column times its H_feat rows (the upper part
  /// read as transposed rows of the lower triangle). Hh = stacked_head_rows(rows).
  [[nodiscard]] MatX cross_covariance(const std::vector<Linearisation>& rows, const MatX& Hh) const;
  /// S = H (P H^T) + R (symmetrised) from the rows of P H^T at the head and the observed features.
  [[nodiscard]] MatX innovation_covariance(const std::vector<Linearisation>& rows, const MatX& Hh,
                                           const MatX& PHt) const;
  /// cols (n x m) += P(:, feature block of f) HfT, from the stored lower triangle.
  void add_block_columns(Eigen::Ref<MatX> cols, int off, int d, const MatX& HfT) const;
  /// Feature parameters after the state correction dx (E = Exp(theta), Jl =
  /// J_l(theta) of the head's rotation correction for invariant features).
  Vec6 corrected_feature(const Feature& f, const Eigen::VectorXd& dx, const Mat3& E, const Mat3& Jl) const;

  // ---- the steps of update() ----
  /// Indices of the observed features; throws (nothing changed) for bad observations.
  std::vector<int> check_observations(const std::vector<StereoObservation>& observations, const char* function) const;
  /// Linearises each observation and keeps those inside the chi^2 gate
  /// (matched[k] set for their features); the others are counted rejected.
  std::vector<Linearisation> gate(const std::vector<StereoObservation>& observations, const std::vector<int>& idx,
                                  std::vector<char>& matched, UpdateReport& rep);
  /// The joint EKF update of the accepted rows: P <- P - W W^T; returns dx.
  Eigen::VectorXd joint_update(const std::vector<Linearisation>& accepted, UpdateReport& rep);
  /// Applies dx to the head and the features, then the quaternion
  /// normalisation / motor orthogonalisation with its covariance projection.
  void correct(const Eigen::VectorXd& dx);
  /// Failures of the features predicted in view and not matched (except
  /// not_searched), and the deletion policy.
  void count_failures(const std::vector<char>& matched, const std::vector<int>& not_searched, UpdateReport& rep);

  int index_of(int id) const;
  int landmark_index_of(int id) const;
  /// Removes the block (off, d) from P and shifts the offsets after it.
  void erase_block(int off, int d);
  /// Grows P by Jh.rows() rows and writes their cross-covariances with the
  /// head and every block, Jh [P_hh | P_h,rest] (Jh: d x nh, the new block's
  /// Jacobian with respect to the head); returns P_hh. The caller writes the
  /// new block's own covariance at (n_, n_) and then adds d to n_.
  MatX append_block(const MatX& Jh);
  MatX sym_block(int off, int size) const;
  void reserve(int n);
  void erase_feature_at(std::size_t k);
  void validate_snapshot(const FilterSnapshot& s) const;

  camera::Rigd rig_;
  StereoView view_;  ///< rig_'s primary pair as the measurement model takes it
  FilterOptions opt_;
  VecX head_;
  std::vector<Feature> features_;
  std::vector<MapLandmark> landmarks_;
  MatX P_;  ///< capacity x capacity, lower triangle of the top-left n_ x n_ is valid
  int n_ = 0;
  int nh_ = 0;
  long frame_ = 0;
  int next_id_ = 0;
  int next_landmark_id_ = 0;
  StageTimings timings_;
  double gate_[6] = {0, 0, 0, 0, 0, 0};  ///< chi^2 gate for 1..5 rows, computed once
  double landmark_new_ = 0;              ///< chi^2 (5 dof) quantile of landmark_new_probability
};

/// Quantile of the chi^2 distribution with `dof` degrees of freedom: closed
/// form for dof 2 (-2 ln(1 - p)), Newton's method on the exact CDF (from the
/// Wilson-Hilferty start, a few steps) for other dof <= 200, Wilson-Hilferty
/// beyond. The filter computes its gate thresholds once, at construction.
/// @throws horopter::InvalidArgument p outside (0, 1) or dof < 1.
double chi2_quantile(double p, int dof);

}  // namespace horopter::slam
