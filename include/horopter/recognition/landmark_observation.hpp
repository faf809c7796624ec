#pragma once
/// @file
/// A recognition::Landmark as the slam filter's measurement (Sec. 4.4-4.5):
/// the plane's centre of gravity and normal with the covariance of
/// (centroid, normal), in the frame the landmark is in; for the filter that
/// is the head frame (a Landmark made from a LandmarkEstimate is). Header
/// only, so that neither module depends on the other: include it where both
/// are used.

#include "horopter/recognition/landmark.hpp"
#include "horopter/slam/landmark_model.hpp"

namespace horopter::recognition {

/// The measurement slam::StereoEkf::update_landmarks() takes. The filter
/// checks it (slam::validate_landmark_observation).
[[nodiscard]] inline slam::LandmarkObservation to_observation(const Landmark& head_landmark) {
  slam::LandmarkObservation z;
  z.label = head_landmark.label;
  z.centre = head_landmark.plane_centroid;
  z.normal = head_landmark.normal();
  z.covariance = head_landmark.centroid_normal_cov;
  return z;
}

}  // namespace horopter::recognition
