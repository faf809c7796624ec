#pragma once
/// @file
/// The simulator: a SimulationSpec (scene + head + cameras + trajectory +
/// sensor + seed) turned into per-frame ground truth and rendered views.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/camera/rig.hpp"
#include "horopter/camera/stereo_calibration.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/sim/actuator.hpp"
#include "horopter/sim/renderer.hpp"
#include "horopter/sim/scene_file.hpp"

namespace horopter::sim {

/// Exact ground truth of one frame.
struct FrameTruth {
  long index = 0;
  double t = 0;  ///< seconds: first keyframe time + index / fps + the skips of the kidnaps at or before it
  /// A kidnap's black frame (SimulationSpec::kidnaps): every view is black
  /// (image, depth and ids 0), no landmark box, no object pixel; the poses
  /// below are still the true ones.
  bool black = false;
  /// The first frame of a kidnap's jump (skip > 0): its pose does not follow
  /// from the previous frame's (the clock ran `skip` seconds ahead).
  bool jumped = false;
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

/// Ground truth of a scene object (Scene::objects()) at one frame.
struct ObjectTruth {
  int object = 0;  ///< index into Scene::objects(); its pixels in View::ids are object_id(object)
  std::string name;
  cga::Motord world_T_object;  ///< maps object coordinates to world coordinates
};

/// A scene object seen by one camera, from the renderer's id image.
/// Box = the pixels whose id is the object's, as pixel-edge coordinates
/// (x_min = leftmost column - 1/2, x_max = rightmost column + 1/2; all 0
/// when no pixel is visible); visible_fraction = visible_pixels /
/// silhouette_pixels (the object drawn alone, inside the image; at most 1,
/// 0 when the silhouette is empty).
struct ObjectView {
  int camera = 0;
  int object = 0;
  std::string name;
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  int visible_pixels = 0;
  int silhouette_pixels = 0;
  double visible_fraction = 0;
};

struct Frame {
  FrameTruth truth;
  std::vector<View> views;  ///< one per camera, sensor model applied to the images
  std::vector<LandmarkBox> landmarks;
  std::vector<ObjectTruth> objects;       ///< one per scene object
  std::vector<ObjectView> object_views;   ///< one per camera and object (camera-major)
  std::vector<LightState> lights;         ///< the lights of the frame
  /// Set for frames made by Simulator::step: the command, the applied
  /// command, the true joint state (= truth.joints) and the encoders.
  std::optional<HeadStep> drive;
};

/// The mask (CV_8U, 255 where the object is seen) of scene object `object` in a view.
[[nodiscard]] cv::Mat object_mask(const View& view, int object);

/// Boxes and visible fractions of every scene object in a view (ids + silhouettes).
[[nodiscard]] std::vector<ObjectView> object_views(const Scene& scene, const View& view, int camera);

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
  /// The object poses and lights at the frame's time.
  [[nodiscard]] WorldState world(const FrameTruth& truth) const { return spec_.scene.state(truth.t); }
  /// Renders one camera (sensor model applied) without the landmark boxes;
  /// with silhouettes when the scene has objects.
  [[nodiscard]] View render_camera(const FrameTruth& truth, int camera);
  [[nodiscard]] std::vector<LandmarkBox> landmark_boxes(const FrameTruth& truth, const std::vector<View>& views) const;

  /// The driven head (docs/sim.md, "Driven head"): applies `command` through
  /// the spec's actuator model, advances one frame and renders it from the
  /// resulting true joint state; the base pose follows the trajectory (its
  /// joint channels only give the initial state, at frame 0), held after its
  /// end. The n-th call renders frame n (any n >= 0). Frame::drive holds the
  /// command, the encoders and the true state. Independent of render(frame),
  /// which keeps the open-loop joints.
  [[nodiscard]] Frame step(const JointCommand& command);
  /// The driven head's state (created at the first step or here).
  [[nodiscard]] const DrivenHead& driven_head();

 private:
  FrameTruth truth_at(long frame, const JointAngles* joints) const;
  Frame render_truth(FrameTruth truth);
  SimulationSpec spec_;
  Renderer renderer_;
  std::optional<DrivenHead> head_;
};

}  // namespace horopter::sim
