#pragma once
// The demo's stages and their results (internal to horopter_demo_lib).
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "horopter/sim/scene_file.hpp"
#include "horopter/sim/simulator.hpp"
#include "horopter/slam.hpp"

namespace horopter::demo {

/// Progress lines on stderr ("<program>: <text>"), silent with --quiet.
struct Progress {
  std::string program;
  bool quiet = false;
  void operator()(const std::string& text) const {
    if (!quiet) std::fprintf(stderr, "%s: %s\n", program.c_str(), text.c_str());
  }
};

/// Wall-clock stopwatch (ms).
struct Stopwatch {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  [[nodiscard]] double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
};

// --- the scene (demo_scene.cpp) ---

/// One object of the table (recognition class).
struct TableObject {
  std::string name;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< world, the object's middle
};

/// The embedded scene's three set-ups on one world.
struct DemoScene {
  std::string description;
  sim::SimulationSpec tour;  ///< stereo head walking the corridor (SLAM, landmarks)
  sim::SimulationSpec gaze;  ///< wide + narrow cameras, driven joints (foveation, cyclopean view)
  std::string gaze_target;   ///< the object the gaze centres
  std::vector<TableObject> objects;
  /// Per object: the views its camera takes, train and test (one spec each,
  /// one camera circling the object; frame k = azimuth k).
  std::vector<sim::SimulationSpec> train_views, test_views;
  int window_width = 80, window_height = 60;
  std::size_t text_hash = 0;  ///< of the scene text (cache key)
};

/// Parses the scene document (the embedded text by default).
[[nodiscard]] DemoScene load_demo_scene(const std::string& text, const std::string& name);
/// The embedded scene's text.
[[nodiscard]] const char* embedded_scene_text();

// --- the stages (demo_stages.cpp) ---

/// One tour frame of the two SLAM runs: [0] points only, [1] with landmarks.
struct TourFrame {
  long index = 0;
  double time = 0;
  cga::Motord truth;
  cga::Motord est[2];
  Eigen::Matrix<double, 6, 6> cov[2];
  slam::LandmarkStageReport landmarks;  ///< of run [1]
  double render_ms = 0, slam_ms[2] = {0, 0}, landmark_ms = 0;
  bool black = false;   ///< a kidnap's black frame (the sim's truth)
  bool jumped = false;  ///< the first frame of a kidnap's jump
};

/// One kidnap of the tour and what the landmark run did after it.
struct KidnapResult {
  sim::Kidnap event;
  long first_visible = 0;  ///< the first frame after its black frames
  long lost = -1;          ///< the frame the landmark run was declared lost (-1: never)
  long fix = -1;           ///< the frame of the first relocalisation after it (-1: none)
  int fix_landmarks = 0;   ///< landmarks the fix was computed from
  long fix_hypotheses = 0;
  double fix_position_error = std::nan("");  ///< m, the fix (relocalise's pose) against the truth
  double fix_heading_error_deg = std::nan("");  ///< rotation angle of the fix's error
  /// The landmark run's pose error `after` frames after the fix (m, deg).
  long after = 30;
  double position_error_after = std::nan(""), rotation_error_deg_after = std::nan("");
  /// The largest position error of the landmark run from the fix to the tour's end, and the
  /// points-only run's mean position error from the first visible frame to the end (m).
  double landmarks_max_error_after_fix = std::nan(""), points_mean_error_after = std::nan("");
  /// Position-covariance trace of the landmark run the frame before the fix (lost: grown over the
  /// black frames) and 10 frames after it (m^2).
  double trace_before_fix = std::nan(""), trace_after_fix = std::nan("");
  double jump_m = 0;  ///< how far the head was carried (true position at the jump against the frame before)
};

/// A landmark poster of the scene and what became of it.
struct PosterResult {
  std::string name;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitX();  ///< world, the sim's truth
  int sightings = 0;          ///< landmark observations of run [1] that lie on it (through the true pose)
  std::vector<int> map_ids;   ///< map landmarks on it (centre within 0.5 m, normal within 30 deg)
};

/// A landmark of the map seen again after it was out of sight.
struct Resighting {
  int landmark = 0;
  std::string label;
  long frame = 0, previous = 0;  ///< this sighting, the one before
  double trace_before = 0;       ///< position-block trace the frame before (m^2)
  double trace_after = 0;        ///< 10 frames later
  double ratio = 0;
};

struct TourResult {
  std::vector<TourFrame> frames;
  slam::RunLog log[2];
  std::vector<slam::TimedPose> truth;
  std::unique_ptr<slam::StereoSlam> slam[2];
  std::vector<Resighting> resightings;
  slam::TrajectoryErrors errors[2];
  /// The same before the first kidnap (the whole tour when there is none).
  slam::TrajectoryErrors errors_before_kidnap[2];
  std::vector<KidnapResult> kidnaps;
  std::vector<PosterResult> posters;
  int spurious_landmarks = 0;  ///< map landmarks on no poster
  long cached_frames = 0;  ///< frames read from --cache instead of rendered
};

/// Renders the tour (or reads it from `cache`, when not empty) and runs both
/// filters on every frame.
[[nodiscard]] TourResult run_tour(const DemoScene& scene, const slam::SlamOptions& points,
                                  const slam::SlamOptions& landmarks, std::shared_ptr<slam::LandmarkSensor> sensor,
                                  const std::filesystem::path& cache, const Progress& progress);

struct GazeResult {
  std::vector<double> t, error_left_px, error_right_px;  ///< true distance from the narrow principal points
  std::vector<bool> seen;
  double frame_ms = 0;  ///< render + tracking + control, per frame
  double settling_s = -1, rms_tail_px = 0, final_px = 0, tail_from_s = 0;
  cv::Mat narrow_left;              ///< last frame's left narrow view (BGR)
  cv::Mat window;                   ///< its object window (160 x 120), empty if none
  cv::Mat wide_left;                ///< last frame's left wide view
  cv::Mat cyclopean;                ///< the cyclopean view of the last frame
  double cyclopean_ms = 0;
  std::size_t cyclopean_points = 0;
  Eigen::Vector3d fixation_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d horopter_centre_world = Eigen::Vector3d::Zero();  ///< the horopter sphere through the fixation
  double horopter_radius = 0;
  double vergence_deg = 0;
  Eigen::Isometry3d world_T_head = Eigen::Isometry3d::Identity();
};

/// The gaze loop on the gaze set-up, then the cyclopean view of its last frame.
[[nodiscard]] GazeResult run_gaze(const DemoScene& scene, const Progress& progress);

struct RecognitionResult {
  std::vector<std::string> classes;
  std::vector<std::vector<int>> confusion;  ///< rows: true, columns: predicted
  int train_views = 0, test_views = 0;
  double accuracy = 0;
  double render_ms = 0;   ///< per view
  double features_ms = 0; ///< per window (jets)
  double train_ms = 0;    ///< whole training
  double predict_ms = 0;  ///< per window (classification after the jets)
  cv::Mat examples;       ///< one test window per class, side by side
};

/// Jet recognition: windows of each object cut from its mask, jet-kernel SVM
/// trained on the training views, tested on the test views.
[[nodiscard]] RecognitionResult run_recognition(const DemoScene& scene, const Progress& progress);

// --- the report (demo_report.cpp) ---

/// One figure of summary.json with its bound.
struct Figure {
  std::string name, unit, what;
  double value = 0;
  double bound = 0;
  bool upper = true;  ///< value <= bound (else value >= bound)
  [[nodiscard]] bool ok() const;
};

struct Report {
  const DemoScene* scene = nullptr;
  const TourResult* tour = nullptr;
  const GazeResult* gaze = nullptr;
  const RecognitionResult* recognition = nullptr;
  std::vector<Figure> figures;
  std::map<std::string, double> timings_ms;  ///< per frame / per window, by stage
  double wall_s = 0;
};

/// The figures and their bounds (docs/demo.md).
[[nodiscard]] std::vector<Figure> figures_of(const TourResult& tour, const GazeResult& gaze,
                                             const RecognitionResult& recognition);

/// Where the 3D view's scripts come from (Debian's libjs-three).
struct ThreeJs {
  std::filesystem::path three, orbit_controls;
};
/// Finds three.min.js and OrbitControls.js; IoError naming the package when absent.
[[nodiscard]] ThreeJs find_three_js();

/// Writes every file of the report into `out` (which exists).
void write_report(const std::filesystem::path& out, const Report& report, const ThreeJs& three, const Progress& progress);

/// The files write_report writes (the test checks them).
[[nodiscard]] std::vector<std::string> report_files();

}  // namespace horopter::demo
