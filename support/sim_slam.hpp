#pragma once
// The sim's rendered frames as the slam module takes them, in memory (the
// integration tests and the sequence reader's test): the frames with their
// per-frame rig, the truth as slam poses. (The calibration is
// horopter::sim::stereo_calibration, the camera module's type that slam
// takes.) No file is written.
#include "horopter/detail/grey.hpp"
#include "horopter/sim.hpp"
#include "horopter/slam.hpp"
#include "horopter/stereo/calibration.hpp"

#include <vector>

namespace sim_slam {

/// A sim pose (Eigen isometry) as a slam pose (checked).
inline horopter::cga::Motord pose_of(const Eigen::Isometry3d& T) { return horopter::camera::motor_from_isometry(T); }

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
