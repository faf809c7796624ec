#pragma once
/// @file
/// Trajectory evaluation against ground truth (Sturm et al., "A benchmark for
/// the evaluation of RGB-D SLAM systems", IROS 2012; Umeyama 1991):
///  - ATE, the RMSE of the position errors |p_est - p_true|, without
///    alignment (the filter starts at the true pose: the number users see),
///    after the best rigid (SE(3)) and after the best similarity (Sim(3))
///    alignment of the estimate onto the truth (Eigen::umeyama);
///  - RPE over pairs of frames (i, j): E = (T_true,i^-1 T_true,j)^-1
///    (T_est,i^-1 T_est,j), translational error |t(E)| and rotational error
///    angle(R(E)); j is the first frame after i at which the true path length
///    since i reaches `distance` (RPE per metre, KITTI style) or the time
///    since i reaches `interval`; RMSE over all such pairs.
/// The two trajectories are associated frame by frame: same length, time
/// stamps equal within 1e-6 s.

#include "horopter/slam/io.hpp"
#include "horopter/slam/sequence.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace horopter::slam {

enum class Alignment { None, SE3, Sim3 };

/// RMSE of the relative pose errors over pairs.
struct RelativeErrors {
  std::size_t pairs = 0;            ///< 0 when no pair reaches the distance / interval
  double translation_rmse = 0;      ///< m
  double rotation_rmse_deg = 0;     ///< degrees
};

struct TrajectoryErrors {
  std::size_t poses = 0;
  double path_length = 0;           ///< m, of the ground truth
  double ate_rmse = 0;              ///< m, no alignment
  double ate_se3_rmse = 0;          ///< m, after the rigid alignment (NaN for fewer than 3 poses)
  /// m, after the similarity alignment; NaN when the true positions stay at
  /// one point (a head turning on the spot: a scale of 0 would fit anything)
  /// or for fewer than 3 poses.
  double ate_sim3_rmse = 0;
  double sim3_scale = 1;            ///< scale of that alignment (estimate -> truth), NaN likewise
  double rotation_rmse_deg = 0;     ///< RMSE of angle(R_true^T R_est), no alignment
  double final_position_error = 0;  ///< m, last frame, no alignment
  RelativeErrors rpe_1m;            ///< pairs whose true path length first reaches 1 m
  RelativeErrors rpe_1s;            ///< pairs 1 s apart (first frame at or after)
};

/// ATE RMSE of the positions after the given alignment; `scale` (optional)
/// receives the alignment's scale (1 unless Sim3).
/// @throws horopter::InvalidArgument different lengths, fewer than 3 poses
///         for an alignment, non-finite positions, a Sim3 alignment of a
///         truth that stays at one point (RMS spread below 1e-6 m).
[[nodiscard]] double ate_rmse(const std::vector<TimedPose>& estimate, const std::vector<TimedPose>& truth,
                              Alignment alignment = Alignment::None, double* scale = nullptr);

/// RPE over pairs whose true path length first reaches `distance` (m).
[[nodiscard]] RelativeErrors rpe_by_distance(const std::vector<TimedPose>& estimate, const std::vector<TimedPose>& truth,
                                             double distance);
/// RPE over pairs whose time difference first reaches `interval` (s).
[[nodiscard]] RelativeErrors rpe_by_time(const std::vector<TimedPose>& estimate, const std::vector<TimedPose>& truth,
                                         double interval);

/// All of the above (RPE at 1 m and 1 s).
/// @throws horopter::InvalidArgument different lengths or time stamps, no poses.
[[nodiscard]] TrajectoryErrors evaluate_trajectory(const std::vector<TimedPose>& estimate,
                                                   const std::vector<TimedPose>& truth);

/// The errors as JSON text (keys as the fields above, with their units; an
/// undefined figure is null).
[[nodiscard]] std::string to_json(const TrajectoryErrors& errors);
/// Writes to_json(errors) through a temporary file and a rename.
void write_evaluation(const std::filesystem::path& file, const TrajectoryErrors& errors);

/// Head angles of the estimate against the encoders, for a head on a fixed
/// base (e.g. the Fig. 9 sequence): the base is taken from the first frame,
/// world_R_base = R_true,0 (Ry(pan_0) Rx(tilt_0))^T (docs/sim.md:
/// base_R_head = Ry(pan) Rx(tilt)), and pan, tilt of world_R_base^T R_est
/// are compared with the joints of the frame.
struct EncoderErrors {
  double pan_rms_deg = 0, tilt_rms_deg = 0;
  std::size_t frames = 0;
};
/// nullopt when the base is not fixed: the truth implies a base rotation of
/// more than 1e-6 rad away from the first frame's (then `base_turn_deg`, if
/// given, receives the largest turn).
[[nodiscard]] std::optional<EncoderErrors> compare_with_encoders(const std::vector<TimedPose>& estimate,
                                                                 const std::vector<TimedPose>& truth,
                                                                 const std::vector<JointSample>& joints,
                                                                 double* base_turn_deg = nullptr);

}  // namespace horopter::slam
