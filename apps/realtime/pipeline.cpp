// The real-time pipeline (pipeline.hpp): the sequence rendered into memory,
// the recognizer trained, then the timed loop.
#include "pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "foveation_loop.hpp"
#include "horopter/error.hpp"
#include "horopter/foveation/ellipse.hpp"
#include "horopter/foveation/stereo_depth.hpp"
#include "horopter/foveation/tracker.hpp"
#include "horopter/foveation/wide_narrow.hpp"
#include "horopter/foveation/window.hpp"
#include "horopter/sim/scene_file.hpp"
#include "horopter/sim/simulator.hpp"
#include "sim_slam.hpp"

namespace horopter::realtime {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// Restores OpenCV's thread count on scope exit.
struct OpenCvThreads {
  int saved;
  explicit OpenCvThreads(int n) : saved(cv::getNumThreads()) { cv::setNumThreads(n); }
  ~OpenCvThreads() { cv::setNumThreads(saved); }
  OpenCvThreads(const OpenCvThreads&) = delete;
  OpenCvThreads& operator=(const OpenCvThreads&) = delete;
};

}  // namespace

sim::SimulationSpec extended_tour(const std::string& scene_text, const std::string& scene_name, double seconds) {
  if (!(seconds > 0 && seconds <= 31.5))
    throw InvalidArgument("realtime: the tour's length must be in (0, 31.5] s", {}, std::to_string(seconds));
  nlohmann::json doc = nlohmann::json::parse(scene_text);
  auto& kf = doc.at("tour").at("trajectory").at("keyframes");
  // The first lap ends at (2.0, 0.3) facing -x (yaw 180 deg); the second
  // turns at the corridor's near end as the first turned at its far end
  // (facing a side wall, 1.1 m away) and walks the first lap's first 4.6 m
  // again, looking at the posters as it passes them.
  const double t_end = kf.back().at("t").get<double>();
  const auto key = [](double t, double x, double y, double yaw, double pan) {
    return nlohmann::json{{"t", t}, {"position", {x, y, 1.5}}, {"yaw_deg", yaw}, {"pan_deg", pan}};
  };
  if (t_end < 31.5) {
    kf.push_back(key(t_end + 2.0, 0.8, 0.0, 270, 0));
    kf.push_back(key(t_end + 4.0, 1.3, -0.3, 360, 0));
    kf.push_back(key(t_end + 6.0, 2.3, -0.3, 360, -35));
    kf.push_back(key(t_end + 8.0, 3.6, -0.3, 360, 35));
    kf.push_back(key(t_end + 9.5, 4.6, -0.3, 360, 0));
  }
  const demo::DemoScene scene = demo::load_demo_scene(doc.dump(), scene_name);
  sim::SimulationSpec spec = scene.tour;
  spec.frames = std::min<int>(spec.frames, static_cast<int>(std::floor(seconds * spec.fps + 1e-9)) + 1);
  return spec;
}

std::size_t Sequence::bytes() const {
  std::size_t b = 0;
  for (const auto& f : frames) b += f.left.total() * f.left.elemSize() + f.right.total() * f.right.elemSize();
  for (const auto& g : gaze)
    for (const cv::Mat* m : {&g.wide_left, &g.wide_right, &g.narrow_left, &g.mask_left, &g.mask_right})
      b += m->total() * m->elemSize();
  return b;
}

