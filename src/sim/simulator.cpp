#include "horopter/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "horopter/error.hpp"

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
  FrameTruth f;
  f.index = frame;
  const double t0 = spec_.trajectory.keys().empty() ? 0 : spec_.trajectory.keys().front().t;
  f.t = t0 + static_cast<double>(frame) / spec_.fps;
  const TrajectorySample s = spec_.trajectory.at(f.t);
  f.world_T_base = s.world_T_base;
  f.joints = s.joints;
  f.world_T_head = s.world_T_base * base_T_head(spec_.head, s.joints);
  for (const auto& c : spec_.cameras) f.head_T_cam.push_back(head_T_camera(spec_.head, c, s.joints));
  return f;
}

View Simulator::render_camera(const FrameTruth& truth, int camera) {
  const auto i = static_cast<std::size_t>(camera);
  View v = renderer_.render(spec_.cameras.at(i).camera, truth.world_T_head * truth.head_T_cam.at(i));
  apply_sensor(v.image, spec_.sensor, spec_.seed, truth.index, camera, truth.t);
  return v;
}

Frame Simulator::render(long frame) {
  Frame f;
  f.truth = truth(frame);
  for (int c = 0; c < static_cast<int>(spec_.cameras.size()); ++c) f.views.push_back(render_camera(f.truth, c));
  f.landmarks = landmark_boxes(f.truth, f.views);
  return f;
}

std::vector<LandmarkBox> Simulator::landmark_boxes(const FrameTruth& truth, const std::vector<View>& views) const {
  std::vector<LandmarkBox> out;
  const double near = spec_.render.near;
  for (int c = 0; c < static_cast<int>(spec_.cameras.size()) && c < static_cast<int>(views.size()); ++c) {
    const PinholeCamera& cam = spec_.cameras[static_cast<std::size_t>(c)].camera;
    const Eigen::Isometry3d cam_T_world =
        (truth.world_T_head * truth.head_T_cam[static_cast<std::size_t>(c)]).inverse(Eigen::Isometry);
    const cv::Mat& depth = views[static_cast<std::size_t>(c)].depth;
    for (const auto& l : spec_.scene.landmarks()) {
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
