#pragma once
/// @file
/// Reader of a stereo sequence folder, the layout sim_render writes
/// (docs/sim.md, "Output folder") and slam_run reads:
///   left/NNNNNN.png, right/NNNNNN.png   the images (same file names in both)
///   calib.yml                           the stereo calibration (stereo::read_calibration)
///   head_T_left.txt, head_T_right.txt   optional, both or neither: the per-frame rig (TUM)
///   groundtruth.txt                     optional: world_T_head per frame (TUM)
///   joints.csv                          optional: frame,t,pan,tilt,vergence_left,vergence_right (radians)
/// Every optional file, when present, must hold one row per image, and the
/// times of the files must agree (1e-6 s). Images are read when a frame is
/// asked for; everything else when the folder is opened, so a malformed
/// folder is refused before any processing.

#include "horopter/slam/camera.hpp"
#include "horopter/slam/io.hpp"
#include "horopter/stereo/calibration.hpp"

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace horopter::slam {

/// The joint angles of one frame as the encoders report them (radians;
/// the sim's convention, docs/sim.md: base_R_head = Ry(pan) Rx(tilt),
/// vergence > 0 turns an eye inward).
struct JointSample {
  long frame = 0;
  double time = 0;
  double pan = 0, tilt = 0, vergence_left = 0, vergence_right = 0;
};

/// Reads joints.csv (a header line, then frame,t,pan,tilt,vergence_left,vergence_right).
/// @throws horopter::IoError missing file, malformed line (its number), non-finite value.
[[nodiscard]] std::vector<JointSample> read_joints(const std::filesystem::path& path);

/// One stereo frame of a sequence.
struct StereoFrame {
  long index = 0;
  double time = 0;    ///< seconds
  cv::Mat left, right;  ///< 8-bit grey (the project's one grey conversion)
  std::optional<cga::Motord> head_T_left, head_T_right;  ///< the per-frame rig, when the folder has it
};

class SequenceFolder {
 public:
  /// Opens and checks the folder; the calibration's image size is resolved
  /// from the first left image (stereo::resolve_image_size).
  /// @throws horopter::IoError missing folder, images or calibration, a
  ///         left image without its right one, malformed text files;
  ///         horopter::InvalidArgument files that disagree (row counts,
  ///         times, image size).
  explicit SequenceFolder(const std::filesystem::path& dir);

  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  [[nodiscard]] long size() const { return static_cast<long>(lefts_.size()); }
  [[nodiscard]] const stereo::StereoCalibration& calibration() const { return calibration_; }
  /// Notes of the calibration reader (e.g. a file without its image size).
  [[nodiscard]] const std::vector<std::string>& notes() const { return notes_; }
  /// Time of frame i (s): from groundtruth.txt, head_T_left.txt or
  /// joints.csv, whichever the folder has; otherwise i / 20 s (the sim's
  /// default frame rate), said in notes().
  [[nodiscard]] double time(long i) const;
  /// Frame i with its images.
  /// @throws horopter::InvalidArgument i outside [0, size()); IoError an unreadable image.
  [[nodiscard]] StereoFrame frame(long i) const;
  [[nodiscard]] bool has_rig() const { return !head_T_left_.empty(); }
  /// world_T_head per frame (empty when the folder has no groundtruth.txt).
  [[nodiscard]] const std::vector<TimedPose>& ground_truth() const { return ground_truth_; }
  /// Encoder angles per frame (empty when the folder has no joints.csv).
  [[nodiscard]] const std::vector<JointSample>& joints() const { return joints_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> lefts_;
  stereo::StereoCalibration calibration_;
  std::vector<std::string> notes_;
  std::vector<TimedPose> ground_truth_;
  std::vector<cga::Motord> head_T_left_, head_T_right_;
  std::vector<double> times_;
  std::vector<JointSample> joints_;
};

}  // namespace horopter::slam
