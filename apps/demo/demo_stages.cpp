// The demo's stages on the real modules: the tour through both SLAM front
// ends, the gaze loop with the cyclopean view of its last frame, the jet
// recognition of the table's objects.
#include "demo_internal.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "foveation_loop.hpp"
#include "horopter/binocular/cyclopean.hpp"
#include "horopter/binocular/horopter.hpp"
#include "horopter/binocular/rig.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/grey.hpp"
#include "horopter/error.hpp"
#include "horopter/foveation/ellipse.hpp"
#include "horopter/foveation/window.hpp"
#include "horopter/recognition/jet_classifier.hpp"
#include "horopter/recognition/jet_evaluation.hpp"
#include "sim_slam.hpp"

namespace horopter::demo {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

double position_trace(const Eigen::Matrix<double, 6, 6>& P) { return P.bottomRightCorner<3, 3>().trace(); }

/// The tour's frames as grey stereo pairs, rendered or read from the cache
/// folder (`dir`/NNNNNN_left.png, _right.png: written after rendering, read
/// when both are there). The truth always comes from the simulator.
class TourFrames {
 public:
  TourFrames(const sim::SimulationSpec& spec, std::filesystem::path dir) : sim_(spec), dir_(std::move(dir)) {
    if (!dir_.empty()) std::filesystem::create_directories(dir_);
  }
  slam::StereoFrame frame(long i, bool& cached) {
    const auto& sp = sim_.spec();
    const int li = sp.stereo_pair[0], ri = sp.stereo_pair[1];
    cached = false;
    if (!dir_.empty()) {
      const auto l = path(i, "left"), r = path(i, "right");
      if (std::filesystem::exists(l) && std::filesystem::exists(r)) {
        const sim::FrameTruth t = sim_.truth(i);
        slam::StereoFrame s;
        s.index = t.index;
        s.time = t.t;
        s.left = cv::imread(l.string(), cv::IMREAD_GRAYSCALE);
        s.right = cv::imread(r.string(), cv::IMREAD_GRAYSCALE);
        s.head_T_left = sim_slam::pose_of(t.head_T_cam[static_cast<std::size_t>(li)]);
        s.head_T_right = sim_slam::pose_of(t.head_T_cam[static_cast<std::size_t>(ri)]);
        if (!s.left.empty() && !s.right.empty()) {
          cached = true;
          return s;
        }
      }
    }
    const sim::Frame f = sim_.render(i);
    slam::StereoFrame s = sim_slam::stereo_frame_of(f, li, ri);
    if (!dir_.empty()) {
      for (const auto& [img, which] : {std::pair{&s.left, "left"}, std::pair{&s.right, "right"}})
        detail::write_atomically(path(i, which), [&](const std::filesystem::path& tmp) {
          return cv::imwrite(tmp.string(), *img);
        });
    }
    return s;
  }
  [[nodiscard]] sim::FrameTruth truth(long i) const { return sim_.truth(i); }

 private:
  std::filesystem::path path(long i, const char* which) const {
    char name[48];
    std::snprintf(name, sizeof name, "%06ld_%s.png", i, which);
    return dir_ / name;
  }
  sim::Simulator sim_;
  std::filesystem::path dir_;
};

/// The tour's frames made on a second thread (the simulator and its
/// off-screen GL context live there), at most `depth` frames ahead of the
/// filters that take them on the calling thread: rendering and the two
/// filters share the machine's two cores. An exception on the producer is
/// rethrown by next().
class FramePipeline {
 public:
  struct Item {
    slam::StereoFrame frame;
    cga::Motord world_T_head;
    double render_ms = 0;
    bool cached = false;
    bool black = false, jumped = false;
  };
  FramePipeline(const sim::SimulationSpec& spec, const std::filesystem::path& cache, long frames, std::size_t depth = 4)
      : depth_(depth) {
    thread_ = std::thread([this, &spec, cache, frames] {
      try {
        TourFrames source(spec, cache);
        for (long i = 0; i < frames; ++i) {
          Item it;
          const Stopwatch sw;
          it.frame = source.frame(i, it.cached);
          const sim::FrameTruth truth = source.truth(i);
          it.world_T_head = sim_slam::pose_of(truth.world_T_head);
          it.black = truth.black;
          it.jumped = truth.jumped;
          it.render_ms = sw.ms();
          std::unique_lock lock(mutex_);
          room_.wait(lock, [&] { return queue_.size() < depth_ || stop_; });
          if (stop_) return;
          queue_.push_back(std::move(it));
          ready_.notify_one();
        }
      } catch (...) {
        const std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        ready_.notify_one();
      }
    });
  }
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;
  ~FramePipeline() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
      room_.notify_all();
    }
    thread_.join();
  }
  Item next() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || error_; });
    if (queue_.empty()) std::rethrow_exception(error_);
    Item it = std::move(queue_.front());
    queue_.pop_front();
    room_.notify_one();
    return it;
  }

 private:
  std::size_t depth_;
  std::mutex mutex_;
  std::condition_variable ready_, room_;
  std::deque<Item> queue_;
  std::exception_ptr error_;
  bool stop_ = false;
  std::thread thread_;
};

