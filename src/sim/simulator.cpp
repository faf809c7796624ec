#include "horopter/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "horopter/camera/convert.hpp"
#include "horopter/error.hpp"
#include "horopter/sim/random.hpp"

namespace horopter::sim {

camera::Rigd rig(const SimulationSpec& spec, const JointAngles& q) {
  return head_rig(spec.head, spec.cameras, q, static_cast<std::size_t>(spec.stereo_pair[0]),
                  static_cast<std::size_t>(spec.stereo_pair[1]));
}

camera::StereoCalibration stereo_calibration(const SimulationSpec& spec, int l, int r, const JointAngles& q) {
  const int n = static_cast<int>(spec.cameras.size());
  if (l < 0 || l >= n || r < 0 || r >= n)
    throw InvalidArgument("sim::stereo_calibration: camera index out of range", {},
                          std::to_string(l) + ", " + std::to_string(r) + " of " + std::to_string(n));
  return camera::stereo_calibration(rig(spec, q), static_cast<std::size_t>(l), static_cast<std::size_t>(r));
}

Simulator::Simulator(SimulationSpec spec) : spec_(std::move(spec)), renderer_(spec_.scene, spec_.render) {}

FrameTruth Simulator::truth(long frame) const {
  if (frame < 0 || frame >= spec_.frames)
    throw InvalidArgument("simulator: frame index out of range", spec_.source, std::to_string(frame));
  return truth_at(frame, nullptr);
}

FrameTruth Simulator::truth_at(long frame, const JointAngles* joints) const {
  FrameTruth f;
  f.index = frame;
  const double t0 = spec_.trajectory.keys().empty() ? 0 : spec_.trajectory.keys().front().t;
  f.t = t0 + static_cast<double>(frame) / spec_.fps;
  for (const Kidnap& k : spec_.kidnaps) {
    if (frame >= k.frame) f.t += k.skip;
    if (frame >= k.frame && frame < k.frame + k.black_frames) f.black = true;
    if (frame == k.frame && k.skip > 0) f.jumped = true;
  }
  TrajectorySample s = spec_.trajectory.at(f.t);
  if (joints) s.joints = *joints;
  f.world_T_base = s.world_T_base;
  f.joints = s.joints;
  f.world_T_head = s.world_T_base * base_T_head(spec_.head, s.joints);
  for (const auto& c : spec_.cameras) f.head_T_cam.push_back(head_T_camera(spec_.head, c, s.joints));
  return f;
}

cv::Mat object_mask(const View& view, int object) { return view.ids == object_id(object); }

std::vector<ObjectView> object_views(const Scene& scene, const View& view, int camera) {
  std::vector<ObjectView> out;
  const int n = static_cast<int>(scene.objects().size());
  std::vector<int> xmin(static_cast<std::size_t>(n), 1 << 30), ymin(xmin), xmax(static_cast<std::size_t>(n), -1),
      ymax(xmax), count(static_cast<std::size_t>(n), 0);
  for (int y = 0; y < view.ids.rows; ++y) {
    const unsigned char* p = view.ids.ptr<unsigned char>(y);
    for (int x = 0; x < view.ids.cols; ++x) {
      const int k = p[x] - object_id(0);
      if (k < 0 || k >= n) continue;
      const auto ku = static_cast<std::size_t>(k);
      xmin[ku] = std::min(xmin[ku], x);
      xmax[ku] = std::max(xmax[ku], x);
      ymin[ku] = std::min(ymin[ku], y);
      ymax[ku] = std::max(ymax[ku], y);
      ++count[ku];
    }
  }
  for (int k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    ObjectView o;
    o.camera = camera;
    o.object = k;
    o.name = scene.objects()[ku].name;
    o.visible_pixels = count[ku];
    if (count[ku] > 0) {
      o.x_min = xmin[ku] - 0.5;
      o.x_max = xmax[ku] + 0.5;
      o.y_min = ymin[ku] - 0.5;
      o.y_max = ymax[ku] + 0.5;
    }
    if (ku < view.silhouette_pixels.size()) o.silhouette_pixels = view.silhouette_pixels[ku];
    if (o.silhouette_pixels > 0)
      o.visible_fraction = std::min(1.0, static_cast<double>(o.visible_pixels) / o.silhouette_pixels);
    out.push_back(o);
  }
  return out;
}

View Simulator::render_camera(const FrameTruth& truth, int camera) {
  const auto i = static_cast<std::size_t>(camera);
  if (truth.black) {  // a kidnap's black frame: nothing is rendered, every pixel is 0
    const PinholeCamera& c = spec_.cameras.at(i).camera;
    View v;
    v.image = cv::Mat(c.height(), c.width(), CV_8UC3, cv::Scalar::all(0));
    v.depth = cv::Mat(c.height(), c.width(), CV_32F, cv::Scalar(0));
    v.ids = cv::Mat(c.height(), c.width(), CV_8U, cv::Scalar(0));
    if (!spec_.scene.objects().empty()) v.silhouette_pixels.assign(spec_.scene.objects().size(), 0);
    return v;
  }
  View v = renderer_.render(spec_.cameras.at(i).camera, truth.world_T_head * truth.head_T_cam.at(i), world(truth),
                            !spec_.scene.objects().empty());
  apply_sensor(v.image, spec_.sensor, spec_.seed, truth.index, camera, truth.t);
  return v;
}

const DrivenHead& Simulator::driven_head() {
  if (!head_) {
    const double t0 = spec_.trajectory.keys().empty() ? 0 : spec_.trajectory.keys().front().t;
    head_.emplace(spec_.actuators, spec_.fps, spec_.trajectory.at(t0).joints, mix_seed(spec_.seed, hash_name("actuators")));
  }
  return *head_;
}

Frame Simulator::step(const JointCommand& command) {
  (void)driven_head();
  const long n = head_->steps();
  const HeadStep hs = head_->step(command);
  Frame f = render_truth(truth_at(n, &hs.joints));
  f.drive = hs;
  return f;
}

Frame Simulator::render(long frame) { return render_truth(truth(frame)); }

Frame Simulator::render_truth(FrameTruth truth) {
  Frame f;
  f.truth = std::move(truth);
  for (int c = 0; c < static_cast<int>(spec_.cameras.size()); ++c) f.views.push_back(render_camera(f.truth, c));
  f.landmarks = landmark_boxes(f.truth, f.views);
  const WorldState w = world(f.truth);
  for (std::size_t k = 0; k < w.world_T_object.size(); ++k)
    f.objects.push_back(ObjectTruth{static_cast<int>(k), spec_.scene.objects()[k].name,
                                    camera::motor_from_isometry(w.world_T_object[k])});
  for (int c = 0; c < static_cast<int>(f.views.size()); ++c) {
    auto ov = object_views(spec_.scene, f.views[static_cast<std::size_t>(c)], c);
    f.object_views.insert(f.object_views.end(), ov.begin(), ov.end());
  }
  f.lights = w.lights;
  return f;
}

std::vector<LandmarkBox> Simulator::landmark_boxes(const FrameTruth& truth, const std::vector<View>& views) const {
  std::vector<LandmarkBox> out;
  if (truth.black) return out;  // nothing is seen in a black frame
  const double near = spec_.render.near;
  const WorldState w = world(truth);
  for (int c = 0; c < static_cast<int>(spec_.cameras.size()) && c < static_cast<int>(views.size()); ++c) {
    const PinholeCamera& cam = spec_.cameras[static_cast<std::size_t>(c)].camera;
    const Eigen::Isometry3d cam_T_world =
        (truth.world_T_head * truth.head_T_cam[static_cast<std::size_t>(c)]).inverse(Eigen::Isometry);
    const cv::Mat& depth = views[static_cast<std::size_t>(c)].depth;
    for (const auto& landmark : spec_.scene.landmarks()) {
      Landmark l = landmark;  // corners in the world
      if (l.object >= 0)
        for (auto& c4 : l.corners) c4 = w.world_T_object.at(static_cast<std::size_t>(l.object)) * c4;
      const Eigen::Vector3d o = l.corners[0], eu = l.corners[1] - l.corners[0], ev = l.corners[3] - l.corners[0];
      // Visible share of a 12 x 12 grid of cell centres.
      int seen = 0;
      constexpr int G = 12;
      for (int j = 0; j < G; ++j)
        for (int i = 0; i < G; ++i) {
          const Eigen::Vector3d X = cam_T_world * (o + eu * ((i + 0.5) / G) + ev * ((j + 0.5) / G));
          if (X.z() <= near) continue;
          const Eigen::Vector2d p = cam.project(X);
          const long u = std::lround(p.x()), v = std::lround(p.y());
          if (u < 0 || v < 0 || u >= cam.width() || v >= cam.height()) continue;
          const float d = depth.empty() ? static_cast<float>(X.z()) : depth.at<float>(static_cast<int>(v), static_cast<int>(u));
          if (d > 0 && std::abs(d - X.z()) <= 0.01 * X.z()) ++seen;
        }
      if (seen == 0) continue;
      LandmarkBox b;
      b.camera = c;
      b.name = l.name;
      b.visible_fraction = static_cast<double>(seen) / (G * G);
      b.x_min = b.y_min = 1e300;
      b.x_max = b.y_max = -1e300;
      constexpr int S = 32;
      for (int e = 0; e < 4; ++e)
        for (int k = 0; k <= S; ++k) {
          const Eigen::Vector3d a = l.corners[static_cast<std::size_t>(e)], bb = l.corners[static_cast<std::size_t>((e + 1) % 4)];
          const Eigen::Vector3d X = cam_T_world * (a + (bb - a) * (static_cast<double>(k) / S));
          if (X.z() <= near) continue;
          const Eigen::Vector2d p = cam.project(X);
          b.x_min = std::min(b.x_min, p.x());
          b.y_min = std::min(b.y_min, p.y());
          b.x_max = std::max(b.x_max, p.x());
          b.y_max = std::max(b.y_max, p.y());
        }
      b.x_min = std::clamp(b.x_min, -0.5, cam.width() - 0.5);
      b.x_max = std::clamp(b.x_max, -0.5, cam.width() - 0.5);
      b.y_min = std::clamp(b.y_min, -0.5, cam.height() - 0.5);
      b.y_max = std::clamp(b.y_max, -0.5, cam.height() - 0.5);
      out.push_back(b);
    }
  }
  return out;
}

}  // namespace horopter::sim
