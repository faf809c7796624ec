#pragma once
/// @file
/// The simulator: a SimulationSpec (scene + head + cameras + trajectory +
/// sensor + seed) turned into per-frame ground truth and rendered views.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/camera/rig.hpp"
#include "horopter/camera/stereo_calibration.hpp"
#include "horopter/sim/renderer.hpp"
#include "horopter/sim/scene_file.hpp"

namespace horopter::sim {

/// Exact ground truth of one frame.
struct FrameTruth {
  long index = 0;
  double t = 0;  ///< seconds: first keyframe time + index / fps
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_T_head = Eigen::Isometry3d::Identity();
  JointAngles joints;
  std::vector<Eigen::Isometry3d> head_T_cam;  ///< one per camera, in SimulationSpec::cameras order
};

/// Image box of a landmark poster in one camera (pixel coordinates, OpenCV
/// convention, clipped to the image): the box of the projected (distorted)
/// poster border; visible_fraction = share of a 12 x 12 grid of points on the
/// poster that are in the image and not occluded (checked against the
/// rendered depth, 1% tolerance).
struct LandmarkBox {
  int camera = 0;
  std::string name;
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  double visible_fraction = 0;
};

struct Frame {
  FrameTruth truth;
  std::vector<View> views;  ///< one per camera, sensor model applied to the images
  std::vector<LandmarkBox> landmarks;
};

/// The head's cameras at joint angles q as the shared rig (head_rig), the
/// spec's stereo_pair as its primary pair; for a frame, rig(spec, truth.joints).
[[nodiscard]] camera::Rigd rig(const SimulationSpec& spec, const JointAngles& q = {});

/// Calibration of a stereo pair at given joint angles, in cv::stereoCalibrate's
/// convention: camera::stereo_calibration(rig(spec, q), left_camera,
/// right_camera) (X_r = R X_l + T, E = [T]x R, F = K_r^-T E K_l^-1 scaled to
/// F(2,2) = 1). Throws InvalidArgument for an index out of range or a camera
/// with skew (no OpenCV form).
[[nodiscard]] camera::StereoCalibration stereo_calibration(const SimulationSpec& spec, int left_camera,
                                                           int right_camera, const JointAngles& q = {});

class Simulator {
 public:
  explicit Simulator(SimulationSpec spec);
  [[nodiscard]] const SimulationSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] FrameTruth truth(long frame) const;
  /// Renders every camera of the frame (throws horopter::InvalidArgument for a frame outside 0..frames-1).
  [[nodiscard]] Frame render(long frame);
  /// Renders one camera (sensor model applied) without the landmark boxes.
  [[nodiscard]] View render_camera(const FrameTruth& truth, int camera);
  [[nodiscard]] std::vector<LandmarkBox> landmark_boxes(const FrameTruth& truth, const std::vector<View>& views) const;

 private:
  SimulationSpec spec_;
  Renderer renderer_;
};

}  // namespace horopter::sim