/// Re-sightings: an accepted landmark update whose landmark was last seen
/// (first sighting or accepted update) at least `gap` frames before.
std::vector<Resighting> find_resightings(const std::vector<TourFrame>& frames, const slam::StereoEkf& ekf, long gap,
                                         long after) {
  std::map<int, long> last;
  std::vector<Resighting> out;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& lr = frames[i].landmarks;
    if (!lr.updated) continue;
    for (const int id : lr.update.landmark_ids) {
      if (id < 0) continue;
      const auto it = last.find(id);
      if (it != last.end() && frames[i].index - it->second >= gap && i >= 1 && i + static_cast<std::size_t>(after) < frames.size()) {
        Resighting r;
        r.landmark = id;
        for (const auto& l : ekf.landmarks())
          if (l.id == id) r.label = l.label;
        r.frame = frames[i].index;
        r.previous = it->second;
        r.trace_before = position_trace(frames[i - 1].cov[1]);
        r.trace_after = position_trace(frames[i + static_cast<std::size_t>(after)].cov[1]);
        r.ratio = r.trace_after / r.trace_before;
        out.push_back(r);
      }
      last[id] = frames[i].index;
    }
  }
  return out;
}

double position_error(const cga::Motord& est, const cga::Motord& truth) {
  return (slam::translation_of(est) - slam::translation_of(truth)).norm();
}

double rotation_error_deg(const cga::Motord& est, const cga::Motord& truth) {
  const Eigen::Matrix3d d = slam::rotation_of(est).transpose() * slam::rotation_of(truth);
  return std::acos(std::clamp((d.trace() - 1) / 2, -1.0, 1.0)) / kDeg;
}

/// Each kidnap: when the landmark run was declared lost, its first fix after
/// the black frames (before the next kidnap), the fix's error, the error
/// `after` frames later; the points-only run's error after it.
std::vector<KidnapResult> kidnap_results(const std::vector<TourFrame>& frames, const std::vector<sim::Kidnap>& events) {
  std::vector<KidnapResult> out;
  const long n = static_cast<long>(frames.size());
  for (std::size_t e = 0; e < events.size(); ++e) {
    KidnapResult k;
    k.event = events[e];
    k.first_visible = k.event.frame + k.event.black_frames;
    const long end = e + 1 < events.size() ? events[e + 1].frame : n;
    if (k.event.frame < 1 || k.event.frame >= n) continue;
    const auto at = [&](long i) -> const TourFrame& { return frames[static_cast<std::size_t>(i)]; };
    k.jump_m = position_error(at(k.event.frame).truth, at(k.event.frame - 1).truth);
    for (long i = k.event.frame; i < end && k.lost < 0; ++i)
      if (at(i).landmarks.lost) k.lost = i;
    for (long i = k.event.frame; i < end && k.fix < 0; ++i)
      if (at(i).landmarks.relocalised && at(i).landmarks.fix) k.fix = i;
    double sum = 0;
    long count = 0;
    for (long i = std::min(k.first_visible, n); i < end; ++i, ++count) sum += position_error(at(i).est[0], at(i).truth);
    if (count > 0) k.points_mean_error_after = sum / static_cast<double>(count);
    if (k.fix >= 0) {
      const slam::Relocalisation& z = *at(k.fix).landmarks.fix;
      k.fix_landmarks = z.matched;
      k.fix_hypotheses = z.hypotheses;
      k.fix_position_error = position_error(z.world_T_head, at(k.fix).truth);
      k.fix_heading_error_deg = rotation_error_deg(z.world_T_head, at(k.fix).truth);
      const long a = std::min(k.fix + k.after, end - 1);
      k.after = a - k.fix;
      k.position_error_after = position_error(at(a).est[1], at(a).truth);
      k.rotation_error_deg_after = rotation_error_deg(at(a).est[1], at(a).truth);
      double worst = 0;
      for (long i = k.fix; i < end; ++i) worst = std::max(worst, position_error(at(i).est[1], at(i).truth));
      k.landmarks_max_error_after_fix = worst;
      if (k.fix + 10 < end) {
        k.trace_before_fix = position_trace(at(k.fix - 1).cov[1]);
        k.trace_after_fix = position_trace(at(k.fix + 10).cov[1]);
      }
    }
    out.push_back(k);
  }
  return out;
}

