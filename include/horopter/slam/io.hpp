#pragma once
/// @file
/// Outputs of the slam module: TUM trajectory (world_T_head), per-frame pose
/// covariance with its ellipsoid axes and stage timings (CSV), the map as PLY,
/// map save/load (features + covariance + patches) to resume a session, and
/// a PNG plot of the trajectory with uncertainty ellipses (Figs. 11-12 style).
/// Every writer writes a temporary file and renames it: no partial output.

#include <horopter/slam/stereo_ekf.hpp>

#include <string>
#include <vector>

namespace horopter::slam {

/// One trajectory sample: time stamp (s) and world_T_head.
struct TimedPose {
  double time = 0;
  Pose world_T_head;
};

/// Principal semi-axes (1 sigma) of a 3x3 covariance: axes.col(i) = sqrt(lambda_i) e_i, ascending.
Mat3 ellipsoid_axes(const Mat3& cov);

/// Per-frame record for the CSV log.
struct FrameRecord {
  long frame = 0;
  double time = 0;
  Pose world_T_head;
  Eigen::Matrix<double, 6, 6> pose_covariance = Eigen::Matrix<double, 6, 6>::Zero();  ///< (theta_head, t_world)
  UpdateReport report;
  StageTimings timings;
  double motor_error = 0;
};

/// Record of the filter's current frame.
FrameRecord make_record(const StereoEkf& ekf, double time, const UpdateReport& report);

/// TUM RGB-D format: "time tx ty tz qx qy qz qw" per line.
void write_tum(const std::string& path, const std::vector<TimedPose>& poses);
/// CSV: frame, time, t, trace of the translation covariance, its 3 ellipsoid
/// semi-axes lengths, rotation sigma (rad), accepted/rejected/too_few, stage timings (us).
void write_frame_log(const std::string& path, const std::vector<FrameRecord>& records);
/// ASCII PLY of the map's Euclidean feature positions (xyz white, inverse depth orange).
void write_map_ply(const std::string& path, const StereoEkf& ekf);

/// Binary map file: head, features (type, parameters, counters, patch), full covariance.
void save_map(const std::string& path, const StereoEkf& ekf);
/// Reads a map file (IoError if missing/malformed, InvalidArgument if inconsistent).
FilterSnapshot load_map(const std::string& path);

/// Top view (x-z plane of the world) of the estimated trajectory with 3-sigma
/// position ellipses every `ellipse_every` frames, optional ground truth
/// (grey) and the map points; written as PNG with OpenCV.
void plot_trajectory_png(const std::string& path, const std::vector<FrameRecord>& records,
                         const std::vector<Vec3>& truth = {}, const std::vector<Vec3>& map_points = {},
                         int ellipse_every = 20, int size_px = 900);

}  // namespace horopter::slam