Sequence render_sequence(const sim::SimulationSpec& tour, const demo::DemoScene& scene, long tour_frames,
                         const std::function<void(const std::string&)>& progress) {
  Sequence seq;
  const auto t0 = Clock::now();
  seq.calibration = sim::stereo_calibration(tour, tour.stereo_pair[0], tour.stereo_pair[1]);
  const long n = tour_frames > 0 ? std::min<long>(tour_frames, tour.frames) : tour.frames;
  {
    sim::Simulator s(tour);
    seq.frames.reserve(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) {
      const sim::Frame f = s.render(i);
      seq.frames.push_back(sim_slam::stereo_frame_of(f, tour.stereo_pair[0], tour.stereo_pair[1]));
      seq.truth.push_back(sim_slam::truth_of(f.truth));
      if (progress && ((i + 1) % 100 == 0 || i + 1 == n))
        progress("rendered " + std::to_string(i + 1) + " / " + std::to_string(n) + " tour frames");
    }
  }
  // The gaze set-up: the demo's closed loop (its commands drive the joints
  // of the next rendered frame), recorded.
  seq.gaze_spec = scene.gaze;
  const int target = fov_loop::object_index(scene.gaze, scene.gaze_target);
  (void)fov_loop::run_rendered(foveation::GazeOptions{}, scene.gaze, scene.gaze_target,
                               [&](const fov_loop::RenderedFrame& rf) {
                                 GazeFrame g;
                                 g.wide_left = rf.frame->views.at(0).image.clone();
                                 g.wide_right = rf.frame->views.at(1).image.clone();
                                 g.narrow_left = rf.frame->views.at(2).image.clone();
                                 g.encoders = sim::joint_array(rf.frame->drive->encoders);
                                 if (seq.gaze.empty()) {
                                   g.mask_left = sim::object_mask(rf.frame->views.at(0), target);
                                   g.mask_right = sim::object_mask(rf.frame->views.at(1), target);
                                 }
                                 seq.gaze.push_back(std::move(g));
                               });
  if (seq.gaze.empty()) throw InvalidArgument("realtime: the gaze set-up has no frames");
  seq.render_s = ms_since(t0) / 1000;
  if (progress) progress("rendered " + std::to_string(seq.gaze.size()) + " gaze frames (4 cameras)");
  return seq;
}

Recognition train_recognition(const demo::DemoScene& scene) {
  Recognition r;
  const auto t0 = Clock::now();
  r.window_width = scene.window_width;
  r.window_height = scene.window_height;
  recognition::JetOptions jo;
  jo.width = scene.window_width;
  jo.height = scene.window_height;
  r.model = std::make_unique<recognition::JetRecognizer>(jo, recognition::JetClassifierKind::svm);
  foveation::WindowOptions wo;
  wo.width = scene.window_width;
  wo.height = scene.window_height;
  std::vector<std::string> classes;
  for (const auto& o : scene.objects) classes.push_back(o.name);
  cv::Mat features;
  std::vector<int> labels;
  for (std::size_t k = 0; k < scene.train_views.size() && k < classes.size(); ++k) {
    sim::Simulator s(scene.train_views[k]);
    const int object = fov_loop::object_index(scene.train_views[k], classes[k]);
    for (long f = 0; f < scene.train_views[k].frames; ++f) {
      const sim::View v = s.render_camera(s.truth(f), 0);
      const cv::Moments m = cv::moments(sim::object_mask(v, object), true);
      if (m.m00 < 20) continue;  // hidden from this view
      features.push_back(r.model->features(foveation::warp_window(v.image, foveation::Ellipse::from_moments(m), wo).image));
      labels.push_back(static_cast<int>(k));
    }
  }
  r.model->train(features, labels, classes);
  r.train_windows = features.rows;
  r.train_s = ms_since(t0) / 1000;
  return r;
}

slam::SlamOptions slam_options(const Options& o) {
  if (o.discovery_every < 1) throw InvalidArgument("realtime: the discovery rate k must be >= 1", {}, std::to_string(o.discovery_every));
  if (o.recognition_every < 1) throw InvalidArgument("realtime: the recognition rate must be >= 1", {}, std::to_string(o.recognition_every));
  if (o.gaze_every < 1) throw InvalidArgument("realtime: the gaze rate must be >= 1", {}, std::to_string(o.gaze_every));
  if (o.opencv_threads < 0) throw InvalidArgument("realtime: OpenCV's thread count must be >= 0", {}, std::to_string(o.opencv_threads));
  slam::SlamOptions s;
  s.filter.variant = slam::Variant::Motor;
  s.front_end.landmarks.cascade = "poster_long_tour";
  s.front_end.landmarks.every = o.discovery_every;
  s.front_end.landmarks.predicted = o.predicted;
  s.front_end.landmarks.concurrent = o.concurrent;
  s.front_end.landmarks.min_size_px = o.min_box_px;
  s.front_end.landmarks.max_canny_points = o.max_canny_points;
  slam::validate(s);
  return s;
}