/// The scene's posters, the landmark run's sightings of each (an
/// observation's centre through the TRUE pose within `near` of the poster's
/// centre, its normal within 30 degrees) and the map landmarks on each (the
/// estimated centre within `near`, the normal within 30 degrees).
void poster_results(TourResult& r, const sim::Scene& scene) {
  constexpr double near = 0.5;
  const double cos_max = std::cos(30 * kDeg);
  for (const sim::Landmark& l : scene.landmarks()) {
    PosterResult p;
    p.name = l.name;
    p.centre = 0.25 * (l.corners[0] + l.corners[1] + l.corners[2] + l.corners[3]);
    // corners c0..c3 go around the quad, the texture's top-left at c0 and top-right at c1: facing (c1 - c0) x (c3 - c0)
    p.normal = (l.corners[1] - l.corners[0]).cross(l.corners[3] - l.corners[0]).normalized();
    r.posters.push_back(p);
  }
  const auto on = [&](const PosterResult& p, const Eigen::Vector3d& c, const Eigen::Vector3d& n) {
    return (c - p.centre).norm() < near && std::abs(n.dot(p.normal)) >= cos_max;
  };
  for (const TourFrame& f : r.frames) {
    const Eigen::Matrix3d R = slam::rotation_of(f.truth);
    const Eigen::Vector3d t = slam::translation_of(f.truth);
    for (const slam::LandmarkObservation& z : f.landmarks.observations)
      for (PosterResult& p : r.posters)
        if (on(p, R * z.centre + t, R * z.normal)) ++p.sightings;
  }
  for (const slam::MapLandmark& l : r.slam[1]->filter().landmarks()) {
    bool placed = false;
    for (PosterResult& p : r.posters)
      if (!placed && on(p, l.centre, l.normal())) {
        p.map_ids.push_back(l.id);
        placed = true;
      }
    r.spurious_landmarks += placed ? 0 : 1;
  }
}

}  // namespace

