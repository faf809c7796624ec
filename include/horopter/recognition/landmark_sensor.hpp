#pragma once
/// @file
/// The SLAM front end's Viola-Jones landmark stage (paper Secs. 4.2-4.5):
/// slam::LandmarkSensor implemented with recognition's CascadeDetector
/// (left image, then the right image's epipolar band of the current,
/// verging rig), estimate_landmark (Canny points, ZNCC within the pair's
/// disparity prior, triangulation: plane centroid and normal with
/// covariance), make_landmark and to_observation; and make_stereo_slam, the
/// StereoSlam whose landmark stage is that sensor, built from
/// SlamOptions::front_end.landmarks.
///
/// Header only, like landmark_observation.hpp, so that neither the slam nor
/// the recognition library depends on the other: include it where both are
/// linked (`horopter slam`, the long-tour tests).

#include "horopter/camera/convert.hpp"
#include "horopter/recognition/detector.hpp"
#include "horopter/recognition/landmark.hpp"
#include "horopter/recognition/landmark3d.hpp"
#include "horopter/recognition/landmark_observation.hpp"
#include "horopter/slam/landmark_sensor.hpp"
#include "horopter/slam/stereo_slam.hpp"

#include <chrono>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <memory>
#include <string>

namespace horopter::recognition {

/// recognition::DetectorOptions of the landmark stage's options.
[[nodiscard]] inline DetectorOptions detector_options(const slam::LandmarkStageOptions& o) {
  DetectorOptions d;
  d.scale_factor = o.scale_factor;
  d.min_neighbors = o.min_neighbors;
  d.min_size = {o.min_size_px, o.min_size_px};
  d.level_weights = false;
  d.min_depth = o.min_depth;
  d.max_depth = o.max_depth;
  d.min_object_size = o.min_object_size;
  d.max_object_size = o.max_object_size;
  return d;
}

/// recognition::LandmarkOptions of the landmark stage's options.
[[nodiscard]] inline LandmarkOptions landmark_options(const slam::LandmarkStageOptions& o) {
  LandmarkOptions l;
  l.box_inset = o.box_inset;
  l.sigma_px = o.sigma_px;
  l.plane_threshold = o.plane_threshold;
  l.min_points = static_cast<std::size_t>(o.min_points);
  l.min_planarity = o.min_planarity;
  l.max_canny_points = static_cast<std::size_t>(o.max_canny_points);
  return l;
}

class CascadeLandmarkSensor final : public slam::LandmarkSensor {
 public:
  /// Loads options.cascade (a file, or a name resolve_cascade finds).
  /// @throws horopter::IoError a missing or malformed cascade;
  ///         horopter::InvalidArgument an empty cascade name, options out of range.
  explicit CascadeLandmarkSensor(const slam::LandmarkStageOptions& options)
      : detector_(checked(options).cascade, detector_options(options)),
        label_(options.label.empty() ? detector_.file().stem().string() : options.label),
        options_(landmark_options(options)),
        centre_sigma_fraction_(options.centre_sigma_fraction) {
    validate(options_);
  }

  /// Undistorts the pair with the rig's cameras, detect_stereo, then one
  /// landmark per pair (the pairs whose 3D step throws InvalidArgument, e.g.
  /// too few points or no plane, are counted as failed).
  slam::LandmarkSensing sense(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig) override {
    check_stereo_images(left, right, rig, "recognition::CascadeLandmarkSensor::sense");
    cv::Mat ul, ur;
    undistort_[0].apply(left, rig.left().model, ul);
    undistort_[1].apply(right, rig.right().model, ur);
    const auto t0 = std::chrono::steady_clock::now();
    const StereoDetections found = detector_.detect_stereo(ul, ur, rig);
    return landmarks_of(found, ul, ur, rig, t0);
  }

  /// The same with the left image searched only in `regions` (their box
  /// sizes; CascadeDetector::detect_stereo with DetectionRegions), the right
  /// image in the epipolar band of each box found. Nothing to search: no
  /// detection (the images are not even undistorted).
  slam::LandmarkSensing sense_regions(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                      const std::vector<slam::LandmarkRegion>& regions) override {
    check_stereo_images(left, right, rig, "recognition::CascadeLandmarkSensor::sense_regions");
    if (regions.empty()) return {};
    std::vector<DetectionRegion> dr;
    dr.reserve(regions.size());
    for (const slam::LandmarkRegion& r : regions)
      dr.push_back({r.box, cv::Size(r.min_size_px, r.min_size_px), cv::Size(r.max_size_px, r.max_size_px),
                    r.min_depth, r.max_depth});
    cv::Mat ul, ur;
    undistort_[0].apply(left, rig.left().model, ul);
    undistort_[1].apply(right, rig.right().model, ur);
    const auto t0 = std::chrono::steady_clock::now();
    const StereoDetections found = detector_.detect_stereo(ul, ur, rig, dr);
    return landmarks_of(found, ul, ur, rig, t0);
  }

