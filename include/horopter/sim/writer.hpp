#pragma once
/// @file
/// Writes a simulated sequence to a folder (layout in docs/sim.md):
///   <camera>/000000.png ...        8-bit BGR images, one folder per camera
///   depth_<camera>/000000.png      z-depth, 16-bit PNG in millimetres (0 = invalid), or
///   depth_<camera>/000000.pfm      float32 metres (0 = invalid), with DepthFormat::Pfm
///   calib.yml                      the stereo pair, OpenCV names M1 D1 M2 D2 R T E F image_width image_height
///   calib_<l>_<r>.yml              every further left/right camera pair (k-th left with k-th right)
///   groundtruth.txt                world_T_head, TUM format: t tx ty tz qx qy qz qw
///   head_T_<camera>.txt            per-frame camera extrinsics, TUM format
///   joints.csv                     frame,t,pan,tilt,vergence_left,vergence_right (radians)
///   landmarks.csv                  frame,t,camera,name,x_min,y_min,x_max,y_max,visible_fraction
///   lights.csv                     frame,t,light,kind,x,y,z,intensity (direction towards the light or position)
///   objects.csv, ids_<camera>/     scenes with objects: per frame, camera and object the pose, box and
///                                  visible fraction; the 8-bit id image (mask) of every camera
///   commands.csv                   driven frames (Simulator::step): frame,t,joint,mode,command,applied,
///                                  position,velocity,encoder; joints.csv then holds the encoders
///   info.json                      source, seed, frames, fps, cameras, warnings
/// Every file is written to a temporary name in the same folder and renamed,
/// so no partial file is ever left under its final name.

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "horopter/camera/sequence_files.hpp"
#include "horopter/sim/simulator.hpp"

namespace horopter::sim {

enum class DepthFormat { None, Png16, Pfm };

struct WriterOptions {
  DepthFormat depth = DepthFormat::Png16;
};

/// Writes `bytes` to `path` through a temporary file + rename (throws horopter::IoError).
void write_file_atomic(const std::string& path, const std::string& bytes);
/// PNG / any cv::imencode format by the extension of path, atomically.
void write_image_atomic(const std::string& path, const cv::Mat& image);
/// Float PFM ("Pf", one channel, little-endian, rows bottom to top) of a CV_32F image.
void write_pfm(const std::string& path, const cv::Mat& image);
[[nodiscard]] cv::Mat read_pfm(const std::string& path);
/// The calibration as cv::FileStorage YAML with cv::stereoCalibrate's names:
/// the camera module's one writer.
using camera::write_stereo_calibration;

/// The records of objects.csv, lights.csv, commands.csv and events.csv and
/// their readers: the camera module's (camera/sequence_files.hpp), shared
/// with slam::SequenceFolder. They throw horopter::IoError for a missing
/// file, a wrong header or a malformed row (the message names the line).
using camera::CommandRecord;
using camera::EventRecord;
using camera::LightRecord;
using camera::ObjectRecord;
using camera::read_commands_csv;
using camera::read_events_csv;
using camera::read_lights_csv;
using camera::read_objects_csv;

class SequenceWriter {
 public:
  /// Creates the folders and writes the calibration files right away.
  SequenceWriter(std::string dir, const SimulationSpec& spec, WriterOptions options = {});
  /// Writes the images and depth maps of one frame and records its ground truth.
  void write(const Frame& frame);
  /// Writes the text files (ground truth, joints, extrinsics, landmarks, info).
  void finish();

  /// The entries (files and folders, names relative to the sequence folder)
  /// that a sequence of cameras with these names may hold, whatever the
  /// options and the scene: every one this writer can create (calib_<l>_<r>.yml
  /// for each ordered pair of two cameras), info.json last, so that a removal
  /// in this order that is cut short leaves the folder recognisable.
  /// (`horopter sim --overwrite` removes these and nothing else.)
  [[nodiscard]] static std::vector<std::string> entries(const std::vector<std::string>& camera_names);

 private:
  std::string dir_;
  const SimulationSpec& spec_;
  WriterOptions opt_;
  std::string gt_, joints_, landmarks_, objects_, lights_, commands_, events_;
  std::vector<std::string> extr_;
  std::vector<Eigen::Quaterniond> q_prev_;  // [0] world_T_head, [1 + c] head_T_cam
  long frames_ = 0;
  bool driven_ = false;
};

}  // namespace horopter::sim
