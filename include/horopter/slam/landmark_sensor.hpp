#pragma once
/// @file
/// The landmark stage's sensor as the front end sees it (paper Secs.
/// 4.2-4.3): something that turns the frame's stereo pair and the current
/// rig (verging eyes) into labelled landmark observations in the head frame.
/// StereoSlam calls it on every k-th frame (LandmarkStageOptions::every),
/// and on the frames between in the regions where landmarks are predicted
/// (LandmarkStageOptions::predicted, sense_regions), and gives what it returns to StereoEkf::update_landmarks, or to relocalise()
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
  double detect_us = 0;    ///< wall clock of the detection (both images; 0 when the sensor does not say)
  double landmark_us = 0;  ///< wall clock of the 3D landmarks of the pairs
};

/// Where a landmark is predicted in the left image of a frame (the
/// predicted-region pass, LandmarkStageOptions::predicted): a region in the
/// pixels of the left camera matrix without distortion (what the sensor's
/// undistorted image holds) and the box heights to search there.
struct LandmarkRegion {
  cv::Rect box;              ///< inside the left image
  int min_size_px = 0;       ///< smallest box searched (px)
  int max_size_px = 0;       ///< largest box searched (px)
  int landmark = -1;         ///< the map landmark predicted there (-1: a first sighting waiting for confirmation)
  /// Depth range (m, left camera) of the right image's band for the boxes
  /// found here (0: the sensor's own).
  double min_depth = 0, max_depth = 0;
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
  /// The same, searching the left image only inside `regions` (and the
  /// right image where those boxes say). A sensor that cannot restrict its
  /// search senses the whole pair (this default): the result is a superset.
  /// Must not touch anything the caller's thread uses meanwhile: StereoSlam
  /// may call it on a second thread (LandmarkStageOptions::concurrent).
  virtual LandmarkSensing sense_regions(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                        const std::vector<LandmarkRegion>& regions) {
    (void)regions;
    return sense(left, right, rig);
  }
};

}  // namespace horopter::slam