double Result::mean(double FrameTimes::*stage) const {
  double s = 0;
  for (const auto& f : frames) s += f.*stage;
  return frames.empty() ? 0 : s / static_cast<double>(frames.size());
}

double Result::mean_when_run(double FrameTimes::*stage) const {
  double s = 0;
  int n = 0;
  for (const auto& f : frames)
    if (f.*stage > 0) {
      s += f.*stage;
      ++n;
    }
  return n ? s / n : 0;
}

namespace {

/// The gaze and recognition stages (their own state: trackers, controller).
class GazeStage {
 public:
  GazeStage(const Sequence& seq, const Recognition& rec) : seq_(seq), rec_(rec) {
    wo_.width = rec.window_width;
    wo_.height = rec.window_height;
  }
  /// Frame i of the pipeline: gaze frame i mod G. Returns the window's class
  /// (-1 when not recognised this frame or no window).
  int run(long i, bool recognise, FrameTimes& t) {
    const auto t0 = Clock::now();
    const std::size_t g = static_cast<std::size_t>(i) % seq_.gaze.size();
    const GazeFrame& f = seq_.gaze[g];
    if (g == 0) start();
    std::optional<Eigen::Vector2d> uv[2];
    std::optional<foveation::Ellipse> ell;
    for (int c = 0; c < 2; ++c) {
      if (!trackers_[c]) continue;
      const auto r = trackers_[c]->track(c == 0 ? f.wide_left : f.wide_right);
      if (r.found) {
        uv[c] = r.ellipse.centre;
        if (c == 0) ell = r.ellipse;
      }
    }
    std::array<double, 4> vel{};
    const double fps = seq_.gaze_spec.fps;
    for (int k = 0; k < 4; ++k) vel[static_cast<std::size_t>(k)] = g == 0 ? 0.0 : (f.encoders[k] - prev_enc_[k]) * fps;
    prev_enc_ = f.encoders;
    const camera::Rigd rig_enc = sim::rig(seq_.gaze_spec, sim::joint_angles(f.encoders));
    last_command_ = fov_loop::control_step(*ctl_, rig_enc, uv[0], uv[1], vel);
    bool have_window = false;
    if (uv[0] && uv[1] && ell) {
      // The narrow-view ellipse: the triangulated centre projected into the
      // left narrow camera, the axes scaled by the focal lengths' ratio.
      const auto p = foveation::triangulate_wide(rig_enc, 0, 1, *uv[0], *uv[1]);
      const Eigen::Vector3d Xn = fov_loop::in_camera(rig_enc, 2, p.head_point);
      foveation::Ellipse e = *ell;
      const double s = rig_enc.camera(2).model.fx() / rig_enc.camera(0).model.fx();
      e.centre = rig_enc.camera(2).model.project(Xn);
      e.a *= s;
      e.b *= s;
      try {
        foveation::warp_window(f.narrow_left, e, window_, wo_);
        have_window = true;
      } catch (const InvalidArgument&) {  // the ellipse outside the narrow view: no window
      }
    }
    t.gaze = ms_since(t0);
    if (!recognise || !have_window) return -1;
    const auto t1 = Clock::now();
    const int label = rec_.model->predict(window_.image);
    t.recognition = ms_since(t1);
    t.recognised = true;
    return label;
  }