  [[nodiscard]] const CascadeDetector& detector() const { return detector_; }
  [[nodiscard]] const std::string& label() const { return label_; }

 private:
  slam::LandmarkSensing landmarks_of(const StereoDetections& found, const cv::Mat& ul, const cv::Mat& ur,
                                     const camera::Rigd& rig, std::chrono::steady_clock::time_point t0) const {
    slam::LandmarkSensing out;
    const auto t1 = std::chrono::steady_clock::now();
    out.detect_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    out.detections = static_cast<int>(found.left.size());
    out.pairs = static_cast<int>(found.pairs.size());
    for (const StereoDetection& p : found.pairs) {
      slam::LandmarkObservation z;
      try {
        z = to_observation(make_landmark(label_, estimate_landmark(ul, ur, rig, p, options_)));
      } catch (const InvalidArgument&) {
        ++out.failed;
        continue;
      }
      // Where the box was placed moves the centroid in the plane (LandmarkStageOptions::centre_sigma_fraction).
      const double s = centre_sigma_fraction_ * p.object_size;
      if (s > 0 && std::isfinite(s))
        z.covariance.topLeftCorner<3, 3>() += s * s * (Eigen::Matrix3d::Identity() - z.normal * z.normal.transpose());
      out.observations.push_back(std::move(z));
    }
    out.landmark_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t1).count();
    return out;
  }
  static const slam::LandmarkStageOptions& checked(const slam::LandmarkStageOptions& o) {
    if (o.cascade.empty()) throw InvalidArgument("CascadeLandmarkSensor: no cascade given (front_end.landmarks.cascade)");
    slam::validate(o);
    return o;
  }
  /// undistort_pair's image for one camera through maps made once per
  /// camera model (cv::initUndistortRectifyMap, CV_16SC2, then cv::remap
  /// bilinear: what cv::undistort does, without remaking the map per call).
  struct Undistorter {
    cv::Matx33d K;
    cv::Vec<double, 5> D;
    cv::Size size;
    cv::Mat map1, map2;
    void apply(const cv::Mat& in, const camera::PinholeCamerad& cam, cv::Mat& out) {
      if (!cam.has_distortion()) {
        out = in;
        return;
      }
      const cv::Matx33d k = camera::camera_matrix(cam);
      const cv::Vec<double, 5> d = camera::distortion_coefficients(cam);
      if (map1.empty() || k != K || d != D || in.size() != size) {
        K = k;
        D = d;
        size = in.size();
        cv::initUndistortRectifyMap(K, D, cv::noArray(), K, size, CV_16SC2, map1, map2);
      }
      cv::remap(in, out, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    }
  };
  CascadeDetector detector_;
  Undistorter undistort_[2];
  std::string label_;
  LandmarkOptions options_;
  double centre_sigma_fraction_ = 0;
};

/// The front end of `options`: with a CascadeLandmarkSensor when
/// options.front_end.landmarks.cascade is set (loaded here, before the
/// filter exists), a plain StereoSlam otherwise.
/// @throws horopter::IoError a missing or malformed cascade;
///         horopter::InvalidArgument what StereoSlam's constructor refuses.
[[nodiscard]] inline std::unique_ptr<slam::StereoSlam> make_stereo_slam(const stereo::StereoCalibration& calibration,
                                                                       const slam::SlamOptions& options,
                                                                       const slam::HeadState& initial = {}) {
  if (options.front_end.landmarks.cascade.empty())
    return std::make_unique<slam::StereoSlam>(calibration, options, initial);
  slam::validate(options);
  auto sensor = std::make_shared<CascadeLandmarkSensor>(options.front_end.landmarks);
  return std::make_unique<slam::StereoSlam>(calibration, options, initial, options.initial.covariance(), std::move(sensor));
}

}  // namespace horopter::recognition