TourResult run_tour(const DemoScene& scene, const slam::SlamOptions& points, const slam::SlamOptions& landmarks,
                    std::shared_ptr<slam::LandmarkSensor> sensor, const std::filesystem::path& cache,
                    const Progress& progress) {
  TourResult r;
  const auto& spec = scene.tour;
  const stereo::StereoCalibration cal = sim::stereo_calibration(spec, spec.stereo_pair[0], spec.stereo_pair[1]);
  const long n = spec.frames;
  FramePipeline source(spec, cache, n);
  r.frames.reserve(static_cast<std::size_t>(n));
  progress("tour: " + std::to_string(n) + " stereo frames " + std::to_string(spec.cameras[0].camera.width()) + "x" +
           std::to_string(spec.cameras[0].camera.height()) + ", two EKF front ends (motor variant): points only, and "
           "points + Viola-Jones landmarks every " + std::to_string(landmarks.front_end.landmarks.every) + " frames");
  const Stopwatch all;
  for (long i = 0; i < n; ++i) {
    TourFrame tf;
    const FramePipeline::Item item = source.next();
    const slam::StereoFrame& f = item.frame;
    tf.render_ms = item.render_ms;
    r.cached_frames += item.cached ? 1 : 0;
    tf.index = i;
    tf.time = f.time;
    tf.truth = item.world_T_head;
    tf.black = item.black;
    tf.jumped = item.jumped;
    if (i == 0) {
      const slam::HeadState start = slam::head_state_at(tf.truth);
      r.slam[0] = std::make_unique<slam::StereoSlam>(cal, points, start);
      r.slam[1] = std::make_unique<slam::StereoSlam>(cal, landmarks, start, landmarks.initial.covariance(), sensor);
    }
    r.truth.push_back({f.time, tf.truth});
    // The head's own clock: one frame period. At a kidnap's jump the tour's
    // clock (f.time, the truth's) runs ahead; the filter is not told.
    const double dt = i == 0 ? 0.0 : 1.0 / spec.fps;
    for (int k = 0; k < 2; ++k) {
      Stopwatch s;
      slam::FrontEndReport rep = r.slam[k]->process(f.left, f.right, dt, f.head_T_left, f.head_T_right);
      tf.slam_ms[k] = s.ms();
      tf.est[k] = r.slam[k]->filter().world_T_head();
      tf.cov[k] = r.slam[k]->filter().pose_covariance();
      r.log[k].add(*r.slam[k], f.time, rep);
      if (k == 1) {
        tf.landmark_ms = rep.landmarks.us / 1000.0;
        tf.landmarks = std::move(rep.landmarks);
      }
    }
    r.frames.push_back(std::move(tf));
    if ((i + 1) % 50 == 0 || i + 1 == n) {
      const double s = all.ms() / 1000.0, rate = static_cast<double>(i + 1) / s;
      progress(fmt("tour: frame %.0f / %.0f (%.1f frames/s, ETA %.0f s)", static_cast<double>(i + 1),
                   static_cast<double>(n), rate, static_cast<double>(n - i - 1) / rate) +
               ", landmarks in the map " + std::to_string(r.slam[1]->filter().landmark_count()));
    }
  }
  for (int k = 0; k < 2; ++k) r.errors[k] = slam::evaluate_trajectory(r.log[k].trajectory, r.truth);
  const std::size_t before = spec.kidnaps.empty() ? r.truth.size()
                                                   : static_cast<std::size_t>(std::clamp<long>(spec.kidnaps.front().frame, 0, n));
  for (int k = 0; k < 2; ++k)
    r.errors_before_kidnap[k] = slam::evaluate_trajectory(
        {r.log[k].trajectory.begin(), r.log[k].trajectory.begin() + static_cast<std::ptrdiff_t>(before)},
        {r.truth.begin(), r.truth.begin() + static_cast<std::ptrdiff_t>(before)});
  r.kidnaps = kidnap_results(r.frames, spec.kidnaps);
  poster_results(r, spec.scene);
  // a re-sighting: seen again after 2 s out of sight; the trace 10 frames later
  r.resightings = find_resightings(r.frames, r.slam[1]->filter(), static_cast<long>(2 * spec.fps), 10);
  progress(fmt("tour: ATE %.3f m points only, %.3f m with landmarks; %.0f landmark re-sightings",
               r.errors[0].ate_rmse, r.errors[1].ate_rmse, static_cast<double>(r.resightings.size())));
  for (const KidnapResult& k : r.kidnaps)
    progress(fmt("tour: kidnap at frame %.0f (head carried %.2f m): ", static_cast<double>(k.event.frame), k.jump_m) +
             (k.fix < 0 ? std::string("no relocalisation")
                        : fmt("relocalised at frame %.0f from %.0f landmarks, %.3f m / %.2f deg", static_cast<double>(k.fix),
                              k.fix_landmarks, k.fix_position_error, k.fix_heading_error_deg)) +
             fmt("; points only: %.2f m mean error after it", k.points_mean_error_after));
  int mapped = 0, seen = 0;
  for (const PosterResult& p : r.posters) {
    seen += p.sightings > 0 ? 1 : 0;
    mapped += p.map_ids.empty() ? 0 : 1;
  }
  progress(fmt("tour: landmark map: %.0f landmarks, %.0f of %.0f posters seen are mapped, %.0f on no poster",
               static_cast<double>(r.slam[1]->filter().landmark_count()), mapped, seen, r.spurious_landmarks));
  return r;
}