 private:
  void start() {
    foveation::GazeOptions o;
    o.dt = 1.0 / seq_.gaze_spec.fps;
    ctl_.emplace(o);
    const GazeFrame& f0 = seq_.gaze.front();
    for (int c = 0; c < 2; ++c) {
      trackers_[c].reset();
      const cv::Moments m = cv::moments(c == 0 ? f0.mask_left : f0.mask_right, true);
      if (m.m00 > 0) trackers_[c].emplace(c == 0 ? f0.wide_left : f0.wide_right, foveation::Ellipse::from_moments(m));
    }
    prev_enc_ = f0.encoders;
  }
  const Sequence& seq_;
  const Recognition& rec_;
  foveation::WindowOptions wo_;
  foveation::ObjectWindow window_;
  std::optional<foveation::GazeController> ctl_;
  std::optional<foveation::ColourTracker> trackers_[2];
  std::array<double, 4> prev_enc_{};
  foveation::GazeCommand last_command_;
};

}  // namespace

Result run_pipeline(const Sequence& seq, const Recognition& rec, const demo::DemoScene& scene, const Options& o,
                    std::shared_ptr<slam::LandmarkSensor> sensor) {
  if (seq.frames.empty()) throw InvalidArgument("realtime: the sequence has no frames");
  if (!rec.model || !rec.model->trained()) throw InvalidArgument("realtime: the recognizer is not trained");
  const slam::SlamOptions so = slam_options(o);
  const OpenCvThreads threads(o.opencv_threads);
  Result r;
  r.target = scene.gaze_target;
  int target_class = -1;
  for (std::size_t k = 0; k < rec.model->class_names().size(); ++k)
    if (rec.model->class_names()[k] == scene.gaze_target) target_class = static_cast<int>(k);
  slam::StereoSlam slam(seq.calibration, so, slam::head_state_at(seq.truth.front().world_T_head),
                        so.initial.covariance(), std::move(sensor));
  GazeStage gaze(seq, rec);
  r.frames.reserve(seq.frames.size());
  const auto wall = Clock::now();
  double prev_t = seq.frames.front().time;
  for (std::size_t i = 0; i < seq.frames.size(); ++i) {
    const slam::StereoFrame& f = seq.frames[i];
    FrameTimes t;
    const auto t0 = Clock::now();
    const long li = static_cast<long>(i);
    const bool do_gaze = li % o.gaze_every == 0;
    const bool recognise = li % o.recognition_every == 0;
    int label = -1;
    FrameTimes gt;
    std::future<void> side;
    if (do_gaze && o.concurrent)
      side = std::async(std::launch::async, [&] { label = gaze.run(li, recognise, gt); });
    const double dt = i == 0 ? 0.0 : f.time - prev_t;
    prev_t = f.time;
    const auto ts = Clock::now();
    const slam::FrontEndReport rep = slam.process(f.left, f.right, dt, f.head_T_left, f.head_T_right);
    t.slam = ms_since(ts);
    if (do_gaze && !o.concurrent) label = gaze.run(li, recognise, gt);
    if (side.valid()) side.get();
    t.frame = ms_since(t0);
    t.ekf = (rep.predict_us + rep.search_us + rep.update_us) / 1000;
    t.stereo = rep.init_us / 1000;
    const auto& lr = rep.landmarks;
    if (lr.ran) {
      t.landmarks = lr.us / 1000;
      t.detect = lr.detect_us / 1000;
      t.landmark_3d = lr.landmark_us / 1000;
      t.landmark_wait = lr.wait_us / 1000;
      t.full = lr.full;
      t.regions = !lr.full;
      if (lr.updated)
        for (const int id : lr.update.landmark_ids) r.landmark_updates += id >= 0 ? 1 : 0;
    }
    t.gaze = gt.gaze;
    t.recognition = gt.recognition;
    t.recognised = gt.recognised;
    if (gt.recognised) {
      ++r.recognised;
      r.correct += label == target_class ? 1 : 0;
    }
    r.frames.push_back(t);
    r.trajectory.push_back({f.time, slam.filter().world_T_head()});
  }
  r.wall_s = ms_since(wall) / 1000;
  r.landmarks_in_map = slam.filter().landmark_count();
  r.errors = slam::evaluate_trajectory(r.trajectory, std::vector<slam::TimedPose>(seq.truth.begin(),
                                                                                   seq.truth.begin() + static_cast<long>(seq.frames.size())));
  return r;
}

}  // namespace horopter::realtime
