#pragma once
/// @file
/// The real-time perception pipeline (docs/benchmarks.md, "Real time"): the
/// whole system per frame over a sequence rendered into memory before the
/// timed loop.
///
/// Per frame i of the tour (stereo head walking the demo scene's corridor,
/// 640x480 grey pairs):
///  - stereo + EKF: slam::StereoSlam::process on every frame (predict,
///    active search, update; new features from Shi-Tomasi corners matched
///    along the epipolar line and triangulated);
///  - landmarks: the Viola-Jones poster cascade's full pass (discovery) on
///    every k-th frame, on the other frames only in the regions where a
///    mapped landmark (or a first sighting waiting for confirmation) is
///    predicted (LandmarkStageOptions::predicted); optionally on a second
///    thread while the points are searched and updated (concurrent);
///  - gaze: the ColourTracker on the gaze set-up's two wide views, the wide
///    targets and the control law (foveation::GazeController: the joint
///    velocity command), the object window cut from the left narrow view;
///    every frame, on the gaze set-up's frames (recorded when they were
///    rendered with the demo's closed loop; here the commands are computed
///    but not fed back: open loop on pre-rendered frames), cycled;
///  - recognition: the Gabor jets of that window and the jet-kernel SVM
///    (trained before the timed loop on the demo scene's training views) on
///    every r-th frame.
/// The gaze and recognition stages of frame i run on a second thread while
/// stereo + EKF + landmarks of frame i run on the first (they share no
/// state), when Options::concurrent.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "demo_internal.hpp"
#include "horopter/foveation/gaze.hpp"
#include "horopter/recognition/jet_classifier.hpp"
#include "horopter/slam.hpp"

namespace horopter::realtime {

/// The demo scene's tour extended to `seconds` (a second lap of the corridor
/// after the first: the tour's 22 s are 441 frames at 20 frames/s; 31.5 s
/// give 631). Throws InvalidArgument for seconds outside (0, 31.5].
[[nodiscard]] sim::SimulationSpec extended_tour(const std::string& scene_text, const std::string& scene_name,
                                                double seconds);

/// One recorded frame of the gaze set-up.
struct GazeFrame {
  cv::Mat wide_left, wide_right, narrow_left;  ///< BGR
  std::array<double, 4> encoders{};
  cv::Mat mask_left, mask_right;               ///< the target's true mask (frame 0 only: the trackers' start)
};

/// Everything rendered before the timed loop.
struct Sequence {
  stereo::StereoCalibration calibration;
  std::vector<slam::StereoFrame> frames;   ///< grey pairs with the per-frame rig
  std::vector<slam::TimedPose> truth;      ///< world_T_head per frame
  sim::SimulationSpec gaze_spec;
  std::vector<GazeFrame> gaze;             ///< the gaze set-up's frames (cycled)
  double render_s = 0;
  [[nodiscard]] std::size_t bytes() const;
};

/// Renders `tour_frames` frames of `tour` (0: all) and the gaze set-up's
/// frames (the demo's closed loop, recorded) into memory.
[[nodiscard]] Sequence render_sequence(const sim::SimulationSpec& tour, const demo::DemoScene& scene,
                                       long tour_frames, const std::function<void(const std::string&)>& progress);

/// The recognizer trained on the scene's training views (80x60 windows).
struct Recognition {
  std::unique_ptr<recognition::JetRecognizer> model;
  int window_width = 80, window_height = 60;
  int train_windows = 0;
  double train_s = 0;
};
[[nodiscard]] Recognition train_recognition(const demo::DemoScene& scene);

struct Options {
  int discovery_every = 10;     ///< k: the cascade's full pass on every k-th frame
  bool predicted = true;        ///< between full passes, the predicted regions
  bool concurrent = true;       ///< the second thread (landmark sensing; gaze + recognition)
  int recognition_every = 5;    ///< r: jets + SVM on every r-th frame
  int gaze_every = 1;           ///< tracking + gaze command on every g-th frame
  int opencv_threads = 1;       ///< cv::setNumThreads for the run (restored after)
  /// Smallest poster box searched (px): 64 = posters nearer than about
  /// f 1.2 m / 64 = 9.4 m (the stage's default, 32, reaches 19 m; the
  /// smallest scales are most of a full pass's time).
  int min_box_px = 64;
  int max_canny_points = 400;   ///< Canny points matched per box for its 3D landmark (0: all)
};

/// Per-stage wall clock of one frame (ms). The stages of the second thread
/// overlap the first's: `frame` is the frame's wall clock.
struct FrameTimes {
  double frame = 0;
  double ekf = 0;          ///< predict + active search + update
  double stereo = 0;       ///< new features: undistortion, corners, epipolar ZNCC, triangulation (+ map management)
  double landmarks = 0;    ///< sensor (detection + 3D landmarks) + landmark update (0 when it did not run)
  double detect = 0;       ///< of which the cascade
  double landmark_3d = 0;  ///< of which the 3D landmarks
  double landmark_wait = 0;///< concurrent: waiting for the sensor after the point update
  double gaze = 0;         ///< tracking + control + window
  double recognition = 0;  ///< jets + SVM (0 when it did not run)
  double slam = 0;         ///< StereoSlam::process as a whole
  bool full = false, regions = false, recognised = false;
};

struct Result {
  std::vector<FrameTimes> frames;
  std::vector<slam::TimedPose> trajectory;
  slam::TrajectoryErrors errors;
  int landmarks_in_map = 0;
  long landmark_updates = 0;  ///< accepted landmark observations over the run
  int recognised = 0, correct = 0;  ///< windows classified, and as the gaze target
  std::string target;
  double wall_s = 0;
  [[nodiscard]] double fps() const { return wall_s > 0 ? static_cast<double>(frames.size()) / wall_s : 0; }
  /// Mean of a stage over all frames, and over the frames it ran.
  [[nodiscard]] double mean(double FrameTimes::*stage) const;
  [[nodiscard]] double mean_when_run(double FrameTimes::*stage) const;
};

/// The slam options of the pipeline: the motor variant, the poster cascade,
/// k, predicted regions, concurrency.
[[nodiscard]] slam::SlamOptions slam_options(const Options& o);

/// Runs the pipeline over `seq` (timed). `sensor`: the landmark sensor
/// (loaded before); `rec`: the trained recognizer.
[[nodiscard]] Result run_pipeline(const Sequence& seq, const Recognition& rec, const demo::DemoScene& scene,
                                  const Options& o, std::shared_ptr<slam::LandmarkSensor> sensor);

}  // namespace horopter::realtime