GazeResult run_gaze(const DemoScene& scene, const Progress& progress) {
  GazeResult g;
  foveation::GazeOptions options;  // the defaults: PD with commanded feed-forward
  progress("gaze: " + std::to_string(scene.gaze.frames) + " frames, 4 cameras (wide + narrow per eye): centre the " +
           scene.gaze_target + " in the narrow views");
  // The last frame's views and truth, for the cyclopean view.
  std::optional<sim::FrameTruth> last_truth;
  cv::Mat depth_left;
  std::optional<foveation::Ellipse> narrow_ellipse;
  const Stopwatch sw;
  const std::vector<fov_loop::Record> rec =
      fov_loop::run_rendered(options, scene.gaze, scene.gaze_target, [&](const fov_loop::RenderedFrame& f) {
        last_truth = f.frame->truth;
        g.wide_left = f.frame->views.at(0).image.clone();
        depth_left = f.frame->views.at(0).depth.clone();
        g.narrow_left = f.frame->views.at(2).image.clone();
        narrow_ellipse = f.narrow_left;
      });
  g.frame_ms = sw.ms() / std::max<double>(1, static_cast<double>(rec.size()));
  for (const auto& r : rec) {
    g.t.push_back(r.t);
    g.error_left_px.push_back(r.narrow_left_px);
    g.error_right_px.push_back(r.narrow_right_px);
    g.seen.push_back(r.seen);
  }
  if (rec.empty() || !last_truth) throw InvalidArgument("demo: the gaze set-up has no frames");
  // settling: from then on the left error stays within 10 px; RMS of both eyes over the last second
  const double end = rec.back().t;
  g.tail_from_s = std::max(rec.front().t, end - 1.0);
  const auto fig = fov_loop::figures(rec, 0.0, end + 1e-9, 10.0);
  g.settling_s = fig.settling;
  double ss = 0;
  int n = 0;
  for (const auto& r : rec)
    if (r.t >= g.tail_from_s) {
      ss += 0.5 * (r.narrow_left_px * r.narrow_left_px + r.narrow_right_px * r.narrow_right_px);
      ++n;
    }
  g.rms_tail_px = std::sqrt(ss / std::max(1, n));
  g.final_px = std::max(rec.back().narrow_left_px, rec.back().narrow_right_px);
  if (narrow_ellipse) {
    try {
      g.window = foveation::warp_window(g.narrow_left, *narrow_ellipse).image;
    } catch (const InvalidArgument&) {  // the predicted ellipse outside the narrow view: no window
    }
  }
  progress(fmt("gaze: settled (10 px) at %.2f s, RMS over the last second %.2f px, %.1f ms/frame", g.settling_s,
               g.rms_tail_px, g.frame_ms));

  // The cyclopean view of the last frame: the left wide view's pixels (every
  // 4th, at their rendered depth) in the head frame, drawn around the
  // egocentre with the horopter of the current fixation.
  const Stopwatch cw;
  const camera::Rigd rig = sim::rig(scene.gaze, last_truth->joints);
  const binocular::StereoRig stereo_rig = binocular::StereoRig::from_rig(rig);
  const auto& model = scene.gaze.cameras.at(0).camera;
  const Eigen::Isometry3d head_T_cam = last_truth->head_T_cam.at(0);
  std::vector<binocular::Vec3d> points;
  for (int v = 0; v < depth_left.rows; v += 4)
    for (int u = 0; u < depth_left.cols; u += 4) {
      const float z = depth_left.at<float>(v, u);
      if (!(z > 0)) continue;
      const auto ray = model.ray(Eigen::Vector2d(u, v));
      if (!ray) continue;
      const Eigen::Vector3d X = head_T_cam * (static_cast<double>(z) * *ray);
      points.push_back(cga::to_vec3(X));
    }
  binocular::CyclopeanOptions co;
  co.width = 800;
  co.height = 600;
  const binocular::CyclopeanView view = binocular::render_cyclopean(stereo_rig, points, co);
  g.cyclopean = view.image;
  g.cyclopean_points = view.drawn;
  g.world_T_head = last_truth->world_T_head;
  if (const auto F = stereo_rig.fixation_point()) {
    const binocular::HoropterPencil pencil(stereo_rig);
    g.fixation_world = g.world_T_head * cga::to_eigen(*F);
    if (const auto s = pencil.sphere_through(*F)) {
      g.horopter_centre_world = g.world_T_head * cga::to_eigen(s->first.centre());
      g.horopter_radius = s->first.radius();
    }
  }
  g.vergence_deg = stereo_rig.vergence() / kDeg;
  g.cyclopean_ms = cw.ms();
  return g;
}

