#pragma once
/// @file
/// Reader of a stereo sequence folder, the layout `horopter sim` writes
/// (docs/sim.md, "Output folder") and `horopter slam` reads:
///   left/NNNNNN.png, right/NNNNNN.png   the images (same file names in both)
///   calib.yml                           the stereo calibration (stereo::read_calibration)
///   head_T_left.txt, head_T_right.txt   optional, both or neither: the per-frame rig (TUM)
///   groundtruth.txt                     optional: world_T_head per frame (TUM)
///   joints.csv                          optional: frame,t,pan,tilt,vergence_left,vergence_right (radians)
///   objects.csv, lights.csv,            optional: the sim's record files (camera/sequence_files.hpp),
///   commands.csv, events.csv              any number of rows per frame (events: only black or jump frames)
///   ids_left/NNNNNN.png, ids_right/…    optional, both or neither: the 8-bit object id image of every frame
/// The pose and joint files, when present, must hold one row per image, and
/// the times of the files must agree (1e-6 s); every row of a record file
/// must name a frame of the folder and carry that frame's time (1e-6 s). Images are read when a frame is
/// asked for; everything else when the folder is opened, so a malformed
/// folder is refused before any processing.

#include "horopter/camera/sequence_files.hpp"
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
  cv::Mat left_ids, right_ids;  ///< 8-bit object id images (0 = no object), empty when the folder has none
};

class SequenceFolder {
 public:
  /// Opens and checks the folder; the calibration's image size is resolved
  /// from the first left image (stereo::resolve_image_size).
  /// @throws horopter::IoError missing folder, images or calibration, a
  ///         left image without its right one (or its id images), malformed
  ///         text files (the record files: the reader, line and file);
  ///         horopter::InvalidArgument files that disagree (row counts,
  ///         times, image size; a record row of an unknown frame or time).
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
  /// The sim's record files, in file order; each is empty when the folder
  /// lacks the file (a scene without objects, a head not driven, no kidnaps).
  /// objects.csv: per frame, camera and object the pose, box and visible fraction.
  [[nodiscard]] const std::vector<camera::ObjectRecord>& objects() const { return objects_; }
  /// lights.csv: per frame and light its kind, vector and intensity.
  [[nodiscard]] const std::vector<camera::LightRecord>& lights() const { return lights_; }
  /// commands.csv: per driven frame and joint the command, the applied command, the true state and the encoder.
  [[nodiscard]] const std::vector<camera::CommandRecord>& commands() const { return commands_; }
  /// events.csv: one row per black (kidnap) or jump frame.
  [[nodiscard]] const std::vector<camera::EventRecord>& events() const { return events_; }
  /// True when the folder has ids_left/ and ids_right/ (then frame() fills left_ids, right_ids).
  [[nodiscard]] bool has_ids() const { return has_ids_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> lefts_;
  stereo::StereoCalibration calibration_;
  std::vector<std::string> notes_;
  std::vector<TimedPose> ground_truth_;
  std::vector<cga::Motord> head_T_left_, head_T_right_;
  std::vector<double> times_;
  std::vector<JointSample> joints_;
  std::vector<camera::ObjectRecord> objects_;
  std::vector<camera::LightRecord> lights_;
  std::vector<camera::CommandRecord> commands_;
  std::vector<camera::EventRecord> events_;
  bool has_ids_ = false;
};

}  // namespace horopter::slam
