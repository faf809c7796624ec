#pragma once
// The sim's rendered frames as the slam module takes them, in memory (the
// integration tests and the sequence reader's test): the stereo calibration
// with the matrices that calib.yml holds, the frames with their per-frame rig,
// the truth as slam poses. No file is written.
#include "horopter/detail/grey.hpp"
#include "horopter/sim.hpp"
#include "horopter/slam.hpp"
#include "horopter/stereo/calibration.hpp"

#include <vector>

namespace sim_slam {

inline horopter::slam::Pose pose_of(const Eigen::Isometry3d& T) {
  horopter::slam::Pose p;
  p.R = T.rotation();
  p.t = T.translation();
  return p;
}

/// The sim's calibration (what calib.yml holds) as the slam front end takes
/// it, without the file: the same matrices, the left image size.
inline horopter::stereo::StereoCalibration stereo_calibration_of(const horopter::camera::StereoCalibration& c) {
  horopter::stereo::StereoCalibration s;
  s.M1 = c.M1;
  s.D1 = c.D1;
  s.M2 = c.M2;
  s.D2 = c.D2;
  s.R = c.R;
  s.T = c.T;
  s.E = c.E;
  s.F = c.F;
  s.image_size = c.image_size;
  horopter::stereo::validate(s);
  return s;
}

/// The stereo pair (cameras `left`, `right` of the spec) of a rendered frame,
/// grey through the project's one conversion, with the frame's rig.
inline horopter::slam::StereoFrame stereo_frame_of(const horopter::sim::Frame& f, int left, int right) {
  horopter::slam::StereoFrame s;
  s.index = f.truth.index;
  s.time = f.truth.t;
  s.left = horopter::detail::to_grey(f.views[static_cast<std::size_t>(left)].image, "stereo_frame_of");
  s.right = horopter::detail::to_grey(f.views[static_cast<std::size_t>(right)].image, "stereo_frame_of");
  s.head_T_left = pose_of(f.truth.head_T_cam[static_cast<std::size_t>(left)]);
  s.head_T_right = pose_of(f.truth.head_T_cam[static_cast<std::size_t>(right)]);
  return s;
}

inline horopter::slam::TimedPose truth_of(const horopter::sim::FrameTruth& t) { return {t.t, pose_of(t.world_T_head)}; }

inline horopter::slam::JointSample joints_of(const horopter::sim::FrameTruth& t) {
  horopter::slam::JointSample j;
  j.frame = t.index;
  j.time = t.t;
  j.pan = t.joints.pan;
  j.tilt = t.joints.tilt;
  j.vergence_left = t.joints.vergence_left;
  j.vergence_right = t.joints.vergence_right;
  return j;
}

}  // namespace sim_slam
