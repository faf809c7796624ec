#pragma once
/// @file
/// Outputs of the slam module: TUM trajectory (world_T_head), per-frame pose
/// covariance with its ellipsoid axes (CSV), the front end's counts (CSV),
/// the stage timings (CSV, the only output that differs between two runs of
/// the same input), the map as PLY, map save/load (features + covariance +
/// patches) to resume a session, and a PNG plot of the trajectory with
/// uncertainty ellipses (Figs. 11-12 style).
/// Every writer writes a temporary file and renames it: no partial output.

#include "horopter/slam/stereo_ekf.hpp"
#include "horopter/slam/stereo_slam.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace horopter::slam {

/// One trajectory sample: time stamp (s) and world_T_head.
struct TimedPose {
  double time = 0;
  cga::Motord world_T_head;
};

/// Principal semi-axes (1 sigma) of a 3x3 covariance: axes.col(i) = sqrt(lambda_i) e_i, ascending.
Mat3 ellipsoid_axes(const Mat3& cov);

/// Per-frame record for the CSV log.
struct FrameRecord {
  long frame = 0;
  double time = 0;
  cga::Motord world_T_head;
  Eigen::Matrix<double, 6, 6> pose_covariance = Eigen::Matrix<double, 6, 6>::Zero();  ///< (theta_head, t_world)
  UpdateReport report;
  StageTimings timings;
  double motor_error = 0;
};

/// Record of the filter's current frame.
FrameRecord make_record(const StereoEkf& ekf, double time, const UpdateReport& report);

/// What the front end did on one frame (FrontEndReport without its observations).
struct FrontEndRecord {
  long frame = 0;
  double time = 0;
  int searched = 0, not_searched = 0, found = 0, deferred = 0, accepted = 0, rejected = 0, initialised = 0,
      evicted = 0, deleted = 0, features = 0;
  double predict_us = 0, search_us = 0, update_us = 0, init_us = 0, total_us = 0;
};

/// The records of a run, one entry per frame: what `horopter slam` writes.
struct RunLog {
  std::vector<FrameRecord> frames;
  std::vector<FrontEndRecord> front_end;
  std::vector<TimedPose> trajectory;
  /// Appends the records of the frame `slam` has just processed.
  void add(const StereoSlam& slam, double time, const FrontEndReport& report);
};

/// TUM RGB-D format: "time tx ty tz qx qy qz qw" per line (time with 6
/// decimals, the rest with 9; one '#' comment line first).
void write_tum(const std::string& path, const std::vector<TimedPose>& poses);
/// Every pose of a TUM file (comment lines skipped).
/// @throws horopter::IoError missing file, malformed line (named), non-unit quaternion.
[[nodiscard]] std::vector<TimedPose> read_tum(const std::filesystem::path& path);
/// CSV: frame, time, t, trace of the translation covariance, its 3 ellipsoid
/// semi-axes lengths, rotation sigma (rad), accepted/rejected/too_few, |M M~ - 1|.
void write_frame_log(const std::string& path, const std::vector<FrameRecord>& records);
/// CSV of the front end's counts per frame (FrontEndRecord without the times).
void write_front_end_log(const std::string& path, const std::vector<FrontEndRecord>& records);
/// CSV of the wall-clock times per frame (microseconds): the filter's stages
/// (StageTimings) and the front end's (FrontEndRecord). The two vectors are
/// of one run (same length).
void write_timings(const std::string& path, const std::vector<FrameRecord>& frames,
                   const std::vector<FrontEndRecord>& front_end);
/// ASCII PLY of the map's Euclidean feature positions (xyz white, inverse depth orange).
void write_map_ply(const std::string& path, const StereoEkf& ekf);

/// CSV of the map's landmarks, one row each: "id,label,cx,cy,cz,nx,ny,nz,
/// sigma_cx,sigma_cy,sigma_cz,times_matched,last_matched" (world centre and
/// normal, the standard deviations of the centre from the landmark's
/// covariance block, the sightings; 9 significant digits).
void write_landmarks_csv(const std::string& path, const StereoEkf& ekf);

/// Binary map file: head, features (type, parameters, counters, patch), full covariance.
void save_map(const std::string& path, const StereoEkf& ekf);
/// Reads a map file (IoError if missing/malformed, InvalidArgument if inconsistent).
FilterSnapshot load_map(const std::string& path);

/// Top view of the estimated trajectory on the ground plane of its world
/// (the plane orthogonal to `world_up`: z for the sim's z-up world, -y for a
/// world that is the first head frame, whose y points down), with 3-sigma
/// position ellipses every `ellipse_every` frames, optional ground truth
/// (grey) and the map points; written as PNG with OpenCV. The image's x axis
/// is the world axis closest to orthogonal to `world_up` (x, unless up is x),
/// its vertical axis up x that axis; both at the same scale, the whole
/// drawing fitted to size_px - 40 pixels over 1.1 times its larger extent.
/// @throws horopter::InvalidArgument no frames, a zero or non-finite world_up.
void plot_trajectory_png(const std::string& path, const std::vector<FrameRecord>& records,
                         const std::vector<Vec3>& truth = {}, const std::vector<Vec3>& map_points = {},
                         const Vec3& world_up = Vec3::UnitZ(), int ellipse_every = 20, int size_px = 900);

}  // namespace horopter::slam