RecognitionResult run_recognition(const DemoScene& scene, const Progress& progress) {
  RecognitionResult r;
  for (const auto& o : scene.objects) r.classes.push_back(o.name);
  const std::size_t nc = r.classes.size();
  foveation::WindowOptions wo;
  wo.width = scene.window_width;
  wo.height = scene.window_height;
  recognition::JetOptions jo;
  jo.width = scene.window_width;
  jo.height = scene.window_height;
  recognition::JetRecognizer rec(jo, recognition::JetClassifierKind::svm);
  progress("recognition: " + std::to_string(nc) + " objects, windows " + std::to_string(wo.width) + "x" +
           std::to_string(wo.height) + ", jet layout " + std::to_string(rec.layout().points.size()) + " points x " +
           std::to_string(rec.layout().kernels.size()) + " kernels, jet-kernel SVM trained in this run");
  double render_ms = 0, features_ms = 0;
  int views = 0, windows = 0;
  std::vector<cv::Mat> example(nc);
  // The windows of one set: every view of every object, the object cut from
  // its mask by the ellipse of its moments (the tracker's window, Ude & Asfour).
  auto windows_of = [&](const std::vector<sim::SimulationSpec>& specs, bool keep_example, std::vector<int>& labels) {
    cv::Mat features;
    for (std::size_t k = 0; k < specs.size(); ++k) {
      sim::Simulator s(specs[k]);
      const int object = fov_loop::object_index(specs[k], r.classes[k]);
      for (long f = 0; f < specs[k].frames; ++f) {
        Stopwatch sw;
        const sim::View v = s.render_camera(s.truth(f), 0);
        render_ms += sw.ms();
        ++views;
        const cv::Moments m = cv::moments(sim::object_mask(v, object), true);
        if (m.m00 < 20) continue;  // hidden from this view
        const cv::Mat w = foveation::warp_window(v.image, foveation::Ellipse::from_moments(m), wo).image;
        Stopwatch fw;
        features.push_back(rec.features(w));
        features_ms += fw.ms();
        ++windows;
        labels.push_back(static_cast<int>(k));
        if (keep_example && example[k].empty()) example[k] = w.clone();
      }
    }
    return features;
  };
  std::vector<int> train_labels, test_labels;
  const cv::Mat train = windows_of(scene.train_views, false, train_labels);
  Stopwatch tw;
  rec.train(train, train_labels, r.classes);
  r.train_ms = tw.ms();
  const cv::Mat test = windows_of(scene.test_views, true, test_labels);
  r.train_views = train.rows;
  r.test_views = test.rows;
  r.confusion.assign(nc, std::vector<int>(nc, 0));
  std::vector<int> predicted;
  Stopwatch pw;
  for (int i = 0; i < test.rows; ++i) predicted.push_back(rec.predict_features(test.row(i)));
  r.predict_ms = pw.ms() / std::max(1, test.rows);
  for (std::size_t i = 0; i < predicted.size(); ++i)
    ++r.confusion[static_cast<std::size_t>(test_labels[i])][static_cast<std::size_t>(predicted[i])];
  r.accuracy = recognition::accuracy(predicted, test_labels);
  r.render_ms = render_ms / std::max(1, views);
  r.features_ms = features_ms / std::max(1, windows);
  std::vector<cv::Mat> row;
  for (const auto& e : example)
    row.push_back(e.empty() ? cv::Mat(wo.height, wo.width, CV_8UC3, cv::Scalar::all(0)) : e);
  cv::hconcat(row, r.examples);
  progress(fmt("recognition: %.0f training and %.0f test windows, accuracy %.1f %%", r.train_views, r.test_views,
               100 * r.accuracy));
  return r;
}

}  // namespace horopter::demo
