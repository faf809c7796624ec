#pragma once
/// @file
/// The landmark stage's sensor as the front end sees it (paper Secs.
/// 4.2-4.3): something that turns the frame's stereo pair and the current
/// rig (verging eyes) into labelled landmark observations in the head frame.
/// StereoSlam calls it on every k-th frame (LandmarkStageOptions::every) and
/// gives what it returns to StereoEkf::update_landmarks, or to relocalise()
/// when tracking is lost.
///
/// An interface, so that the slam module does not depend on the recognition
/// module (nor recognition on slam): the Viola-Jones implementation,
/// recognition::CascadeLandmarkSensor, and the factory that builds a
/// StereoSlam with it from LandmarkStageOptions::cascade,
/// recognition::make_stereo_slam, are in the header-only
/// horopter/recognition/landmark_sensor.hpp, included where both modules are
/// linked (docs/slam.md, "Landmark stage"). Tests give synthetic sensors.

#include "horopter/camera/rig.hpp"
#include "horopter/slam/landmark_model.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace horopter::slam {

/// What the sensor found in one stereo pair.
struct LandmarkSensing {
  std::vector<LandmarkObservation> observations;  ///< head frame, one per landmark made
  int detections = 0;  ///< boxes found in the left image
  int pairs = 0;       ///< left boxes paired with a right box
  int failed = 0;      ///< pairs whose 3D landmark could not be made (too few points, no plane, ...)
};

class LandmarkSensor {
 public:
  virtual ~LandmarkSensor() = default;
  /// Landmarks in the pair. `left`, `right`: the frame's 8-bit grey raw
  /// (distorted) images, of the rig's sizes; `rig`: the frame's rig (the
  /// filter's, with the per-frame head_T_cameras). Observations are in the
  /// rig's head frame. May throw horopter errors; the front end lets
  /// InvalidArgument and IoError through before the filter is touched
  /// by the stage.
  virtual LandmarkSensing sense(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig) = 0;
};

}  // namespace horopter::slam
